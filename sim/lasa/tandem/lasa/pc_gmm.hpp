// The physically-consistent GMM of LPV-DS (Figueroa and Billard, CoRL 2018, Sec. 3): a
// Bayesian non-parametric mixture of the positions whose clusters are made of samples that
// are close AND move in similar directions. The prior is a distance-dependent Chinese
// restaurant process (ddCRP): every sample links to itself with weight alpha or to another
// sample j with the physically-consistent similarity
//   Delta_ij = (1 + cos angle(xdot_i, xdot_j)) / 2 * exp(-|x_i - x_j|^2 / (2 l^2)),
// and the clusters are the connected groups of links. The positions of a cluster are Gaussian
// with a Normal-inverse-Wishart prior, integrated out; the links are drawn by collapsed Gibbs
// sampling, and the most probable draw is kept. The number of Gaussians follows from the data.
#pragma once

#include <cstdint>
#include <vector>

#include "tandem/lasa/gmm.hpp"
#include "tandem/lasa/mixture_ds.hpp"

namespace tandem::lasa {

struct PcGmmOptions {
  double alpha = 1.0;          // ddCRP self-link weight
  double length_scale = 0.25;  // l, in the units of the positions given
  double prior_width = 0.1;    // NIW scale: a cluster's expected standard deviation, same units
  int sweeps = 60;             // Gibbs sweeps over every sample
  int min_size = 3;            // smaller clusters are merged into the nearest larger one
  std::uint64_t seed = 1;
};

struct PcGmmResult {
  Gmm gmm;                      // 2-D, the clusters of the most probable draw
  std::vector<int> assignment;  // each sample's cluster in gmm
  double log_posterior = 0.0;   // of that draw (up to a constant)
};

// log p(X) of n points under a Gaussian with a Normal-inverse-Wishart prior (mean mu0, kappa0,
// nu0, scale Lambda0), the Gaussian integrated out; from the sufficient statistics n, sum x
// and sum x x^T.
double niwLogMarginal(double n, const Vec2& sum, const Mat2& sum_squares, const Vec2& mu0, double kappa0,
                      double nu0, const Mat2& lambda0);

// x, v: the samples' positions and velocities (one length, non-empty). Throws
// std::invalid_argument for bad sizes or options.
PcGmmResult fitPcGmm(const std::vector<Vec2>& x, const std::vector<Vec2>& v, const PcGmmOptions& options);

}  // namespace tandem::lasa
