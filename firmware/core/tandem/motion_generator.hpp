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
  double w_th_margin = 0.005;   // eq (16) with hysteresis: an open gate closes above w_th + this, >= 0
  double k_obs = 1.0;           // repulsion gain of eq (9) (m^2/s), >= 0
  double rho = 1e300;           // influence distance of eq (9) (m), > 0; huge = paper's form
  double clearance_min = 1e-3;  // d - r is clamped to at least this (m), > 0
  Vec3 v_dir = Vec3::Zero();    // guidance direction of eq (11) (dimensionless: added to a unit vector)
  double v_ff_min = 1e-6;       // |v_ff| below this has no direction, eq (11) guard (m/s)
  // The progress-aware nearest sample (firmware/core/README.md, "Nearest point"): eq (4)
  // within the `window` samples ahead of the last nearest one, in the contact metric where
  // that sample's demonstrated force exceeds contact_force; eq (4) over the whole
  // demonstration where the window's best is farther than window_distance, at its far end,
  // or alpha_h exceeds window_authority. Joining the path (the last nearest sample eq 4's, and
  // more than 2 window_distance from the robot) the window is not scanned.
  int window = 16;                // samples ahead searched (wrapping on a closed loop); 0: eq (4) alone, >= 0
  double window_distance = 0.01;  // (m) in the world, > 0
  double window_authority = 0.3;  // in [0, 1]
  double contact_force = 1.0;     // |f_d| (N) above which the contact metric applies, > 0
  double lateral_weight = 0.05;   // its weight of the squared distance across f_d, in [0, 1]
  int contact_step = 1;           // in contact, samples the index advances a tick at most, >= 1
  // Approach-speed shaping in contact: where |f_d| rises by more than impact_rise within the
  // window ahead (an impact the demonstrator made), |xdot_ref| is bounded like eq (14) by
  // impact_speed + impact_braking * (distance to where it rises), so the arm arrives slowly.
  double impact_rise = 3.0;      // (N), > 0
  double impact_speed = 0.008;   // (m/s), > 0
  double impact_braking = 12.0;  // (1/s), > 0
  int search_leaf_budget = 0;    // kd-tree leaves per search at most; 0: exact, >= 0
  int search_node_budget = 0;    // kd-tree nodes per search at most; 0: no bound, else >= kKdStackSize
  // eq (15)'s W_d in the placed frame, (R f_d, R tau_d) (task key motion.rotate_wrench).
  // The paper names orientations and angular velocities as untransformed and leaves wrenches
  // unstated: false (the default) keeps them as demonstrated.
  bool rotate_wrench = false;

  // The task keys `motion.<name>`, in order (visitTaskSections, controller_params.hpp).
  // Not in it: search_leaf_budget and search_node_budget, the board's real-time bounds
  // (firmware/app/tandem/app/fr3_setup.hpp).
  template <class Self, class Visitor>
  static void visit(Self& p, Visitor&& key) {
    key("lambda_linear", p.lambda_linear);
    key("lambda_angular", p.lambda_angular);
    key("v_th", p.v_th);
    key("omega_th", p.omega_th);
    key("w_th", p.w_th);
    key("w_th_margin", p.w_th_margin);
    key("k_obs", p.k_obs);
    key("rho", p.rho);
    key("clearance_min", p.clearance_min);
    key("v_dir", p.v_dir);
    key("v_ff_min", p.v_ff_min);
    key("rotate_wrench", p.rotate_wrench);
    key("window", p.window);
    key("window_distance", p.window_distance);
    key("window_authority", p.window_authority);
    key("contact_force", p.contact_force);
    key("lateral_weight", p.lateral_weight);
    key("contact_step", p.contact_step);
    key("impact_rise", p.impact_rise);
    key("impact_speed", p.impact_speed);
    key("impact_braking", p.impact_braking);
  }
};

struct MotionOutput {
  std::int32_t i_min = -1;                      // eq (4)
  bool nearest_exact = true;                    // false: the search's leaf or node budget ran out
  bool windowed = false;                        // i_min from the window ahead (else eq 4's global search)
  Vec3 x_nearest = Vec3::Zero();                // x~_d^imin, world
  Quat orientation_nearest = Quat::Identity();  // theta_d^imin
  Vec3 v_fb = Vec3::Zero();                     // eq (5)
  Vec3 omega_fb = Vec3::Zero();                 // eq (5), orientation attraction
  Vec3 v_ff = Vec3::Zero();                     // eq (6)
  Vec3 omega_ff = Vec3::Zero();                 // eq (6)
  Vec3 v_obs = Vec3::Zero();                    // v_r + v_g, eqs (8), (10), summed
  Vec3 xdot_ref = Vec3::Zero();                 // eqs (13)-(14)
  double speed_limit = 0.0;                     // eq (14)'s bound: v_th, or less before an impact
  Vec3 omega_ref = Vec3::Zero();                // angular reference, scaled and limited
  double beta = 0.0;                            // eq (16)
  bool gate_open = false;     // eq (16)'s gate (with its hysteresis), kept for the next tick
  Vec6 w_ref = Vec6::Zero();  // eq (15)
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

// The progress-aware nearest sample: the best of samples last .. last + window (wrapping on a
// closed loop, clipped at the end of an open one) in the metric of sample `last`, or -1 where
// eq (4)'s global search must decide (see MotionParams::window). `query` in the demonstration's
// frame; `scale` the placement's (window_distance is in the world).
std::int32_t windowedNearest(const MotionParams& p, const Demonstration& demo, std::int32_t last,
                             const double query[3], double scale);

// The approach-speed bound before a demonstrated impact, in contact (|f_d(i)| above
// contact_force): impact_speed + impact_braking d,
// with d the distance (world) from `x` to the first sample of the window ahead of `i` whose
// |f_d| exceeds |f_d(i)| by impact_rise; v_th where there is none.
double approachSpeedLimit(const MotionParams& p, const Demonstration& demo, const Placement& placement,
                          std::int32_t i, const Vec3& x);

// Eqs (4)-(16) at the measured pose. `out` on entry is the last tick's output (a
// default-constructed one at the start): its nearest sample, if a valid index, starts the
// search (windowedNearest; the kd search's warm start, with a budget never farther than it),
// its gate_open gives eq (16)'s hysteresis.
// Returns status flags (types.hpp), 0 when all is well: kStatusInputOutOfRange if alpha_h
// was outside [0, 1] (clamped; a NaN is taken as 1, the human's authority) or an active
// obstacle was not finite or had a negative radius (that obstacle ignored);
// kStatusNumericalFault if no nearest sample was found (a non-finite query, an empty table):
// then `out` is a motion at rest (no velocity, no wrench, i_min = -1).
std::uint32_t evaluateMotion(const MotionParams& p, const Demonstration& demo, const Placement& placement,
                             const Pose& pose, double alpha_h, const Obstacle* obstacles, int obstacle_count,
                             MotionOutput& out);

}  // namespace tandem
