#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>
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
    // Started from any candidate, the exact search gives the same point, ties included (the
    // search computes the start's distance itself: one the caller summed in another order,
    // as this test did before, was a bit off and lost ties to the start's larger index).
    const auto start_index = static_cast<std::int32_t>(rng() % pts.size());
    const KdStart start{start_index, pts[static_cast<size_t>(start_index)].data()};
    const KdNearest c = kdNearest(tree.view(), q, start);
    LONGS_EQUAL(b.index, c.index);
    // With a budget of one leaf: never farther than the start (its distance in any order,
    // within an ulp); exact if it says so.
    const auto& s = pts[static_cast<size_t>(start_index)];
    const double start_d2 =
        (q[2] - s[2]) * (q[2] - s[2]) + (q[1] - s[1]) * (q[1] - s[1]) + (q[0] - s[0]) * (q[0] - s[0]);
    const KdNearest d = kdNearest(tree.view(), q, start, 1);
    CHECK(d.squared_distance <= start_d2 * (1.0 + 4e-16));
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

namespace {

// The depth of a built tree, by walking it (nodes on the longest root-to-leaf path).
int depthOf(const KdTreeView& t, std::int32_t k = 0) {
  const KdNode& n = t.node[k];
  if (n.right == 0) return 1;
  return 1 + std::max(depthOf(t, k + 1), depthOf(t, n.right));
}

// A mutable copy of a tree's tables, to corrupt one entry at a time.
struct TreeCopy {
  std::vector<std::array<double, 3>> point;
  std::vector<std::int32_t> index;
  std::vector<KdNode> node;
  std::array<double, 6> bounds{};
  std::int32_t count = 0, node_count = 0;
  explicit TreeCopy(const KdTreeView& t)
      : point(reinterpret_cast<const std::array<double, 3>*>(t.point),
              reinterpret_cast<const std::array<double, 3>*>(t.point) + t.count),
        index(t.index, t.index + t.count),
        node(t.node, t.node + kdNodeCount(t.count)),
        count(t.count),
        node_count(t.node_count) {
    for (int c = 0; c < 6; ++c) bounds[c] = t.bounds[c];
  }
  KdTreeView view() const {
    return KdTreeView{reinterpret_cast<const double(*)[3]>(point.data()),
                      index.data(),
                      node.data(),
                      bounds.data(),
                      count,
                      node_count};
  }
};

std::string checkOf(const TreeCopy& t) {
  const char* e = kdCheck(t.view());
  return e ? e : "";
}

}  // namespace

// The depth bound, from the split rule by hand: a split keeps at least
// max(8, n / 4) points on each side. 100 points: 100 -> 75 -> 57 -> 43 -> 33 -> 25 -> 17 -> 9,
// eight levels; 2^31 - 1 points need 66 levels, more than the stacks' 64 hold.
TEST(KdTree, DepthBoundFollowsTheSplitRule) {
  LONGS_EQUAL(1, kdMaxDepth(16));
  LONGS_EQUAL(2, kdMaxDepth(17));
  LONGS_EQUAL(3, kdMaxDepth(32));
  LONGS_EQUAL(8, kdMaxDepth(100));
  CHECK(kdMaxDepth(2147483647) > kKdStackSize);
  CHECK(kdMaxDepth(kKdMaxPoints) <= kKdStackSize);
  CHECK(kdMaxDepth(kKdMaxPoints + 1) > kKdStackSize);  // the largest that fits
  // Built trees stay within the bound; points spaced geometrically along x (each split's
  // middle leaves almost all on one side, so the quarter rule decides) reach it.
  static KdTree<kCapacity> tree;
  std::mt19937 rng(3);
  for (int n : {17, 100, 333, kCapacity}) {
    std::vector<std::array<double, 3>> geometric(n);
    for (int i = 0; i < n; ++i) geometric[i] = {std::pow(1.5, 0.1 * i), 0.0, 0.0};
    CHECK(tree.build(reinterpret_cast<const double(*)[3]>(geometric.data()), n));
    const int deepest = depthOf(tree.view());
    CHECK(deepest <= kdMaxDepth(n));
    CHECK(deepest >= kdMaxDepth(n) - 1);
    const auto cloud = makeCloud(Cloud::kUniform, n, rng);
    CHECK(tree.build(reinterpret_cast<const double(*)[3]>(cloud.data()), n));
    CHECK(depthOf(tree.view()) <= kdMaxDepth(n));
  }
}

