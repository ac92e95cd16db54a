// The safe state: what the controller commands while a measurement cannot be trusted (the
// screen's faults, measurement_screen.hpp), after a numerical fault, and until
// `input.recovery_ticks` valid measurements have followed; the tick then re-anchors xi_ref on
// the measured pose and resumes.
#pragma once

#include <cmath>
#include <cstdint>

#include "tandem/controller_model.hpp"
#include "tandem/controller_state.hpp"
#include "tandem/measurement_screen.hpp"
#include "tandem/tank_books.hpp"
#include "tandem/torque_limits.hpp"

namespace tandem {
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

namespace detail {

// The safe command at a valid measurement m, once the tick has booked the period that ended
// there (held work) and computed the terms at m.q (the last valid q; gravity does not depend
// on qdot). Under sampled power, safeCommand itself.
template <class Robot>
void safeAtValid(const ControllerModel<Robot>& model, ControllerState<Robot::kJoints>& s,
                 const Measurement<Robot::kJoints>& m, const RobotTerms<Robot::kJoints>& terms,
                 std::uint32_t status, Command<Robot::kJoints>& cmd) {
  constexpr int N = Robot::kJoints;
  const ControllerParams<N>& p = model.params();
  if (!booksHeldWork(p)) {
    safeCommand(model, s, &m, status, cmd);
    return;
  }
  const JointVector<N> target =
      p.gravity_in_command && allFinite(terms.gravity) ? terms.gravity : JointVector<N>::Zero();
  safeOutput(model, s, &m, true, terms, target, status, cmd);
}

}  // namespace detail
}  // namespace tandem
