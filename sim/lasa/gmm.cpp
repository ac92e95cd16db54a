#include "tandem/lasa/gmm.hpp"

#include <algorithm>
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

// The components' Cholesky factors and log weights (log prior + log normalizer), factored
// once per use rather than once per point.
struct Factored {
  std::vector<Eigen::MatrixXd> lower;
  std::vector<double> log_weight;

  explicit Factored(const Gmm& g) {
    for (int k = 0; k < g.components(); ++k) {
      const Eigen::LLT<Eigen::MatrixXd> llt(g.covariances[k]);
      lower.push_back(llt.matrixL());
      const double d = static_cast<double>(g.covariances[k].rows());
      log_weight.push_back(std::log(g.priors[k]) - lower.back().diagonal().array().log().sum() -
                           0.5 * d * std::log(2.0 * M_PI));
    }
  }

  Eigen::VectorXd logWeighted(const Gmm& g, const Eigen::VectorXd& x) const {
    Eigen::VectorXd l(g.components());
    for (int k = 0; k < g.components(); ++k) {
      const Eigen::VectorXd z = lower[k].triangularView<Eigen::Lower>().solve(x - g.means[k]);
      l[k] = log_weight[k] - 0.5 * z.squaredNorm();
    }
    return l;
  }
};

double logSumExp(const Eigen::VectorXd& l) {
  const double m = l.maxCoeff();
  return m + std::log((l.array() - m).exp().sum());
}

}  // namespace

Eigen::VectorXd Gmm::posteriors(const Eigen::VectorXd& x) const {
  const Eigen::VectorXd l = Factored(*this).logWeighted(*this, x);
  return (l.array() - logSumExp(l)).exp();
}

double Gmm::logLikelihood(const Eigen::MatrixXd& data) const {
  const Factored f(*this);
  double sum = 0.0;
  for (int i = 0; i < data.cols(); ++i) sum += logSumExp(f.logWeighted(*this, data.col(i)));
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
    const Factored f(g);
    for (int i = 0; i < n; ++i) {  // E step
      const Eigen::VectorXd l = f.logWeighted(g, data.col(i));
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

int bicElbow(const std::vector<double>& bics) {
  if (bics.empty()) throw std::invalid_argument("bicElbow: no BIC values");
  const int n = static_cast<int>(bics.size());
  const auto lowest = std::min_element(bics.begin(), bics.end());
  const double top = *std::max_element(bics.begin(), bics.end()), range = top - *lowest;
  if (n < 3 || !(range > 0.0)) return static_cast<int>(lowest - bics.begin()) + 1;
  int best = static_cast<int>(lowest - bics.begin()) + 1;
  double farthest = 0.0;
  for (int i = 1; i + 1 < n; ++i) {  // chord height minus curve height, in scaled units
    const double s = static_cast<double>(i) / (n - 1);
    const double chord = ((1.0 - s) * bics.front() + s * bics.back() - *lowest) / range;
    const double below = chord - (bics[static_cast<std::size_t>(i)] - *lowest) / range;
    if (below > farthest) {
      farthest = below;
      best = i + 1;
    }
  }
  return best;
}

}  // namespace tandem::lasa
