// The authority filter's terms for the proofs: the core's kernel (authority_step.hpp) on
// z3's binary64 terms, and its unclamped step on z3's reals.
#pragma once

#include "fp_model.hpp"
#include "tandem/authority_step.hpp"

namespace tandem::proofs {

struct AuthorityTerms {
  z3::expr g_plus, g_minus, alpha_previous, alpha_target;
};

// The reals as a kernel's arithmetic (double_arithmetic.hpp): exact + - *, no rounding.
struct RealModel {
  using Scalar = z3::expr;
  z3::context& ctx;
  z3::expr constant(double v) const { return ctx.real_val(std::to_string(v).c_str()); }
  static z3::expr select(const z3::expr& c, const z3::expr& a, const z3::expr& b) { return z3::ite(c, a, b); }
};

// The filter step without the final clamp (authorityFilter) over the reals.
inline z3::expr unclampedAuthority(z3::context& c, const AuthorityTerms& t) {
  return authorityFilter(RealModel{c}, t.g_plus, t.g_minus, t.alpha_previous, t.alpha_target);
}

// updateAuthority: the core's authorityStep.
inline z3::expr authorityNext(const FpModel& m, const AuthorityTerms& t) {
  return authorityStep(m, t.g_plus, t.g_minus, t.alpha_previous, t.alpha_target);
}

// The gains validation admits: g_plus in (0, 1], g_minus in (0, 0.5].
inline z3::expr admittedGains(const AuthorityTerms& t, const z3::expr& zero, const z3::expr& one,
                              const z3::expr& half) {
  return t.g_plus > zero && t.g_plus <= one && t.g_minus > zero && t.g_minus <= half;
}

}  // namespace tandem::proofs
