// The authority filter of firmware/core/src/authority_arbitrator.cpp (updateAuthority),
// eqs (18)-(19), as z3 floating-point terms, and its unclamped form over the reals.
#pragma once

#include "fp_model.hpp"

namespace tandem::proofs {

struct AuthorityTerms {
  z3::expr g_plus, g_minus, alpha_previous, alpha_target;
};

// The filter step without the final clamp, in the sort of the terms (FP or Real).
inline z3::expr unclampedAuthority(const AuthorityTerms& t, const z3::expr& one) {
  const z3::expr rest = one - t.alpha_previous;
  const z3::expr g =
      z3::ite(t.alpha_target > t.alpha_previous, t.g_plus, t.g_minus + t.g_minus * rest * rest);  // eq (19)
  return t.alpha_previous + g * (t.alpha_target - t.alpha_previous);                              // eq (18)
}

// updateAuthority: the step, 1 if it is NaN, else std::min(1, std::max(0, alpha)).
inline z3::expr authorityNext(const FpModel& m, const AuthorityTerms& t) {
  const z3::expr alpha = unclampedAuthority(t, m.val(1.0));
  return FpModel::select(m.nan(alpha), m.val(1.0),
                         FpModel::stdMin(m.val(1.0), FpModel::stdMax(m.val(0.0), alpha)));
}

// The gains validation admits: g_plus in (0, 1], g_minus in (0, 0.5].
inline z3::expr admittedGains(const AuthorityTerms& t, const z3::expr& zero, const z3::expr& one,
                              const z3::expr& half) {
  return t.g_plus > zero && t.g_plus <= one && t.g_minus > zero && t.g_minus <= half;
}

}  // namespace tandem::proofs
