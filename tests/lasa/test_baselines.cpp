// The three methods of the LASA benchmark on the shape Line: SEDS and LPV-DS are stable by
// construction (the learned constraints' eigenvalues, a Lyapunov function decreasing on a
// grid), and every method, the project's generator included, reproduces the shape within
// the stated tolerances.
#include <cmath>
#include <stdexcept>
#include <string>

#include "tandem/codegen/lasa.hpp"
#include "tandem/lasa/evaluation.hpp"
#include "tandem/lasa/lpv_ds.hpp"
#include "tandem/lasa/seds.hpp"
#include "tandem/lasa/vpf_field.hpp"

// CppUTest last: its leak detector redefines new.
#include <CppUTest/TestHarness.h>

using namespace tandem::lasa;

namespace {

ShapeSplit lineSplit() {
  const std::string folder =
      tandem::codegen::lasaFolder(std::string(TANDEM_SOURCE_DIR) + "/../shared/data/lasa");
  return splitShape("Line", tandem::codegen::readLasa(folder + "/Line.mat"));
}

double meanSpeed(const std::vector<Vec2>& v) {
  double sum = 0.0;
  for (const Vec2& vi : v) sum += vi.norm();
  return sum / v.size();
}

// Largest distance of a path's points from the nearest point of another.
double largestDeviation(const std::vector<Vec2>& path, const std::vector<Vec2>& from) {
  double worst = 0.0;
  for (const Vec2& x : path) {
    double nearest = 1e300;
    for (const Vec2& p : from) nearest = std::min(nearest, (p - x).norm());
    worst = std::max(worst, nearest);
  }
  return worst;
}

// V = x^T P x decreases along f everywhere on a grid over the workspace.
bool lyapunovDecreasesOnGrid(const MixtureDs& ds, const Mat2& p) {
  for (double a = -60; a <= 60; a += 2.5) {
    for (double b = -60; b <= 60; b += 2.5) {
      const Vec2 x(a, b);
      if (x.norm() < 1e-9) continue;
      if (!(2.0 * x.dot(p * ds.velocity(x)) < 0.0)) return false;
    }
  }
  return true;
}

}  // namespace

// Tolerances for Line (extent about 50 dataset units, mean test speed 20 units/s). Its
// recorded velocities are noisy (the first samples even point away from the target), so
// the velocity error of any smooth field is large: the RMSE bound is loose; the path bound
// (a reproduction from each test start stays within it of that test demonstration) is
// what "reproduces the shape" means.
constexpr double kRelativeRmse = 0.7;   // test velocity RMSE / mean test speed
constexpr double kPathTolerance = 5.0;  // dataset units (mm)

TEST_GROUP(LasaLine) {
  ShapeSplit split = lineSplit();

  // From each test demonstration's first sample: arrives, and stays near that demonstration.
  void checkReproduces(const Field& f, const char* name, double relative_rmse = kRelativeRmse) {
    const double relative = rmsVelocityError(f, split.test_x, split.test_v) / meanSpeed(split.test_v);
    CHECK_TEXT(relative < relative_rmse,
               (std::string(name) + ": RMSE / mean speed " + std::to_string(relative)).c_str());
    for (const Trajectory& demo : split.test) {
      const std::vector<Vec2> path = reproduce(f, demo.x.front(), split.target);
      CHECK_TEXT((path.back() - split.target).norm() <= kArrivalRadius,
                 (std::string(name) + ": did not reach the target").c_str());
      const double off = largestDeviation(path, demo.x);
      CHECK_TEXT(off <= kPathTolerance,
                 (std::string(name) + ": off the test path by " + std::to_string(off)).c_str());
    }
    const TestScores s = score(f, split, 6);
    DOUBLES_EQUAL_TEXT(1.0, s.grid_converged, 0.0,
                       (std::string(name) + ": a grid start did not converge").c_str());
  }
};

