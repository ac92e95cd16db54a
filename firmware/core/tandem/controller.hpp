// One controller tick: (parameters, tables, state, measurement) -> (state, command).
//
//   robot model -> MotionGenerator (alpha_h of the last tick) -> reference integrator
//   -> AuthorityArbitrator -> ImpedanceController + EnergyTank -> joint torques -> limits
//
// No heap, exceptions, RTTI, recursion or virtual calls. Any NaN, Inf, out-of-range or
// stale measurement gives the safe command (see safeTorque) with a status flag; after
// `input.recovery_ticks` valid measurements the controller re-anchors xi_ref on the
// measured pose and resumes.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "tandem/controller_params.hpp"
#include "tandem/demonstration.hpp"
#include "tandem/placement.hpp"
#include "tandem/robot_model.hpp"
#include "tandem/task_space.hpp"

namespace tandem {

template <int N>
struct Measurement {
  std::uint32_t counter = 0;  // must advance every tick (else the input is stale)
  JointVector<N> q = JointVector<N>::Zero();
  JointVector<N> qdot = JointVector<N>::Zero();
  Vec6 w_est = Vec6::Zero();  // joint-torque-based external wrench, exerted by the robot
  Vec6 w_s = Vec6::Zero();    // wrist force-torque sensor, exerted by the robot (tool side)
  int obstacle_count = 0;     // in [0, kMaxObstacles]
  Obstacle obstacles[kMaxObstacles];
  bool has_start_goal = false;  // open tasks: new x_start, x_goal this tick
  Vec3 x_start = Vec3::Zero();
  Vec3 x_goal = Vec3::Zero();
};

template <int N>
struct Command {
  JointVector<N> tau = JointVector<N>::Zero();
  double alpha_h = 0.0;
  double tank_energy = 0.0;  // psi
  std::uint32_t status = kStatusNotInitialized;
  std::int32_t i_min = -1;
  Vec3 x_ref = Vec3::Zero();  // the reference position after this tick (diagnostics)
  Vec6 w_ref = Vec6::Zero();  // the reference wrench of eq (15) this tick (diagnostics)
};

template <int N>
struct ControllerState {
  bool initialized = false;
  Placement placement;
  ReferenceState reference;
  double alpha_h = 0.0;
  double psi = 0.0;
  Vec6 force_integral = Vec6::Zero();
  JointVector<N> tau_previous = JointVector<N>::Zero();
  JointVector<N> q_last_valid = JointVector<N>::Zero();
  bool have_valid_q = false;
  std::uint32_t last_counter = 0;
  bool have_counter = false;
  bool safe = false;
  int valid_streak = 0;
  // Diagnostics of the last tick (for logging and tests).
  MotionOutput motion;
  ImpedanceOutput impedance;
  Twist reference_twist;
  Vec6 task_wrench = Vec6::Zero();
  Vec6 limiter_wrench = Vec6::Zero();  // Jbar^T (tau applied - tau computed): the limits' share
  double limiter_unpaid = 0.0;         // J: the limits' work over the next period the tank could not pay
};

// Validates parameters and tables and resets the state. Returns the first failed check.
template <int N>
Check initialize(const ControllerParams<N>& params, const Demonstration& demo, const Placement& placement,
                 ControllerState<N>& state) {
  state = ControllerState<N>{};
  const Check c = validate(params);
  if (!c.ok()) return c;
  if (!isValid(demo)) return fail("demonstration", "tables missing, non-finite or inconsistent");
  if (!std::isfinite(placement.scale) || !(placement.scale > 0.0) || !placement.rotation.allFinite() ||
      !placement.world_origin.allFinite() || !placement.demo_origin.allFinite()) {
    return fail("placement", "scale must be > 0 and all entries finite");
  }
  state.placement = placement;
  state.psi = params.tank.psi_initial;
  state.initialized = true;
  return Check{};
}

namespace detail {

template <int N>
std::uint32_t checkMeasurement(const ControllerParams<N>& p, const RobotLimits<N>& limits,
                               const Measurement<N>& m, const ControllerState<N>& s) {
  std::uint32_t status = 0;
  if (s.have_counter && m.counter == s.last_counter) status |= kStatusInputStale;
  bool finite = m.q.allFinite() && m.qdot.allFinite() && m.w_est.allFinite() && m.w_s.allFinite();
  const bool count_ok = m.obstacle_count >= 0 && m.obstacle_count <= kMaxObstacles;
  if (!count_ok) status |= kStatusInputOutOfRange;
  bool in_range = true;
  const double pmax = p.input.position_max;
  for (int k = 0; count_ok && k < m.obstacle_count; ++k) {
    const Obstacle& o = m.obstacles[k];
    finite = finite && o.center.allFinite() && std::isfinite(o.radius);
    in_range = in_range && o.radius >= 0.0 && o.center.cwiseAbs().maxCoeff() <= pmax;
  }
  if (m.has_start_goal) {
    finite = finite && m.x_start.allFinite() && m.x_goal.allFinite();
    in_range = in_range && m.x_start.cwiseAbs().maxCoeff() <= pmax && m.x_goal.cwiseAbs().maxCoeff() <= pmax;
  }
  if (!finite) return status | kStatusInputNonFinite;
  const double margin = p.input.joint_margin;
  in_range = in_range && (m.q.array() >= limits.q_lower.array() - margin).all() &&
             (m.q.array() <= limits.q_upper.array() + margin).all() &&
             (m.qdot.cwiseAbs().array() <= p.input.velocity_factor * limits.qdot_max.array()).all() &&
             m.w_est.cwiseAbs().maxCoeff() <= p.input.wrench_max &&
             m.w_s.cwiseAbs().maxCoeff() <= p.input.wrench_max;
  if (!in_range) status |= kStatusInputOutOfRange;
  return status;
}

// The torque limits change the torque the tank accounted: over the coming period the
// difference does the work e_dot^T Jbar^T (tau_applied - tau) dt on the task's port (the
// rectangle rule, as the tank accounts the rest; eq 24's balance with the applied wrench).
// Work the limiter adds is drawn from the tank, if it holds it above psi_low (else it is
// flagged unpaid); work it takes away flows in, up to psi_high. Both are tank steps of
// eqs (25)-(27), so psi_low <= psi <= psi_high still holds.
inline double payLimiter(const TankParams& tank, double dt, double psi, double limiter_power,
                         std::uint32_t& status) {
  if (limiter_power > 0.0) {
    const TankStep t = stepTank(tank, psi, dt, 0.0, limiter_power);
    if (t.zeta == 0.0) status |= kStatusLimiterUnpaid;
    return t.psi_next;
  }
  if (limiter_power < 0.0) return stepTank(tank, psi, dt, -limiter_power, 0.0).psi_next;
  return psi;
}

// Torque and torque-rate limits; sets the status flags of what was clipped.
template <int N>
JointVector<N> limitTorque(const RobotLimits<N>& limits, double dt, const JointVector<N>& tau,
                           const JointVector<N>& previous, std::uint32_t& status) {
  JointVector<N> out = tau.cwiseMax(-limits.tau_max).cwiseMin(limits.tau_max);
  if ((out.array() != tau.array()).any()) status |= kStatusTorqueLimited;
  const JointVector<N> step = dt * limits.dtau_max;
  JointVector<N> limited = out.cwiseMax(previous - step).cwiseMin(previous + step);
  if ((limited.array() != out.array()).any()) status |= kStatusRateLimited;
  return limited;
}

}  // namespace detail

// The safe command: gravity compensation at the last valid configuration (if the command
// carries gravity), otherwise zero; no impedance, no force feed-forward; rate-limited.
template <class Robot>
void safeCommand(const Robot& robot, const ControllerParams<Robot::kJoints>& p,
                 ControllerState<Robot::kJoints>& s, std::uint32_t status, Command<Robot::kJoints>& cmd) {
  constexpr int N = Robot::kJoints;
  JointVector<N> target = JointVector<N>::Zero();
  if (p.gravity_in_command && s.have_valid_q) {
    RobotTerms<N> terms;
    robot.computeTerms(s.q_last_valid, JointVector<N>::Zero(), terms);
    if (terms.gravity.allFinite()) target = terms.gravity;
  }
  status |= kStatusSafeState;
  cmd.tau = detail::limitTorque(robot.limits(), p.dt, target, s.tau_previous, status);
  s.tau_previous = cmd.tau;
  s.limiter_wrench.setZero();  // no tank account in the safe state
  s.limiter_unpaid = 0.0;
  s.safe = true;
  cmd.alpha_h = s.alpha_h;
  cmd.tank_energy = s.psi;
  cmd.status = status;
  cmd.i_min = -1;
  cmd.x_ref = s.reference.pose.position;
  cmd.w_ref = Vec6::Zero();
}

template <class Robot>
void tick(const Robot& robot, const ControllerParams<Robot::kJoints>& p, const Demonstration& demo,
          ControllerState<Robot::kJoints>& s, const Measurement<Robot::kJoints>& m,
          Command<Robot::kJoints>& cmd) {
  constexpr int N = Robot::kJoints;
  if (!s.initialized) {
    cmd = Command<N>{};
    cmd.status = kStatusNotInitialized | kStatusSafeState;
    return;
  }
  std::uint32_t status = detail::checkMeasurement(p, robot.limits(), m, s);
  s.last_counter = m.counter;
  s.have_counter = true;
  if (status != 0) {
    s.valid_streak = 0;
    safeCommand(robot, p, s, status, cmd);
    return;
  }
  const bool first_valid = !s.have_valid_q;
  s.q_last_valid = m.q;
  s.have_valid_q = true;

  RobotTerms<N> terms;
  robot.computeTerms(m.q, m.qdot, terms);
  Pose pose = terms.flange;
  Twist twist;
  const Vec6 xi_dot = terms.jacobian * m.qdot;
  twist.linear = xi_dot.head<3>();
  twist.angular = xi_dot.tail<3>();

  if (s.safe) {  // leave the safe state only after a run of valid measurements
    if (++s.valid_streak < p.input.recovery_ticks) {
      safeCommand(robot, p, s, kStatusRecovering, cmd);
      return;
    }
    s.safe = false;
    s.reference.primed = false;
    s.force_integral.setZero();
  }
  if (!s.reference.primed) {
    anchorReference(pose, s.reference);
    // Start from gravity compensation rather than ramping up to it.
    if (p.gravity_in_command && first_valid) s.tau_previous = terms.gravity;
  }

  // Time-varying start and goal, eqs (2)-(3); a rejected update keeps the last placement.
  if (m.has_start_goal) {
    const std::int32_t last = demo.count - 1;
    const Vec3 first(demo.position[0][0], demo.position[0][1], demo.position[0][2]);
    const Vec3 end(demo.position[last][0], demo.position[last][1], demo.position[last][2]);
    if (demo.closed ||
        placementFromStartGoal(first, end, m.x_start, m.x_goal, s.placement) != PlacementError::kNone) {
      status |= kStatusPlacementInvalid;
    }
  }

  // Motion generator, eqs (4)-(16), with alpha_h of the previous tick.
  evaluateMotion(p.motion, demo, s.placement, pose, s.alpha_h, m.obstacles, m.obstacle_count, s.motion);
  const Twist desired_twist =
      referenceTwist(p.reference, s.reference, pose, s.alpha_h, s.motion.xdot_ref, s.motion.omega_ref);
  updateAcceleration(p.reference, p.dt, desired_twist, s.reference);
  const Twist ref_twist = s.reference.twist;  // xi_dot_ref now; it moves towards the desired twist
  s.reference_twist = ref_twist;

  // Authority, eqs (17)-(19).
  const double w_diff = wrenchDifference(p.arbitrator, m.w_s, m.w_est, s.motion.w_ref);
  s.alpha_h = updateAuthority(p.arbitrator, s.alpha_h, authorityTarget(p.arbitrator, w_diff));

  // Impedance, force control and tank, eqs (21)-(28).
  ImpedanceInput in;
  in.pose = pose;
  in.twist = twist;
  in.reference = s.reference.pose;
  in.reference_twist = ref_twist;
  in.w_ref = s.motion.w_ref;
  in.w_s = m.w_s;
  in.alpha_h = s.alpha_h;
  in.beta = s.motion.beta;
  Vec6 integral = s.force_integral;
  computeImpedance(p.impedance, p.tank, p.dt, in, s.psi, integral, s.impedance);
  if (s.impedance.zeta == 0.0) status |= kStatusTankDepleted;

  // Model terms of eq (21): M_x xi_ddot_ref + C_x xi_dot_ref with the null-space coupling
  // (taskCoriolisFeedForward), gravity in joint space.
  TaskSpace<N> ts;
  computeTaskSpace(terms, p.task_regularization, ts);
  const Vec6 wrench = applyLambda(ts, s.reference.acceleration) +
                      taskCoriolisFeedForward(terms, ts, m.qdot, s.impedance.e_dot) + s.impedance.wrench;
  const auto& ns = p.null_space;
  const JointVector<N> tau_null =
      ns.stiffness.cwiseProduct(ns.posture - m.q) - ns.damping.cwiseProduct(m.qdot);
  JointVector<N> tau = jointTorque(terms, ts, wrench, tau_null);
  if (p.gravity_in_command) tau += terms.gravity;

  if (!tau.allFinite() || !std::isfinite(s.impedance.psi_next)) {
    safeCommand(robot, p, s, status | kStatusNumericalFault, cmd);
    return;
  }

  // Commit the tick.
  s.task_wrench = wrench;
  s.psi = s.impedance.psi_next;
  s.force_integral = integral;
  cmd.tau = detail::limitTorque(robot.limits(), p.dt, tau, s.tau_previous, status);
  s.tau_previous = cmd.tau;
  s.limiter_wrench.setZero();
  s.limiter_unpaid = 0.0;
  if ((status & (kStatusTorqueLimited | kStatusRateLimited)) != 0) {  // the limits changed tau
    s.limiter_wrench = applyJbarTransposed(ts, JointVector<N>(cmd.tau - tau));
    const double limiter_power = s.impedance.e_dot.dot(s.limiter_wrench);
    s.psi = detail::payLimiter(p.tank, p.dt, s.psi, limiter_power, status);
    if ((status & kStatusLimiterUnpaid) != 0) s.limiter_unpaid = p.dt * limiter_power;
  }
  advanceReference(p.dt, s.reference);
  cmd.alpha_h = s.alpha_h;
  cmd.tank_energy = s.psi;
  cmd.status = status;
  cmd.i_min = s.motion.i_min;
  cmd.x_ref = s.reference.pose.position;
  cmd.w_ref = s.motion.w_ref;
}

}  // namespace tandem
