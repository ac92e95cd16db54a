// Exact nearest neighbour in 3-D by a kd-tree (eq 4).
//
// The tree is a permutation of the points plus a table of nodes in pre-order (node 0 is
// the root; a node's left child follows it, its right child is at `right`). A node splits
// its points [lo, hi) along `axis` at the middle of their extent (kept between a quarter
// and three quarters of the points, so the depth stays logarithmic, and at least
// kKdLeafSize / 2 points on each side); `low` and `high` are the largest coordinate on the
// left and the smallest on the right; `box` is the tight bounding box of its points. Nodes
// of at most kKdLeafSize points are leaves, scanned linearly. A query descends nearer side
// first and skips any node whose box is farther than the best point so far (the box
// distance is a tighter bound than the distance to the splitting planes, and in floating
// point it never exceeds the distance to a point inside, so exact ties are never pruned). Built once (host or
// code generation) into storage the caller owns; queried without heap or recursion, with a fixed-size stack.
// Ties go to the smallest original index, so the result equals a brute-force scan.
#pragma once

#include <cstdint>

namespace tandem {

constexpr int kKdLeafSize = 16;

// The most nodes on a root-to-leaf path of a tree of n points: a split leaves at most
// n - max(kKdLeafSize / 2, n / 4) points on its larger side, so the depth is about
// log_{4/3}(n / kKdLeafSize) + 1 (not log_2 n).
constexpr int kdMaxDepth(std::int32_t n) {
  int depth = 1;
  while (n > kKdLeafSize) {
    n -= n / 4 > kKdLeafSize / 2 ? n / 4 : kKdLeafSize / 2;
    ++depth;
  }
  return depth;
}

// The build and the search keep at most kdMaxDepth(n) pending nodes on their stacks.
constexpr int kKdStackSize = 64;

// The most points a tree may hold: the largest n whose depth fits the stack (kdBuild
// returns an empty tree beyond it). kdMaxDepth is non-decreasing in n: bisection.
constexpr std::int32_t kdMaxPoints() {
  std::int32_t fits = 1, too_deep = 2147483647;
  if (kdMaxDepth(too_deep) <= kKdStackSize) return too_deep;
  while (too_deep - fits > 1) {
    const std::int32_t mid = fits + (too_deep - fits) / 2;
    (kdMaxDepth(mid) <= kKdStackSize ? fits : too_deep) = mid;
  }
  return fits;
}
constexpr std::int32_t kKdMaxPoints = kdMaxPoints();
static_assert(kdMaxDepth(kKdMaxPoints) <= kKdStackSize, "the stack holds the deepest tree");
static_assert(kKdMaxPoints >= 65536, "the task file's largest capacity (65536 samples) fits the stack");

struct KdNode {
  std::int32_t lo;     // first point (tree order)
  std::int32_t hi;     // one past the last point
  std::int32_t right;  // index of the right child; 0 for a leaf
  std::int32_t axis;   // split axis (0, 1, 2)
  double low;          // largest coordinate along `axis` in the left child
  double high;         // smallest coordinate along `axis` in the right child
  double box[6];       // bounding box of the node's points: min x, y, z, max x, y, z
};

// Entries of the node table for n points (leaves hold at least kKdLeafSize / 2 points).
constexpr std::int32_t kdNodeCount(std::int32_t n) {
  return n <= kKdLeafSize ? 1 : 2 * (n / (kKdLeafSize / 2)) + 1;
}

// Read-only view of a built tree (the tables the query needs; `const` arrays in flash).
struct KdTreeView {
  const double (*point)[3] = nullptr;   // points in tree order
  const std::int32_t* index = nullptr;  // original index of each tree-ordered point
  const KdNode* node = nullptr;         // nodes in pre-order
  const double* bounds = nullptr;       // 6: min x, y, z, max x, y, z of all points
  std::int32_t count = 0;               // points
  std::int32_t node_count = 0;
};

struct KdNearest {
  std::int32_t index = -1;  // original index of the nearest point, -1 for an empty tree
  double squared_distance = 0.0;
  bool exact = true;  // false: the leaf or the node budget ran out first
};

// A known candidate to start from (the last tick's nearest point): a sample's original index
// and its coordinates (the demonstration's position row, equal to the tree's copy). The
// search computes its distance with the leaf scan's own arithmetic: a distance the caller
// summed in another order could differ in its last bit and break the tie rule.
struct KdStart {
  std::int32_t index = -1;
  const double* point = nullptr;
};

// The squared distance as the search computes it: dx^2 + dy^2 + dz^2 with d = point - query.
inline double kdSquaredDistance(const double point[3], const double query[3]) {
  const double dx = point[0] - query[0];
  const double dy = point[1] - query[1];
  const double dz = point[2] - query[2];
  return dx * dx + dy * dy + dz * dz;
}

// The nearest point to `query` (ties to the smallest index). `start`, if its index is >= 0,
// is a known candidate: the search then prunes from the first node on. `max_leaves` > 0
// bounds the leaves scanned and `max_nodes` > 0 the nodes visited (each a box test, a leaf
// included): when either runs out the best point so far is returned (never farther than
// `start`), with exact = false. Both bound the worst case: at most max_nodes box tests and
// max_leaves * kKdLeafSize distances. 0 leaves that bound off; both 0 search exactly.
KdNearest kdNearest(const KdTreeView& tree, const double query[3], KdStart start = KdStart{},
                    int max_leaves = 0, int max_nodes = 0);

// Storage of a tree of n points: `point` and `index` of length n (`point` holds the
// points on entry), `node` of length kdNodeCount(n), `bounds` of length 6.
struct KdTreeStorage {
  double (*point)[3];
  std::int32_t* index;
  KdNode* node;
  double* bounds;
};

// Orders the points into a tree and fills the node table. Iterative; no heap. More than
// kKdMaxPoints points give an empty tree (count 0).
KdTreeView kdBuild(const KdTreeStorage& storage, std::int32_t n);

// Checks a tree's tables before a search trusts them (at initialization: the tables may be
// flashed, or built by another tool): the original indices a permutation of [0, count);
// node 0 the root over all points and the nodes in pre-order, each inner node's children
// splitting its points at `low` <= `high` along `axis` in [0, 2]; every point inside its
// nodes' boxes, the root's box the bounds; the depth within the stack; node_count within
// the table kdNodeCount(count) sizes. Returns nullptr if valid, else what is wrong.
// O(count^2 / 64 + count depth); no heap.
const char* kdCheck(const KdTreeView& tree);

// A tree with compile-time capacity whose storage is this object (static on the board).
template <int Capacity>
class KdTree {
 public:
  static_assert(Capacity > 0, "capacity must be positive");
  static_assert(Capacity <= kKdMaxPoints, "the tree's depth must fit the search's stack");
  static constexpr std::int32_t kNodes = kdNodeCount(Capacity);

  // Builds from n points (x, y, z). Returns false if n is out of [1, Capacity].
  bool build(const double (*points)[3], std::int32_t n) {
    if (n < 1 || n > Capacity) return false;
    for (std::int32_t i = 0; i < n; ++i) {
      for (int k = 0; k < 3; ++k) point_[i][k] = points[i][k];
    }
    view_ = kdBuild(KdTreeStorage{point_, index_, node_, bounds_}, n);
    return true;
  }

  const KdTreeView& view() const { return view_; }
  static constexpr int capacity() { return Capacity; }

 private:
  double point_[Capacity][3] = {};
  std::int32_t index_[Capacity] = {};
  KdNode node_[kNodes] = {};
  double bounds_[6] = {};
  KdTreeView view_;
};

}  // namespace tandem
