// The tank's books on the physical port: the held command's work (interpretation.md, "The
// tank's books"). The board holds each command tau_k for one period (zero-order hold), so
// at the next sample the tick knows exactly what it did to the robot, whatever the plant:
//   W_k+1 = tau_k^T (q_k+1 - q_k) - (P(q_k+1) - P(q_k)) + (U_k+1 - U_k)       eq (25), booked
// less the potentials the command is entitled to: P the gravity model's (when the command
// carries gravity), U the Kbar spring's energy at the samples (0 while the spring is off).
// The tank pays it: psi_k+1 = min(psi_high, psi_k - W_k+1) (bookWork); what the cap lets go
// is discarded, which passivity allows. The dampers' refill is in W (their work is < 0).
//
// Admission (admits): W_k+1 is not known when tau_k goes out, so tau_k is admitted only if
// psi_k can pay the worst work it can do in one period at the robot's screened velocity
// bound (periodReserve, R): psi_k - R >= psi_low. Rounding is monotone, so W <= R gives
// psi_k - W >= psi_k - R >= psi_low: the expression that decides is the one that is booked.
// A period whose work exceeded R all the same (the bound is first order in dt) leaves psi at
// psi_low and reports the rest as unpaid (kStatusWorkUnpaid).
//
// Both kernels are written once for any arithmetic `A` (tank_step.hpp): `double` on the
// board, the solver's binary64 terms in the proofs (verification/proofs).
#pragma once

#include <cmath>

#include "tandem/double_arithmetic.hpp"
#include "tandem/energy_tank.hpp"
#include "tandem/robot_model.hpp"

namespace tandem {

template <class S>
struct BookingOf {
  S psi_next;   // the tank after the period
  S discarded;  // J the psi_high cap let go (>= 0)
  S unpaid;     // J the tank could not pay below psi_low (>= 0; +inf if W was not a number)
};

// psi_k+1 from psi_k and the period's work (above). A work that is not a finite number is
// not known: psi is kept and all of it (+inf) is unpaid, to be flagged. Under the negative
// controls' rules (`rule` other than kDiscrete) the tank only keeps account: no floor.
template <class A, class S = typename A::Scalar>
BookingOf<S> bookWork(const A& a, const S& psi_low, const S& psi_high, const S& psi, const S& work,
                      TankRule rule = TankRule::kDiscrete) {
  const S zero = a.constant(0.0);
  const auto known = a.finite(work) && a.finite(psi);
  const S booked = psi - work;
  const S capped = a.select(booked > psi_high, psi_high, booked);
  const S kept = rule == TankRule::kDiscrete ? a.select(capped < psi_low, psi_low, capped) : capped;
  return BookingOf<S>{a.select(known, kept, psi), a.select(known, booked - capped, zero),
                      a.select(known, kept - capped, a.infinity())};
}

// Whether psi can pay a period whose work is at most `reserve` (above). `Mutation` is 0 in
// the code that runs; 3 is the proofs' planted defect (tandem-prove --mutation 3 must refute
// it): admission decided on psi >= psi_low + R, not on the expression that is booked.
template <int Mutation = 0, class A, class S = typename A::Scalar>
auto admits(const A&, const S& psi_low, const S& psi, const S& reserve) {
  if constexpr (Mutation == 3) {
    return psi >= psi_low + reserve;
  } else {
    return psi - reserve >= psi_low;
  }
}

// Whether the normal mode goes out under the tank's rule: kDiscrete admits (above); the
// negative controls' rules admit as named, kDisabled always (no tank), kSampledContinuous on
// psi_k >= psi_low alone (eq 27 sampled, the reserve ignored). The tick decides with this;
// the proofs instantiate it on both branches (held-work-books, and the negative control
// held-admission-sampled-rule, which must find the overdraw).
template <int Mutation = 0, class A, class S = typename A::Scalar>
auto admitsUnder(const A& a, TankRule rule, const S& psi_low, const S& psi, const S& reserve) {
  using Decision = decltype(admits<Mutation>(a, psi_low, psi, reserve));
  if (rule == TankRule::kDiscrete) return admits<Mutation>(a, psi_low, psi, reserve);
  if (rule == TankRule::kDisabled) return Decision(a.truth(true));
  return Decision(psi >= psi_low);
}

// The period's start, as the tick recorded it when the command went out.
template <int N>
struct HeldCommand {
  bool open = false;        // a command went out and its work is not booked yet
  bool from_known = false;  // it went out at a known sample: q, P and U below are that sample's
  JointVector<N> tau = JointVector<N>::Zero();
  JointVector<N> q = JointVector<N>::Zero();
  double gravity_potential = 0.0;  // P(q) if the command carries gravity, else 0
  double spring_energy = 0.0;      // U at the sample with the reference the command used
  bool spring_on = false;          // the command holds the Kbar spring
};

// W of the period that ends at the sample (q, P(q), U(pose, reference)).
template <int N>
double heldWork(const HeldCommand<N>& held, const JointVector<N>& q, double gravity_potential,
                double spring_energy) {
  return held.tau.dot(q - held.q) - (gravity_potential - held.gravity_potential) +
         (spring_energy - held.spring_energy);
}

// R: the worst work of the held command tau over one period dt at any motion with
// |qdot_i| <= v_max_i, less the potentials' share, to first order in dt: the torque that is
// neither gravity nor the Kbar spring, tau_nc = tau - g + J^T s_bar (s_bar = 0 with the
// spring off), on the worst velocity, and the reference's velocity v_ref stretching the
// spring; plus the spring's second-order term, the held spring against the stretched one,
// 1/2 dt^2 (k_t (|J_v v_max| + |v_ref,v|)^2 + k_r (|J_w v_max| + |v_ref,w|)^2) with k_t, k_r the largest
// translational and rotational stiffness of Kbar and |J_v v_max| bounded column by column. Gravity's second
// order term (mJ on the FR3 at full speed) is left to psi_low.
template <int N>
double periodReserve(double dt, const JointVector<N>& tau_nc, const JointVector<N>& v_max,
                     const TaskJacobian<N>& jacobian, const Vec6& k_bar, const Vec6& spring,
                     const Vec6& v_ref) {
  double first = std::fabs(spring.dot(v_ref));
  double linear = 0.0, angular = 0.0;
  for (int i = 0; i < N; ++i) {
    first += std::fabs(tau_nc[i]) * v_max[i];
    linear += jacobian.template block<3, 1>(0, i).norm() * v_max[i];
    angular += jacobian.template block<3, 1>(3, i).norm() * v_max[i];
  }
  linear += v_ref.head<3>().norm();
  angular += v_ref.tail<3>().norm();
  const double second =
      0.5 * dt * dt *
      (k_bar.head<3>().maxCoeff() * linear * linear + k_bar.tail<3>().maxCoeff() * angular * angular);
  return dt * first + second;
}

}  // namespace tandem
