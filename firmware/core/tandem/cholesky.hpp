// Cholesky factorization A = L L^T of a small fixed-size symmetric positive-definite matrix,
// and triangular solves with L: plain loops over compile-time sizes that the compiler
// unrolls. (Eigen's LLT takes a generic blocked path: about twice the instructions on the
// target, and its matrix solvers reference malloc.) A matrix that is not positive definite
// gives NaN entries (the square root of a non-positive pivot), which the tick's finiteness
// check turns into the safe state.
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace tandem {

// Lower triangle of L from the lower triangle of A; the strict upper part is left as is.
template <int N>
void choleskyFactor(const Eigen::Matrix<double, N, N>& a, Eigen::Matrix<double, N, N>& l) {
  for (int j = 0; j < N; ++j) {
    double d = a(j, j);
    for (int k = 0; k < j; ++k) d -= l(j, k) * l(j, k);
    const double pivot = std::sqrt(d);
    l(j, j) = pivot;
    for (int i = j + 1; i < N; ++i) {
      double s = a(i, j);
      for (int k = 0; k < j; ++k) s -= l(i, k) * l(j, k);
      l(i, j) = s / pivot;
    }
  }
}

// x = L^-1 x (forward substitution), for each column of x.
template <int N, class Matrix>
void solveLower(const Eigen::Matrix<double, N, N>& l, Matrix& x) {
  for (int c = 0; c < x.cols(); ++c) {
    for (int i = 0; i < N; ++i) {
      double s = x(i, c);
      for (int k = 0; k < i; ++k) s -= l(i, k) * x(k, c);
      x(i, c) = s / l(i, i);
    }
  }
}

// x = L^-T x (back substitution), for each column of x.
template <int N, class Matrix>
void solveLowerTransposed(const Eigen::Matrix<double, N, N>& l, Matrix& x) {
  for (int c = 0; c < x.cols(); ++c) {
    for (int i = N - 1; i >= 0; --i) {
      double s = x(i, c);
      for (int k = i + 1; k < N; ++k) s -= l(k, i) * x(k, c);
      x(i, c) = s / l(i, i);
    }
  }
}

}  // namespace tandem
