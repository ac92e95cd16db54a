// One controller tick: (model, state, measurement) -> (state, command); the model (the
// robot, the parameters, the demonstration's tables: controller_model.hpp) is what
// initialize() validated. The tick's steps, each in its own file:
//
//   screen the measurement (measurement_screen.hpp; a fault: safe_command.hpp)
//   -> robot terms; the ended period booked (tank_books.hpp)
//   -> leave the safe state, re-anchor xi_ref -> placement, eqs (2)-(3)
//   -> MotionGenerator (alpha_h of the last tick), eqs (4)-(16)
//   -> AuthorityArbitrator, eqs (17)-(19)
//   -> the normal or the low-impedance mode with the tank, eqs (21)-(27) (impedance_modes.hpp)
//   -> commit, or the safe command on a numerical fault
//   -> torque limits and their pay (torque_limits.hpp, tank_books.hpp) -> xi_ref integrated
//
// No heap, exceptions, RTTI, recursion or virtual calls. Any NaN, Inf, out-of-range or
// stale measurement gives the safe command (see safeCommand) with a status flag; after
// `input.recovery_ticks` valid measurements the controller re-anchors xi_ref on the
// measured pose and resumes.
#pragma once

#include <cmath>
#include <cstdint>

#include "tandem/authority_arbitrator.hpp"
#include "tandem/controller_model.hpp"
#include "tandem/controller_params.hpp"
#include "tandem/controller_state.hpp"
#include "tandem/demonstration.hpp"
#include "tandem/impedance_modes.hpp"
#include "tandem/measurement_screen.hpp"
#include "tandem/placement.hpp"
#include "tandem/robot_model.hpp"
#include "tandem/safe_command.hpp"
#include "tandem/spatial_spring.hpp"
#include "tandem/tank_books.hpp"
#include "tandem/task_space.hpp"
#include "tandem/torque_limits.hpp"

