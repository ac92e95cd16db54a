// The core's own elementary functions against the C library: a few ulp over the ranges the
// tick uses (seen: sinCos 1 x 2^-52, atan2 5 ulp, tanh 4 ulp), exact special cases.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "tandem/elementary.hpp"
#include "tandem/types.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;

namespace {

// Error in units of the last place of the reference.
double ulps(double value, double reference) {
  const double ulp = std::nextafter(std::fabs(reference), INFINITY) - std::fabs(reference);
  return std::fabs(value - reference) / (reference == 0.0 ? std::numeric_limits<double>::denorm_min() : ulp);
}

}  // namespace

TEST_GROUP(Elementary){};

TEST(Elementary, SinCosWithinTwoUlpOfTheLibrary) {
  std::mt19937 rng(3);
  double worst = 0.0;
  for (int k = 0; k < 200000; ++k) {
    const double range = k % 3 == 0 ? 4.0 : (k % 3 == 1 ? 100.0 : 1e5);
    const double x = std::uniform_real_distribution<double>(-range, range)(rng);
    double s, c;
    sinCos(x, s, c);
    // Absolute error against the magnitude 1 of the values (ulps near a zero are meaningless).
    worst = std::max({worst, std::fabs(s - std::sin(x)) / 2.220446049250313e-16,
                      std::fabs(c - std::cos(x)) / 2.220446049250313e-16});
  }
  std::printf("\nsinCos: largest error %.2f x 2^-52\n", worst);
  CHECK(worst <= 2.0);
  double s, c;
  sinCos(0.0, s, c);
  DOUBLES_EQUAL(0.0, s, 0.0);
  DOUBLES_EQUAL(1.0, c, 0.0);
  sinCos(NAN, s, c);
  CHECK(std::isnan(s) && std::isnan(c));
  sinCos(1e6, s, c);  // outside the range: NaN, never a wrong number
  CHECK(std::isnan(s));
}

TEST(Elementary, Atan2WithinEightUlpOfTheLibraryInEveryQuadrant) {
  std::mt19937 rng(5);
  double worst = 0.0;
  for (int k = 0; k < 200000; ++k) {
    const double y = std::uniform_real_distribution<double>(-2.0, 2.0)(rng);
    const double x = std::uniform_real_distribution<double>(-2.0, 2.0)(rng) * (k % 7 == 0 ? 1e-6 : 1.0);
    worst = std::max(worst, ulps(atan2Deterministic(y, x), std::atan2(y, x)));
  }
  std::printf("atan2: largest error %.2f ulp\n", worst);
  CHECK(worst <= 8.0);  // the three halvings carry the rounding of their square roots
  DOUBLES_EQUAL(0.0, atan2Deterministic(0.0, 1.0), 0.0);
  DOUBLES_EQUAL(M_PI, atan2Deterministic(0.0, -1.0), 0.0);
  DOUBLES_EQUAL(M_PI / 2, atan2Deterministic(1.0, 0.0), 0.0);
  DOUBLES_EQUAL(-M_PI / 2, atan2Deterministic(-3.0, 0.0), 0.0);
  DOUBLES_EQUAL(0.0, atan2Deterministic(0.0, 0.0), 0.0);
  CHECK(std::isnan(atan2Deterministic(NAN, 1.0)));
}

TEST(Elementary, TanhWithinSixUlpOfTheLibrary) {
  std::mt19937 rng(7);
  double worst = 0.0;
  for (int k = 0; k < 200000; ++k) {
    const double scale = k % 3 == 0 ? 0.1 : (k % 3 == 1 ? 3.0 : 25.0);
    const double x = std::uniform_real_distribution<double>(-scale, scale)(rng);
    worst = std::max(worst, ulps(tanhDeterministic(x), std::tanh(x)));
  }
  std::printf("tanh: largest error %.2f ulp\n", worst);
  CHECK(worst <= 6.0);
  DOUBLES_EQUAL(1.0, tanhDeterministic(50.0), 0.0);
  DOUBLES_EQUAL(-1.0, tanhDeterministic(-50.0), 0.0);
  DOUBLES_EQUAL(0.0, tanhDeterministic(0.0), 0.0);
  CHECK(std::isnan(tanhDeterministic(NAN)));
}

// allFinite (types.hpp) equals Eigen's coefficient test, also where the sum it starts with
// overflows (finite coefficients near the largest double) or cancels infinities.
TEST(Elementary, AllFiniteEqualsTheCoefficientTest) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double big = std::numeric_limits<double>::max();
  const double cases[][3] = {{1, 2, 3},      {big, big, 0}, {-big, -big, big}, {inf, 0, 0},
                             {inf, -inf, 0}, {0, nan, 0},   {big, big, nan},   {0, 0, -inf}};
  for (const auto& c : cases) {
    const Vec3 v(c[0], c[1], c[2]);
    CHECK(v.allFinite() == allFinite(v));
  }
  CHECK(allFinite(Vec3(big, big, 0)));  // the sum overflows; every coefficient is finite
  Vec6 w = Vec6::Ones();
  w[4] = nan;
  CHECK(!allFinite(w));
}
