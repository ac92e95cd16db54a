// The elementary functions of the tick, computed by the project itself: only IEEE-754
// additions, multiplications, divisions and square roots (each correctly rounded), so that
// the host and the Cortex-M7 compute the same bits (glibc's and newlib's libm differ in the
// last bit now and then, and those differences accumulate in the controller's state), and
// in fewer instructions than newlib on the target. Accuracy (tests/unit/test_elementary.cpp):
// sinCos 1 x 2^-52 absolute, atan2 5 ulp, tanh 4 ulp (the tests allow 2, 8 and 6).
//
//   sinCos: |x| <= 1e5 (joint angles); Cody-Waite reduction by pi/2 in three parts, then
//           the Taylor series on [-pi/4, pi/4] (terms to x^21). Beyond the range: NaN.
//   atan2:  quadrant folding to z in [0, 1], three angle halvings
//           (atan z = 2 atan(z / (1 + sqrt(1 + z^2)))), then the series to z^19.
//   tanh:   through exp(2|x|) - 1 (the series for small |x|, else exp by reduction with
//           ln 2 in two parts and 2^k scaling); +-1 beyond |x| = 20.
#pragma once

namespace tandem {

void sinCos(double x, double& sine, double& cosine);
double atan2Deterministic(double y, double x);
double tanhDeterministic(double x);

}  // namespace tandem
