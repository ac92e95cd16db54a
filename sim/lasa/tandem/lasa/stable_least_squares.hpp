// LPV-DS's A-step (Figueroa and Billard, CoRL 2018, Sec. 4): the linear systems A_k that fit
// the demonstrations' velocities best under the Lyapunov condition of a given P > 0,
//   minimize   mean_i |sum_k h_k(x_i) A_k (x_i - x*) - xdot_i|^2
//   subject to A_k^T P + P A_k <= -margin I       (k = 1..K; P = I is the paper's O1, a
//                                                  learned P its O3)
// a convex problem, solved globally as a semidefinite program with DSDP (Benson and Ye):
// the quadratic objective through its epigraph t >= |R a - d|^2 (R^T R the normal matrix),
// which the Schur complement makes one linear matrix inequality, and one 2 x 2 inequality per
// component.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "tandem/lasa/mixture_ds.hpp"

namespace tandem::lasa {

struct StableLeastSquares {
  std::vector<Mat2> a;     // A_k, satisfying the constraints
  double mse = 0.0;        // the objective at a
  int iterations = 0;      // DSDP's
  bool converged = false;  // DSDP converged, or stopped with the duality gap closed
  int stop_reason = 0;     // DSDP's DSDPTerminationReason (1: converged)
  double gap = 0.0;        // DSDP's duality gap at the end
};

// x: the samples relative to x*; v: their velocities; h: each sample's K posteriors.
// ridge: a Tikhonov term ridge * mean(diag Q) * |a|^2 added to the objective (Q its normal
// matrix, a the entries of every A_k). The data do not see every direction of a (the part of
// A_k across a straight segment, a component that owns no sample), and on such a flat, unbounded
// face of the feasible set an interior-point solver stops anywhere: the ridge picks the
// smallest A_k there and makes the solution unique (measured, 8 shapes: EM LPV-DS RMSE 6.45
// with 1e-9, 6.15 with 1e-4; PC-GMM 5.75 and 4.50; Line alone 12.6 and 10.2, 15.3 and 5.6).
// Throws std::invalid_argument for inconsistent sizes, a P that is not positive definite, a
// margin <= 0 or a ridge < 0, std::runtime_error when DSDP fails.
StableLeastSquares solveStableLeastSquares(const std::vector<Vec2>& x, const std::vector<Vec2>& v,
                                           const std::vector<Eigen::VectorXd>& h, const Mat2& p,
                                           double margin, double ridge = 1e-4);

}  // namespace tandem::lasa
