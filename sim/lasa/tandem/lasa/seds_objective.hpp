// SEDS's learning problem (Khansari-Zadeh and Billard, IEEE T-RO 2011, Sec. V) in the
// normalized units of scaled_data.hpp (target at the origin), with analytic gradients.
//
// A component k of the joint model over (x, xdot) is parameterized by 13 numbers:
//   t_k                      prior logit: pi_k = exp(t_k) / sum_j exp(t_j)
//   mu_k (2)                 position mean
//   log l00, l10, log l11    Cholesky factor of Sigma_x,k (log of the diagonal: Sigma_x > 0)
//   A_k (4, column-major)    the linear system: Sigma_xdot-x,k = A_k Sigma_x,k and
//                            mu_xdot,k = A_k mu_k, which is SEDS's b_k = 0 (the target is x* = 0)
//   log c00, c10, log c11    Cholesky factor of the conditional covariance
//                            Sigma_xdot|x,k = Sigma_xdot,k - A_k Sigma_x,k A_k^T (likelihood only)
// so that the regression f(x) = sum_k h_k(x) A_k x (SEDS eq. 9 with b_k = 0) and the joint
// density p(x, xdot) = sum_k pi_k N(x; mu_k, Sigma_x,k) N(xdot; A_k x, Sigma_xdot|x,k) are
// those of the GMM (pi, [mu; A mu], [[Sigma_x, Sigma_x A^T], [A Sigma_x, Sigma_xdot]]).
//
// SEDS's stability conditions (Theorem 1: A_k + A_k^T negative definite) are, for 2 x 2 and
// a margin m > 0, exactly  T_k = A_k + A_k^T + m I  negative semi-definite, i.e.
//   trace(T_k) <= 0  and  -det(T_k) <= 0,
// two smooth constraints per component (largest eigenvalue of A_k + A_k^T <= -m).
#pragma once

#include <vector>

#include "tandem/lasa/mixture_ds.hpp"
#include "tandem/lasa/scaled_data.hpp"

namespace tandem::lasa {

constexpr int kSedsPerComponent = 13;

// The mixture a parameter vector describes (normalized units, target at the origin).
MixtureDs sedsMixture(const std::vector<double>& theta);

// The conditional covariance Sigma_xdot|x of component k.
Mat2 sedsConditionalCovariance(const std::vector<double>& theta, int k);

// SEDS's MSE objective (eq. 20 without the 1/2): mean over samples of |f(x_i) - xdot_i|^2.
// `gradient`, when non-empty, receives its derivative with respect to theta.
double sedsMeanSquaredError(const std::vector<double>& theta, const ScaledData& data,
                            std::vector<double>& gradient);

// SEDS's likelihood objective (eq. 19): minus the mean log-likelihood of the samples
// (x_i, xdot_i) under the joint model, with its constants.
double sedsNegativeLogLikelihood(const std::vector<double>& theta, const ScaledData& data,
                                 std::vector<double>& gradient);

// The stability constraints of component k (<= 0 when satisfied): trace(T_k) and -det(T_k).
double sedsTraceConstraint(const std::vector<double>& theta, int k, double margin,
                           std::vector<double>& gradient);
double sedsDeterminantConstraint(const std::vector<double>& theta, int k, double margin,
                                 std::vector<double>& gradient);

}  // namespace tandem::lasa
