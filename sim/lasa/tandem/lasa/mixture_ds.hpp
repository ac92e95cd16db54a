// The dynamical system shared by SEDS and LPV-DS: a mixture of linear systems around the
// target,
//   f(x) = sum_k h_k(x) A_k (x - x*),   h_k(x) = pi_k N(x; mu_k, Sigma_k) / sum_j (...)
// (2-D, the LASA plane). f(x*) = 0; stability comes from the constraints each learner puts
// on the A_k (seds.hpp, lpv_ds.hpp).
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace tandem::lasa {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;

struct MixtureDs {
  std::vector<double> priors;
  std::vector<Vec2> means;
  std::vector<Mat2> covariances;
  std::vector<Mat2> a;  // A_k
  Vec2 target = Vec2::Zero();

  int components() const { return static_cast<int>(priors.size()); }
  Eigen::VectorXd posteriors(const Vec2& x) const;
  Vec2 velocity(const Vec2& x) const;
};

// Largest eigenvalue of a symmetric 2 x 2 matrix.
double largestEigenvalue(const Mat2& symmetric);

}  // namespace tandem::lasa
