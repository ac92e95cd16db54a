#include "gmm.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace tandem::lasa {

double logGaussian(const Eigen::VectorXd& x, const Eigen::VectorXd& mean, const Eigen::MatrixXd& covariance) {
  const Eigen::LLT<Eigen::MatrixXd> llt(covariance);
  const Eigen::VectorXd z = llt.matrixL().solve(x - mean);
  const double log_det = 2.0 * llt.matrixL().toDenseMatrix().diagonal().array().log().sum();
  return -0.5 * (z.squaredNorm() + log_det + static_cast<double>(x.size()) * std::log(2.0 * M_PI));
}

namespace {

Eigen::VectorXd logWeighted(const Gmm& g, const Eigen::VectorXd& x) {
  Eigen::VectorXd l(g.components());
  for (int k = 0; k < g.components(); ++k)
    l[k] = std::log(g.priors[k]) + logGaussian(x, g.means[k], g.covariances[k]);
  return l;
}

double logSumExp(const Eigen::VectorXd& l) {
  const double m = l.maxCoeff();
  return m + std::log((l.array() - m).exp().sum());
}

}  // namespace

Eigen::VectorXd Gmm::posteriors(const Eigen::VectorXd& x) const {
  const Eigen::VectorXd l = logWeighted(*this, x);
  return (l.array() - logSumExp(l)).exp();
}

double Gmm::logLikelihood(const Eigen::MatrixXd& data) const {
  double sum = 0.0;
  for (int i = 0; i < data.cols(); ++i) sum += logSumExp(logWeighted(*this, data.col(i)));
  return sum;
}

Gmm fitGmm(const Eigen::MatrixXd& data, int components, std::uint64_t seed, const EmOptions& o) {
  const int d = static_cast<int>(data.rows()), n = static_cast<int>(data.cols());
  if (components < 1 || n < components)
    throw std::invalid_argument("fitGmm: need at least as many points as components");
  std::mt19937_64 rng(seed);
  // k-means++ seeding of the means.
  std::vector<Eigen::VectorXd> centres{data.col(std::uniform_int_distribution<int>(0, n - 1)(rng))};
  Eigen::VectorXd nearest = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
  while (static_cast<int>(centres.size()) < components) {
    for (int i = 0; i < n; ++i)
      nearest[i] = std::min(nearest[i], (data.col(i) - centres.back()).squaredNorm());
    std::discrete_distribution<int> pick(nearest.data(), nearest.data() + n);
    centres.push_back(data.col(pick(rng)));
  }
  const Eigen::VectorXd centre = data.rowwise().mean();
  const Eigen::MatrixXd centred = data.colwise() - centre;
  const Eigen::MatrixXd spread = centred * centred.transpose() / n;
  const Eigen::MatrixXd reg = o.regularization * spread.diagonal().mean() * Eigen::MatrixXd::Identity(d, d);
  Gmm g;
  for (int k = 0; k < components; ++k) {
    g.priors.push_back(1.0 / components);
    g.means.push_back(centres[k]);
    g.covariances.push_back(spread / (components * components) + reg);
  }
  Eigen::MatrixXd r(components, n);
  double previous = -std::numeric_limits<double>::infinity();
  for (int it = 0; it < o.iterations; ++it) {
    double ll = 0.0;
    for (int i = 0; i < n; ++i) {  // E step
      const Eigen::VectorXd l = logWeighted(g, data.col(i));
      const double s = logSumExp(l);
      ll += s;
      r.col(i) = (l.array() - s).exp();
    }
    for (int k = 0; k < components; ++k) {  // M step
      const double nk = r.row(k).sum();
      if (nk < 1e-12) {  // an empty component restarts on a random point
        g.means[k] = data.col(std::uniform_int_distribution<int>(0, n - 1)(rng));
        g.covariances[k] = spread / (components * components) + reg;
        g.priors[k] = 1.0 / n;
        continue;
      }
      g.priors[k] = nk / n;
      g.means[k] = data * r.row(k).transpose() / nk;
      const Eigen::MatrixXd c = data.colwise() - g.means[k];
      g.covariances[k] = (c * r.row(k).asDiagonal() * c.transpose()) / nk + reg;
    }
    double total = 0.0;
    for (double p : g.priors) total += p;
    for (double& p : g.priors) p /= total;
    if (std::abs(ll - previous) <= o.tolerance * std::abs(ll)) break;
    previous = ll;
  }
  return g;
}

double bic(const Gmm& g, const Eigen::MatrixXd& data) {
  const double d = static_cast<double>(data.rows()), k = g.components();
  const double parameters = (k - 1) + k * d + k * d * (d + 1) / 2;
  return -2.0 * g.logLikelihood(data) + parameters * std::log(static_cast<double>(data.cols()));
}

}  // namespace tandem::lasa
