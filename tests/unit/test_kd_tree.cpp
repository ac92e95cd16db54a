#include <array>
#include <limits>
#include <random>
#include <vector>

#include "tandem/kd_tree.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;

namespace {

constexpr int kCapacity = 1024;

KdNearest bruteForce(const std::vector<std::array<double, 3>>& pts, const double q[3]) {
  KdNearest best;
  best.squared_distance = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < pts.size(); ++i) {
    const double dx = pts[i][0] - q[0], dy = pts[i][1] - q[1], dz = pts[i][2] - q[2];
    const double d2 = dx * dx + dy * dy + dz * dz;
    if (d2 < best.squared_distance) {
      best.squared_distance = d2;
      best.index = static_cast<std::int32_t>(i);
    }
  }
  return best;
}

enum class Cloud { kUniform, kDuplicates, kCollinear };

std::vector<std::array<double, 3>> makeCloud(Cloud kind, int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> small(0, 3);
  std::vector<std::array<double, 3>> pts(n);
  for (auto& p : pts) {
    switch (kind) {
      case Cloud::kUniform:
        p = {u(rng), u(rng), u(rng)};
        break;
      case Cloud::kDuplicates:  // a 4x4x4 lattice: many exact duplicates and ties
        p = {0.5 * small(rng), 0.5 * small(rng), 0.5 * small(rng)};
        break;
      case Cloud::kCollinear: {
        const double s = u(rng);
        p = {0.3 * s, -0.7 * s, 0.2 * s};
        break;
      }
    }
  }
  return pts;
}

// Builds a tree over `pts` and compares `queries` random queries (and, for small clouds,
// each point itself: exact hits and ties).
int budget_ran_out = 0;  // queries where the one-leaf budget stopped the search

int compare(KdTree<kCapacity>& tree, const std::vector<std::array<double, 3>>& pts, int queries,
            std::mt19937& rng) {
  const int self = pts.size() <= 64 ? static_cast<int>(pts.size()) : 0;
  CHECK(tree.build(reinterpret_cast<const double(*)[3]>(pts.data()), static_cast<std::int32_t>(pts.size())));
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  int checked = 0;
  for (int k = 0; k < queries + self; ++k) {
    double q[3];
    if (k < queries) {
      q[0] = u(rng), q[1] = u(rng), q[2] = u(rng);
    } else {
      const auto& p = pts[k - queries];
      q[0] = p[0], q[1] = p[1], q[2] = p[2];
    }
    const KdNearest a = kdNearest(tree.view(), q);
    const KdNearest b = bruteForce(pts, q);
    LONGS_EQUAL(b.index, a.index);
    DOUBLES_EQUAL(b.squared_distance, a.squared_distance, 0.0);
    CHECK(a.exact);
    // Started from any candidate, the exact search gives the same point.
    KdNearest start;
    start.index = static_cast<std::int32_t>(rng() % pts.size());
    const auto& s = pts[static_cast<size_t>(start.index)];
    start.squared_distance =
        (s[0] - q[0]) * (s[0] - q[0]) + (s[1] - q[1]) * (s[1] - q[1]) + (s[2] - q[2]) * (s[2] - q[2]);
    const KdNearest c = kdNearest(tree.view(), q, start);
    LONGS_EQUAL(b.index, c.index);
    // With a budget of one leaf: never farther than the start; exact if it says so.
    const KdNearest d = kdNearest(tree.view(), q, start, 1);
    CHECK(d.squared_distance <= start.squared_distance);
    if (d.exact) LONGS_EQUAL(b.index, d.index);
    budget_ran_out += d.exact ? 0 : 1;
    ++checked;
  }
  return checked;
}

}  // namespace

TEST_GROUP(KdTree){};

TEST(KdTree, EqualsBruteForceOnEverySizeUpToCapacity) {
  std::mt19937 rng(11);
  static KdTree<kCapacity> tree;
  int checked = 0;
  for (int n = 1; n <= kCapacity; ++n) {
    for (Cloud kind : {Cloud::kUniform, Cloud::kDuplicates, Cloud::kCollinear}) {
      checked += compare(tree, makeCloud(kind, n, rng), n <= 64 ? 20 : 4, rng);
    }
  }
  CHECK(checked > 10000);
  CHECK(budget_ran_out > 1000);  // the bounded search was exercised
}

TEST(KdTree, EqualsBruteForceOnTenThousandQueriesPerSize) {
  std::mt19937 rng(5);
  static KdTree<kCapacity> tree;
  for (int n : {1, 2, 7, 8, 9, 17, 100, 513, kCapacity}) {
    for (Cloud kind : {Cloud::kUniform, Cloud::kDuplicates, Cloud::kCollinear}) {
      CHECK(compare(tree, makeCloud(kind, n, rng), 10000, rng) >= 10000);
    }
  }
}

TEST(KdTree, RejectsSizesOutsideItsCapacityAndAnswersEmptyViews) {
  static KdTree<4> tree;
  const double pts[5][3] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}};
  CHECK_FALSE(tree.build(pts, 0));
  CHECK_FALSE(tree.build(pts, 5));
  CHECK(tree.build(pts, 4));
  LONGS_EQUAL(4, KdTree<4>::capacity());
  const double q[3] = {2.6, 0, 0};
  LONGS_EQUAL(3, kdNearest(tree.view(), q).index);
  LONGS_EQUAL(-1, kdNearest(KdTreeView{}, q).index);
}
