// The tank step of eqs (25)-(27) (energy_tank.hpp) and the payment of work after it
// (payWorkStep), written once for any arithmetic `A` (double_arithmetic.hpp): `double` on
// the board (stepTank, payWork), the solver's binary64 terms in the proofs. Every branch is
// a select, so the proofs see all of it; the rule is a parameter (each instantiation runs or
// proves one rule).
// `Mutation` is 0 in the code that runs; 1 and 2 are the proofs' planted defects, which
// tandem-prove --mutation must refute with a counterexample: 1 decides zeta on
// (psi + inflow) - dt P_u but commits psi + (inflow - dt P_u), 2 drops the cap at psi_high.
#pragma once

#include "tandem/double_arithmetic.hpp"
#include "tandem/energy_tank.hpp"

namespace tandem {

template <class S>
struct TankStepOf {
  S zeta, gamma, psi_next, discarded;
};

template <int Mutation = 0, class A, class S = typename A::Scalar>
TankStepOf<S> tankStep(const A& a, TankRule rule, const S& psi_low, const S& psi_high, const S& psi,
                       const S& dt, const S& power_in, const S& power_u) {
  const S one = a.constant(1.0), zero = a.constant(0.0);
  // NaN or +-Inf: the tank cannot know what it holds (a +Inf inflow would fill it): a NaN
  // psi and zeta = 0, which the tick's finiteness check makes a fault.
  const auto finite = a.finite(psi) && a.finite(power_in) && a.finite(power_u);
  const S gamma = a.select(psi <= psi_high, one, zero);  // eq (26)
  const S inflow = dt * (gamma * power_in);
  const S candidate = psi + (inflow - dt * power_u);  // eq (25)
  const S decided_on = Mutation == 1 ? S((psi + inflow) - dt * power_u) : candidate;
  S zeta = a.select(decided_on >= psi_low, one, zero);  // eq (27), discrete
  if (rule == TankRule::kSampledContinuous) zeta = a.select(psi >= psi_low, one, zero);
  if (rule == TankRule::kDisabled) zeta = one;
  const S next = a.select(zeta == one, candidate, psi + inflow);
  // A comparison, not std::min, which turns a NaN into psi_high (a full tank).
  const S capped = Mutation == 2 ? next : a.select(next > psi_high, psi_high, next);
  TankStepOf<S> t{a.select(finite, zeta, zero), a.select(finite, gamma, zero),
                  a.select(finite, capped, a.nan()),
                  a.select(finite, (next - capped) + (dt * power_in - inflow), zero)};
  return t;
}

template <class S>
struct PaymentOf {
  S psi_next;
  S flow;    // W into the tank: -power, or -(what it held) / dt where it could not pay
  S cap;     // W the psi_high cap let go, as the tank_flows.hpp term (<= 0)
  S unpaid;  // J it could not pay (>= 0), +inf if the power is not a number
};

// Work that goes out after the tank decided, `power` (W) into the robot over the period by
// the rectangle rule (tank_books.hpp: payWork): drawn if the tank holds it above psi_low,
// else all it holds (psi ends at psi_low) and the rest unpaid; taken away, it flows in up to
// psi_high. A power that is not finite is not known: nothing booked, all of it unpaid.
template <class A, class S = typename A::Scalar>
PaymentOf<S> payWorkStep(const A& a, TankRule rule, const S& psi_low, const S& psi_high, const S& psi,
                         const S& dt, const S& power) {
  const S zero = a.constant(0.0);
  const auto finite = a.finite(power);
  const S p = a.select(finite, power, zero);  // no arithmetic on a non-finite power
  const auto positive = p > zero, negative = p < zero;
  const TankStepOf<S> draw = tankStep(a, rule, psi_low, psi_high, psi, dt, zero, a.select(positive, p, zero));
  const TankStepOf<S> credit =
      tankStep(a, rule, psi_low, psi_high, psi, dt, a.select(negative, -p, zero), zero);
  const S held = psi - psi_low;
  const auto refused = positive && draw.zeta == zero;
  const S short_by = dt * p - held;
  const S psi_paid = a.select(refused, psi_low, draw.psi_next);
  return PaymentOf<S>{
      a.select(positive, psi_paid, a.select(negative, credit.psi_next, psi)),
      a.select(positive, a.select(refused, -(held / dt), -p), a.select(negative, -p, zero)),
      a.select(negative, -(credit.discarded / dt), zero),
      a.select(finite, a.select(refused, a.select(zero < short_by, short_by, zero), zero), a.infinity())};
}

}  // namespace tandem
