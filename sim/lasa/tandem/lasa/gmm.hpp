// A Gaussian mixture fitted by expectation-maximization (k-means++ seeding from a seed),
// for the LASA baselines (SEDS, LPV-DS). Host-side; dynamic sizes.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <vector>

namespace tandem::lasa {

struct Gmm {
  std::vector<double> priors;                // sum to 1
  std::vector<Eigen::VectorXd> means;        // D each
  std::vector<Eigen::MatrixXd> covariances;  // D x D, positive definite

  int components() const { return static_cast<int>(priors.size()); }
  // Posterior probabilities h_k(x) (log-sum-exp: no underflow far from every component).
  Eigen::VectorXd posteriors(const Eigen::VectorXd& x) const;
  double logLikelihood(const Eigen::MatrixXd& data) const;  // data: D x N
};

// log N(x; mean, covariance) through a Cholesky factor.
double logGaussian(const Eigen::VectorXd& x, const Eigen::VectorXd& mean, const Eigen::MatrixXd& covariance);

struct EmOptions {
  int iterations = 300;
  double tolerance = 1e-7;       // relative change of the log-likelihood that ends EM
  double regularization = 1e-6;  // added to the covariances' diagonal, times the data's variance
};

// Fits `components` Gaussians to the columns of `data` (D x N). Throws std::invalid_argument
// for fewer points than components.
Gmm fitGmm(const Eigen::MatrixXd& data, int components, std::uint64_t seed, const EmOptions& options = {});

// Bayesian information criterion of a fit (lower is better).
double bic(const Gmm& gmm, const Eigen::MatrixXd& data);

// The elbow of a BIC curve bics[K - 1], K = 1..size: the K whose point lies farthest below
// the chord from the first point to the last (both axes scaled to [0, 1]), where adding
// components stops paying. A curve with no point below its chord gives its minimum's K.
int bicElbow(const std::vector<double>& bics);

}  // namespace tandem::lasa
