// One run's storage account around the core's tick, the same for every plant: what the tick
// will use (before it), then one StorageSample after it. The plant supplies the energy
// integrals and, on the physical port, its own kinetic energy and gravity.
//
// Error port (eq 23): V = 1/2 e_dot^T M_x e_dot + U(Kbar) + psi against the supply on
// (e_dot, w_env); intervals across the safe state, and across a change into or out of low
// impedance (which stops the reference: e_dot is redefined), are not checked.
// Physical port (interpretation.md, "The tank's port"): H = 1/2 qdot^T M qdot (the plant's M,
// rotor inertia included) + U(Kbar) + psi against the supply on (qdot, tau_ext), every
// interval, the safe state included (its ramp is paid; the spring is off in it, so U = 0).
#pragma once

#include <algorithm>

#include "passivity_run.hpp"
#include "tandem/controller.hpp"

namespace tandem::verification {

// What the plant measured, cumulative to this tick, and at it.
template <int N>
struct PlantSample {
  double supplied = 0.0;    // the checked port's supply (J)
  double throughput = 0.0;  // |supply| + |the controller's power| on that port (J)
  double kinetic = 0.0;     // physical port: 1/2 qdot^T M qdot of the plant
  JointVector<N> qdot = JointVector<N>::Zero();     // physical port: the measured joint velocity
  JointVector<N> gravity = JointVector<N>::Zero();  // physical port: the plant's g(q)
};

// The physical port's rectangle-rule error over one interval (storage_check.hpp): the tank
// charges each part's power v_k^T w_k at the sample, the plant does the integral of
// v(t)^T w(t). The parts: the held torque tau_c (the command less the gravity it
// compensates) on the varying qdot; the held gravity compensation g(q_k) against the plant's
// g(q(t)) (w(t) = g(q_k) - g(q(t)), w_k = 0); and the Kbar spring's rate e_dot_U^T s_bar
// (e_dot_U = xi_dot - the reference's velocity). With Taylor series of v and w in the
// interval, written in the samples' differences (dv = v_k+1 - v_k, d2v its change from the
// last interval, likewise dw, d2w):
//   error = dt/2 (dv^T w_k + v_k^T dw) + dt/3 dv^T dw - dt/12 (d2v^T w_k + v_k^T d2w) + O(dt^4)
// and each part is bounded by the absolute values (Cauchy-Schwarz). The second differences
// stand for v'' dt^2, w'' dt^2; across a sample they also see the held torque's step, which
// only makes them larger (conservative).
template <int N>
struct PhysicalSample {
  JointVector<N> qdot = JointVector<N>::Zero(), tau_c = JointVector<N>::Zero(), gravity = JointVector<N>::Zero();
  Vec6 spring_velocity = Vec6::Zero();         // e_dot_U at the sample
  Vec6 reference_velocity_end = Vec6::Zero();  // the reference's velocity at the end of the interval
  Vec6 spring = Vec6::Zero();                  // s_bar at the sample
  bool spring_on = false;
};

// |error| of one part by the expansion above (norms of the vectors given).
inline double partBound(double dt, double v, double dv, double d2v, double w, double dw, double d2w) {
  return dt * (0.5 * (dv * w + v * dw) + dv * dw / 3.0 + (d2v * w + v * d2w) / 12.0);
}

template <int N>
class StorageAccount {
 public:
  StorageAccount(const CheckTolerance& tolerance, TankPort port) : check_(tolerance), port_(port) {}

  void beforeTick(const ControllerState<N>& s) {
    primed_ = s.reference.primed && !s.safe;
    reference_ = s.reference.pose;
    psi_ = s.psi;
    unpaid_ = s.unpaid_work;  // of the command the plant ran since the last sample
  }