// The authors' procedure: K at the BIC elbow over 1..15, SLSQP on the MSE from the safe start.
TEST(LasaLine, SedsIsStableByConstructionAndReproducesLine) {
  const SedsOptions o;
  const SedsResult r = learnSeds(split.train_x, split.train_v, split.target, o);
  LONGS_EQUAL(o.max_components, r.bic.size());
  CHECK(r.ds.components() >= 2 && r.ds.components() < o.max_components);           // an elbow, not an end
  for (const Mat2& a : r.ds.a) CHECK(largestEigenvalue(a + a.transpose()) < 0.0);  // A_k + A_k^T < 0
  CHECK(r.largest_eigenvalue < 0.0);
  for (const Mat2& c : r.ds.covariances) CHECK(-largestEigenvalue(-c) > 0.0);  // Sigma_k > 0
  CHECK(lyapunovDecreasesOnGrid(r.ds, Mat2::Identity()));
  CHECK(r.final_mse < 0.5 * r.initial_mse);  // the optimization improved on the safe start
  CHECK(r.evaluations > 10 && r.evaluations <= o.evaluations + 1);
  checkReproduces([&](const Vec2& x) { return r.ds.velocity(x); }, "SEDS");
}

TEST(LasaLine, SedsWithTheLikelihoodObjectiveIsStableAndReproducesLine) {
  SedsOptions o;
  o.objective = SedsObjective::Likelihood;
  o.components = 4;
  const SedsResult r = learnSeds(split.train_x, split.train_v, split.target, o);
  CHECK(r.bic.empty());
  LONGS_EQUAL(4, r.ds.components());
  CHECK(r.largest_eigenvalue < 0.0);
  CHECK(lyapunovDecreasesOnGrid(r.ds, Mat2::Identity()));
  checkReproduces([&](const Vec2& x) { return r.ds.velocity(x); }, "SEDS (likelihood)");
}

TEST(LasaLine, SedsRejectsOutOfRangeOptions) {
  SedsOptions o;
  o.min_width = 0.0;
  CHECK_THROWS(std::invalid_argument, learnSeds(split.train_x, split.train_v, split.target, o));
  o = SedsOptions{};
  o.components = -1;
  CHECK_THROWS(std::invalid_argument, learnSeds(split.train_x, split.train_v, split.target, o));
}

TEST(LasaLine, LpvDsIsStableByConstructionAndReproducesLine) {
  const LpvDsResult r = learnLpvDs(split.train_x, split.train_v, split.target, LpvDsOptions{});
  CHECK(-largestEigenvalue(-r.p) > 0.0);  // P > 0
  for (const Mat2& a : r.ds.a) CHECK(largestEigenvalue(a.transpose() * r.p + r.p * a) < 0.0);
  CHECK(lyapunovDecreasesOnGrid(r.ds, r.p));
  CHECK(r.converged);  // DSDP solved every A-step
  CHECK(r.ds.components() >= 1 && r.ds.components() <= LpvDsOptions{}.max_components);
  // The velocity bound is LPV-DS's own: BIC gives Line's straight demonstrations 15 thin
  // Gaussians, each A_k fitted where its Gaussian sees data, and the test samples, a few mm
  // beside the training ones, fall under the sharp switches between them (measured: RMS error
  // / mean speed 1.49; the figures of sim/lasa/README.md). Paths, arrival and the grid as for
  // every method.
  checkReproduces([&](const Vec2& x) { return r.ds.velocity(x); }, "LPV-DS", 1.6);
}

TEST(LasaLine, VpfOfTheMeanDemonstrationReproducesLine) {
  const VpfField f(meanTrajectory(split.train), VpfOptions{});
  CHECK(f.velocity(split.target).norm() < 1e-9);  // the target is an equilibrium
  checkReproduces([&](const Vec2& x) { return f.velocity(x); }, "VPF (mean)");
}

TEST(LasaLine, VpfOfTheBestSingleDemonstrationReproducesLine) {
  const int best = bestSingleDemonstration(split, VpfOptions{});
  CHECK(best >= 0 && best < kTrainDemos);
  const VpfField f(split.train[static_cast<std::size_t>(best)], VpfOptions{});
  checkReproduces([&](const Vec2& x) { return f.velocity(x); }, "VPF (best single)");
}

TEST(LasaLine, ProtocolSplitsDemonstrationsOneToFourFromFiveToSeven) {
  LONGS_EQUAL(4, split.train.size());
  LONGS_EQUAL(3, split.test.size());
  LONGS_EQUAL(500, split.train[0].x.size());  // every 2nd of 1000, the last one moved to the end
  LONGS_EQUAL(4 * 500, split.train_x.size());
  CHECK(split.train[0].x.back().norm() == 0.0);  // ends at the target, at rest
  CHECK(split.train[0].v.back().norm() == 0.0);
}
