// The check of each run: the storage of eq (23) against the energy supplied on the port
// (e_dot, w_env), per sample interval and cumulatively, and the tank's bounds every tick.
//
//   V = 1/2 e_dot^T M_x e_dot + U(Kbar; xi, xi_ref) + psi       (eq 23; U of spatial_spring.hpp)
//   passive on [t_i, t_j]:  V(t_j) - V(t_i) <= S(t_j) - S(t_i) + allowance,
//   allowance = absolute + relative * (energy throughput on [t_i, t_j]) + hold + unpaid
// where S is the integral of e_dot^T w_env, the throughput is the integral of
// |e_dot^T w_env| + |e_dot^T w_task| plus |psi(t_j) - psi(t_i)|, and `hold` is the error
// bound of the rectangle rule by which a sampled controller accounts its power: over an
// interval the held wrench w_k does the integral of e_dot(t)^T w_k, the tank charges
// dt e_dot_k^T w_k, and the continuous loop the paper analyses would do the integral of
// e_dot(t)^T w(t). For e_dot and w varying linearly over the interval both differences are
// bounded by
//   hold = dt/2 (|e_dot_k+1 - e_dot_k| sum_p |w_p,k| + |e_dot_k| sum_p |w_p,k+1 - w_p,k|)
// (Cauchy-Schwarz; O(dt^2) per interval, it vanishes with the sample time), taken part by
// part p (holdBound), so that parts which cancel in the sum do not hide their errors.
// `unpaid` is the work the core could not draw from a tank at psi_low and reported
// (ControllerState::unpaid_work: kStatusWorkUnpaid, kStatusLimiterUnpaid): the torque has
// gone out, so that energy is made; it is allowed only as much as the core reported, and the
// summary gives it.
// On the physical port (storage_account.hpp) there is no `hold`, no relative term and no
// `absolute`: the tank books the held command's exact work, and what remains is the plant's
// own bound on its integration error (`integration`) and a rounding floor derived from the
// arithmetic (`rounding`, rounding_bounds.hpp).
// Margin of an interval: 1 - excess / allowance with excess = dV - dS (1: lossless, > 1:
// dissipative, < 0: a violation).
#pragma once

#include <algorithm>
#include <limits>

#include "tandem/energy_tank.hpp"
#include "tandem/spatial_spring.hpp"

namespace tandem::verification {

struct CheckTolerance {
  double absolute = 1e-9;  // J per interval (the error port; 0 on the physical port, which derives its floor)
  double relative = 0.02;  // of the interval's energy throughput (the error port; 0 on the physical port)
};

struct StorageSample {
  double kinetic = 0.0;      // 1/2 e_dot^T M_x e_dot
  double potential = 0.0;    // U(Kbar)
  double psi = 0.0;          // tank energy at the sample
  double supplied = 0.0;     // S, cumulative
  double throughput = 0.0;   // cumulative integral of |e_dot^T w_env| + |e_dot^T w_task|
  double hold = 0.0;         // the rectangle rule's error bound for the interval ending here
  double unpaid = 0.0;       // the torque limits' work over that interval the core reported unpaid (J, >= 0)
  double integration = 0.0;  // the plant's bound on its supply integral's error over that interval (J, >= 0)
  double rounding = 0.0;     // the rounding floor of that interval (J, >= 0; physical port)
  double storage() const { return kinetic + potential + psi; }
};

// The controller's task wrench in the parts the storage accounts apart: the model terms of
// eq (21) (feed-forward, Coriolis, gravity: the task wrench less the impedance wrench), the
// Kbar spring, the Dbar damper, u of eq (22) (the rest of the impedance wrench), and the
// torque limits' share of the applied wrench (which the tank pays, tank_books.hpp: payLimits).
struct WrenchParts {
  static constexpr int kParts = 5;
  Vec6 part[kParts];
};

inline WrenchParts wrenchParts(const Vec6& task_wrench, const Vec6& impedance_wrench, const Vec6& k_bar,
                               const Vec6& d_bar, const Pose& pose, const Pose& reference, const Vec6& e_dot,
                               const Vec6& limiter_wrench) {
  WrenchParts w;
  w.part[0] = task_wrench - impedance_wrench;
  w.part[1] = -springWrench(k_bar, pose, reference);
  w.part[2] = -d_bar.cwiseProduct(e_dot);
  w.part[3] = impedance_wrench - w.part[1] - w.part[2];
  w.part[4] = limiter_wrench;
  return w;
}

// The rectangle rule's error bound for the interval from sample k to k+1 (above).
inline double holdBound(double dt, const Vec6& e_dot_k, const Vec6& e_dot_next, const WrenchParts& k,
                        const WrenchParts& next) {
  double size = 0.0, change = 0.0;
  for (int p = 0; p < WrenchParts::kParts; ++p) {
    size += k.part[p].norm();
    change += (next.part[p] - k.part[p]).norm();
  }
  return 0.5 * dt * ((e_dot_next - e_dot_k).norm() * size + e_dot_k.norm() * change);
}

struct CheckSummary {
  long intervals = 0;
  long interval_violations = 0;
  long cumulative_violations = 0;
  long tank_violations = 0;  // ticks with psi outside [psi_low, psi_high] or s = sqrt(2 psi) not > 0
  double worst_interval_margin = std::numeric_limits<double>::infinity();
  double worst_cumulative_margin = std::numeric_limits<double>::infinity();
  double worst_interval_excess = -std::numeric_limits<double>::infinity();  // J
  double psi_min = std::numeric_limits<double>::infinity();
  double psi_max = -std::numeric_limits<double>::infinity();
  double storage_rise = 0.0;  // largest V(t) - V(0) (J)
  double supplied = 0.0;      // S at the end (J)
  long unpaid_intervals = 0;  // intervals with limiter work the tank could not pay (kStatusLimiterUnpaid)
  double unpaid = 0.0;        // that work, summed (J); the allowance includes it, interval by interval
  long total_violations() const { return interval_violations + cumulative_violations + tank_violations; }
};

struct IntervalResult {
  double excess = 0.0, allowance = 0.0, cumulative_excess = 0.0, cumulative_allowance = 0.0;
};

class StorageCheck {
 public:
  explicit StorageCheck(const CheckTolerance& tolerance) : tol_(tolerance) {}

