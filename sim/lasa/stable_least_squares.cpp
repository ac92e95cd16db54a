#include "tandem/lasa/stable_least_squares.hpp"

#include <dsdp/dsdp5.h>

#include <cmath>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <string>

namespace tandem::lasa {
namespace {

// Packed lower-triangular index of (i, j), i >= j: DSDP's storage of a symmetric matrix.
int packed(int i, int j) { return i * (i + 1) / 2 + j; }

// DSDP keeps pointers to its data: the arrays live here until the solver is destroyed.
struct SparseMatrix {
  std::vector<int> index;
  std::vector<double> value;
};

struct Solver {
  DSDP dsdp = nullptr;
  explicit Solver(int variables) {
    if (DSDPCreate(variables, &dsdp) != 0) throw std::runtime_error("DSDP: cannot create the solver");
  }
  ~Solver() { DSDPDestroy(dsdp); }
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;
};

void check(int code, const char* what) {
  if (code != 0)
    throw std::runtime_error(std::string("DSDP: ") + what + " failed (" + std::to_string(code) + ")");
}

}  // namespace

StableLeastSquares solveStableLeastSquares(const std::vector<Vec2>& x, const std::vector<Vec2>& v,
                                           const std::vector<Eigen::VectorXd>& h, const Mat2& p,
                                           double margin, double ridge) {
  if (x.empty() || x.size() != v.size() || x.size() != h.size())
    throw std::invalid_argument("solveStableLeastSquares: x, v and h must be non-empty and of one length");
  const int k_count = static_cast<int>(h.front().size());
  for (const Eigen::VectorXd& hi : h) {
    if (hi.size() != k_count || k_count < 1)
      throw std::invalid_argument("solveStableLeastSquares: every sample needs K >= 1 posteriors");
  }
  if (!(margin > 0.0) || !(ridge >= 0.0) || !(-largestEigenvalue(-p) > 0.0) || !p.allFinite())
    throw std::invalid_argument("solveStableLeastSquares: margin > 0, ridge >= 0 and P positive definite");

  // The objective mean_i |M_i a - v_i|^2 with a = (vec A_1, ..., vec A_K) (column-major) and
  // M_i = [h_i1 (x_i^T (x) I), ..., h_iK (x_i^T (x) I)] is a^T Q a - 2 q^T a + c.
  const int n = 4 * k_count;
  const double count = static_cast<double>(x.size());
  Eigen::MatrixXd q_matrix = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
  double c = 0.0;
  Eigen::MatrixXd m(2, n);
  for (std::size_t i = 0; i < x.size(); ++i) {
    m.setZero();
    for (int k = 0; k < k_count; ++k) {
      const double w = h[i][k];
      m.block<2, 4>(0, 4 * k) << w * x[i][0], 0.0, w * x[i][1], 0.0, 0.0, w * x[i][0], 0.0, w * x[i][1];
    }
    q_matrix.noalias() += m.transpose() * m / count;
    q.noalias() += m.transpose() * v[i] / count;
    c += v[i].squaredNorm() / count;
  }
  // The ridge: Q + ridge mean(diag Q) I = R^T R. Then the objective is |R a - d|^2 + const
  // with d = R^-T q.
  q_matrix.diagonal().array() += ridge * q_matrix.trace() / n;
  const Eigen::LLT<Eigen::MatrixXd> llt(q_matrix);
  if (llt.info() != Eigen::Success)
    throw std::runtime_error("solveStableLeastSquares: normal matrix not definite");
  const Eigen::MatrixXd r = llt.matrixU();
  const Eigen::VectorXd d = r.transpose().triangularView<Eigen::Lower>().solve(q);

  // DSDP's dual form: maximize b^T y subject to C - sum_j y_j A_j >= 0, y = (a, t), b = -e_t.
  // DSDP keeps global state (its event log): one solve at a time in the process.
  static std::mutex one_at_a_time;
  const std::lock_guard<std::mutex> lock(one_at_a_time);
  const int variables = n + 1;
  Solver solver(variables);
  for (int j = 1; j <= n; ++j) check(DSDPSetDualObjective(solver.dsdp, j, 0.0), "objective");
  check(DSDPSetDualObjective(solver.dsdp, variables, -1.0), "objective");
  SDPCone cone = nullptr;
  check(DSDPCreateSDPCone(solver.dsdp, 1 + k_count, &cone), "cone");
  std::deque<SparseMatrix> data;  // a deque never moves its elements
  const auto set = [&](int block, int variable, int size, SparseMatrix entries) {
    data.push_back(std::move(entries));
    SparseMatrix& e = data.back();
    check(SDPConeSetASparseVecMat(cone, block, variable, size, 1.0, 0, e.index.data(), e.value.data(),
                                  static_cast<int>(e.index.size())),
          "data");
  };
  // Block 0, the epigraph: [[I, R a - d], [(R a - d)^T, t]] >= 0.
  check(SDPConeSetBlockSize(cone, 0, n + 1), "block size");
  {
    SparseMatrix constant;
    for (int i = 0; i < n; ++i) {
      constant.index.push_back(packed(i, i));
      constant.value.push_back(1.0);
      constant.index.push_back(packed(n, i));
      constant.value.push_back(-d[i]);
    }
    set(0, 0, n + 1, constant);
    for (int j = 0; j < n; ++j) {
      SparseMatrix column;            // - [[0, r_j], [r_j^T, 0]]
      for (int i = 0; i <= j; ++i) {  // R is upper triangular
        column.index.push_back(packed(n, i));
        column.value.push_back(-r(i, j));
      }
      set(0, j + 1, n + 1, column);
    }
    set(0, variables, n + 1, SparseMatrix{{packed(n, n)}, {-1.0}});
  }
  // Blocks 1..K: -(A_k^T P + P A_k) - margin I >= 0.
  for (int k = 0; k < k_count; ++k) {
    check(SDPConeSetBlockSize(cone, 1 + k, 2), "block size");
    set(1 + k, 0, 2, SparseMatrix{{packed(0, 0), packed(1, 1)}, {-margin, -margin}});
    for (int col = 0; col < 2; ++col) {
      for (int row = 0; row < 2; ++row) {
        Mat2 e = Mat2::Zero();
        e(row, col) = 1.0;
        const Mat2 s = e.transpose() * p + p * e;
        set(1 + k, 4 * k + 2 * col + row + 1, 2,
            SparseMatrix{{packed(0, 0), packed(1, 0), packed(1, 1)}, {s(0, 0), s(1, 0), s(1, 1)}});
      }
    }
  }
  check(DSDPSetGapTolerance(solver.dsdp, 1e-9), "gap tolerance");
  check(DSDPSetMaxIts(solver.dsdp, 500), "iterations");
  check(DSDPSetup(solver.dsdp), "setup");
  check(DSDPSolve(solver.dsdp), "solve");
  DSDPTerminationReason reason;
  check(DSDPStopReason(solver.dsdp, &reason), "stop reason");
  std::vector<double> y(static_cast<std::size_t>(variables));
  check(DSDPGetY(solver.dsdp, y.data(), variables), "solution");

  StableLeastSquares result;
  result.stop_reason = static_cast<int>(reason);
  check(DSDPGetDualityGap(solver.dsdp, &result.gap), "duality gap");
  // Converged: DSDP says so, or it stopped on a numerical difficulty with the duality gap
  // already closed (|gap| <= 1e-6 (1 + t)): the point is optimal to that accuracy.
  result.converged = reason == DSDP_CONVERGED ||
                     std::abs(result.gap) <= 1e-6 * (1.0 + std::abs(y[static_cast<std::size_t>(n)]));
  check(DSDPGetIts(solver.dsdp, &result.iterations), "iterations");
  Eigen::VectorXd a(n);
  for (int j = 0; j < n; ++j) a[j] = y[static_cast<std::size_t>(j)];
  for (int k = 0; k < k_count; ++k) {
    Mat2 ak;
    ak << a[4 * k], a[4 * k + 2], a[4 * k + 1], a[4 * k + 3];
    // The interior-point iterate satisfies the inequality; round-off may not: pull A_k in
    // (A - sI shifts A^T P + P A by -2sP).
    const double worst = largestEigenvalue(ak.transpose() * p + p * ak);
    if (!(worst <= -margin)) ak -= ((worst + margin) / (2.0 * -largestEigenvalue(-p))) * Mat2::Identity();
    result.a.push_back(ak);
    a.segment<4>(4 * k) << ak(0, 0), ak(1, 0), ak(0, 1), ak(1, 1);
  }
  if (!a.allFinite())
    throw std::runtime_error("solveStableLeastSquares: DSDP returned a non-finite solution");
  for (std::size_t i = 0; i < x.size(); ++i) {
    Vec2 f = Vec2::Zero();
    for (int k = 0; k < k_count; ++k) f += h[i][k] * (result.a[static_cast<std::size_t>(k)] * x[i]);
    result.mse += (f - v[i]).squaredNorm() / count;
  }
  return result;
}

}  // namespace tandem::lasa
