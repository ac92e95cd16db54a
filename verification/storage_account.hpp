// One run's storage account around the core's tick, the same for every plant: what the tick
// will use (before it), then one StorageSample of eq (23) after it, or a pause while the
// controller is in its safe state. The plant supplies the energy integrals.
#pragma once

#include <algorithm>

#include "passivity_run.hpp"
#include "tandem/controller.hpp"

namespace tandem::verification {

template <int N>
class StorageAccount {
 public:
  explicit StorageAccount(const CheckTolerance& tolerance) : check_(tolerance) {}

  void beforeTick(const ControllerState<N>& s) {
    primed_ = s.reference.primed && !s.safe;
    reference_ = s.reference.pose;
    psi_ = s.psi;
    unpaid_ = s.unpaid_work;  // of the command the plant ran since the last sample
  }

  // `terms` at the tick's measurement; `supplied` and `throughput` cumulative to this tick.
  IntervalResult afterTick(const ControllerParams<N>& p, const RobotTerms<N>& terms,
                           const ControllerState<N>& s, const Command<N>& cmd, double supplied,
                           double throughput, RunResult& result) {
    ++result.ticks;
    result.alpha_max = std::max(result.alpha_max, s.alpha_h);
    if ((cmd.status & (kStatusTorqueLimited | kStatusRateLimited)) != 0) ++result.limited_ticks;
    if ((cmd.status & kStatusSafeState) != 0) {
      if (result.safe_ticks++ == 0) result.first_safe_status = cmd.status;
      check_.restart();
      have_previous_ = false;
      return IntervalResult{};
    }
    // The first tick (or the first after a safe state) anchors xi_ref on the measured pose.
    const Pose& reference = primed_ ? reference_ : terms.flange;
    TaskSpace<N> ts;
    computeTaskSpace(terms, 0.0, ts);  // the plant's own M_x, unregularized
    const Vec6& e_dot = s.impedance.e_dot;
    StorageSample sample;
    sample.kinetic = 0.5 * e_dot.dot(applyLambda(ts, e_dot));
    sample.potential = springEnergy(p.impedance.k_bar, terms.flange, reference);
    sample.psi = std::max(psi_, 0.0);  // 1/2 s^2 of eq (23) is never negative (a negative control's psi is)
    sample.supplied = supplied;
    sample.throughput = throughput;
    sample.unpaid = unpaid_;
    const WrenchParts parts =
        wrenchParts(s.task_wrench, s.impedance.wrench, p.impedance.k_bar, p.impedance.d_bar, terms.flange,
                    reference, e_dot, s.limiter_wrench);
    sample.hold = have_previous_ ? holdBound(p.dt, e_dot_previous_, e_dot, parts_previous_, parts) : 0.0;
    parts_previous_ = parts;
    e_dot_previous_ = e_dot;
    have_previous_ = true;
    const IntervalResult r = check_.add(sample);
    check_.tank(p.tank, s.psi);
    if (s.impedance.zeta == 0.0) ++result.depleted_ticks;
    last_ = sample;
    return r;
  }

  const StorageSample& lastSample() const { return last_; }
  const CheckSummary& summary() const { return check_.summary(); }

 private:
  StorageCheck check_;
  bool primed_ = false;
  Pose reference_;
  double psi_ = 0.0;
  double unpaid_ = 0.0;
  bool have_previous_ = false;
  Vec6 e_dot_previous_ = Vec6::Zero();
  WrenchParts parts_previous_;
  StorageSample last_;
};

}  // namespace tandem::verification
