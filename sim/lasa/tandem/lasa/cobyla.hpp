// One COBYLA run (NLopt, derivative-free, nonlinear inequality constraints) as the LASA
// learners use it: the budget, the relative tolerance and the first step set, and a stop on
// round-off keeping the last point (the learners re-check their constraints after it).
#pragma once

#include <nlopt.hpp>
#include <vector>

namespace tandem::lasa {

// Minimizes from `x` (in place); returns the evaluations used.
inline int runCobyla(nlopt::opt& opt, std::vector<double>& x, int evaluations, double xtol_rel,
                     double first_step) {
  opt.set_maxeval(evaluations);
  opt.set_xtol_rel(xtol_rel);
  opt.set_initial_step(first_step);
  double value = 0.0;
  try {
    opt.optimize(x, value);
  } catch (const nlopt::roundoff_limited&) {
  }
  return static_cast<int>(opt.get_numevals());
}

}  // namespace tandem::lasa