namespace tandem {

namespace detail {

// Validates parameters and tables and resets the state. Returns the first failed check.
template <int N>
Validation initializeState(const ControllerParams<N>& params, const Demonstration& demo,
                           const Placement& placement, ControllerState<N>& state) {
  state = ControllerState<N>{};
  const Validation c = validate(params);
  if (!c.ok()) return c;
  if (const char* wrong = demonstrationError(demo)) return fail("demonstration", wrong);
  if (!std::isfinite(placement.scale) || !(placement.scale > 0.0) || !allFinite(placement.rotation) ||
      !allFinite(placement.world_origin) || !allFinite(placement.demo_origin)) {
    return fail("placement", "scale must be > 0 and all entries finite");
  }
  state.placement = placement;
  state.psi = params.tank.psi_initial;
  state.initialized = true;
  return Validation{};
}

}  // namespace detail

// Validates the parameters, the demonstration's tables and the placement, makes the model
// (valid only if every check passed) and resets the state. Returns the first failed check.
template <class Robot>
Validation initialize(const Robot& robot, const ControllerParams<Robot::kJoints>& params,
                      const Demonstration& demo, const Placement& placement, ControllerModel<Robot>& model,
                      ControllerState<Robot::kJoints>& state) {
  Validation c = detail::initializeState(params, demo, placement, state);
  if (c.ok() && detail::booksHeldWork(params)) {
    const auto& v = robot.limits().qdot_max;
    if (!allFinite(v) || !(v.minCoeff() > 0.0) || !(v.maxCoeff() < 1e100)) {
      c = fail("robot.qdot_max",
               "must be finite and > 0 on the physical port (the tank's reserve, held_work.hpp)");
    }
  }
  model.robot_ = &robot;
  model.params_ = params;
  model.demonstration_ = &demo;
  model.valid_ = c.ok();
  return c;
}

namespace detail {

// Leaves the safe state after a run of `input.recovery_ticks` valid measurements (this one
// counted); returns whether it did. Leaving re-anchors xi_ref and clears the force loop.
template <int N>
bool leaveSafeState(const ControllerParams<N>& p, ControllerState<N>& s) {
  if (++s.valid_streak < p.input.recovery_ticks) return false;
  s.safe = false;
  s.reference.primed = false;
  s.force_integral.setZero();
  s.tool_difference = 0.0;
  return true;
}

// An unprimed reference (the first tick, after the safe state) starts on the measured pose
// and twist; the first valid tick starts from gravity compensation rather than ramping to it.
template <int N>
void primeReference(const ControllerParams<N>& p, bool first_valid, const RobotTerms<N>& terms,
                    const Twist& measured_twist, ControllerState<N>& s) {
  if (s.reference.primed) return;
  anchorReference(terms.flange, s.reference);
  restartReference(measured_twist, s.reference);
  if (p.gravity_in_command && first_valid) s.tau_previous = terms.gravity;
}

// Eqs (2)-(3): an open task's new start and goal, into the tick's tentative placement. A
// rejected update (start = goal, a closed task) keeps the last one: kStatusPlacementInvalid.
template <int N>
std::uint32_t updatePlacement(const Demonstration& demo, const Measurement<N>& m, Placement& placement) {
  if (!m.has_start_goal) return 0;
  if (demo.closed || placementFromStartGoal(samplePosition(demo, 0), samplePosition(demo, demo.count - 1),
                                            m.x_start, m.x_goal, placement) != PlacementError::kNone) {
    return kStatusPlacementInvalid;
  }
  return 0;
}

// What a tick works out before it knows whether it faults; commit() writes it to the state.
template <int N>
struct TickWork {
  Placement placement;
  AuthorityUpdate authority;
  Vec6 e;  // the pose error against xi_ref
  ModeResult<N> mode;
};

template <int N>
void commit(const TickWork<N>& w, ControllerState<N>& s) {
  const ModeResult<N>& r = w.mode;
  s.placement = w.placement;
  s.alpha_h = w.authority.alpha_h;
  s.tool_difference = w.authority.tool_difference;
  s.low_impedance = !r.normal;
  s.psi = r.step.psi_next;
  s.force_integral = r.integral;
  s.reference = r.reference;
  s.task_wrench = r.wrench;
  s.reference_twist = r.normal ? r.reference.twist : Twist{};  // the impedance's xi_dot_ref
  s.impedance.wrench = r.impedance_wrench;
  s.impedance.e = w.e;
  s.impedance.e_dot = r.it.e_dot;
  s.impedance.phi = r.it.phi;
  s.impedance.zeta = r.normal ? 1.0 : 0.0;
  s.impedance.gamma = r.step.gamma;
  s.impedance.psi_next = r.step.psi_next;
}

// The committed command through the torque limits (held work: the mode limited it already,
// to size its reserve), and the limits' share of it booked; returns the limits' flags.
template <int N>
std::uint32_t limitCommand(const ControllerParams<N>& p, const RobotLimits<N>& limits, const TaskSpace<N>& ts,
                           const JointVector<N>& qdot, ModeResult<N>& r, ControllerState<N>& s,
                           TankFlows& flows, Command<N>& cmd) {
  const bool held = booksHeldWork(p);
  if (!held) r.tau_out = limitTorque(limits, p.dt, r.tau, s.tau_previous, r.limit_status);
  std::uint32_t status = r.limit_status;
  cmd.tau = r.tau_out;
  s.tau_previous = cmd.tau;
  s.limiter_wrench.setZero();
  if (!held) s.unpaid_work = 0.0;
  if (r.limit_status != 0)
    status |= payLimits(p, ts, qdot, r.it.e_dot, JointVector<N>(cmd.tau - r.tau), s, flows);
  return status;
}

}  // namespace detail

template <class Robot>
void tick(const ControllerModel<Robot>& model, ControllerState<Robot::kJoints>& s,
          const Measurement<Robot::kJoints>& m, Command<Robot::kJoints>& cmd) {
  constexpr int N = Robot::kJoints;
  if (!model.valid() || !s.initialized) {
    notInitializedCommand(cmd);
    return;
  }
  const Robot& robot = model.robot();
  const ControllerParams<N>& p = model.params();
  std::uint32_t status = detail::screenMeasurement(p, robot.limits(), m, s);
  if (status != 0) {
    s.valid_streak = 0;
    safeCommand(model, s, &m, status, cmd);
    return;
  }
  const bool first_valid = !s.have_valid_q;
  s.q_last_valid = m.q;
  s.have_valid_q = true;
  RobotTerms<N> terms;
  robot.computeTerms(m.q, m.qdot, terms);
  ImpedanceInput in;  // xi_dot, the pose difference and e computed once for every user below
  in.xi_dot = terms.jacobian * m.qdot;
  const Twist measured_twist{in.xi_dot.head<3>(), in.xi_dot.tail<3>()};
  const bool held = detail::booksHeldWork(p);
  if (held) detail::bookEndedPeriod(p, s, m.q, terms, status);
  if (s.safe && !detail::leaveSafeState(p, s)) {
    detail::safeAtValid(model, s, m, terms, status | kStatusRecovering, cmd);
    return;
  }
  detail::primeReference(p, first_valid, terms, measured_twist, s);

  // The tentative work: nothing below but the generator's output (its warm start, cleared
  // by a fault) and the tick's account is written to the state before commit().
  detail::TickWork<N> w;
  w.placement = s.placement;
  status |= detail::updatePlacement(model.demonstration(), m, w.placement);
  const std::uint32_t motion_status =
      evaluateMotion(p.motion, model.demonstration(), w.placement, terms.flange, s.alpha_h, m.obstacles,
                     m.obstacle_count, s.motion);
  if (!s.motion.nearest_exact) status |= kStatusNearestInexact;  // a host sees the bounded search
  w.authority = arbitrate(p.arbitrator, p.dt, m.w_s, m.w_est, s.motion.w_ref, s.tool_difference, s.alpha_h);

  TaskSpace<N> ts;
  computeTaskSpace(terms, p.task_regularization, ts);
  const JointVector<N> gravity = p.gravity_in_command ? terms.gravity : JointVector<N>::Zero();
  in.difference = poseDifference(terms.flange, s.reference.pose);
  in.w_ref = s.motion.w_ref;
  in.w_s = m.w_s;
  in.alpha_h = w.authority.alpha_h;
  in.beta = s.motion.beta;
  w.e = poseError(in.difference);
  // This tick's terms: the tick's account under sampled power; under the held command's
  // books, the terms as sampled, which the next sample's account starts from.
  TankFlows& flows = held ? s.planned_flows : s.tank_flows;
  const detail::ModeInput<N> c{p, robot.limits(), m, terms, ts, gravity, measured_twist, w.e};
  const bool normal = !lowImpedanceAtStart(p.tank, s.low_impedance, s.psi) &&
                      detail::normalMode(c, s, s.motion, in, flows, w.mode);
  if (!normal) {
    detail::lowImpedanceMode(c, s, in, flows, w.mode);
    status |= kStatusTankDepleted;
  }

  if (!w.mode.finite || !allFinite(w.mode.tau) || !std::isfinite(w.mode.step.psi_next) ||
      !std::isfinite(w.authority.alpha_target) || motion_status != 0) {
    s.motion = MotionOutput{};
    detail::safeAtValid(model, s, m, terms, status | motion_status | kStatusNumericalFault, cmd);
    return;
  }
  detail::commit(w, s);
  status |= detail::limitCommand(p, robot.limits(), ts, m.qdot, w.mode, s, flows, cmd);
  if (held) {
    detail::openPeriod(p, s, cmd.tau, m.q, terms, true, springEnergy(p.impedance.k_bar, in.difference));
  }
  advanceReference(p.dt, s.reference);
  detail::fillCommand(s, status, s.motion.i_min, s.motion.w_ref, cmd);
}

}  // namespace tandem
