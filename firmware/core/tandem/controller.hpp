// One controller tick: (model, state, measurement) -> (state, command); the model (the
// robot, the parameters, the demonstration's tables: controller_model.hpp) is what
// initialize() validated.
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
#include <limits>

#include "tandem/controller_model.hpp"
#include "tandem/controller_params.hpp"
#include "tandem/demonstration.hpp"
#include "tandem/held_work.hpp"
#include "tandem/placement.hpp"
#include "tandem/robot_model.hpp"
#include "tandem/spatial_spring.hpp"
#include "tandem/tank_step.hpp"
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
  double tool_difference = 0.0;  // eq (17)'s tool-side term, low-passed (filterToolSide)
  double psi = 0.0;
  bool low_impedance = false;  // latched until psi >= tank.psi_resume (lowImpedanceAtStart)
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
  TankFlows tank_flows;                // the tank's account of this tick, by term (tank_flows.hpp)
  Vec6 limiter_wrench = Vec6::Zero();  // error port: Jbar^T (tau applied - tau computed), the limits' share
  // J the tank could not pay: held work, the last period's (kStatusWorkUnpaid); sampled power,
  // the next period's (limits, safe ramp: kStatusLimiterUnpaid, kStatusSafeRampUnpaid).
  double unpaid_work = 0.0;
  // The held command's books (held_work.hpp): the period under way, and its terms as sampled.
  HeldCommand<N> held;
  TankFlows planned_flows;
};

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

// The screen's bounds on a finite joint state: q within the joint limits and their margin
// (beyond them is not a place the arm can be), |qdot| within velocity_factor * qdot_max.
template <int N>
bool positionWithinBounds(const ControllerParams<N>& p, const RobotLimits<N>& limits,
                          const JointVector<N>& q) {
  const double margin = p.input.joint_margin;
  return (q.array() >= limits.q_lower.array() - margin).all() &&
         (q.array() <= limits.q_upper.array() + margin).all();
}

template <int N>
bool velocityWithinBounds(const ControllerParams<N>& p, const RobotLimits<N>& limits,
                          const JointVector<N>& qdot) {
  return (qdot.cwiseAbs().array() <= p.input.velocity_factor * limits.qdot_max.array()).all();
}

template <int N>
std::uint32_t measurementFaults(const ControllerParams<N>& p, const RobotLimits<N>& limits,
                                const Measurement<N>& m, const ControllerState<N>& s) {
  std::uint32_t status = 0;
  if (s.have_counter && m.counter == s.last_counter) status |= kStatusInputStale;
  bool finite = allFinite(m.q) && allFinite(m.qdot) && allFinite(m.w_est) && allFinite(m.w_s);
  const bool count_ok = m.obstacle_count >= 0 && m.obstacle_count <= kMaxObstacles;
  if (!count_ok) status |= kStatusInputOutOfRange;
  const int obstacles = count_ok ? m.obstacle_count : 0;
  for (int k = 0; k < obstacles; ++k) {
    finite = finite && allFinite(m.obstacles[k].center) && isFinite(m.obstacles[k].radius);
  }
  if (m.has_start_goal) finite = finite && allFinite(m.x_start) && allFinite(m.x_goal);
  if (!finite) return status | kStatusInputNonFinite;
  // Compared only once finite: an ordered comparison with a NaN raises an invalid operation.
  const double pmax = p.input.position_max;
  bool in_range = positionWithinBounds(p, limits, m.q) && velocityWithinBounds(p, limits, m.qdot) &&
                  m.w_est.cwiseAbs().maxCoeff() <= p.input.wrench_max &&
                  m.w_s.cwiseAbs().maxCoeff() <= p.input.wrench_max;
  for (int k = 0; k < obstacles; ++k) {
    const Obstacle& o = m.obstacles[k];
    in_range = in_range && o.radius >= 0.0 && o.center.cwiseAbs().maxCoeff() <= pmax;
  }
  if (m.has_start_goal) {
    in_range = in_range && m.x_start.cwiseAbs().maxCoeff() <= pmax && m.x_goal.cwiseAbs().maxCoeff() <= pmax;
  }
  if (!in_range) status |= kStatusInputOutOfRange;
  return status;
}

