// The time-invariant motion generator: the virtual potential field of eqs (4)-(16).
//
// Given the measured pose, the placement of the demonstration and the obstacles, it
// returns the reference linear and angular velocity and the reference wrench (eq 1).
#pragma once

#include <cstdint>

#include "tandem/demonstration.hpp"
#include "tandem/obstacle.hpp"
#include "tandem/placement.hpp"
#include "tandem/types.hpp"

namespace tandem {

struct MotionParams {
  Vec3 lambda_linear = Vec3::Constant(2.0);   // Lambda_L, diagonal (1/s), > 0
  Vec3 lambda_angular = Vec3::Constant(2.0);  // Lambda_A, diagonal (1/s), > 0
  double v_th = 0.25;                         // norm limit of xdot_ref (m/s), eq (14), > 0
  double omega_th = 0.5;                      // norm limit of omega_ref (rad/s), > 0
  double w_th = 0.02;                         // wrench gate threshold, eq (16) (m + rad), >= 0
  double k_obs = 1.0;                         // repulsion gain of eq (9) (m^2/s), >= 0
  double rho = 1e300;                         // influence distance of eq (9) (m), > 0; huge = paper's form
  double clearance_min = 1e-3;                // d - r is clamped to at least this (m), > 0
  Vec3 v_dir = Vec3::Zero();   // guidance direction of eq (11) (dimensionless: added to a unit vector)
  double v_ff_min = 1e-6;      // |v_ff| below this has no direction, eq (11) guard (m/s)
  int search_leaf_budget = 0;  // kd-tree leaves per search at most; 0: exact, >= 0
  // eq (15)'s W_d in the placed frame, (R f_d, R tau_d) (task key motion.rotate_wrench).
  // The paper names orientations and angular velocities as untransformed and leaves wrenches
  // unstated: false (the default) keeps them as demonstrated.
  bool rotate_wrench = false;

  // The task keys `motion.<name>`, in order (visitTaskSections, controller_params.hpp).
  // Not in it: search_leaf_budget, the board's real-time bound (firmware/app/fr3_setup.hpp).
  template <class Self, class Visitor>
  static void visit(Self& p, Visitor&& key) {
    key("lambda_linear", p.lambda_linear);
    key("lambda_angular", p.lambda_angular);
    key("v_th", p.v_th);
    key("omega_th", p.omega_th);
    key("w_th", p.w_th);
    key("k_obs", p.k_obs);
    key("rho", p.rho);
    key("clearance_min", p.clearance_min);
    key("v_dir", p.v_dir);
    key("v_ff_min", p.v_ff_min);
    key("rotate_wrench", p.rotate_wrench);
  }
};

struct MotionOutput {
  std::int32_t i_min = -1;                      // eq (4)
  bool nearest_exact = true;                    // false: the search's leaf budget ran out
  Vec3 x_nearest = Vec3::Zero();                // x~_d^imin, world
  Quat orientation_nearest = Quat::Identity();  // theta_d^imin
  Vec3 v_fb = Vec3::Zero();                     // eq (5)
  Vec3 omega_fb = Vec3::Zero();                 // eq (5), orientation attraction
  Vec3 v_ff = Vec3::Zero();                     // eq (6)
  Vec3 omega_ff = Vec3::Zero();                 // eq (6)
  Vec3 v_obs = Vec3::Zero();                    // v_r + v_g, eqs (8), (10), summed
  Vec3 xdot_ref = Vec3::Zero();                 // eqs (13)-(14)
  Vec3 omega_ref = Vec3::Zero();                // angular reference, scaled and limited
  double beta = 0.0;                            // eq (16)
  Vec6 w_ref = Vec6::Zero();                    // eq (15)
};

// Repulsion gain of eq (9) with influence distance and clamped clearance.
double repulsionGain(const MotionParams& p, double distance, double radius);

// v_r + v_g of one obstacle, eqs (7)-(12).
Vec3 obstacleVelocity(const MotionParams& p, const Obstacle& obstacle, const Vec3& x, const Vec3& v_ff);

// Scales v to norm at most limit, eq (14).
Vec3 limitNorm(const Vec3& v, double limit);

// Index whose feed-forward applies at i_min: on a closed loop the last sample (which
// repeats the first) hands over to the first one.
std::int32_t feedForwardIndex(const Demonstration& demo, std::int32_t i_min);

// Eqs (4)-(16) at the measured pose. `out.i_min` on entry, if a valid index, is the last
// tick's nearest sample: the nearest-point search starts from it (with a leaf budget the
// result is then never farther than it; without one the result does not depend on it).
// Returns status flags (types.hpp), 0 when all is well: kStatusInputOutOfRange if alpha_h
// was outside [0, 1] (clamped; a NaN is taken as 1, the human's authority) or an active
// obstacle was not finite or had a negative radius (that obstacle ignored);
// kStatusNumericalFault if no nearest sample was found (a non-finite query, an empty table):
// then `out` is a motion at rest (no velocity, no wrench, i_min = -1).
std::uint32_t evaluateMotion(const MotionParams& p, const Demonstration& demo, const Placement& placement,
                             const Pose& pose, double alpha_h, const Obstacle* obstacles, int obstacle_count,
                             MotionOutput& out);

}  // namespace tandem
