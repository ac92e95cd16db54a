// IEEE-754 double semantics of the C++ the core runs, as z3 floating-point terms.
//
// The core is built with -ffp-contract=off (no fused multiply-add), so every + - * is one
// correctly rounded binary64 operation (round to nearest even), as modelled here.
// Comparisons are IEEE comparisons (false on NaN); std::min / std::max are modelled by
// their definitions, (b < a) ? b : a and (a < b) ? b : a, which differ from fp.min/fp.max
// on NaN and signed zeros.
#pragma once

#include <z3++.h>

namespace tandem::proofs {

// Also the arithmetic of the core's scalar-generic kernels (tank_step.hpp): Scalar,
// constant, truth, select, finite, nan, infinity.
struct FpModel {
  using Scalar = z3::expr;
  z3::context& ctx;
  z3::sort f64;

  explicit FpModel(z3::context& c) : ctx(c), f64(c.fpa_sort<64>()) { ctx.set_rounding_mode(z3::RNE); }
  z3::expr constant(double v) const { return ctx.fpa_val(v); }
  z3::expr truth(bool b) const { return ctx.bool_val(b); }
  z3::expr nan() const { return ctx.fpa_nan(f64); }
  z3::expr infinity() const { return ctx.fpa_inf(f64, false); }

  z3::expr var(const char* name) const { return ctx.constant(name, f64); }
  z3::expr val(double v) const { return ctx.fpa_val(v); }
  z3::expr finite(const z3::expr& x) const { return !x.mk_is_inf() && !x.mk_is_nan(); }
  z3::expr nan(const z3::expr& x) const { return x.mk_is_nan(); }
  static z3::expr select(const z3::expr& c, const z3::expr& a, const z3::expr& b) { return z3::ite(c, a, b); }
  static z3::expr stdMin(const z3::expr& a, const z3::expr& b) { return z3::ite(b < a, b, a); }
  static z3::expr stdMax(const z3::expr& a, const z3::expr& b) { return z3::ite(a < b, b, a); }
};

}  // namespace tandem::proofs
