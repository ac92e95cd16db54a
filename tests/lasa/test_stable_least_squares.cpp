// LPV-DS's A-step (stable_least_squares.hpp, DSDP) against independent answers: the
// generating system when the constraint is not active; NLopt's SLSQP on the same small convex
// problem when it is (a different algorithm, and a global optimum either way); the
// constraint itself for a non-identity P; and the errors for bad input.
#include <cmath>
#include <nlopt.hpp>
#include <random>
#include <stdexcept>
#include <vector>

#include "tandem/lasa/stable_least_squares.hpp"

// CppUTest last: its leak detector redefines new.
#include <CppUTest/TestHarness.h>

using namespace tandem::lasa;

namespace {

struct Samples {
  std::vector<Vec2> x, v;
  std::vector<Eigen::VectorXd> h;
};

// Samples of xdot = A x (+ noise) on a ring, each owned by one component (h = e_1).
Samples linearSystem(const Mat2& a, double noise) {
  Samples s;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n(0.0, noise);
  for (int i = 0; i < 80; ++i) {
    const double t = 2.0 * M_PI * i / 80.0;
    const Vec2 x(std::cos(t) * (1.0 + 0.3 * std::sin(3 * t)), 0.6 * std::sin(t));
    s.x.push_back(x);
    s.v.push_back(a * x + Vec2(n(rng), n(rng)));
    s.h.push_back(Eigen::VectorXd::Ones(1));
  }
  return s;
}

double meanSquaredError(const Samples& s, const Mat2& a) {
  double sum = 0.0;
  for (std::size_t i = 0; i < s.x.size(); ++i) sum += (a * s.x[i] - s.v[i]).squaredNorm();
  return sum / static_cast<double>(s.x.size());
}

// The oracle: SLSQP on the 4 entries of A, with lambda_max(A + A^T) <= -margin written as
// trace <= 0 and det >= 0 of A + A^T + margin I.
struct Oracle {
  const Samples& s;
  double margin;
};

double oracleObjective(const std::vector<double>& t, std::vector<double>& g, void* user) {
  const auto* o = static_cast<const Oracle*>(user);
  const Mat2 a = (Mat2() << t[0], t[2], t[1], t[3]).finished();
  if (!g.empty()) {
    Mat2 d = Mat2::Zero();
    for (std::size_t i = 0; i < o->s.x.size(); ++i)
      d += 2.0 * (a * o->s.x[i] - o->s.v[i]) * o->s.x[i].transpose();
    d /= static_cast<double>(o->s.x.size());
    g = {d(0, 0), d(1, 0), d(0, 1), d(1, 1)};
  }
  return meanSquaredError(o->s, a);
}

double oracleTrace(const std::vector<double>& t, std::vector<double>& g, void* user) {
  const double m = static_cast<const Oracle*>(user)->margin;
  if (!g.empty()) g = {2.0, 0.0, 0.0, 2.0};
  return 2.0 * t[0] + 2.0 * t[3] + 2.0 * m;
}

double oracleDeterminant(const std::vector<double>& t, std::vector<double>& g, void* user) {
  const double m = static_cast<const Oracle*>(user)->margin;
  const double t00 = 2.0 * t[0] + m, t11 = 2.0 * t[3] + m, t01 = t[1] + t[2];
  if (!g.empty()) g = {-2.0 * t11, 2.0 * t01, 2.0 * t01, -2.0 * t00};
  return -(t00 * t11 - t01 * t01);
}

}  // namespace

TEST_GROUP(StableLeastSquares){};

TEST(StableLeastSquares, RecoversAStableGeneratingSystemWhenTheConstraintIsInactive) {
  const Mat2 a = (Mat2() << -1.0, 2.0, -2.0, -0.5).finished();  // a stable spiral: A + A^T = diag(-2, -1)
  const Samples s = linearSystem(a, 0.0);
  const StableLeastSquares r = solveStableLeastSquares(s.x, s.v, s.h, Mat2::Identity(), 1e-3, 0.0);
  CHECK(r.converged);
  CHECK((r.a[0] - a).norm() < 1e-5);
  CHECK(r.mse < 1e-9);
}

