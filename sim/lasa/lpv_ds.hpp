// LPV-DS (Figueroa and Billard, CoRL 2018): a Gaussian mixture over positions (EM, the
// number of components by BIC) and linear systems A_k learned with NLopt (COBYLA) for the
// mean squared velocity error under the P-QLF stability constraint
//   A_k^T P + P A_k negative definite,  P positive definite,
// with P estimated first from the data (the quadratic Lyapunov function the demonstrations
// violate least). x* is globally asymptotically stable (V = (x - x*)^T P (x - x*)).
#pragma once

#include <cstdint>
#include <vector>

#include "mixture_ds.hpp"

namespace tandem::lasa {

struct LpvDsOptions {
  int max_components = 7;  // BIC chooses among 1..max
  int evaluations = 6000;
  double margin = 1e-3;
  std::uint64_t seed = 1;
};

struct LpvDsResult {
  MixtureDs ds;
  Mat2 p = Mat2::Identity();  // the P-QLF
  double final_mse = 0.0;
  int evaluations = 0;
};

LpvDsResult learnLpvDs(const std::vector<Vec2>& positions, const std::vector<Vec2>& velocities,
                       const Vec2& target, const LpvDsOptions& options);

}  // namespace tandem::lasa
