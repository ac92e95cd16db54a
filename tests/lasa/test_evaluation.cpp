// The benchmark's metrics against values worked out by hand.
#include <cmath>
#include <stdexcept>

#include "tandem/lasa/evaluation.hpp"
#include "tandem/lasa/shape_split.hpp"
#include "tandem/lasa/vpf_field.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem::lasa;

namespace {

// A straight demonstration from (-10, 0) to the origin at constant speed 5 (t 0..2 s).
Trajectory straight(int n = 201) {
  Trajectory tr;
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * i / (n - 1);
    tr.t.push_back(t);
    tr.x.emplace_back(-10.0 + 5.0 * t, 0.0);
    tr.v.emplace_back(i + 1 < n ? 5.0 : 0.0, 0.0);
  }
  return tr;
}

}  // namespace

TEST_GROUP(LasaMetrics){};

TEST(LasaMetrics, RmseAndEdotOfKnownFields) {
  const std::vector<Vec2> x{Vec2(1, 0), Vec2(0, 1)}, v{Vec2(1, 0), Vec2(0, 2)};
  DOUBLES_EQUAL(0.0, rmsVelocityError([](const Vec2& p) { return Vec2(p.x(), 2 * p.y()); }, x, v), 1e-15);
  DOUBLES_EQUAL(0.0, publishedRmse([](const Vec2& p) { return Vec2(p.x(), 2 * p.y()); }, x, v), 1e-15);
  // Errors of norm 1 and 2: the benchmark's RMS sqrt((1 + 4) / 2); the published figure the
  // mean of the per-sample RMS over the two coordinates, (1 / sqrt 2 + 2 / sqrt 2) / 2.
  const Field zero = [](const Vec2&) { return Vec2::Zero(); };
  DOUBLES_EQUAL(std::sqrt((1.0 + 4.0) / 2.0), rmsVelocityError(zero, x, v), 1e-15);
  DOUBLES_EQUAL(1.5 / std::sqrt(2.0), publishedRmse(zero, x, v), 1e-15);
  // Errors (3, 4) and (1, 0): per sample sqrt((9 + 16) / 2) and sqrt(1 / 2).
  const std::vector<Vec2> x2{Vec2(0, 0), Vec2(0, 0)}, v2{Vec2(3, 4), Vec2(1, 0)};
  DOUBLES_EQUAL((std::sqrt(12.5) + std::sqrt(0.5)) / 2.0, publishedRmse(zero, x2, v2), 1e-15);
  DOUBLES_EQUAL(std::sqrt(13.0), rmsVelocityError(zero, x2, v2), 1e-15);
  DOUBLES_EQUAL(2.0, meanEdot([](const Vec2& p) { return Vec2(-p.x(), -p.y()); }, x, v), 1e-15);  // opposite
  DOUBLES_EQUAL(1.0, meanEdot([](const Vec2& p) { return Vec2(-p.y(), p.x()); }, x, v), 1e-15);  // orthogonal
  // A zero velocity has no direction: left out, not counted as an error.
  DOUBLES_EQUAL(0.0,
                meanEdot([](const Vec2& p) { return p; }, {Vec2(1, 0), Vec2(0, 0)}, {Vec2(2, 0), Vec2(0, 0)}),
                0.0);
}

TEST(LasaMetrics, DtwOfIdenticalShiftedAndResampledPaths) {
  const std::vector<Vec2> a{Vec2(0, 0), Vec2(1, 0), Vec2(2, 0)};
  DOUBLES_EQUAL(0.0, dtwDistance(a, a), 0.0);
  DOUBLES_EQUAL(3.0, dtwDistance(a, {Vec2(0, 1), Vec2(1, 1), Vec2(2, 1)}), 1e-15);
  // Repeating a point costs nothing: the warp absorbs it.
  DOUBLES_EQUAL(0.0, dtwDistance(a, {Vec2(0, 0), Vec2(0, 0), Vec2(1, 0), Vec2(2, 0), Vec2(2, 0)}), 0.0);
}

