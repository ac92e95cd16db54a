// LPV-DS (Figueroa and Billard, CoRL 2018): a Gaussian mixture over positions (EM with the
// number of components by BIC over 1..15, or the physically-consistent GMM of pc_gmm.hpp) and linear systems
// A_k fitted to the velocities by the convex A-step of stable_least_squares.hpp (an SDP, solved globally by
// DSDP) under one of the paper's stability constraints:
//   O1: A_k + A_k^T negative definite                (V = |x - x*|^2)
//   O3: A_k^T P + P A_k negative definite, P > 0     (V = (x - x*)^T P (x - x*)), with P
//       estimated first from the data (the quadratic Lyapunov function they violate least)
// or both, keeping the one with the smaller training error (the published figures are the
// best of the paper's variants). x* is globally asymptotically stable by construction.
#pragma once

#include <cstdint>
#include <vector>

#include "tandem/lasa/mixture_ds.hpp"
#include "tandem/lasa/pc_gmm.hpp"

namespace tandem::lasa {

enum class LpvDsConstraint { O1, O3, BestOfO1O3 };
enum class LpvDsMixture { Em, PhysicallyConsistent };

struct LpvDsOptions {
  LpvDsMixture mixture = LpvDsMixture::Em;
  PcGmmOptions pc_gmm;      // for LpvDsMixture::PhysicallyConsistent (normalized units)
  int max_components = 15;  // BIC chooses among 1..max, as the authors' model selection
  LpvDsConstraint constraint = LpvDsConstraint::BestOfO1O3;
  int evaluations = 2000;  // COBYLA's budget for P (O3)
  // In the normalized units of scaled_data.hpp. Measured (26 single-pattern shapes, 2
  // trainings; EM / PC-GMM): 1e-3 gives RMSE 5.96 / 4.68, edot 0.083 / 0.061, but 3 of 156
  // test starts creep and do not arrive within 30 s; 0.03 gives 6.05 / 4.76, 0.093 / 0.078,
  // and every start arrives; 0.1 gives 6.19 / 4.94, 0.100 / 0.086.
  double margin = 0.03;
  std::uint64_t seed = 1;
};

struct LpvDsResult {
  MixtureDs ds;
  Mat2 p = Mat2::Identity();  // the Lyapunov matrix of the kept variant (I for O1)
  LpvDsConstraint kept = LpvDsConstraint::O1;
  double final_mse = 0.0;  // over the training points, data units
  int evaluations = 0;     // COBYLA's (P) plus DSDP's iterations
  bool converged = true;   // DSDP converged on every A-step solved
};

LpvDsResult learnLpvDs(const std::vector<Vec2>& positions, const std::vector<Vec2>& velocities,
                       const Vec2& target, const LpvDsOptions& options);

}  // namespace tandem::lasa
