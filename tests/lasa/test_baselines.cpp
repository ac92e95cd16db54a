// SEDS and LPV-DS on the LASA shape Line: stable by construction (the learned constraints'
// eigenvalues), and each reproduces the shape within the stated tolerances.
#include <cmath>
#include <string>

#include "lpv_ds.hpp"
#include "seds.hpp"
#include "tandem_codegen/lasa.hpp"

// CppUTest last: its leak detector redefines new.
#include <CppUTest/CommandLineTestRunner.h>
#include <CppUTest/TestHarness.h>

using namespace tandem::lasa;

namespace {

struct Split {
  std::vector<Vec2> train_x, train_v, test_x, test_v;
  std::vector<Vec2> test_starts;
  std::vector<std::vector<Vec2>> test_paths;
};

// The LPV-DS authors' protocol: demonstrations 1-4 train, 5-7 test, every 2nd sample.
Split lineSplit() {
  const std::string folder =
      tandem::codegen::lasaFolder(std::string(TANDEM_SOURCE_DIR) + "/../shared/data/lasa");
  const auto demos = tandem::codegen::readLasa(folder + "/Line.mat");
  Split s;
  for (int d = 0; d < 7; ++d) {
    for (std::size_t i = 0; i < demos[d].pos.size(); i += 2) {
      const Vec2 x(demos[d].pos[i][0], demos[d].pos[i][1]), v(demos[d].vel[i][0], demos[d].vel[i][1]);
      (d < 4 ? s.train_x : s.test_x).push_back(x);
      (d < 4 ? s.train_v : s.test_v).push_back(v);
    }
    if (d >= 4) {
      s.test_starts.emplace_back(demos[d].pos[0][0], demos[d].pos[0][1]);
      s.test_paths.emplace_back();
      for (const auto& p : demos[d].pos) s.test_paths.back().emplace_back(p[0], p[1]);
    }
  }
  return s;
}

double rmse(const MixtureDs& ds, const std::vector<Vec2>& x, const std::vector<Vec2>& v) {
  double sum = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) sum += (ds.velocity(x[i]) - v[i]).squaredNorm();
  return std::sqrt(sum / x.size());
}

double meanSpeed(const std::vector<Vec2>& v) {
  double sum = 0.0;
  for (const Vec2& vi : v) sum += vi.norm();
  return sum / v.size();
}

// Forward Euler, dt 0.01 s, at most 3000 steps (the protocol's simulation); returns the
// largest distance of the reproduction from the demonstration's path, and its end.
double simulate(const MixtureDs& ds, Vec2 x, const std::vector<Vec2>& path, Vec2& end) {
  double worst = 0.0;
  for (int i = 0; i < 3000 && x.norm() > 0.1; ++i) {
    x += 0.01 * ds.velocity(x);
    double nearest = 1e300;
    for (const Vec2& p : path) nearest = std::min(nearest, (p - x).norm());
    worst = std::max(worst, nearest);
  }
  end = x;
  return worst;
}

void checkReproductions(const MixtureDs& ds, const Split& split, double tolerance, const char* name) {
  for (std::size_t d = 0; d < split.test_starts.size(); ++d) {
    Vec2 end;
    const double off = simulate(ds, split.test_starts[d], split.test_paths[d], end);
    CHECK_TEXT(end.norm() <= 0.1, (std::string(name) + ": did not reach the target").c_str());
    CHECK_TEXT(off <= tolerance,
               (std::string(name) + " reproduction off the test path by " + std::to_string(off)).c_str());
  }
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
// the velocity error of any smooth field is large: the RMSE bound is loose, the path bound
// is what "reproduces the shape" means.
constexpr double kRelativeRmse =
    0.7;  // test velocity RMSE / mean test speed (measured: SEDS 0.42, LPV-DS 0.63)
constexpr double kPathTolerance = 5.0;  // dataset units (mm)

TEST_GROUP(LasaBaselines) { Split split = lineSplit(); };

TEST(LasaBaselines, SedsIsStableByConstructionAndReproducesLine) {
  SedsOptions o;
  const SedsResult r = learnSeds(split.train_x, split.train_v, Vec2::Zero(), o);
  for (const Mat2& a : r.ds.a) CHECK(largestEigenvalue(a + a.transpose()) < 0.0);  // A_k + A_k^T < 0
  for (const Mat2& c : r.ds.covariances) CHECK(-largestEigenvalue(-c) > 0.0);      // Sigma_k > 0
  CHECK(lyapunovDecreasesOnGrid(r.ds, Mat2::Identity()));
  CHECK(r.final_mse < r.initial_mse);  // the optimization improved on the EM start
  const double relative = rmse(r.ds, split.test_x, split.test_v) / meanSpeed(split.test_v);
  CHECK_TEXT(relative < kRelativeRmse, ("SEDS test RMSE / mean speed = " + std::to_string(relative)).c_str());
  checkReproductions(r.ds, split, kPathTolerance, "SEDS");
}

TEST(LasaBaselines, LpvDsIsStableByConstructionAndReproducesLine) {
  LpvDsOptions o;
  const LpvDsResult r = learnLpvDs(split.train_x, split.train_v, Vec2::Zero(), o);
  CHECK(-largestEigenvalue(-r.p) > 0.0);  // P > 0
  for (const Mat2& a : r.ds.a) CHECK(largestEigenvalue(a.transpose() * r.p + r.p * a) < 0.0);
  CHECK(lyapunovDecreasesOnGrid(r.ds, r.p));
  const double relative = rmse(r.ds, split.test_x, split.test_v) / meanSpeed(split.test_v);
  CHECK_TEXT(relative < kRelativeRmse,
             ("LPV-DS test RMSE / mean speed = " + std::to_string(relative)).c_str());
  checkReproductions(r.ds, split, kPathTolerance, "LPV-DS");
}

int main(int argc, char** argv) { return CommandLineTestRunner::RunAllTests(argc, argv); }