// The sampled-power books (the error port, and the physical port's negative control): work
// that goes out after the tank decided (the torque limits' difference, the safe command's
// ramp), paid at the sample by payWorkStep (tank_step.hpp). Returns the J it could not pay
// (+inf if not known), to be flagged; psi_low <= psi <= psi_high holds (tank-tick-bounds).
// `flow` and `cap` are the tank_flows.hpp terms it books into.
inline double payWork(const TankParams& tank, double dt, double power, double& psi, double& flow,
                      double& cap) {
  const PaymentOf<double> pay =
      payWorkStep(DoubleArithmetic{}, tank.rule, tank.psi_low, tank.psi_high, psi, dt, power);
  psi = pay.psi_next;
  flow += pay.flow;
  cap += pay.cap;
  return pay.unpaid;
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

// Whether the tick books the held command's work (held_work.hpp) rather than sampled powers.
template <int N>
bool booksHeldWork(const ControllerParams<N>& p) {
  return p.tank.port == TankPort::kPhysical && p.tank.booking == TankBooking::kHeldWork;
}

// The held command's books, at a measurement: the period that ends here, its work paid and
// its account in s.tank_flows (the caller cleared both). `known`: a finite, fresh
// measurement q within the joint limits' margin, at which `terms` are the model's; without
// one, or if the period began without one, the work is not known (kStatusWorkUnknown).
// Once per period: a second call is a no-op.
template <int N>
void bookPeriod(const ControllerParams<N>& p, ControllerState<N>& s, bool known, const JointVector<N>& q,
                const RobotTerms<N>& terms, std::uint32_t& status) {
  if (!s.held.open) return;
  s.held.open = false;
  if (known && s.held.from_known) {
    const double potential = p.gravity_in_command ? terms.gravity_potential : 0.0;
    const double spring =
        s.held.spring_on ? springEnergy(p.impedance.k_bar, terms.flange, s.reference.pose) : 0.0;
    const double work = heldWork(s.held, q, potential, spring);
    const BookingOf<double> b =
        bookWork(DoubleArithmetic{}, p.tank.psi_low, p.tank.psi_high, s.psi, work, p.tank.rule);
    if (std::isfinite(b.unpaid)) {
      s.psi = b.psi_next;
      s.tank_flows = s.planned_flows;
      s.tank_flows.sampling = -work / p.dt - s.planned_flows.sum();
      s.tank_flows.cap = -b.discarded / p.dt;
      s.tank_flows.unpaid = b.unpaid / p.dt;
      s.unpaid_work = b.unpaid;
      if (b.unpaid > 0.0) status |= kStatusWorkUnpaid;
      return;
    }
  }
  status |= kStatusWorkUnknown;
}

// The period that starts with the command `tau` going out at the measurement q (above).
template <int N>
void openPeriod(const ControllerParams<N>& p, ControllerState<N>& s, const JointVector<N>& tau,
                const JointVector<N>& q, const RobotTerms<N>& terms, bool spring_on, double spring_energy) {
  s.held.open = true;
  s.held.from_known = true;
  s.held.tau = tau;
  s.held.q = q;
  s.held.gravity_potential = p.gravity_in_command ? terms.gravity_potential : 0.0;
  s.held.spring_on = spring_on;
  s.held.spring_energy = spring_on ? spring_energy : 0.0;
}

// The command's reports (cmd.tau is set by its caller): the state after the tick, its status,
// the nearest sample and the reference wrench (-1 and zero in the safe state).
template <int N>
void fillCommand(const ControllerState<N>& s, std::uint32_t status, std::int32_t i_min, const Vec6& w_ref,
                 Command<N>& cmd) {
  cmd.alpha_h = s.alpha_h;
  cmd.tank_energy = s.psi;
  cmd.status = status;
  cmd.i_min = i_min;
  cmd.x_ref = s.reference.pose.position;
  cmd.w_ref = w_ref;
}

}  // namespace detail