  // A sample at a tick; the first (or the first after restart()) opens the account.
  IntervalResult add(const StorageSample& s) {
    IntervalResult r;
    if (!open_) {
      first_ = previous_ = s;
      open_ = true;
      return r;
    }
    r.excess = (s.storage() - previous_.storage()) - (s.supplied - previous_.supplied);
    const double throughput = s.throughput - previous_.throughput + std::abs(s.psi - previous_.psi);
    r.allowance = tol_.absolute + tol_.relative * throughput + s.hold + s.unpaid + s.integration + s.rounding;
    path_throughput_ += throughput;
    path_hold_ += s.hold + s.integration + s.rounding;
    path_unpaid_ += s.unpaid;
    if (s.unpaid != 0.0) {
      ++summary_.unpaid_intervals;
      summary_.unpaid += s.unpaid;
    }
    r.cumulative_excess = (s.storage() - first_.storage()) - (s.supplied - first_.supplied);
    r.cumulative_allowance = tol_.absolute * static_cast<double>(++intervals_since_open_) +
                             tol_.relative * path_throughput_ + path_hold_ + path_unpaid_;
    ++summary_.intervals;
    if (r.excess > r.allowance) ++summary_.interval_violations;
    if (r.cumulative_excess > r.cumulative_allowance) ++summary_.cumulative_violations;
    summary_.worst_interval_margin = std::min(summary_.worst_interval_margin, 1.0 - r.excess / r.allowance);
    summary_.worst_cumulative_margin =
        std::min(summary_.worst_cumulative_margin, 1.0 - r.cumulative_excess / r.cumulative_allowance);
    summary_.worst_interval_excess = std::max(summary_.worst_interval_excess, r.excess);
    summary_.storage_rise = std::max(summary_.storage_rise, s.storage() - first_.storage());
    summary_.supplied = s.supplied;
    previous_ = s;
    return r;
  }

  // The controller left its nominal mode (safe state): intervals across it are not checked.
  void restart() {
    open_ = false;
    path_throughput_ = 0.0;
    path_hold_ = 0.0;
    path_unpaid_ = 0.0;
    intervals_since_open_ = 0;
  }

  void tank(const TankParams& p, double psi) {
    summary_.psi_min = std::min(summary_.psi_min, psi);
    summary_.psi_max = std::max(summary_.psi_max, psi);
    if (!(psi >= p.psi_low && psi <= p.psi_high && psi > 0.0)) ++summary_.tank_violations;
  }

  const CheckSummary& summary() const { return summary_; }

 private:
  CheckTolerance tol_;
  bool open_ = false;
  StorageSample first_, previous_;
  double path_throughput_ = 0.0;
  double path_hold_ = 0.0;
  double path_unpaid_ = 0.0;
  long intervals_since_open_ = 0;
  CheckSummary summary_;
};

}  // namespace tandem::verification
