#include "tandem/lasa/mixture_ds.hpp"

#include <cmath>

namespace tandem::lasa {

Eigen::VectorXd MixtureDs::posteriors(const Vec2& x) const {
  const int k_count = components();
  Eigen::VectorXd l(k_count);
  for (int k = 0; k < k_count; ++k) {
    const Eigen::LLT<Mat2> llt(covariances[k]);
    const Vec2 z = llt.matrixL().solve(x - means[k]);
    const Mat2 lower = llt.matrixL();
    l[k] = std::log(priors[k]) - 0.5 * z.squaredNorm() - std::log(lower(0, 0) * lower(1, 1));
  }
  const double m = l.maxCoeff();
  const Eigen::VectorXd w = (l.array() - m).exp();
  return w / w.sum();
}

Vec2 MixtureDs::velocity(const Vec2& x) const {
  const Eigen::VectorXd h = posteriors(x);
  Vec2 v = Vec2::Zero();
  for (int k = 0; k < components(); ++k) v += h[k] * (a[k] * (x - target));
  return v;
}

double largestEigenvalue(const Mat2& s) {
  const double half_trace = 0.5 * (s(0, 0) + s(1, 1));
  const double det = s(0, 0) * s(1, 1) - 0.5 * (s(0, 1) + s(1, 0)) * 0.5 * (s(0, 1) + s(1, 0));
  return half_trace + std::sqrt(std::max(0.0, half_trace * half_trace - det));
}

}  // namespace tandem::lasa