TEST(LasaMetrics, SweptAreaIsZeroForTheExactFieldAndTheStripForAnOffset) {
  const Trajectory demo = straight();
  const Field exact = [](const Vec2& x) { return x.x() < 0.0 ? Vec2(5.0, 0.0) : Vec2(0.0, 0.0); };
  DOUBLES_EQUAL(0.0, sweptErrorArea(demo, 0, reproduce(exact, demo.x[0], Vec2::Zero())), 1e-9);
  // Drifting sideways at 1 unit/s: the area between the lines is 1/2 * 2 s * 2 units * 10 units.
  const Field drift = [](const Vec2& x) { return x.x() < 0.0 ? Vec2(5.0, 1.0) : Vec2(0.0, 1.0); };
  DOUBLES_EQUAL(10.0, sweptErrorArea(demo, 0, reproduce(drift, demo.x[0], Vec2::Zero())), 0.15);
}

TEST(LasaMetrics, ReproductionStopsOnArrivalOrAfterTheStepLimit) {
  const Field attract = [](const Vec2& x) { return Vec2(-x); };
  const std::vector<Vec2> path = reproduce(attract, Vec2(10, 0), Vec2::Zero());
  CHECK((path.back()).norm() <= kArrivalRadius);
  CHECK((path[path.size() - 2]).norm() > kArrivalRadius);
  const Field still = [](const Vec2&) { return Vec2::Zero(); };
  LONGS_EQUAL(kMaxSteps + 1, reproduce(still, Vec2(10, 0), Vec2::Zero()).size());
  CHECK_FALSE(converges(still, Vec2(10, 0), Vec2::Zero()));
}

// The published reproductions: f = -x from (10, 0) has |x_i| = 10 0.99^(i-1); every
// velocity component is below 0.1 from i = 460 (0.99^459 < 0.01 < 0.99^458), on four steps
// at i = 463: 463 states. Started together with (0, 20) (below 0.1 from i = 529), both run
// to 532. Component-wise, not by the norm: from (0.12, 0.12) below 0.1 from i = 20 (23
// states), where the norm would take until i = 54. A field that never slows: 2999 states.
TEST(LasaMetrics, ThePublishedReproductionsStopWhenEveryComponentIsSlow) {
  const Field attract = [](const Vec2& x) { return Vec2(-x); };
  const auto one = simulateTogether(attract, {Vec2(10, 0)});
  LONGS_EQUAL(1, one.size());
  LONGS_EQUAL(463, one[0].size());
  DOUBLES_EQUAL(10.0 * std::pow(0.99, 462), one[0].back().x(), 1e-12);
  const auto two = simulateTogether(attract, {Vec2(10, 0), Vec2(0, 20)});
  LONGS_EQUAL(532, two[0].size());
  LONGS_EQUAL(532, two[1].size());
  CHECK((two[1].front() - Vec2(0, 20)).norm() == 0.0);
  LONGS_EQUAL(23, simulateTogether(attract, {Vec2(0.12, 0.12)})[0].size());
  const Field drift = [](const Vec2&) { return Vec2(1.0, 0.0); };
  LONGS_EQUAL(kMaxStates, simulateTogether(drift, {Vec2(0, 0)})[0].size());
}

// The published DTWD compares the whole test demonstration with the reproduction from its
// 20th kept sample; the benchmark's own compares from that sample on, its reproduction
// stopping 1 unit before the target. On a straight demonstration (0.05 between samples)
// whose field is exact, the benchmark's costs at most the last unit's 21 samples' distances
// to where it stopped (0.05 (1 + ... + 21)); the published one at least the 19 first
// samples' distances to the reproduction's start (0.05 (1 + ... + 19)), and the slow tail
// nothing more than a step's overshoot.
TEST(LasaMetrics, ThePublishedDtwdTakesTheWholeTestDemonstration) {
  const Trajectory demo = straight();
  ShapeSplit split;
  split.test = {demo, demo, demo};
  split.published_test = {demo, demo, demo};
  for (int k = 0; k < 3; ++k) {
    split.published_test_x.insert(split.published_test_x.end(), demo.x.begin(), demo.x.end());
    split.published_test_v.insert(split.published_test_v.end(), demo.v.begin(), demo.v.end());
    split.train.push_back(demo);
  }
  const Field exact = [](const Vec2& x) { return x.x() < 0.0 ? Vec2(5.0, 0.0) : Vec2(0.0, 0.0); };
  const TestScores s = score(exact, split, 2);
  CHECK(s.dtwd_from_20th <= 0.05 * 21 * 22 / 2 + 1e-9);
  double head = 0.0;  // samples 0..18 (0.05 apart from -10) against the start at -9.05
  for (int i = 0; i < kReproductionStart; ++i) head += (demo.x[i] - demo.x[kReproductionStart]).norm();
  CHECK(s.dtwd >= head - 1e-9);
  CHECK(s.dtwd < head + 1.0);
  DOUBLES_EQUAL(0.0, s.rmse, 1e-12);  // the field is the demonstration's velocity
}

