// The reference pose xi_ref as a controller state.
//
// xi_dot_ref = (motion generator output at the measured pose, eq 1) + kappa (xi - xi_ref),
// kappa = anchor_gain + pull_gain * alpha_h + limit_gain * max(0, |e| - error_limit) / |e|,
// separately for translation and rotation. Eq (14) bounds the generator's output only: the
// pulls add kappa e on top and are not limited to v_th, omega_th, since under human authority
// xi_ref must keep up with a hand that moves the arm faster than v_th (a limited reference
// would lag and snap back on release); the soft limit bounds e, the acceleration limits the
// twist's rate of change. The first term draws xi_ref slowly onto the
// robot at all times: the generator's velocity is evaluated at the measured pose, so where
// it vanishes (at the goal) a reference that force feed-forward or a contact left behind
// would otherwise stay there, its spring fighting the force loop. The second re-anchors
// xi_ref on the robot while the human has authority (no snap back when the human lets go);
// the third is a soft norm limit of e. Both act through the velocity, so xi_ref stays smooth.
//
// That velocity is the *desired* twist. The reference itself is a double integrator that
// follows it with a first-order lag: xi_ddot_ref = (desired - xi_dot_ref) / (tau + dt),
// norm-limited and jerk-limited (a start or a re-anchoring would otherwise ask for the
// desired twist in one tick, a step of the feed-forward M_x xi_ddot_ref), held over the tick, and xi_ref,
// xi_dot_ref are integrated with it: the translation exactly; the rotation, exp(dt w + dt^2/2 alpha) R,
// exactly only when w and alpha are parallel, otherwise off by about dt^3/12 |alpha x w| per tick (the Magnus
// series' commutator term: 8e-9 rad at 1 kHz with |w| = 2 rad/s and |alpha| = 50 rad/s^2, test
// ReferenceIntegrator.RotationUpdateIsExactOnlyForParallelAcceleration). So xi_dot_ref is
// continuous in time, and the feed-forward M_x xi_ddot_ref of eq (21) is the reference's
// true acceleration. The error dynamics of eq (21) then hold between samples up to the
// zero-order hold, with no jump of e_dot at the samples (the passivity suite checks this;
// verification/README.md).
#pragma once

#include "tandem/types.hpp"
#include "tandem/validation.hpp"

namespace tandem {

struct ReferenceParams {
  double pull_gain = 20.0;                    // (1/s) at alpha_h = 1, >= 0
  double anchor_gain = 0.0;                   // (1/s) at any alpha_h, >= 0
  double position_error_limit = 0.05;         // |x - x_ref| soft limit (m), > 0
  double orientation_error_limit = 0.3;       // rotation error soft limit (rad), > 0
  double limit_gain = 50.0;                   // (1/s), >= 0
  double acceleration_time_constant = 0.0;    // tau, lag of xi_dot_ref behind the desired twist (s), >= 0
  double linear_acceleration_limit = 30.0;    // |xi_ddot_ref| linear part at most (m/s^2), > 0
  double angular_acceleration_limit = 100.0;  // |xi_ddot_ref| angular part at most (rad/s^2), > 0
  // |d/dt xi_ddot_ref| at most (m/s^3, rad/s^3) after a restart from rest (the first tick,
  // leaving the safe state or low impedance), > 0: the feed-forward Lambda xi_ddot_ref ramps
  // in instead of stepping (at 100 m/s^3 the FR3's joint torques step by less than its
  // 1,000 Nm/s rate limit allows in a 1 ms tick: unit.Controller RestartsRampTheFeedForward).
  double linear_jerk_limit = 100.0;
  double angular_jerk_limit = 1000.0;

  // The task keys `reference.<name>`, in order (visitTaskSections, controller_params.hpp).
  template <class Self, class Visitor>
  static void visit(Self& p, Visitor&& key) {
    key("pull_gain", p.pull_gain);
    key("anchor_gain", p.anchor_gain);
    key("position_error_limit", p.position_error_limit);
    key("orientation_error_limit", p.orientation_error_limit);
    key("limit_gain", p.limit_gain);
    key("acceleration_time_constant", p.acceleration_time_constant);
    key("linear_acceleration_limit", p.linear_acceleration_limit);
    key("angular_acceleration_limit", p.angular_acceleration_limit);
    key("linear_jerk_limit", p.linear_jerk_limit);
    key("angular_jerk_limit", p.angular_jerk_limit);
  }
};

Validation validate(const ReferenceParams& p);

struct ReferenceState {
  Pose pose;                         // xi_ref
  Twist twist;                       // xi_dot_ref at this tick (continuous)
  Vec6 acceleration = Vec6::Zero();  // xi_ddot_ref
  bool primed = false;
  bool ramping = false;  // after a restart from rest: xi_ddot_ref jerk-limited (updateAcceleration)
};

// A restart (the first tick, leaving the safe state or low impedance): xi_dot_ref starts at
// the arm's measured twist (a coasting arm is not braked by the damper towards a reference
// at rest), xi_ddot_ref at 0, and ramps from there.
inline void restartReference(const Twist& measured, ReferenceState& state) {
  state.twist = measured;
  state.acceleration.setZero();
  state.ramping = true;
}

// Puts xi_ref on the measured pose with zero velocity and acceleration; the reference ramps.
void anchorReference(const Pose& measured, ReferenceState& state);

// The desired twist for this tick from the motion generator's output and the pull terms,
// with e = poseError(measured, xi_ref) (the tick computes it once for all its users).
Twist referenceTwist(const ReferenceParams& p, const Vec6& e, double alpha_h, const Vec3& xdot_generated,
                     const Vec3& omega_generated);
// The same from the measured pose and the reference state.
Twist referenceTwist(const ReferenceParams& p, const ReferenceState& state, const Pose& measured,
                     double alpha_h, const Vec3& xdot_generated, const Vec3& omega_generated);

// xi_ddot_ref for this tick, each part (linear, angular) on its own: (desired - xi_dot_ref) /
// (tau + dt), norm-limited; with tau = 0 and within the limits xi_dot_ref reaches the desired
// twist at the next tick. While the reference ramps (after anchorReference or
// restartReference) the acceleration is also no larger than a stop at the jerk limit j
// allows, j (sqrt(dt^2 + 2 |desired - xi_dot_ref| / j) - dt) (no overshoot), and changes by
// at most j dt a tick; the ramp ends once the deadbeat law is within j dt of it.
void updateAcceleration(const ReferenceParams& p, double dt, const Twist& desired, ReferenceState& state);

// Integrates over the tick with xi_ddot_ref held: x += dt v + dt^2/2 a,
// R <- exp(dt w + dt^2/2 alpha) R, then v += dt a, w += dt alpha.
void advanceReference(double dt, ReferenceState& state);

}  // namespace tandem