// The command without a valid model or state: zero torque, the safe state's flag.
template <int N>
void notInitializedCommand(Command<N>& cmd) {
  cmd = Command<N>{};
  cmd.status = kStatusNotInitialized | kStatusSafeState;
}

// Validates the parameters, the demonstration's tables and the placement, makes the model
// (valid only if every check passed) and resets the state. Returns the first failed check.
template <class Robot>
Validation initialize(const Robot& robot, const ControllerParams<Robot::kJoints>& params,
                      const Demonstration& demo, const Placement& placement, ControllerModel<Robot>& model,
                      ControllerState<Robot::kJoints>& state) {
  Validation c = detail::initializeState(params, demo, placement, state);
  if (c.ok() && params.tank.port == TankPort::kPhysical && params.tank.booking == TankBooking::kHeldWork) {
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

// The safe command's target: gravity at the last valid configuration if the command carries
// it (and it is finite), else zero. `terms` is a workspace.
template <class Robot>
JointVector<Robot::kJoints> safeTarget(const ControllerModel<Robot>& model,
                                       const ControllerState<Robot::kJoints>& s,
                                       RobotTerms<Robot::kJoints>& terms) {
  constexpr int N = Robot::kJoints;
  if (!model.params().gravity_in_command || !s.have_valid_q) return JointVector<N>::Zero();
  model.robot().computeTerms(s.q_last_valid, JointVector<N>::Zero(), terms);
  return allFinite(terms.gravity) ? JointVector<N>(terms.gravity) : JointVector<N>::Zero();
}

// The safe command's output (safeCommand, below) after the period was booked, towards
// `target` (safeTarget). `terms` are the model's at m->q where `known` (a finite
// measurement; held work: also fresh).
template <class Robot>
void safeOutput(const ControllerModel<Robot>& model, ControllerState<Robot::kJoints>& s,
                const Measurement<Robot::kJoints>* m, bool known, const RobotTerms<Robot::kJoints>& terms,
                const JointVector<Robot::kJoints>& target, std::uint32_t status,
                Command<Robot::kJoints>& cmd) {
  constexpr int N = Robot::kJoints;
  const Robot& robot = model.robot();
  const ControllerParams<N>& p = model.params();
  status |= kStatusSafeState;
  cmd.tau = limitTorque(robot.limits(), p.dt, target, s.tau_previous, status);
  s.tau_previous = cmd.tau;
  s.limiter_wrench.setZero();
  if (p.tank.port == TankPort::kPhysical) {
    const JointVector<N> gravity = p.gravity_in_command && known ? terms.gravity : JointVector<N>::Zero();
    // Its power at the sample, at a velocity the screen bounds (else it is not known).
    const bool power_known = known && velocityWithinBounds(p, robot.limits(), m->qdot);
    const double power = power_known ? m->qdot.dot(JointVector<N>(cmd.tau - gravity)) : 0.0;
    if (booksHeldWork(p)) {
      s.planned_flows = TankFlows{};
      s.planned_flows.safe_ramp = std::isfinite(power) ? -power : 0.0;
      if (known) {
        openPeriod(p, s, cmd.tau, m->q, terms, false, 0.0);
      } else {  // its work will not be known: the next sample says so (kStatusWorkUnknown)
        s.held.open = true;
        s.held.from_known = false;
      }
    } else {
      if (power_known && std::isfinite(power)) {
        s.unpaid_work = payWork(p.tank, p.dt, power, s.psi, s.tank_flows.safe_ramp, s.tank_flows.cap);
      }
      if (!power_known || !std::isfinite(power) || s.unpaid_work > 0.0) status |= kStatusSafeRampUnpaid;
    }
  }
  if (!s.safe) s.valid_streak = 0;  // entering: a full run of valid measurements to leave it
  s.safe = true;
  fillCommand(s, status, -1, Vec6::Zero(), cmd);
}

}  // namespace detail

// The safe command: gravity compensation at the last valid configuration (if the command
// carries gravity), otherwise zero; no impedance, no force feed-forward; rate-limited. On the
// physical port the tank books its work like any command's (held_work.hpp) at a finite, fresh
// measurement `m` whose q lies within the joint limits' margin (positionWithinBounds);
// without one (m = nullptr as on a watchdog's heartbeat, a stale one, a non-finite one, an
// encoder glitch) the work cannot be known, and kStatusWorkUnknown says so. Under the
// sampled negative control it pays the ramp, qdot^T (tau - g(q)), at the sample instead
// (kStatusSafeRampUnpaid if it cannot, or cannot know it: also at a velocity beyond the
// screen's bound).
template <class Robot>
void safeCommand(const ControllerModel<Robot>& model, ControllerState<Robot::kJoints>& s,
                 const Measurement<Robot::kJoints>* m, std::uint32_t status, Command<Robot::kJoints>& cmd) {
  constexpr int N = Robot::kJoints;
  const ControllerParams<N>& p = model.params();
  s.tank_flows = TankFlows{};
  s.unpaid_work = 0.0;
  bool known = m != nullptr && allFinite(m->q) && allFinite(m->qdot) &&
               detail::positionWithinBounds(p, model.robot().limits(), m->q);
  RobotTerms<N> terms;  // one workspace: at the last valid q, then at the measurement's
  const JointVector<N> target = detail::safeTarget(model, s, terms);
  if (detail::booksHeldWork(p)) {
    known = known && (status & kStatusInputStale) == 0;
    if (known) {
      model.robot().computeTerms(m->q, JointVector<N>::Zero(), terms);
      known = allFinite(terms.gravity) && std::isfinite(terms.gravity_potential) &&
              allFinite(terms.flange.position) && allFinite(terms.flange.orientation.coeffs());
    }
    detail::bookPeriod(p, s, known, known ? m->q : s.held.q, terms, status);
  } else if (known && p.tank.port == TankPort::kPhysical && p.gravity_in_command) {
    model.robot().computeTerms(m->q, JointVector<N>::Zero(), terms);
    known = allFinite(terms.gravity);
  }
  detail::safeOutput(model, s, m, known, terms, target, status, cmd);
}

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
  const Demonstration& demo = model.demonstration();
  std::uint32_t status = detail::measurementFaults(p, robot.limits(), m, s);
  s.last_counter = m.counter;
  s.have_counter = true;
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
  Pose pose = terms.flange;
  ImpedanceInput in;  // xi_dot, the pose difference and e computed once for every user below
  in.xi_dot = terms.jacobian * m.qdot;
  const Vec6& xi_dot = in.xi_dot;
  const bool physical = p.tank.port == TankPort::kPhysical;
  const bool held = detail::booksHeldWork(p);
  if (held) {  // the period that ended here: its work, paid (held_work.hpp)
    s.tank_flows = TankFlows{};
    s.unpaid_work = 0.0;
    const bool known = std::isfinite(terms.gravity_potential) && allFinite(pose.position) &&
                       allFinite(pose.orientation.coeffs());
    detail::bookPeriod(p, s, known, m.q, terms, status);
  }
  // The safe command from here on: the period is booked (held work), the terms are at m.q,
  // which is the last valid q (gravity does not depend on qdot).
  const auto safe_here = [&](std::uint32_t why) {
    if (held) {
      const JointVector<N> target =
          p.gravity_in_command && allFinite(terms.gravity) ? terms.gravity : JointVector<N>::Zero();
      detail::safeOutput(model, s, &m, true, terms, target, why, cmd);
    } else {
      safeCommand(model, s, &m, why, cmd);
    }
  };

  if (s.safe) {  // leave the safe state only after a run of valid measurements
    if (++s.valid_streak < p.input.recovery_ticks) {
      safe_here(status | kStatusRecovering);
      return;
    }
    s.safe = false;
    s.reference.primed = false;
    s.force_integral.setZero();
    s.tool_difference = 0.0;
  }
  // A numerical fault below enters the safe state, which re-anchors xi_ref when it ends: the
  // reference may be worked on in place; everything else is committed at the end.
  ReferenceState& reference = s.reference;
  const Twist measured_twist{xi_dot.head<3>(), xi_dot.tail<3>()};
  if (!reference.primed) {
    anchorReference(pose, reference);
    restartReference(measured_twist, reference);
    // Start from gravity compensation rather than ramping up to it.
    if (p.gravity_in_command && first_valid) s.tau_previous = terms.gravity;
  }

  // Time-varying start and goal, eqs (2)-(3); a rejected update keeps the last placement
  // (as does a tick that faults: the copy below).
  Placement placement_before;
  if (m.has_start_goal) {
    placement_before = s.placement;
    const std::int32_t last = demo.count - 1;
    const Vec3 first(demo.position[0][0], demo.position[0][1], demo.position[0][2]);
    const Vec3 end(demo.position[last][0], demo.position[last][1], demo.position[last][2]);
    if (demo.closed ||
        placementFromStartGoal(first, end, m.x_start, m.x_goal, s.placement) != PlacementError::kNone) {
      status |= kStatusPlacementInvalid;
    }
  }

  // Motion generator, eqs (4)-(16), with alpha_h of the previous tick (its last nearest
  // sample the search's warm start); a tick that faults clears it (the safe state's motion).
  MotionOutput& motion = s.motion;
  const std::uint32_t motion_status =
      evaluateMotion(p.motion, demo, s.placement, pose, s.alpha_h, m.obstacles, m.obstacle_count, motion);
  if (!motion.nearest_exact) status |= kStatusNearestInexact;  // a host sees the bounded search

  // Authority, eqs (17)-(19), the tool side low-passed (an impact is not a hand); a
  // non-finite target is a fault (updateAuthority would give 1).
  const double tool_difference = filterToolSide(p.arbitrator, p.dt, s.tool_difference,
                                                toolSideDifference(p.arbitrator, m.w_s, motion.w_ref));
  const double w_diff = humanSideDifference(p.arbitrator, m.w_s, m.w_est) + tool_difference;
  const double alpha_target = authorityTarget(p.arbitrator, w_diff);
  const double alpha_h = updateAuthority(p.arbitrator, s.alpha_h, alpha_target);

  TaskSpace<N> ts;
  computeTaskSpace(terms, p.task_regularization, ts);
  const auto& ns = p.null_space;
  const JointVector<N> gravity = p.gravity_in_command ? terms.gravity : JointVector<N>::Zero();

  in.difference = poseDifference(pose, reference.pose);
  in.w_ref = motion.w_ref;
  in.w_s = m.w_s;
  in.alpha_h = alpha_h;
  in.beta = motion.beta;
  ImpedanceTerms it;
  // This tick's terms: the tick's account under sampled power; under the held command's
  // books, the terms as sampled, which the next sample's account starts from.
  TankFlows& flows = held ? s.planned_flows : s.tank_flows;
  flows = TankFlows{};
  TankStep step;
  Vec6 wrench, impedance_wrench;
  JointVector<N> tau_null;
  Vec6 jbar_t_null;  // Jbar^T tau_null
  Vec6 integral = s.force_integral;
  bool normal = false;
  bool terms_finite = true;  // the normal mode's draw: a NaN in it must fault, not read as an empty tank
  JointVector<N> tau = JointVector<N>::Zero();      // the command
  JointVector<N> tau_out = JointVector<N>::Zero();  // the command the limits let out
  std::uint32_t limit_status = 0;
  Vec6 v_ref = Vec6::Zero();  // the reference's velocity over the coming period

  const Vec6 e = poseError(in.difference);
  if (!lowImpedanceAtStart(p.tank, s.low_impedance, s.psi)) {
    // The normal mode: the reference follows the generator; eqs (21)-(22) with zeta = 1 if
    // the tank can pay all it draws this tick (held work: the worst of the coming period).
    const Twist desired = referenceTwist(p.reference, e, s.alpha_h, motion.xdot_ref, motion.omega_ref);
    ReferenceState moving = reference;
    if (s.low_impedance) restartReference(measured_twist, moving);  // leaving low impedance
    updateAcceleration(p.reference, p.dt, desired, moving);
    in.xi_dot_ref = asVector(moving.twist);  // xi_dot_ref now; it moves towards the desired twist
    computeImpedanceTerms(p.impedance, p.tank.port, in, integral, it, flows);
    // Model terms of eq (21): M_x xi_ddot_ref + C_x xi_dot_ref with the null-space coupling
    // (taskCoriolisFeedForward); gravity is added in joint space.
    const Vec6 feed_forward =
        applyLambda(ts, moving.acceleration) + taskCoriolisFeedForward(terms, ts, m.qdot, it.e_dot);
    tau_null = ns.stiffness.cwiseProduct(ns.posture - m.q) - ns.damping.cwiseProduct(m.qdot);
    jbar_t_null = applyJbarTransposed(ts, tau_null);
    if (physical) {
      flows.feed_forward = -xi_dot.dot(feed_forward);
      flows.null_space = -(m.qdot.dot(tau_null) - xi_dot.dot(jbar_t_null));  // -qdot^T N^T tau_null
    }
    const Vec6 candidate = feed_forward + it.passive + it.bracket + it.phi * in.w_ref;  // eqs (21)-(22)
    terms_finite = allFinite(feed_forward) && allFinite(jbar_t_null);
    if (held) {
      tau = jointTorque(terms, candidate, tau_null, jbar_t_null) + gravity;
      tau_out = detail::limitTorque(robot.limits(), p.dt, tau, s.tau_previous, limit_status);
      // The torque that is neither gravity nor the Kbar spring (the command applies -s_bar).
      const JointVector<N> tau_nc = tau_out - gravity + terms.jacobian.transpose() * it.spring_bar;
      const double reserve =
          periodReserve(p.dt, tau_nc, JointVector<N>(p.input.velocity_factor * robot.limits().qdot_max),
                        terms.jacobian, p.impedance.k_bar, it.spring_bar, in.xi_dot_ref);
      terms_finite = terms_finite && allFinite(tau_out) && std::isfinite(reserve);
      // The negative controls' rules: eq (27) sampled (psi_k alone), or no tank at all.
      const bool admitted = admitsUnder(DoubleArithmetic{}, p.tank.rule, p.tank.psi_low, s.psi, reserve);
      normal = terms_finite && admitted;
      step.zeta = normal ? 1.0 : 0.0;
      step.gamma = s.psi <= p.tank.psi_high ? 1.0 : 0.0;
      step.psi_next = s.psi;
    } else {
      step = stepTank(p.tank, s.psi, p.dt, flows.inflow(), flows.drawn());  // eqs (25)-(27)
      // (a non-finite flow gives a NaN step, which low impedance would otherwise replace)
      terms_finite = terms_finite && std::isfinite(step.psi_next);
      normal = step.zeta == 1.0;
    }
    if (normal) {
      reference = moving;
      impedance_wrench = it.passive + it.bracket + it.phi * in.w_ref;
      wrench = candidate;
      v_ref = in.xi_dot_ref;
      if (in.beta > 0.0) integrateForce(p.impedance, p.dt, it.e_w, integral);
    }
  }
  if (!normal) {
    // Low impedance (zeta = 0, latched): the reference stops and is only pulled onto the
    // robot; no feed-forward, no bracket; Kbar, Dbar on xi_dot, phi w_ref and the
    // null-space damping on v_n = (I - Jbar J) qdot act, and all of them dissipate.
    flows = TankFlows{};
    Twist pull = referenceTwist(p.reference, e, s.alpha_h, Vec3::Zero(), Vec3::Zero());
    wrench = lowImpedanceWrench(p.impedance, in, it, flows);
    impedance_wrench = wrench;
    const JointVector<N> v_n = m.qdot - applyJbar(ts, xi_dot);
    tau_null = -ns.damping.cwiseProduct(v_n);
    jbar_t_null = applyJbarTransposed(ts, tau_null);
    flows.dissipation -= v_n.dot(tau_null);
    // The pull relaxes the Kbar spring: pull^T s_bar >= 0 flows in (drawn only through rounding).
    flows.reference = pull.linear.dot(it.spring_bar.head<3>()) + pull.angular.dot(it.spring_bar.tail<3>());
    if (held) {  // its work is booked at the next sample like any command's
      step = TankStep{};
      step.gamma = s.psi <= p.tank.psi_high ? 1.0 : 0.0;
      step.psi_next = s.psi;
    } else {
      step = stepTank(p.tank, s.psi, p.dt, flows.inflow(), -flows.reference);
      if (step.zeta == 0.0) {  // the tank cannot even pay rounding: the reference stands still
        pull = Twist{};
        flows.reference = 0.0;
        step = stepTank(p.tank, s.psi, p.dt, flows.inflow(), 0.0);
      }
    }
    reference.twist = pull;
    reference.acceleration.setZero();
    v_ref << pull.linear, pull.angular;
    tau = jointTorque(terms, wrench, tau_null, jbar_t_null) + gravity;
    limit_status = 0;
    if (held) tau_out = detail::limitTorque(robot.limits(), p.dt, tau, s.tau_previous, limit_status);
    status |= kStatusTankDepleted;
  } else if (!held) {
    tau = jointTorque(terms, wrench, tau_null, jbar_t_null) + gravity;
  }
  if (!held) flows.cap = -step.discarded / p.dt;

  // A tick that faults commits nothing: the placement is restored, the generator's output
  // cleared (at rest), the reference re-anchored when the safe state ends; the rest is
  // committed below.
  if (!terms_finite || !allFinite(tau) || !std::isfinite(step.psi_next) || !std::isfinite(alpha_target) ||
      motion_status != 0) {
    if (m.has_start_goal) s.placement = placement_before;
    s.motion = MotionOutput{};
    safe_here(status | motion_status | kStatusNumericalFault);
    return;
  }

  // Commit the tick.
  s.impedance.wrench = impedance_wrench;
  s.alpha_h = alpha_h;
  s.tool_difference = tool_difference;
  s.low_impedance = !normal;
  s.psi = step.psi_next;
  s.force_integral = integral;
  s.task_wrench = wrench;
  s.reference_twist = normal ? reference.twist : Twist{};  // the impedance's xi_dot_ref
  s.impedance.e = e;
  s.impedance.e_dot = it.e_dot;
  s.impedance.phi = it.phi;
  s.impedance.zeta = normal ? 1.0 : 0.0;
  s.impedance.gamma = step.gamma;
  s.impedance.psi_next = step.psi_next;
  if (!held) {
    tau_out = detail::limitTorque(robot.limits(), p.dt, tau, s.tau_previous, limit_status);
  }
  status |= limit_status;
  cmd.tau = tau_out;
  s.tau_previous = cmd.tau;
  s.limiter_wrench.setZero();
  if (!held) s.unpaid_work = 0.0;
  if (limit_status != 0) {  // the limits changed tau
    const JointVector<N> difference = cmd.tau - tau;
    double power = 0.0;
    if (physical) {
      power = m.qdot.dot(difference);  // the full difference on qdot
    } else {
      s.limiter_wrench = applyJbarTransposed(ts, difference);
      power = it.e_dot.dot(s.limiter_wrench);
    }
    if (held) {
      flows.limiter = -power;  // as sampled; its work is booked with the command's
    } else {
      s.unpaid_work = detail::payWork(p.tank, p.dt, power, s.psi, flows.limiter, flows.cap);
      if (s.unpaid_work > 0.0) status |= kStatusLimiterUnpaid;
    }
  }
  if (held)
    detail::openPeriod(p, s, cmd.tau, m.q, terms, true, springEnergy(p.impedance.k_bar, in.difference));
  advanceReference(p.dt, reference);
  detail::fillCommand(s, status, s.motion.i_min, s.motion.w_ref, cmd);
}

}  // namespace tandem
