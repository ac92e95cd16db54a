// The benchmark's metrics against values worked out by hand.
#include <cmath>
#include <stdexcept>

#include "evaluation.hpp"
#include "shape_split.hpp"
#include "vpf_field.hpp"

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
  DOUBLES_EQUAL(0.0, velocityRmse([](const Vec2& p) { return Vec2(p.x(), 2 * p.y()); }, x, v), 1e-15);
  DOUBLES_EQUAL(std::sqrt((1.0 + 4.0) / 2.0), velocityRmse([](const Vec2&) { return Vec2::Zero(); }, x, v),
                1e-15);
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
