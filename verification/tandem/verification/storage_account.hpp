// One run's storage account around the core's tick, the same for every plant: what the tick
// will use (before it), then one StorageSample after it. The plant supplies the energy
// integrals and, on the physical port, its own kinetic energy and gravity.
//
// Error port (eq 23): V = 1/2 e_dot^T M_x e_dot + U(Kbar) + psi against the supply on
// (e_dot, w_env); intervals across the safe state, and across a change into or out of low
// impedance (which stops the reference: e_dot is redefined), are not checked.
// Physical port (interpretation.md, "The tank's port"): H = 1/2 qdot^T M qdot (the plant's M,
// rotor inertia included) + U(Kbar) + psi against the supply on (qdot, tau_ext), every
// interval, the safe state included (the spring is off in it, so U = 0), with no allowance
// for the sampling: the tank books the held command's work (held_work.hpp), so H changes by
// the supply up to the plant's integration bound and rounding alone. A period whose work the
// core reports not known (kStatusWorkUnknown) restarts the account.
#pragma once

#include <algorithm>
#include <cmath>

#include "tandem/controller.hpp"
#include "tandem/verification/campaign_run.hpp"
#include "tandem/verification/rounding_bounds.hpp"

namespace tandem::verification {

// What the plant measured, cumulative to this tick, and at it.
template <int N>
struct PlantSample {
  double supplied = 0.0;                            // the checked port's supply (J)
  double throughput = 0.0;                          // |supply| + |the controller's power| on that port (J)
  double kinetic = 0.0;                             // physical port: 1/2 qdot^T M qdot of the plant
  JointVector<N> q = JointVector<N>::Zero();        // physical port: the measured joint position
  JointVector<N> qdot = JointVector<N>::Zero();     // and velocity
  JointVector<N> gravity = JointVector<N>::Zero();  // the plant's g(q)
  double gravity_potential = 0.0;  // the plant's P(q) (g = dP/dq), or the integral of qdot^T g
  double integration_bound = 0.0;  // cumulative bound of the error of the plant's supply integral (J)
};

// What the sampled-power books (the negative control) would miss over one interval, exactly:
// they charge each period dt times the power at the sample, the plant does the integral over
// the period. With the held torque tau_c (the command less the gravity it compensates), the
// held gravity compensation g_k, the plant's gravity potential P and the Kbar spring's
// energy U:
//   E = tau_c,k^T (q_k+1 - q_k) - dt qdot_k^T tau_c,k            the held torque on qdot(t)
//     + g_k^T (q_k+1 - q_k) - (P_k+1 - P_k)                       held against real gravity
//     + U(xi_k+1, xi_ref,k+1) - U_k - dt e_dot_U,k^T s_bar,k       the spring's rate at the sample
// (e_dot_U = xi_dot - the reference's velocity); O(dt^2) per interval. The check allows none
// of it; the run reports the sum of E (the allowance that rule would need).
template <int N>
struct PhysicalSample {
  JointVector<N> q = JointVector<N>::Zero(), qdot = JointVector<N>::Zero(), tau_c = JointVector<N>::Zero(),
                 gravity = JointVector<N>::Zero();
  double gravity_potential = 0.0;
  double spring_energy = 0.0;           // U at the sample (the spring acting over the interval)
  Vec6 spring_velocity = Vec6::Zero();  // e_dot_U at the sample
  Vec6 spring = Vec6::Zero();           // s_bar at the sample
  bool spring_on = false;
};

template <int N>
class StorageAccount {
 public:
  StorageAccount(const CheckTolerance& tolerance, TankPort port, TankBooking booking)
      : check_(tolerance),
        port_(port),
        held_(port == TankPort::kPhysical && booking == TankBooking::kHeldWork) {}

  void beforeTick(const ControllerState<N>& s) {
    primed_ = s.reference.primed && !s.safe;
    reference_ = s.reference.pose;
    psi_ = s.psi;
    unpaid_ = s.unpaid_work;  // sampled power: of the command the plant ran since the last sample
  }

  // `terms` at the tick's measurement (the controller's model).
  IntervalResult afterTick(const ControllerParams<N>& p, const RobotTerms<N>& terms,
                           const ControllerState<N>& s, const Command<N>& cmd, const PlantSample<N>& plant,
                           RunResult& result) {
    ++result.ticks;
    result.alpha_max = std::max(result.alpha_max, s.alpha_h);
    if ((cmd.status & (kStatusTorqueLimited | kStatusRateLimited)) != 0) ++result.limited_ticks;
    const bool safe = (cmd.status & kStatusSafeState) != 0;
    if (safe && result.safe_ticks++ == 0) result.first_safe_status = cmd.status;
    if (!safe && s.impedance.zeta == 0.0) ++result.depleted_ticks;
    if ((cmd.status & kStatusNearestInexact) != 0) ++result.inexact_ticks;
    // The first tick (or the first after a safe state) anchors xi_ref on the measured pose.
    const Pose& reference = primed_ ? reference_ : terms.flange;
    StorageSample sample;
    // The tank after the interval: sampled power pays it in advance (psi before this tick),
    // the held command's books at this tick (psi after it). 1/2 s^2 of eq (23) is never
    // negative (a negative control's psi is).
    sample.psi = std::max(held_ ? s.psi : psi_, 0.0);
    sample.supplied = plant.supplied;
    sample.throughput = plant.throughput;
    // Held work: the tick books the period that ended at it, and reports what it could not pay.
    sample.unpaid = held_ ? s.unpaid_work : unpaid_;
    if (held_ && (cmd.status & kStatusWorkUnknown) != 0) {
      check_.restart();
      have_previous_ = false;
    }
    if (port_ == TankPort::kPhysical) {
      physicalSample(p, terms, s, cmd, plant, reference, safe, sample);
    } else {
      const bool restart = safe || (have_previous_ && s.impedance.zeta != zeta_previous_);
      zeta_previous_ = s.impedance.zeta;
      if (restart) {
        check_.restart();
        have_previous_ = false;
        if (safe) return IntervalResult{};
      }
      errorSample(p, terms, s, reference, sample);
    }
    const IntervalResult r = check_.add(sample);
    check_.tank(p.tank, s.psi);
    last_ = sample;
    return r;
  }

