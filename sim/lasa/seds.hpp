// SEDS (Khansari-Zadeh and Billard, IEEE T-RO 2011): a Gaussian mixture over position and
// velocity initialised by EM, then optimized with NLopt (COBYLA) for the mean squared
// velocity error (SEDS's MSE objective) under SEDS's stability constraints
//   A_k + A_k^T negative definite  (largest eigenvalue <= -margin), Sigma_k positive definite,
// which make x* globally asymptotically stable (V = |x - x*|^2) by construction.
#pragma once

#include <cstdint>
#include <vector>

#include "mixture_ds.hpp"

namespace tandem::lasa {

struct SedsOptions {
  int components = 5;
  int evaluations = 6000;  // COBYLA's budget
  double margin = 1e-3;    // eigenvalue margin, times the data's velocity / position scale
  std::uint64_t seed = 1;
};

struct SedsResult {
  MixtureDs ds;
  double initial_mse = 0.0, final_mse = 0.0;  // over the training points
  int evaluations = 0;
};

// positions, velocities: the training samples (target at x*, the origin in LASA).
SedsResult learnSeds(const std::vector<Vec2>& positions, const std::vector<Vec2>& velocities,
                     const Vec2& target, const SedsOptions& options);

}  // namespace tandem::lasa
