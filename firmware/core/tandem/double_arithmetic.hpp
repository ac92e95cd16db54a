// The board's arithmetic for the core's scalar-generic kernels (tank_step.hpp, held_work.hpp,
// authority_step.hpp): IEEE binary64 (types.hpp pins it). A kernel's arithmetic `A` gives
//   A::Scalar, a.constant(v), a.truth(b) (a decision's constant), a.select(c, x, y) (c ? x : y),
//   a.finite(x), a.nan(), a.infinity()
// with the scalar's own + - * / and comparisons; the proofs instantiate the same kernels on
// the solver's binary64 terms (verification/proofs/fp_model.hpp), so that what is proven is
// the code that runs.
#pragma once

#include <cmath>
#include <limits>

namespace tandem {

struct DoubleArithmetic {
  using Scalar = double;
  static double constant(double v) { return v; }
  static bool truth(bool b) { return b; }
  static double select(bool c, double x, double y) { return c ? x : y; }
  static bool finite(double x) { return std::isfinite(x); }
  static double nan() { return std::numeric_limits<double>::quiet_NaN(); }
  static double infinity() { return std::numeric_limits<double>::infinity(); }
};

}  // namespace tandem
