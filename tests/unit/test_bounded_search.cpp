// The kd search with the board's leaf budget (4, fr3_setup.hpp), started
// from the last tick's nearest point as the motion generator starts it, against a brute-force
// scan, on the flashed tasks' generated tables. The claim that it is exact near the path is
// true on the path only: 0.5-2 cm off it, moving along it, a few ticks in a thousand return
// a sample a little farther than the nearest (figures printed; firmware/core/README.md).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "tandem/tasks/button_press_task.hpp"
#include "tandem/tasks/leaf_polish_task.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;

namespace {

constexpr int kBoardBudget = 4;

double squaredDistance(const double a[3], const double b[3]) {
  const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return dx * dx + dy * dy + dz * dz;
}

// The oracle: every sample, the smallest squared distance.
double bruteForce(const Demonstration& d, const double q[3]) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < d.count; ++i) best = std::min(best, squaredDistance(d.position[i], q));
  return best;
}

struct Tally {
  long ticks = 0;
  long flagged_inexact = 0;  // the budget ran out (nearest_exact = false)
  long wrong = 0;            // the answer is farther than the brute-force nearest
  double worst_ratio = 1.0;  // distance returned / nearest distance
  bool never_farther_than_start = true;
};

// One tick's search as evaluateMotion does it: the last nearest index as the start.
void searchTick(const Demonstration& d, const double q[3], KdNearest& last, Tally& t) {
  KdStart start;
  double start_d2 = 0.0;
  if (last.index >= 0) {
    start = KdStart{last.index, d.position[last.index]};
    start_d2 = squaredDistance(d.position[last.index], q);
  }
  const KdNearest found = kdNearest(d.tree, q, start, kBoardBudget);
  const double exact = bruteForce(d, q);
  ++t.ticks;
  t.flagged_inexact += found.exact ? 0 : 1;
  if (found.squared_distance > exact) {
    ++t.wrong;
    t.worst_ratio = std::max(t.worst_ratio, std::sqrt(found.squared_distance / std::max(exact, 1e-300)));
  }
  CHECK(found.exact ? found.squared_distance == exact : true);  // flagged exact: it is
  DOUBLES_EQUAL(squaredDistance(d.position[found.index], q), found.squared_distance, 0.0);
  if (start.index >= 0 && found.squared_distance > start_d2) t.never_farther_than_start = false;
  last = found;
}

// Along the path at `speed` m/tick, `offset` m off it in a slowly turning direction.
Tally alongThePath(const Demonstration& d, double offset, double speed, std::mt19937& rng) {
  Tally t;
  KdNearest last;
  std::uniform_real_distribution<double> phase(0.0, 2.0 * M_PI);
  const double a = phase(rng), b = phase(rng);
  double travelled = 0.0;
  for (int i = 0; i + 1 < d.count; ++i) {
    const double* p0 = d.position[i];
    const double* p1 = d.position[i + 1];
    const double length = std::sqrt(squaredDistance(p0, p1));
    for (double s = 0.0; s < length; s += speed) {
      travelled += speed;
      const double u = s / length;
      const double turn = 40.0 * travelled;  // the offset's direction turns once per 16 cm
      const double dir[3] = {std::cos(turn + a) * std::sin(b + 0.5 * turn),
                             std::sin(turn + a) * std::sin(b + 0.5 * turn), std::cos(b + 0.5 * turn)};
      double q[3];
      for (int c = 0; c < 3; ++c) q[c] = p0[c] + u * (p1[c] - p0[c]) + offset * dir[c];
      searchTick(d, q, last, t);
    }
  }
  return t;
}

// A random walk through the demonstration's bounding box grown by `margin`, at 1 mm per
// tick (1 m/s at 1 kHz), turning at random.
Tally elsewhere(const Demonstration& d, double margin, long ticks, std::mt19937& rng) {
  Tally t;
  KdNearest last;
  double lo[3], hi[3], q[3], v[3] = {0, 0, 0};
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int c = 0; c < 3; ++c) {
    lo[c] = d.tree.bounds[c] - margin;
    hi[c] = d.tree.bounds[c + 3] + margin;
    q[c] = lo[c] + u(rng) * (hi[c] - lo[c]);
  }
  for (long k = 0; k < ticks; ++k) {
    double norm = 0.0;
    for (int c = 0; c < 3; ++c) {
      v[c] = 0.98 * v[c] + 0.2 * n(rng);
      norm += v[c] * v[c];
    }
    norm = std::sqrt(norm) + 1e-12;
    for (int c = 0; c < 3; ++c) {
      q[c] += 0.001 * v[c] / norm;
      if (q[c] < lo[c] || q[c] > hi[c]) v[c] = -v[c];  // bounce off the box
      q[c] = std::clamp(q[c], lo[c], hi[c]);
    }
    searchTick(d, q, last, t);
  }
  return t;
}

void report(const char* what, const Tally& t) {
  std::printf(
      "\n%s: %ld ticks, budget ran out in %.2f %%, farther than the nearest in %.3f %% (worst %.4f x)", what,
      t.ticks, 100.0 * t.flagged_inexact / t.ticks, 100.0 * t.wrong / t.ticks, t.worst_ratio);
}

}  // namespace

TEST_GROUP(BoundedSearch){};

// On the path, moving along it at 0.5 mm to 1 cm per tick (the FR3's limit is 3 mm), the
// budget-4 search returns the brute-force nearest every tick, on both flashed tasks. Off it
// by 0.5 to 2 cm, at most 1 % of the ticks (2 % at 1 cm per tick) return a sample at most
// 1 % (10 %) farther than the nearest: measured 0.6 % and 0.13 % (1 %, 4.5 %), not zero.
TEST(BoundedSearch, ExactOnThePathNearlySoNearIt) {
  std::mt19937 rng(4);
  for (const Demonstration* d : {&tasks::button_press::demonstration, &tasks::leaf_polish::demonstration}) {
    for (double offset : {0.0, 0.005, 0.01, 0.02}) {
      for (double speed : {0.0005, 0.001, 0.003, 0.01}) {
        const Tally t = alongThePath(*d, offset, speed, rng);
        char what[96];
        std::snprintf(what, sizeof what, "%s, offset %.3f m, %.4f m/tick",
                      d == &tasks::button_press::demonstration ? "button_press" : "leaf_polish", offset,
                      speed);
        report(what, t);
        CHECK(t.ticks > 100);
        const bool physical = speed <= 0.003;
        if (offset == 0.0) LONGS_EQUAL(0, t.wrong);
        CHECK(t.wrong <= (physical ? 0.01 : 0.02) * t.ticks);
        CHECK(t.worst_ratio <= (physical ? 1.01 : 1.1));
        CHECK(t.never_farther_than_start);
      }
    }
  }
}

// Elsewhere (anywhere in the tasks' boxes grown by 20 cm), how far from exact: the share of
// ticks whose answer is not the nearest and the worst distance ratio, printed; the answer is
// never farther than the start (the last nearest point), and when flagged exact it is.
TEST(BoundedSearch, HowFarFromExactElsewhere) {
  std::mt19937 rng(9);
  const Tally press = elsewhere(tasks::button_press::demonstration, 0.2, 20000, rng);
  const Tally polish = elsewhere(tasks::leaf_polish::demonstration, 0.2, 20000, rng);
  report("button_press, budget 4, random walk at 1 m/s", press);
  report("leaf_polish, budget 4, random walk at 1 m/s", polish);
  for (const Tally* t : {&press, &polish}) {
    CHECK(t->never_farther_than_start);
    CHECK(t->wrong <= t->flagged_inexact);  // a wrong answer is always flagged
  }
}