  const StorageSample& lastSample() const { return last_; }
  const CheckSummary& summary() const { return check_.summary(); }

 private:
  void errorSample(const ControllerParams<N>& p, const RobotTerms<N>& terms, const ControllerState<N>& s,
                   const Pose& reference, StorageSample& sample) {
    TaskSpace<N> ts;
    computeTaskSpace(terms, 0.0, ts);  // the plant's own M_x, unregularized
    const Vec6& e_dot = s.impedance.e_dot;
    sample.kinetic = 0.5 * e_dot.dot(applyLambda(ts, e_dot));
    sample.potential = springEnergy(p.impedance.k_bar, terms.flange, reference);
    const WrenchParts parts =
        wrenchParts(s.task_wrench, s.impedance.wrench, p.impedance.k_bar, p.impedance.d_bar, terms.flange,
                    reference, e_dot, s.limiter_wrench);
    sample.hold = have_previous_ ? holdBound(p.dt, e_dot_previous_, e_dot, parts_previous_, parts) : 0.0;
    parts_previous_ = parts;
    e_dot_previous_ = e_dot;
    have_previous_ = true;
  }

  void physicalSample(const ControllerParams<N>& p, const RobotTerms<N>& terms, const ControllerState<N>& s,
                      const Command<N>& cmd, const PlantSample<N>& plant, const Pose& reference, bool safe,
                      StorageSample& sample) {
    PhysicalSample<N> now;
    now.q = plant.q;
    now.qdot = plant.qdot;
    now.gravity = plant.gravity;
    now.gravity_potential = plant.gravity_potential;
    now.tau_c = cmd.tau - (p.gravity_in_command ? plant.gravity : JointVector<N>::Zero());
    const Vec6 twist = terms.jacobian * plant.qdot;
    const double spring_energy = springEnergy(p.impedance.k_bar, terms.flange, reference);
    sample.kinetic = plant.kinetic;
    sample.potential = safe ? 0.0 : spring_energy;  // the spring is off in the safe state
    now.spring_on = !safe;
    if (now.spring_on) {
      const Twist& v = s.low_impedance ? s.reference.twist : s.reference_twist;
      Vec6 v_ref;
      v_ref << v.linear, v.angular;
      now.spring_energy = spring_energy;
      now.spring = springWrench(p.impedance.k_bar, terms.flange, reference);
      now.spring_velocity = twist - v_ref;
    }
    sample.integration = std::max(0.0, plant.integration_bound - integration_bound_);
    // The rounding floor, on the magnitudes at both ends (the gravity potential's too: the
    // tank books its change).
    const double magnitude = std::fabs(plant.kinetic) + std::fabs(sample.potential) + std::fabs(sample.psi) +
                             std::fabs(plant.supplied) + std::fabs(plant.gravity_potential);
    if (have_previous_) sample.rounding = storageRoundingFloor(magnitude + previous_magnitude_);
    previous_magnitude_ = magnitude;
    integration_bound_ = plant.integration_bound;
    if (have_previous_) {
      const PhysicalSample<N>& k = previous_;
      const JointVector<N> dq = now.q - k.q;
      double error = k.tau_c.dot(dq) - p.dt * k.qdot.dot(k.tau_c) + k.gravity.dot(dq) -
                     (now.gravity_potential - k.gravity_potential);
      if (k.spring_on) error += spring_energy - k.spring_energy - p.dt * k.spring_velocity.dot(k.spring);
      sampling_error_ += error;
    }
    previous_ = now;
    have_previous_ = true;
  }

 public:
  // The sum of E over the run (J; above): what the sampled-power books would need allowed.
  double samplingError() const { return sampling_error_; }

 private:
  StorageCheck check_;
  TankPort port_;
  bool held_;  // the physical port's books are the held command's work
  bool primed_ = false;
  Pose reference_;
  double psi_ = 0.0;
  double unpaid_ = 0.0;
  bool have_previous_ = false;
  double zeta_previous_ = 1.0;
  Vec6 e_dot_previous_ = Vec6::Zero();
  WrenchParts parts_previous_;
  PhysicalSample<N> previous_;
  double sampling_error_ = 0.0;
  double integration_bound_ = 0.0;
  double previous_magnitude_ = 0.0;  // |T| + |U| + |psi| + |S| + |P| at the last sample
  StorageSample last_;
};

}  // namespace tandem::verification