TEST(LasaMetrics, VpfFollowsAStraightDemonstrationAndAttractsToIt) {
  const VpfField f(straight(), VpfOptions{});
  // On the path: the demonstrated velocity. Beside it: pulled back at Lambda_L (2 / s).
  const Vec2 on = f.velocity(Vec2(-5.0, 0.0));
  DOUBLES_EQUAL(5.0, on.x(), 1e-9);
  DOUBLES_EQUAL(0.0, on.y(), 1e-12);
  DOUBLES_EQUAL(-2.0, f.velocity(Vec2(-5.0, 1.0)).y(), 1e-9);
  // The norm limit: 1.5 x the top speed.
  DOUBLES_EQUAL(7.5, f.velocity(Vec2(-5.0, 50.0)).norm(), 1e-9);
  CHECK(converges([&](const Vec2& x) { return f.velocity(x); }, Vec2(-20.0, 30.0), Vec2::Zero()));
}

// Four parallel straight demonstrations 0.5 apart: a held-out one lies beside the mean of
// the others, where the feedback Lambda_L (ybar - y) turns the field away from the held-out
// velocity (5, 0). The angle grows with Lambda_L, so the smallest gain of the grid has the
// smallest edot (worked out by hand); v_th is one of the grid's.
TEST(LasaMetrics, CrossValidationChoosesOnTheTrainingDemonstrationsAlone) {
  ShapeSplit split;
  for (int k = 0; k < 4; ++k) {
    Trajectory tr = straight();
    for (Vec2& x : tr.x) x.y() += 0.5 * k;
    split.train.push_back(tr);
  }
  double edot = -1.0;
  const VpfOptions chosen = crossValidatedOptions(split, {0.5, 1.0, 2.0, 4.0}, {1.0, 1.5, 2.0, 3.0}, &edot);
  DOUBLES_EQUAL(0.5, chosen.lambda, 0.0);
  CHECK(chosen.speed_factor == 1.0 || chosen.speed_factor == 1.5 || chosen.speed_factor == 2.0 ||
        chosen.speed_factor == 3.0);
  CHECK(edot > 0.0);
  // The larger gains do turn the field more on the held-out demonstrations.
  double larger = -1.0;
  crossValidatedOptions(split, {4.0}, {1.0}, &larger);
  CHECK(larger > edot);
  CHECK_THROWS(std::invalid_argument, crossValidatedOptions(split, {}, {1.0}));
}

TEST(LasaMetrics, BadInputIsRejectedWithItsReason) {
  std::vector<tandem::codegen::LasaDemo> six(6);
  try {
    splitShape("Broken", six);
    FAIL("no exception");
  } catch (const std::invalid_argument& e) {
    STRCMP_CONTAINS("Broken", e.what());
    STRCMP_CONTAINS("7", e.what());
  }
  Trajectory one;
  one.x.emplace_back(0, 0);
  one.v.emplace_back(0, 0);
  one.t.push_back(0);
  CHECK_THROWS(std::invalid_argument, VpfField(one, VpfOptions{}));
  VpfOptions bad;
  bad.lambda = -1.0;
  CHECK_THROWS(std::invalid_argument, VpfField(straight(), bad));
  const Trajectory nan_demo = [] {
    Trajectory t = straight();
    t.x[3].x() = NAN;
    return t;
  }();
  CHECK_THROWS(std::exception, VpfField(nan_demo, VpfOptions{}));
}
