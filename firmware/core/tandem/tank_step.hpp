// The tank step of eqs (25)-(27) (energy_tank.hpp) written once for any scalar: `double` on
// the board (stepTank), the solver's binary64 terms in the proofs (verification/proofs), so
// that what is proven is the code that runs. `A` is the arithmetic: A::Scalar, and
//   a.constant(v), a.select(c, x, y) (c ? x : y), a.finite(x), a.nan()
// with the scalar's own + - * and comparisons. Every branch is a select, so the proofs see
// all of it; the rule is a parameter (each instantiation runs or proves one rule).
// `Mutation` is 0 in the code that runs; 1 and 2 are the proofs' planted defects, which
// tandem-prove --mutation must refute with a counterexample: 1 decides zeta on
// (psi + inflow) - dt P_u but commits psi + (inflow - dt P_u), 2 drops the cap at psi_high.
#pragma once

#include <cmath>
#include <limits>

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

// The arithmetic of the board: IEEE binary64 (types.hpp pins it).
struct DoubleArithmetic {
  using Scalar = double;
  static double constant(double v) { return v; }
  static double select(bool c, double x, double y) { return c ? x : y; }
  static bool finite(double x) { return std::isfinite(x); }
  static double nan() { return std::numeric_limits<double>::quiet_NaN(); }
};

}  // namespace tandem
