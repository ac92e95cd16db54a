#include "tandem/spatial_spring.hpp"

#include "tandem/so3.hpp"

namespace tandem {
// R_ref^T R with eta >= 0 written out here (no helper call: the tick computes it once).
PoseDifference poseDifference(const Pose& pose, const Pose& reference) {
  PoseDifference d;
  d.dx = pose.position - reference.position;
  d.relative = reference.orientation.conjugate() * pose.orientation;
  if (d.relative.w() < 0.0) d.relative.coeffs() = -d.relative.coeffs();
  d.reference = reference.orientation;
  return d;
}

Vec6 poseError(const PoseDifference& d) {
  Vec6 e;
  e.head<3>() = d.dx;
  e.tail<3>() = d.reference * logMap(d.relative);
  return e;
}

Vec6 poseError(const Pose& pose, const Pose& reference) { return poseError(poseDifference(pose, reference)); }

// The moment 2 R_ref (eta I + [eps]x) K_r eps written out in each (a helper was not inlined
// on the board).
Vec6 springWrench(const Vec6& stiffness, const PoseDifference& d) {
  Vec6 w;
  w.head<3>() = stiffness.head<3>().cwiseProduct(d.dx);
  const Vec3 eps = d.relative.vec();
  const Vec3 k_eps = stiffness.tail<3>().cwiseProduct(eps);
  w.tail<3>() = 2.0 * (d.reference * (d.relative.w() * k_eps + eps.cross(k_eps)));
  return w;
}

Vec6 springWrench(const Vec6& stiffness, const Pose& pose, const Pose& reference) {
  return springWrench(stiffness, poseDifference(pose, reference));
}

void springWrenches(const Vec6& k_a, const Vec6& k_b, const PoseDifference& d, Vec6& a, Vec6& b) {
  const Vec3 dx = d.dx;  // local copies: a and b may alias d for the compiler
  const Quat relative = d.relative, reference = d.reference;
  const Vec3 eps = relative.vec();
  const Vec3 ka_eps = k_a.tail<3>().cwiseProduct(eps);
  const Vec3 kb_eps = k_b.tail<3>().cwiseProduct(eps);
  a.head<3>() = k_a.head<3>().cwiseProduct(dx);
  b.head<3>() = k_b.head<3>().cwiseProduct(dx);
  a.tail<3>() = 2.0 * (reference * (relative.w() * ka_eps + eps.cross(ka_eps)));
  b.tail<3>() = 2.0 * (reference * (relative.w() * kb_eps + eps.cross(kb_eps)));
}

double springEnergy(const Vec6& stiffness, const Pose& pose, const Pose& reference) {
  return springEnergy(stiffness, poseDifference(pose, reference));
}

double springEnergy(const Vec6& stiffness, const PoseDifference& d) {
  const Vec3& dx = d.dx;
  const Vec3 eps = d.relative.vec();
  return 0.5 * dx.dot(stiffness.head<3>().cwiseProduct(dx)) +
         2.0 * eps.dot(stiffness.tail<3>().cwiseProduct(eps));
}

}  // namespace tandem