  // `terms` at the tick's measurement (the controller's model).
  IntervalResult afterTick(const ControllerParams<N>& p, const RobotTerms<N>& terms, const ControllerState<N>& s,
                           const Command<N>& cmd, const PlantSample<N>& plant, RunResult& result) {
    ++result.ticks;
    result.alpha_max = std::max(result.alpha_max, s.alpha_h);
    if ((cmd.status & (kStatusTorqueLimited | kStatusRateLimited)) != 0) ++result.limited_ticks;
    const bool safe = (cmd.status & kStatusSafeState) != 0;
    if (safe && result.safe_ticks++ == 0) result.first_safe_status = cmd.status;
    if (!safe && s.impedance.zeta == 0.0) ++result.depleted_ticks;
    // The first tick (or the first after a safe state) anchors xi_ref on the measured pose.
    const Pose& reference = primed_ ? reference_ : terms.flange;
    StorageSample sample;
    sample.psi = std::max(psi_, 0.0);  // 1/2 s^2 of eq (23) is never negative (a negative control's psi is)
    sample.supplied = plant.supplied;
    sample.throughput = plant.throughput;
    sample.unpaid = unpaid_;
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
    now.qdot = plant.qdot;
    now.gravity = plant.gravity;
    now.tau_c = cmd.tau - (p.gravity_in_command ? plant.gravity : JointVector<N>::Zero());
    const Vec6 twist = terms.jacobian * plant.qdot;
    const Vec6 spring_here = springWrench(p.impedance.k_bar, terms.flange, reference);
    sample.kinetic = plant.kinetic;
    sample.potential = safe ? 0.0 : springEnergy(p.impedance.k_bar, terms.flange, reference);
    now.spring_on = !safe;
    if (now.spring_on) {
      const Twist& v = s.low_impedance ? s.reference.twist : s.reference_twist;
      Vec6 v_ref;
      v_ref << v.linear, v.angular;
      now.spring = spring_here;
      now.spring_velocity = twist - v_ref;
      now.reference_velocity_end = v_ref;
      if (!s.low_impedance) now.reference_velocity_end += p.dt * s.reference.acceleration;
    }
    if (have_previous_) {
      const PhysicalSample<N>& k = previous_;
      const JointVector<N> dq = now.qdot - k.qdot;
      const JointVector<N> dg = k.gravity - now.gravity;  // w = g(q_k) - g(q(t)): 0 at t_k
      const double d2q = have_deltas_ ? (dq - dq_previous_).norm() : dq.norm();
      const double d2g = have_deltas_ ? (dg - dg_previous_).norm() : dg.norm();
      double hold = partBound(1.0, k.qdot.norm(), dq.norm(), d2q, k.tau_c.norm(), 0.0, 0.0) +
                    partBound(1.0, k.qdot.norm(), dq.norm(), d2q, 0.0, dg.norm(), d2g);
      if (k.spring_on) {
        const Vec6 dv = (twist - k.reference_velocity_end) - k.spring_velocity;
        const Vec6 dw = spring_here - k.spring;
        const double d2v = have_deltas_ && spring_deltas_ ? (dv - dv_previous_).norm() : dv.norm();
        const double d2w = have_deltas_ && spring_deltas_ ? (dw - dw_previous_).norm() : dw.norm();
        hold += partBound(1.0, k.spring_velocity.norm(), dv.norm(), d2v, k.spring.norm(), dw.norm(), d2w);
        dv_previous_ = dv;
        dw_previous_ = dw;
      }
      spring_deltas_ = k.spring_on;
      dq_previous_ = dq;
      dg_previous_ = dg;
      have_deltas_ = true;
      sample.hold = p.dt * hold;
    }
    previous_ = now;
    have_previous_ = true;
  }

 private:
  StorageCheck check_;
  TankPort port_;
  bool primed_ = false;
  Pose reference_;
  double psi_ = 0.0;
  double unpaid_ = 0.0;
  bool have_previous_ = false;
  double zeta_previous_ = 1.0;
  Vec6 e_dot_previous_ = Vec6::Zero();
  WrenchParts parts_previous_;
  PhysicalSample<N> previous_;
  bool have_deltas_ = false, spring_deltas_ = false;  // the last interval's differences (second differences)
  JointVector<N> dq_previous_ = JointVector<N>::Zero(), dg_previous_ = JointVector<N>::Zero();
  Vec6 dv_previous_ = Vec6::Zero(), dw_previous_ = Vec6::Zero();
  StorageSample last_;
};

}  // namespace tandem::verification
