// The impedance's two modes at one tick, eqs (21)-(22) with the tank's zeta of eq (27):
//
// - normalMode: the reference follows the generator; the impedance and force PI
//   (impedance_controller.hpp), the model terms M_x xi_ddot_ref + C_x xi_dot_ref (with the
//   null-space coupling) and the null-space torque. zeta = 1 if the tank admits it: it can
//   pay the worst work the command can do in the coming period (held work, held_work.hpp)
//   or what all of it draws at the sample (sampled power, eqs 25-27).
// - lowImpedanceMode (zeta = 0, latched until psi >= tank.psi_resume): the reference stops
//   and is only pulled onto the robot; no feed-forward, no bracket; Kbar, Dbar on xi_dot,
//   phi w_ref and the null-space damping on v_n = (I - Jbar J) qdot act, and all of them
//   dissipate.
//
// Each fills a ModeResult, the tick's tentative work (committed by the tick only if nothing
// in it faults), and the tick's account `flows` (tank_flows.hpp).
#pragma once

#include <cmath>
#include <cstdint>

#include "tandem/controller_params.hpp"
#include "tandem/controller_state.hpp"
#include "tandem/held_work.hpp"
#include "tandem/impedance_controller.hpp"
#include "tandem/reference_integrator.hpp"
#include "tandem/robot_model.hpp"
#include "tandem/tank_books.hpp"
#include "tandem/task_space.hpp"
#include "tandem/torque_limits.hpp"