TEST(StableLeastSquares, MatchesSlsqpWhenTheConstraintIsActive) {
  const Mat2 a = (Mat2() << 0.4, 1.5, -1.0, -1.2).finished();  // unstable: A + A^T has eigenvalue > 0
  const Samples s = linearSystem(a, 0.05);
  const double margin = 0.1;
  const StableLeastSquares r = solveStableLeastSquares(s.x, s.v, s.h, Mat2::Identity(), margin, 0.0);
  CHECK(largestEigenvalue(r.a[0] + r.a[0].transpose()) <= -margin + 1e-9);

  Oracle o{s, margin};
  nlopt::opt opt(nlopt::LD_SLSQP, 4);
  opt.set_min_objective(oracleObjective, &o);
  opt.add_inequality_constraint(oracleTrace, &o, 1e-12);
  opt.add_inequality_constraint(oracleDeterminant, &o, 1e-12);
  opt.set_xtol_rel(1e-12);
  opt.set_maxeval(2000);
  std::vector<double> t = {-1.0, 0.0, 0.0, -1.0};
  double best = 0.0;
  opt.optimize(t, best);
  const Mat2 expected = (Mat2() << t[0], t[2], t[1], t[3]).finished();
  DOUBLES_EQUAL(best, r.mse, 1e-6 * best);
  CHECK((r.a[0] - expected).norm() < 1e-3);
  CHECK(r.mse > meanSquaredError(s, a) * 1.01);  // the constraint cost something: it was active
}

TEST(StableLeastSquares, HoldsTheLyapunovConditionOfAGivenP) {
  const Mat2 a = (Mat2() << 0.4, 1.5, -1.0, -1.2).finished();
  const Samples base = linearSystem(a, 0.05);
  Samples s = base;  // two components sharing the samples by a smooth split
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    const double w = 1.0 / (1.0 + std::exp(-4.0 * s.x[i][0]));
    s.h[i] = Eigen::Vector2d(w, 1.0 - w);
  }
  const Mat2 p = (Mat2() << 2.0, 0.5, 0.5, 1.0).finished();
  const StableLeastSquares r = solveStableLeastSquares(s.x, s.v, s.h, p, 0.05);
  LONGS_EQUAL(2, r.a.size());
  for (const Mat2& ak : r.a) CHECK(largestEigenvalue(ak.transpose() * p + p * ak) <= -0.05 + 1e-9);
}

// A component that owns no sample: without a ridge the problem has no unique solution; with
// one, that component's A_k is the smallest feasible (its symmetric part at the margin, no
// rotation), and the other is the fit.
TEST(StableLeastSquares, TheRidgePicksTheSmallestSystemWhereTheDataSeeNothing) {
  const Mat2 a = (Mat2() << -1.0, 2.0, -2.0, -0.5).finished();
  Samples s = linearSystem(a, 0.0);
  for (Eigen::VectorXd& hi : s.h) hi = Eigen::Vector2d(1.0, 0.0);
  CHECK_THROWS(std::runtime_error, solveStableLeastSquares(s.x, s.v, s.h, Mat2::Identity(), 0.1, 0.0));
  const StableLeastSquares r = solveStableLeastSquares(s.x, s.v, s.h, Mat2::Identity(), 0.1, 1e-6);
  CHECK((r.a[0] - a).norm() < 1e-3);
  CHECK((r.a[1] - (-0.05 * Mat2::Identity())).norm() < 1e-3);  // A + A^T = -margin I
}

TEST(StableLeastSquares, RejectsBadInput) {
  const Samples s = linearSystem(-Mat2::Identity(), 0.0);
  const Mat2 not_definite = (Mat2() << 1.0, 2.0, 2.0, 1.0).finished();
  CHECK_THROWS(std::invalid_argument, solveStableLeastSquares(s.x, s.v, s.h, not_definite, 0.1));
  CHECK_THROWS(std::invalid_argument, solveStableLeastSquares(s.x, s.v, s.h, Mat2::Identity(), 0.0));
  CHECK_THROWS(std::invalid_argument, solveStableLeastSquares(s.x, s.v, s.h, Mat2::Identity(), 0.1, -1.0));
  std::vector<Vec2> fewer(s.v.begin(), s.v.end() - 1);
  CHECK_THROWS(std::invalid_argument, solveStableLeastSquares(s.x, fewer, s.h, Mat2::Identity(), 0.1));
}
