#include "tandem/placement.hpp"

#include <cmath>

#include "tandem/so3.hpp"

namespace tandem {

Vec3 Placement::toWorld(const Vec3& demo_point) const {
  return scale * (rotation * (demo_point - demo_origin)) + world_origin;  // eq (3)
}

Vec3 Placement::toDemo(const Vec3& world_point) const {
  return rotation.transpose() * (world_point - world_origin) / scale + demo_origin;
}

Vec3 Placement::velocityToWorld(const Vec3& demo_velocity) const {
  return scale * (rotation * demo_velocity);
}

// Rodrigues' formula in axis-angle form, R = I + sin K + (1 - cos) K^2 with K = [v / |v|]x,
// v = from x to, sin = |v|, cos = from . to: continuous up to exact anti-parallel and exact
// to rounding in the whole range (the form I + [v]x + [v]x^2 / (1 + cos) loses accuracy
// where 1 + cos cancels, which forced a branch at 1 + cos = 1e-6 and a jump across it).
Mat3 alignRotation(const Vec3& from, const Vec3& to) {
  const Vec3 v = from.cross(to);
  const double sine = v.norm(), cosine = from.dot(to);
  if (sine > 1e-300) {  // (also where v underflows: as parallel or anti-parallel below)
    // The axis, made orthogonal to `from` again: near anti-parallel v carries the rounding
    // of its inputs as a direction error eps / |v|, which would otherwise tilt R from onto
    // a point up to 2 eps / |v| from `to`.
    Vec3 n = v / sine;
    n = (n - n.dot(from) * from).normalized();
    const Mat3 k = skew(n);
    return Mat3::Identity() + sine * k + (1.0 - cosine) * (k * k);
  }
  if (cosine > 0.0) return Mat3::Identity();
  // Exactly anti-parallel: pi about u, orthogonal to `from`, from the coordinate axis least
  // aligned with it (deterministic): R = 2 u u^T - I.
  Eigen::Index axis = 0;
  from.cwiseAbs().minCoeff(&axis);
  const Vec3 u = from.cross(Vec3::Unit(axis)).normalized();
  return 2.0 * u * u.transpose() - Mat3::Identity();
}

PlacementError placementFromStartGoal(const Vec3& demo_first, const Vec3& demo_last, const Vec3& x_start,
                                      const Vec3& x_goal, Placement& out) {
  if (!allFinite(demo_first) || !allFinite(demo_last) || !allFinite(x_start) || !allFinite(x_goal)) {
    return PlacementError::kNonFinite;
  }
  const Vec3 d_demo = demo_last - demo_first;
  const Vec3 d_new = x_goal - x_start;
  const double l_demo = d_demo.norm();
  const double l_new = d_new.norm();
  if (!std::isfinite(l_demo) || !std::isfinite(l_new)) return PlacementError::kExtentOverflow;
  if (l_demo < kMinPlacementExtent) return PlacementError::kDegenerateDemonstration;
  if (l_new < kMinPlacementExtent) return PlacementError::kStartEqualsGoal;
  const double scale = l_new / l_demo;  // eq (2)
  if (!std::isfinite(scale)) return PlacementError::kExtentOverflow;
  out.scale = scale;
  out.rotation = alignRotation(d_demo / l_demo, d_new / l_new);
  out.demo_origin = demo_first;
  out.world_origin = x_start;
  return PlacementError::kNone;
}

PlacementError explicitPlacement(const Vec3& demo_first, double scale, const Mat3& rotation,
                                 const Vec3& translation, Placement& out) {
  if (!allFinite(demo_first) || !std::isfinite(scale) || !allFinite(rotation) || !allFinite(translation)) {
    return PlacementError::kNonFinite;
  }
  const bool orthonormal =
      (rotation.transpose() * rotation - Mat3::Identity()).cwiseAbs().maxCoeff() < 1e-9 &&
      rotation.determinant() > 0.0;
  if (!(scale > 0.0) || !orthonormal) return PlacementError::kBadExplicitPlacement;
  out.scale = scale;
  out.rotation = rotation;
  out.demo_origin = demo_first;
  out.world_origin = translation;
  return PlacementError::kNone;
}

const char* toString(PlacementError e) {
  switch (e) {
    case PlacementError::kNone:
      return "ok";
    case PlacementError::kDegenerateDemonstration:
      return "the demonstration's first and last points coincide (closed loop: use an explicit placement)";
    case PlacementError::kStartEqualsGoal:
      return "start equals goal";
    case PlacementError::kNonFinite:
      return "non-finite start, goal or placement";
    case PlacementError::kBadExplicitPlacement:
      return "scale must be > 0 and rotation orthonormal with det +1";
    case PlacementError::kExtentOverflow:
      return "the start-goal or demonstration extent, or their ratio (the scale), overflows";
  }
  return "unknown";
}

}  // namespace tandem
