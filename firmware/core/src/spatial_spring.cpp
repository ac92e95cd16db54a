#include "tandem/spatial_spring.hpp"

#include "tandem/so3.hpp"

namespace tandem {
namespace {

// Unit quaternion of R_ref^T R with non-negative scalar part.
Quat relativeOrientation(const Pose& pose, const Pose& reference) {
  Quat q = reference.orientation.conjugate() * pose.orientation;
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  return q;
}

}  // namespace

Vec6 poseError(const Pose& pose, const Pose& reference) {
  Vec6 e;
  e.head<3>() = pose.position - reference.position;
  e.tail<3>() = reference.orientation * logMap(relativeOrientation(pose, reference));
  return e;
}

Vec6 springWrench(const Vec6& stiffness, const Pose& pose, const Pose& reference) {
  Vec6 w;
  w.head<3>() = stiffness.head<3>().cwiseProduct(pose.position - reference.position);
  const Quat q = relativeOrientation(pose, reference);
  const Vec3 eps = q.vec();
  const Vec3 k_eps = stiffness.tail<3>().cwiseProduct(eps);
  w.tail<3>() = 2.0 * (reference.orientation * (q.w() * k_eps + eps.cross(k_eps)));
  return w;
}

void springWrenches(const Vec6& k_a, const Vec6& k_b, const Pose& pose, const Pose& reference, Vec6& a,
                    Vec6& b) {
  const Vec3 dx = pose.position - reference.position;
  const Quat q = relativeOrientation(pose, reference);
  const Vec3 eps = q.vec();
  const Vec3 ka_eps = k_a.tail<3>().cwiseProduct(eps);
  const Vec3 kb_eps = k_b.tail<3>().cwiseProduct(eps);
  a.head<3>() = k_a.head<3>().cwiseProduct(dx);
  b.head<3>() = k_b.head<3>().cwiseProduct(dx);
  a.tail<3>() = 2.0 * (reference.orientation * (q.w() * ka_eps + eps.cross(ka_eps)));
  b.tail<3>() = 2.0 * (reference.orientation * (q.w() * kb_eps + eps.cross(kb_eps)));
}

double springEnergy(const Vec6& stiffness, const Pose& pose, const Pose& reference) {
  const Vec3 dx = pose.position - reference.position;
  const Vec3 eps = relativeOrientation(pose, reference).vec();
  return 0.5 * dx.dot(stiffness.head<3>().cwiseProduct(dx)) +
         2.0 * eps.dot(stiffness.tail<3>().cwiseProduct(eps));
}

}  // namespace tandem
