#include "tandem/elementary.hpp"

#include <cmath>
#include <limits>

namespace tandem {
namespace {

// pi/2 = kPio2a + kPio2b + kPio2c; a and b have 33 significant bits, so k * a and k * b
// are exact for |k| < 2^20.
constexpr double kPio2a = 1.5707963267341256;
constexpr double kPio2b = 6.077100506303966e-11;
constexpr double kPio2c = 2.0222662487959506e-21;
constexpr double kTwoOverPi = 0.6366197723675814;
constexpr double kPi = 3.141592653589793;
constexpr double kPio2 = 1.5707963267948966;
// ln 2 = kLn2a + kLn2b, kLn2a with 32 significant bits.
constexpr double kLn2a = 0.6931471806019545;
constexpr double kLn2b = -4.2009150726810846e-11;
constexpr double kInvLn2 = 1.4426950408889634;

// 1/n!, rounded once (at compile time, by the compiler's exact arithmetic).
constexpr double inverseFactorial(int n) {
  double f = 1.0;
  for (int k = 2; k <= n; ++k) f *= k;  // exact in double up to 22!
  return 1.0 / f;
}

// The series' coefficients 1/n!, n = 0 .. 21, as compile-time constants.
struct InverseFactorials {
  double value[22];
  constexpr InverseFactorials() : value() {
    for (int n = 0; n < 22; ++n) value[n] = inverseFactorial(n);
  }
};
constexpr InverseFactorials kInverseFactorial;

// sin r and cos r for |r| <= pi/4 + a little: Taylor series to r^21 and r^20, Horner form.
void sinCosReduced(double r, double& s, double& c) {
  const double* f = kInverseFactorial.value;
  const double r2 = r * r;
  double ps = f[21];
  for (int n = 19; n >= 3; n -= 2) ps = f[n] - r2 * ps;
  s = r * (1.0 - r2 * ps);
  double pc = f[20];
  for (int n = 18; n >= 2; n -= 2) pc = f[n] - r2 * pc;
  c = 1.0 - r2 * pc;
}

// atan z for |z| <= tan(pi/32): the series z - z^3/3 + ... to z^19.
double atanSeries(double z) {
  const double z2 = z * z;
  double p = 1.0 / 19.0;
  for (int n = 17; n >= 1; n -= 2) p = 1.0 / n - z2 * p;
  return z * p;
}

// exp(y) - 1 for 0 <= y <= 40.
double expm1Positive(double y) {
  if (y < 0.25) {  // the series y + y^2/2! + ... to y^19: no cancellation
    const double* f = kInverseFactorial.value;
    double p = f[19];
    for (int n = 18; n >= 1; --n) p = f[n] + y * p;
    return y * p;
  }
  const double k = std::floor(y * kInvLn2 + 0.5);
  const double r = (y - k * kLn2a) - k * kLn2b;  // |r| <= ln2 / 2
  const double* f = kInverseFactorial.value;
  double p = f[17];  // e^r to r^17
  for (int n = 16; n >= 0; --n) p = f[n] + r * p;
  return std::ldexp(p, static_cast<int>(k)) - 1.0;
}

}  // namespace

void sinCos(double x, double& sine, double& cosine) {
  if (!(std::fabs(x) <= 1e5)) {
    sine = cosine = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  const double k = std::floor(x * kTwoOverPi + 0.5);
  const double r = ((x - k * kPio2a) - k * kPio2b) - k * kPio2c;
  double s, c;
  sinCosReduced(r, s, c);
  switch (static_cast<long>(k) & 3) {
    case 0:
      sine = s, cosine = c;
      break;
    case 1:
      sine = c, cosine = -s;
      break;
    case 2:
      sine = -s, cosine = -c;
      break;
    default:
      sine = -c, cosine = s;
      break;
  }
}

double atan2Deterministic(double y, double x) {
  if (std::isnan(x) || std::isnan(y)) return std::numeric_limits<double>::quiet_NaN();
  const double ax = std::fabs(x), ay = std::fabs(y);
  if (ax == 0.0 && ay == 0.0) return std::signbit(x) ? std::copysign(kPi, y) : std::copysign(0.0, y);
  const bool swap = ay > ax;
  double z = swap ? ax / ay : ay / ax;                                 // in [0, 1]
  for (int h = 0; h < 3; ++h) z = z / (1.0 + std::sqrt(1.0 + z * z));  // half the angle
  double a = 8.0 * atanSeries(z);                                      // in [0, pi/4]
  if (swap) a = kPio2 - a;
  if (std::signbit(x)) a = kPi - a;
  return std::copysign(a, y);
}

double tanhDeterministic(double x) {
  if (std::isnan(x)) return x;
  const double ax = std::fabs(x);
  if (ax > 20.0) return std::copysign(1.0, x);
  const double em1 = expm1Positive(2.0 * ax);
  return std::copysign(em1 / (em1 + 2.0), x);
}

}  // namespace tandem
