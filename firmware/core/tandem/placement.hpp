// Placement of the demonstration in the world: the similarity transform of eqs (2)-(3).
//
//   world = s_L R (demo - x_d^1) + x_start
//
// The kd-tree lives in the demonstration's own frame; queries are mapped into it with
// toDemo() and results mapped back with toWorld()/velocityToWorld(), so that a moving
// start/goal never rebuilds the tree (a similarity keeps nearest-neighbour order).
#pragma once

#include "tandem/types.hpp"

namespace tandem {

struct Placement {
  double scale = 1.0;                // s_L
  Mat3 rotation = Mat3::Identity();  // R
  Vec3 demo_origin = Vec3::Zero();   // x_d^1, in the demonstration frame
  Vec3 world_origin = Vec3::Zero();  // x_start (or the explicit translation)

  Vec3 toWorld(const Vec3& demo_point) const;
  Vec3 toDemo(const Vec3& world_point) const;
  Vec3 velocityToWorld(const Vec3& demo_velocity) const;
};

enum class PlacementError {
  kNone,
  kDegenerateDemonstration,
  kStartEqualsGoal,
  kNonFinite,
  kBadExplicitPlacement,
  kExtentOverflow
};

// Smallest |x_goal - x_start| (and demonstration extent) accepted, in m.
constexpr double kMinPlacementExtent = 1e-6;

// Rodrigues' rotation taking the unit vector `from` onto the unit vector `to` (the
// minimal one, continuous in both but at exact anti-parallel). For exactly anti-parallel
// vectors: a rotation of pi about the axis orthogonal to `from` built from the coordinate
// axis least aligned with it (deterministic).
Mat3 alignRotation(const Vec3& from, const Vec3& to);

// Eqs (2)-(3): scale and rotation from a start and goal. Fails (and leaves `out` as it
// was) if start equals goal or the demonstration's first and last points coincide.
PlacementError placementFromStartGoal(const Vec3& demo_first, const Vec3& demo_last, const Vec3& x_start,
                                      const Vec3& x_goal, Placement& out);

// Explicit placement for closed-loop tasks: world = scale R (demo - demo_first) + translation.
PlacementError explicitPlacement(const Vec3& demo_first, double scale, const Mat3& rotation,
                                 const Vec3& translation, Placement& out);

const char* toString(PlacementError e);

}  // namespace tandem
