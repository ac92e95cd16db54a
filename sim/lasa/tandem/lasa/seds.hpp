// SEDS (Khansari-Zadeh and Billard, IEEE T-RO 2011) as its authors train it: a Gaussian
// mixture over position and velocity by k-means++ and EM, the number of Gaussians at the
// elbow of its BIC curve, the covariances' blocks made diagonal with a negative
// cross-covariance so that every A_k starts stable, then a gradient-based constrained
// optimization (NLopt's SLSQP with the analytic gradients of seds_objective.hpp) of the MSE
// or the likelihood objective under SEDS's stability constraints
//   A_k + A_k^T negative definite (largest eigenvalue <= -margin), Sigma_k positive definite,
// which make x* globally asymptotically stable (V = |x - x*|^2) by construction. The
// returned model is the best point the optimizer visited that satisfies the constraints
// exactly (the start does; the optimizer's own constraints hold twice the margin, so that
// its iterates, slightly outside them near the boundary, still count), so no eigenvalue of
// any A_k + A_k^T is above -margin.
#pragma once

#include <cstdint>
#include <vector>

#include "tandem/lasa/mixture_ds.hpp"

namespace tandem::lasa {

enum class SedsObjective { MeanSquaredError, Likelihood };

struct SedsOptions {
  int components = 0;       // Gaussians; 0: the BIC elbow over 1..max_components
  int max_components = 15;  // as the LPV-DS authors' model selection
  SedsObjective objective = SedsObjective::MeanSquaredError;
  int evaluations = 1000;  // SLSQP's budget of objective evaluations
  // Eigenvalue margin, in the normalized units of scaled_data.hpp: V = |x - x*|^2 decays at
  // least at this rate. Smaller margins let the fit creep near the target (one training, 26
  // shapes: with 1e-3, 76 of 78 test starts arrive within 30 s and the worst shape's grid
  // 70 %; with 0.05, 78 but Line's grid 81 %; with 0.1 all and 99 %, RMSE 6.39 against
  // 5.96 with 1e-3; 0.2 costs RMSE 6.95).
  double margin = 0.1;
  // Smallest standard deviation (Cholesky diagonal) of a Sigma_x, in the same units (the
  // data's RMS distance from the target is 1): a floor that keeps the densities finite. A
  // wider floor did not help (26 single-pattern shapes, 3 trainings: test RMSE 6.34 with
  // 0.05, 5.98 with 4e-4).
  double min_width = 1e-3;
  std::uint64_t seed = 1;  // EM's k-means++ seeding
};

struct SedsResult {
  MixtureDs ds;
  double initial_mse = 0.0, final_mse = 0.0;  // over the training points, data units
  std::vector<double> bic;                    // BIC(K), K = 1..max (empty when K was given)
  int evaluations = 0;
  double largest_eigenvalue = 0.0;  // max over k of lambda_max(A_k + A_k^T), data units (< 0)
};

// positions, velocities: the training samples (target at x*, the origin in LASA).
SedsResult learnSeds(const std::vector<Vec2>& positions, const std::vector<Vec2>& velocities,
                     const Vec2& target, const SedsOptions& options);

}  // namespace tandem::lasa
