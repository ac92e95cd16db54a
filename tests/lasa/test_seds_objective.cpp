// SEDS's objectives and constraints (seds_objective.hpp) against independent oracles: their
// gradients against central finite differences; the MSE against MixtureDs's own regression;
// the likelihood against the 4-D joint GMM's log-likelihood (gmm.hpp) built from the same
// parameters; the constraints against the largest eigenvalue of A_k + A_k^T. And the BIC
// elbow on hand-worked curves.
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "tandem/lasa/gmm.hpp"
#include "tandem/lasa/scaled_data.hpp"
#include "tandem/lasa/seds_objective.hpp"

// CppUTest last: its leak detector redefines new.
#include <CppUTest/TestHarness.h>

using namespace tandem::lasa;

namespace {

constexpr int kComponents = 3;

// A curved, noisy motion towards the origin, and a parameter point away from any optimum.
struct Fixture {
  std::vector<Vec2> x, v;
  std::vector<double> theta;

  Fixture() {
    std::mt19937_64 rng(7);
    std::normal_distribution<double> noise(0.0, 0.05);
    for (int i = 0; i < 60; ++i) {
      const double s = 1.0 - i / 60.0;
      x.emplace_back(30.0 * s * std::cos(2.0 * s) + noise(rng), 20.0 * s * std::sin(3.0 * s) + noise(rng));
      v.emplace_back(-30.0 * std::cos(2.0 * s) + noise(rng), -20.0 * std::sin(3.0 * s) + 5.0 + noise(rng));
    }
    std::uniform_real_distribution<double> u(-0.8, 0.8);
    for (int k = 0; k < kComponents; ++k) {
      const double p[kSedsPerComponent] = {u(rng),       u(rng),        u(rng), u(rng) - 0.5, u(rng),
                                           u(rng) - 0.5, -1.0 + u(rng), u(rng), u(rng),       -1.2 + u(rng),
                                           u(rng),       u(rng),        u(rng)};
      theta.insert(theta.end(), std::begin(p), std::end(p));
    }
  }
};

template <typename F>
void checkGradient(F f, const std::vector<double>& theta, const char* what) {
  std::vector<double> gradient(theta.size());
  f(theta, gradient);
  std::vector<double> none;
  for (std::size_t j = 0; j < theta.size(); ++j) {
    const double h = 1e-6 * std::max(1.0, std::abs(theta[j]));
    std::vector<double> plus = theta, minus = theta;
    plus[j] += h;
    minus[j] -= h;
    const double numeric = (f(plus, none) - f(minus, none)) / (2.0 * h);
    const double tolerance = 1e-6 * std::max(1.0, std::abs(numeric));
    DOUBLES_EQUAL_TEXT(numeric, gradient[j], tolerance,
                       (std::string(what) + " parameter " + std::to_string(j)).c_str());
  }
}

Mat2 matrixA(const std::vector<double>& theta, int k) {
  const double* p = &theta[static_cast<std::size_t>(kSedsPerComponent * k)];
  return (Mat2() << p[6], p[8], p[7], p[9]).finished();
}

}  // namespace

TEST_GROUP(SedsObjective) {
  Fixture f;
  ScaledData data{f.x, f.v, Vec2::Zero()};
};

TEST(SedsObjective, MeanSquaredErrorGradientMatchesFiniteDifferences) {
  checkGradient(
      [&](const std::vector<double>& t, std::vector<double>& g) { return sedsMeanSquaredError(t, data, g); },
      f.theta, "MSE");
}

TEST(SedsObjective, LikelihoodGradientMatchesFiniteDifferences) {
  checkGradient([&](const std::vector<double>& t,
                    std::vector<double>& g) { return sedsNegativeLogLikelihood(t, data, g); },
                f.theta, "likelihood");
}

TEST(SedsObjective, ConstraintGradientsMatchFiniteDifferences) {
  for (int k = 0; k < kComponents; ++k) {
    checkGradient([&](const std::vector<double>& t,
                      std::vector<double>& g) { return sedsTraceConstraint(t, k, 0.01, g); },
                  f.theta, "trace");
    checkGradient([&](const std::vector<double>& t,
                      std::vector<double>& g) { return sedsDeterminantConstraint(t, k, 0.01, g); },
                  f.theta, "determinant");
  }
}

// The objective is MixtureDs's regression error (its own posteriors and A_k x).
TEST(SedsObjective, MeanSquaredErrorIsTheMixtureRegressionsError) {
  std::vector<double> none;
  const MixtureDs ds = sedsMixture(f.theta);
  DOUBLES_EQUAL(meanSquaredError(ds, data.x, data.v), sedsMeanSquaredError(f.theta, data, none), 1e-12);
}

// The likelihood is the joint GMM's: mu = [mu_x; A mu_x], Sigma = [[Sx, Sx A^T], [A Sx, Sc + A Sx A^T]].
TEST(SedsObjective, LikelihoodIsTheJointGaussianMixtures) {
  const MixtureDs ds = sedsMixture(f.theta);
  Gmm joint;
  for (int k = 0; k < kComponents; ++k) {
    const Mat2 a = matrixA(f.theta, k), sx = ds.covariances[k], sc = sedsConditionalCovariance(f.theta, k);
    Eigen::Vector4d mean;
    mean << ds.means[k], a * ds.means[k];
    Eigen::Matrix4d sigma;
    sigma << sx, sx * a.transpose(), a * sx, sc + a * sx * a.transpose();
    joint.priors.push_back(ds.priors[k]);
    joint.means.emplace_back(mean);
    joint.covariances.emplace_back(sigma);
  }
  Eigen::MatrixXd samples(4, static_cast<Eigen::Index>(data.x.size()));
  for (std::size_t i = 0; i < data.x.size(); ++i)
    samples.col(static_cast<Eigen::Index>(i)) << data.x[i], data.v[i];
  std::vector<double> none;
  DOUBLES_EQUAL(-joint.logLikelihood(samples) / static_cast<double>(data.x.size()),
                sedsNegativeLogLikelihood(f.theta, data, none), 1e-10);
}

// trace <= 0 and -det <= 0 hold exactly when lambda_max(A + A^T) <= -margin.
TEST(SedsObjective, ConstraintsHoldExactlyWhenTheLargestEigenvalueIsBelowTheMargin) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  std::vector<double> theta(kSedsPerComponent, 0.0), none;
  int feasible = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    for (int j = 6; j < 10; ++j) theta[static_cast<std::size_t>(j)] = u(rng);
    const Mat2 a = matrixA(theta, 0);
    const bool inside = largestEigenvalue(a + a.transpose()) <= -0.1;
    const bool constraints = sedsTraceConstraint(theta, 0, 0.1, none) <= 0.0 &&
                             sedsDeterminantConstraint(theta, 0, 0.1, none) <= 0.0;
    CHECK_EQUAL(inside, constraints);
    feasible += inside ? 1 : 0;
  }
  CHECK(feasible > 100 && feasible < 1900);  // both sides were sampled
}

TEST_GROUP(BicElbow){};

// Hand-worked: a steep fall to K = 4, then nearly flat; a straight line has no elbow (its
// minimum); a curve that turns up again still has its knee where the fall ends.
TEST(BicElbow, FindsTheKneeOfHandWorkedCurves) {
  LONGS_EQUAL(4, bicElbow({1000, 700, 400, 100, 95, 90, 85, 80}));
  LONGS_EQUAL(5, bicElbow({100, 90, 80, 70, 60}));
  LONGS_EQUAL(2, bicElbow({500, 100, 90, 95, 120}));
  LONGS_EQUAL(1, bicElbow({42}));
}
