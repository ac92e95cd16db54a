// The authority filter of eqs (18)-(19) written once for any arithmetic `A`
// (double_arithmetic.hpp): `double` on the board (updateAuthority), the solver's binary64
// and real terms in the proofs (verification/proofs).
#pragma once

#include "tandem/double_arithmetic.hpp"

namespace tandem {

// The filter step before the clamp: alpha_previous moved towards alpha_target by the gain of
// eq (19), faster up than down.
template <class A, class S = typename A::Scalar>
S authorityFilter(const A& a, const S& g_plus, const S& g_minus, const S& alpha_previous,
                  const S& alpha_target) {
  const S rest = a.constant(1.0) - alpha_previous;
  const S g = a.select(alpha_target > alpha_previous, g_plus, g_minus + g_minus * rest * rest);  // eq (19)
  return alpha_previous + g * (alpha_target - alpha_previous);                                   // eq (18)
}

// alpha_h of this tick in [0, 1]: the step clamped (std::min(1, std::max(0, alpha)) by their
// definitions), and 1, the human's authority, if an input is not finite or the step is NaN:
// a NaN or -Inf never hands the authority to the robot.
template <class A, class S = typename A::Scalar>
S authorityStep(const A& a, const S& g_plus, const S& g_minus, const S& alpha_previous,
                const S& alpha_target) {
  const S zero = a.constant(0.0), one = a.constant(1.0);
  const auto known = a.finite(alpha_previous) && a.finite(alpha_target);
  const S alpha = authorityFilter(a, g_plus, g_minus, a.select(known, alpha_previous, zero),
                                  a.select(known, alpha_target, zero));  // no arithmetic on Inf
  const S above_zero = a.select(zero < alpha, alpha, zero);
  const S clamped = a.select(above_zero < one, above_zero, one);
  // alpha == alpha is false for NaN (the generic arithmetic has no isnan).
  return a.select(known && alpha == alpha, clamped, one);  // NOLINT(misc-redundant-expression)
}

}  // namespace tandem