namespace tandem {
namespace detail {

// What both modes read, computed once by the tick at the measurement.
template <int N>
struct ModeInput {
  const ControllerParams<N>& p;
  const RobotLimits<N>& limits;
  const Measurement<N>& m;
  const RobotTerms<N>& terms;
  const TaskSpace<N>& ts;
  const JointVector<N>& gravity;  // what the command carries of g(q) (zero without gravity_in_command)
  const Twist& measured_twist;    // xi_dot: a restart's xi_dot_ref
  const Vec6& e;                  // the pose error against xi_ref
};

// A mode's outcome: the tick's tentative work.
template <int N>
struct ModeResult {
  bool normal = false;       // zeta = 1: the tank admitted the normal mode
  bool finite = true;        // the normal mode's draw is finite (a NaN must fault, not read as an empty tank)
  TankStep step;             // eqs (25)-(27); held work: zeta, gamma, psi as it is (paid at the next sample)
  ReferenceState reference;  // xi_ref, xi_dot_ref, xi_ddot_ref for the coming period
  ImpedanceTerms it;
  Vec6 wrench;                                  // the task wrench w of eq (21)
  Vec6 impedance_wrench;                        // w without the model terms (diagnostics)
  Vec6 integral;                                // the force integral after the tick
  JointVector<N> tau = JointVector<N>::Zero();  // the command
  JointVector<N> tau_out =
      JointVector<N>::Zero();      // held work: what the limits let out (else the tick limits)
  std::uint32_t limit_status = 0;  // held work: what the limits clipped
};

// The normal mode; returns r.normal. `in` gets xi_dot_ref (the impedance's input).
template <int N>
bool normalMode(const ModeInput<N>& c, const ControllerState<N>& s, const MotionOutput& motion,
                ImpedanceInput& in, TankFlows& flows, ModeResult<N>& r) {
  const ControllerParams<N>& p = c.p;
  const auto& ns = p.null_space;
  const bool held = booksHeldWork(p);
  flows = TankFlows{};
  r.integral = s.force_integral;
  const Twist desired = referenceTwist(p.reference, c.e, s.alpha_h, motion.xdot_ref, motion.omega_ref);
  r.reference = s.reference;
  if (s.low_impedance) restartReference(c.measured_twist, r.reference);  // leaving low impedance
  updateAcceleration(p.reference, p.dt, desired, r.reference);
  in.xi_dot_ref = asVector(r.reference.twist);  // xi_dot_ref now; it moves towards the desired twist
  computeImpedanceTerms(p.impedance, p.tank.port, in, r.integral, r.it, flows);
  // Model terms of eq (21): M_x xi_ddot_ref + C_x xi_dot_ref with the null-space coupling
  // (taskCoriolisFeedForward); gravity is added in joint space.
  const Vec6 feed_forward = applyLambda(c.ts, r.reference.acceleration) +
                            taskCoriolisFeedForward(c.terms, c.ts, c.m.qdot, r.it.e_dot);
  const JointVector<N> tau_null =
      ns.stiffness.cwiseProduct(ns.posture - c.m.q) - ns.damping.cwiseProduct(c.m.qdot);
  const Vec6 jbar_t_null = applyJbarTransposed(c.ts, tau_null);  // Jbar^T tau_null
  if (p.tank.port == TankPort::kPhysical) {
    flows.feed_forward = -in.xi_dot.dot(feed_forward);
    flows.null_space = -(c.m.qdot.dot(tau_null) - in.xi_dot.dot(jbar_t_null));  // -qdot^T N^T tau_null
  }
  const Vec6 candidate = feed_forward + r.it.passive + r.it.bracket + r.it.phi * in.w_ref;  // eqs (21)-(22)
  r.finite = allFinite(feed_forward) && allFinite(jbar_t_null);
  if (held) {
    r.tau = jointTorque(c.terms, candidate, tau_null, jbar_t_null) + c.gravity;
    r.tau_out = limitTorque(c.limits, p.dt, r.tau, s.tau_previous, r.limit_status);
    // The torque that is neither gravity nor the Kbar spring (the command applies -s_bar).
    const JointVector<N> tau_nc = r.tau_out - c.gravity + c.terms.jacobian.transpose() * r.it.spring_bar;
    const double reserve =
        periodReserve(p.dt, tau_nc, JointVector<N>(p.input.velocity_factor * c.limits.qdot_max),
                      c.terms.jacobian, p.impedance.k_bar, r.it.spring_bar, in.xi_dot_ref);
    r.finite = r.finite && allFinite(r.tau_out) && std::isfinite(reserve);
    // The negative controls' rules: eq (27) sampled (psi_k alone), or no tank at all.
    const bool admitted = admitsUnder(DoubleArithmetic{}, p.tank.rule, p.tank.psi_low, s.psi, reserve);
    r.normal = r.finite && admitted;
    r.step.zeta = r.normal ? 1.0 : 0.0;
    r.step.gamma = s.psi <= p.tank.psi_high ? 1.0 : 0.0;
    r.step.psi_next = s.psi;
  } else {
    r.step = stepTank(p.tank, s.psi, p.dt, flows.inflow(), flows.drawn());  // eqs (25)-(27)
    // (a non-finite flow gives a NaN step, which low impedance would otherwise replace)
    r.finite = r.finite && std::isfinite(r.step.psi_next);
    r.normal = r.step.zeta == 1.0;
  }
  if (r.normal) {
    r.impedance_wrench = r.it.passive + r.it.bracket + r.it.phi * in.w_ref;
    r.wrench = candidate;
    if (in.beta > 0.0) integrateForce(p.impedance, p.dt, r.it.e_w, r.integral);
    if (!held) {
      r.tau = jointTorque(c.terms, r.wrench, tau_null, jbar_t_null) + c.gravity;
      flows.cap = -r.step.discarded / p.dt;
    }
  }
  return r.normal;
}

// Low impedance, at the start of a tick or when the tank did not admit the normal mode
// (whose r.finite stands: a NaN in its draw still faults).
template <int N>
void lowImpedanceMode(const ModeInput<N>& c, const ControllerState<N>& s, const ImpedanceInput& in,
                      TankFlows& flows, ModeResult<N>& r) {
  const ControllerParams<N>& p = c.p;
  const bool held = booksHeldWork(p);
  flows = TankFlows{};
  r.normal = false;
  r.integral = s.force_integral;
  Twist pull = referenceTwist(p.reference, c.e, s.alpha_h, Vec3::Zero(), Vec3::Zero());
  r.wrench = lowImpedanceWrench(p.impedance, in, r.it, flows);
  r.impedance_wrench = r.wrench;
  const JointVector<N> v_n = c.m.qdot - applyJbar(c.ts, in.xi_dot);
  const JointVector<N> tau_null = -p.null_space.damping.cwiseProduct(v_n);
  const Vec6 jbar_t_null = applyJbarTransposed(c.ts, tau_null);
  flows.dissipation -= v_n.dot(tau_null);
  // The pull relaxes the Kbar spring: pull^T s_bar >= 0 flows in (drawn only through rounding).
  const Vec6& spring_bar = r.it.spring_bar;
  flows.reference = pull.linear.dot(spring_bar.head<3>()) + pull.angular.dot(spring_bar.tail<3>());
  if (held) {  // its work is booked at the next sample like any command's
    r.step = TankStep{};
    r.step.gamma = s.psi <= p.tank.psi_high ? 1.0 : 0.0;
    r.step.psi_next = s.psi;
  } else {
    r.step = stepTank(p.tank, s.psi, p.dt, flows.inflow(), -flows.reference);
    if (r.step.zeta == 0.0) {  // the tank cannot even pay rounding: the reference stands still
      pull = Twist{};
      flows.reference = 0.0;
      r.step = stepTank(p.tank, s.psi, p.dt, flows.inflow(), 0.0);
    }
  }
  r.reference = s.reference;
  r.reference.twist = pull;
  r.reference.acceleration.setZero();
  r.tau = jointTorque(c.terms, r.wrench, tau_null, jbar_t_null) + c.gravity;
  r.limit_status = 0;
  if (held) {
    r.tau_out = limitTorque(c.limits, p.dt, r.tau, s.tau_previous, r.limit_status);
  } else {
    flows.cap = -r.step.discarded / p.dt;
  }
}

}  // namespace detail
}  // namespace tandem