// kdCheck accepts every built tree and names each corruption of its tables.
TEST(KdTree, CheckNamesWhatIsWrongWithTheTables) {
  static KdTree<kCapacity> tree;
  std::mt19937 rng(8);
  for (int n : {1, 16, 17, 200, kCapacity}) {
    for (Cloud kind : {Cloud::kUniform, Cloud::kDuplicates, Cloud::kCollinear}) {
      const auto cloud = makeCloud(kind, n, rng);
      CHECK(tree.build(reinterpret_cast<const double(*)[3]>(cloud.data()), n));
      CHECK(kdCheck(tree.view()) == nullptr);
    }
  }
  const auto cloud = makeCloud(Cloud::kUniform, 200, rng);
  CHECK(tree.build(reinterpret_cast<const double(*)[3]>(cloud.data()), 200));
  const TreeCopy good(tree.view());
  STRCMP_EQUAL("", checkOf(good).c_str());
  const KdNode root = good.node[0];
  std::int32_t leaf = 0;  // the first leaf in pre-order (left children follow their parent)
  while (good.node[leaf].right != 0) ++leaf;
  CHECK(good.node_count < kdNodeCount(200));
  auto corrupt = [&](auto change) {
    TreeCopy t = good;
    change(t);
    return checkOf(t);
  };
  STRCMP_EQUAL("kd-tree: point count out of [1, kKdMaxPoints]",
               corrupt([](TreeCopy& t) { t.count = 0; }).c_str());
  STRCMP_EQUAL("kd-tree: node count out of range", corrupt([](TreeCopy& t) { t.node_count = 0; }).c_str());
  STRCMP_EQUAL("kd-tree: node count out of range",
               corrupt([](TreeCopy& t) { t.node_count = kdNodeCount(t.count) + 1; }).c_str());
  STRCMP_EQUAL("kd-tree: an index is out of range", corrupt([](TreeCopy& t) { t.index[5] = 200; }).c_str());
  STRCMP_EQUAL("kd-tree: an index is out of range", corrupt([](TreeCopy& t) { t.index[5] = -1; }).c_str());
  STRCMP_EQUAL("kd-tree: an index appears twice",
               corrupt([](TreeCopy& t) { t.index[150] = t.index[7]; }).c_str());
  STRCMP_EQUAL("kd-tree: a leaf holds more than kKdLeafSize points",
               corrupt([](TreeCopy& t) { t.node[0].right = 0; }).c_str());
  STRCMP_EQUAL("kd-tree: a right child is out of range",
               corrupt([](TreeCopy& t) { t.node[0].right = t.node_count; }).c_str());
  STRCMP_EQUAL("kd-tree: a right child is not where pre-order puts it",
               corrupt([&](TreeCopy& t) { t.node[0].right = root.right - 1; }).c_str());
  STRCMP_EQUAL("kd-tree: a split axis is out of [0, 2]",
               corrupt([](TreeCopy& t) { t.node[0].axis = 3; }).c_str());
  STRCMP_EQUAL("kd-tree: a node's points are not its parent's part",
               corrupt([](TreeCopy& t) { t.node[1].lo += 1; }).c_str());
  STRCMP_EQUAL("kd-tree: a split leaves a side empty", corrupt([&](TreeCopy& t) {
                                                         t.node[1].hi = root.lo;  // the left child empty
                                                       }).c_str());
  STRCMP_EQUAL("kd-tree: a point lies outside its node's box",
               corrupt([&](TreeCopy& t) { t.node[leaf].box[3] -= 1e-9; }).c_str());  // max x of a leaf
  STRCMP_EQUAL("kd-tree: the bounds are not the root's box",
               corrupt([](TreeCopy& t) { t.bounds[2] -= 1.0; }).c_str());
  STRCMP_EQUAL("kd-tree: a split's low exceeds its high",
               corrupt([&](TreeCopy& t) { t.node[0].low = root.high + 1.0; }).c_str());
  STRCMP_EQUAL("kd-tree: a point is on the wrong side of its split",
               corrupt([&](TreeCopy& t) { t.node[0].low = root.low - 1e-9; }).c_str());
  KdTreeView no_index = good.view();
  no_index.index = nullptr;
  STRCMP_EQUAL("kd-tree: a table is missing", kdCheck(no_index));
  STRCMP_EQUAL("kd-tree: node_count is not the number of nodes",
               corrupt([](TreeCopy& t) { t.node_count = kdNodeCount(t.count); }).c_str());
}

// A chain of `levels` levels (each inner node splits off one leaf of 8 points), within the
// node table's size: 64 levels fit the search's stack, 65 do not.
TEST(KdTree, CheckRefusesATreeDeeperThanTheStack) {
  auto chain = [](int levels) {
    const int n = 8 * levels;
    std::vector<std::array<double, 3>> point(n);
    std::vector<std::int32_t> index(n);
    for (int i = 0; i < n; ++i) {
      point[i] = {static_cast<double>(i), 0.0, 0.0};
      index[i] = i;
    }
    std::vector<KdNode> node;
    for (int j = 0; j < levels; ++j) {
      const int lo = 8 * j;
      const bool last = j + 1 == levels;  // the last: a leaf of the final 8 points
      node.push_back(KdNode{lo,
                            n,
                            last ? 0 : static_cast<std::int32_t>(node.size() + 2),
                            0,
                            lo + 7.0,
                            lo + 8.0,
                            {static_cast<double>(lo), 0, 0, n - 1.0, 0, 0}});
      if (!last)
        node.push_back(KdNode{lo, lo + 8, 0, 0, 0.0, 0.0, {static_cast<double>(lo), 0, 0, lo + 7.0, 0, 0}});
    }
    CHECK(static_cast<std::int32_t>(node.size()) <= kdNodeCount(n));
    const std::array<double, 6> bounds{0, 0, 0, n - 1.0, 0, 0};
    const KdTreeView t{reinterpret_cast<const double(*)[3]>(point.data()),
                       index.data(),
                       node.data(),
                       bounds.data(),
                       n,
                       static_cast<std::int32_t>(node.size())};
    const char* e = kdCheck(t);
    return std::string(e ? e : "");
  };
  STRCMP_EQUAL("", chain(kKdStackSize).c_str());
  STRCMP_EQUAL("kd-tree: deeper than the search's stack", chain(kKdStackSize + 1).c_str());
}
