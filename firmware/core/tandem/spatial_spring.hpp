// A 6-D spring between a pose and a reference pose that derives from a potential.
//
// Translation: U_t = 1/2 dx^T K_t dx, dx = x - x_ref (world frame).
// Rotation (Caccavale/Siciliano quaternion form): with (eta, eps) the unit quaternion of
// R_ref^T R (eta >= 0), U_r = 2 eps^T K_r eps, K_r diagonal in the reference frame. Its
// wrench on the angular-velocity error omega - omega_ref (world) is
//   m = 2 R_ref (eta I + [eps]x) K_r eps,
// so that d/dt U_r = (omega - omega_ref)^T m exactly; for small angles m ~= K_r * angle.
#pragma once

#include "tandem/types.hpp"

namespace tandem {

// What the pose error and the springs share, computed once a tick: dx = x - x_ref (world),
// the unit quaternion (eta, eps) of R_ref^T R with eta >= 0, and R_ref.
// (poseDifference fills every field; no default values, which the board would store first.)
struct PoseDifference {
  Vec3 dx;
  Quat relative;
  Quat reference;
};
PoseDifference poseDifference(const Pose& pose, const Pose& reference);

// Pose error e of eq (21): [x - x_ref; R_ref log(R_ref^T R)] (world frame).
Vec6 poseError(const PoseDifference& d);
Vec6 poseError(const Pose& pose, const Pose& reference);

// The spring's restoring direction: the control applies -springWrench(K, ...).
Vec6 springWrench(const Vec6& stiffness, const PoseDifference& d);
Vec6 springWrench(const Vec6& stiffness, const Pose& pose, const Pose& reference);

// Two springs on the same pose difference: a = springWrench(k_a, d), b = springWrench(k_b, d).
void springWrenches(const Vec6& k_a, const Vec6& k_b, const PoseDifference& d, Vec6& a, Vec6& b);

// Its potential energy U_t + U_r (J).
double springEnergy(const Vec6& stiffness, const PoseDifference& d);
double springEnergy(const Vec6& stiffness, const Pose& pose, const Pose& reference);

}  // namespace tandem
