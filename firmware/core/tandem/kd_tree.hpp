// Exact nearest neighbour in 3-D by an implicit, balanced kd-tree (eq 4).
//
// The tree is a permutation of the points: the node of a range [lo, hi) is its median
// m = lo + (hi - lo) / 2, split along split[m]; ranges of at most kKdLeafSize points are
// leaves, scanned linearly. Built once (host or code generation) into storage the caller
// owns; queried without heap or recursion, with a fixed-size stack. Ties are broken
// towards the smallest original index, so the result equals a brute-force scan.
#pragma once

#include <cstdint>

namespace tandem {

constexpr int kKdLeafSize = 8;
constexpr int kKdStackSize = 64;  // enough for any tree of up to 2^60 points

// Read-only view of a built tree (the tables the query needs; `const` arrays in flash).
struct KdTreeView {
  const double (*point)[3] = nullptr;  // points in tree order
  const std::int32_t* index = nullptr; // original index of each tree-ordered point
  const std::uint8_t* split = nullptr; // split axis of each node (at its median)
  std::int32_t count = 0;
};

struct KdNearest {
  std::int32_t index = -1;  // original index of the nearest point, -1 for an empty tree
  double squared_distance = 0.0;
};

KdNearest kdNearest(const KdTreeView& tree, const double query[3]);

// Orders `point`, `index` and `split` (each of length n) into a tree. `point` holds the
// points on entry. Iterative; no heap.
void kdBuild(double (*point)[3], std::int32_t* index, std::uint8_t* split, std::int32_t n);

// A tree with compile-time capacity whose storage is this object (static on the board).
template <int Capacity>
class KdTree {
 public:
  static_assert(Capacity > 0, "capacity must be positive");

  // Builds from n points (x, y, z). Returns false if n is out of [1, Capacity].
  bool build(const double (*points)[3], std::int32_t n) {
    if (n < 1 || n > Capacity) return false;
    for (std::int32_t i = 0; i < n; ++i) {
      for (int k = 0; k < 3; ++k) point_[i][k] = points[i][k];
    }
    kdBuild(point_, index_, split_, n);
    count_ = n;
    return true;
  }

  KdTreeView view() const { return KdTreeView{point_, index_, split_, count_}; }
  static constexpr int capacity() { return Capacity; }

 private:
  double point_[Capacity][3] = {};
  std::int32_t index_[Capacity] = {};
  std::uint8_t split_[Capacity] = {};
  std::int32_t count_ = 0;
};

}  // namespace tandem
