#include "tandem/kd_tree.hpp"

#include <algorithm>
#include <limits>

namespace tandem {
namespace {

struct Range {
  std::int32_t lo;
  std::int32_t hi;
};

// Moves the k-th smallest of [lo, hi) along `axis` to position k (quickselect on the
// tree arrays; ties broken by original index so the build is deterministic).
void select(double (*point)[3], std::int32_t* index, std::int32_t lo, std::int32_t hi,
            std::int32_t k, int axis) {
  auto less = [&](std::int32_t a, std::int32_t b) {
    return point[a][axis] < point[b][axis] ||
           (point[a][axis] == point[b][axis] && index[a] < index[b]);
  };
  auto swap = [&](std::int32_t a, std::int32_t b) {
    for (int c = 0; c < 3; ++c) std::swap(point[a][c], point[b][c]);
    std::swap(index[a], index[b]);
  };
  std::int32_t left = lo;
  std::int32_t right = hi - 1;
  while (left < right) {
    // Median of three as pivot, moved to `right`.
    const std::int32_t mid = left + (right - left) / 2;
    if (less(mid, left)) swap(mid, left);
    if (less(right, left)) swap(right, left);
    if (less(mid, right)) swap(mid, right);
    std::int32_t store = left;
    for (std::int32_t i = left; i < right; ++i) {
      if (less(i, right)) swap(i, store++);
    }
    swap(store, right);
    if (store == k) return;
    if (k < store) {
      right = store - 1;
    } else {
      left = store + 1;
    }
  }
}

}  // namespace

void kdBuild(double (*point)[3], std::int32_t* index, std::uint8_t* split, std::int32_t n) {
  for (std::int32_t i = 0; i < n; ++i) {
    index[i] = i;
    split[i] = 0;
  }
  Range stack[kKdStackSize];
  int top = 0;
  stack[top++] = Range{0, n};
  while (top > 0) {
    const Range r = stack[--top];
    if (r.hi - r.lo <= kKdLeafSize) continue;
    // Split along the axis of largest spread.
    double lower[3] = {point[r.lo][0], point[r.lo][1], point[r.lo][2]};
    double upper[3] = {lower[0], lower[1], lower[2]};
    for (std::int32_t i = r.lo + 1; i < r.hi; ++i) {
      for (int c = 0; c < 3; ++c) {
        lower[c] = std::min(lower[c], point[i][c]);
        upper[c] = std::max(upper[c], point[i][c]);
      }
    }
    int axis = 0;
    for (int c = 1; c < 3; ++c) {
      if (upper[c] - lower[c] > upper[axis] - lower[axis]) axis = c;
    }
    const std::int32_t m = r.lo + (r.hi - r.lo) / 2;
    select(point, index, r.lo, r.hi, m, axis);
    split[m] = static_cast<std::uint8_t>(axis);
    stack[top++] = Range{r.lo, m};
    stack[top++] = Range{m + 1, r.hi};
  }
}

KdNearest kdNearest(const KdTreeView& tree, const double query[3]) {
  KdNearest best;
  if (tree.count <= 0) return best;
  best.squared_distance = std::numeric_limits<double>::infinity();
  auto consider = [&](std::int32_t i) {
    const double dx = tree.point[i][0] - query[0];
    const double dy = tree.point[i][1] - query[1];
    const double dz = tree.point[i][2] - query[2];
    const double d2 = dx * dx + dy * dy + dz * dz;
    if (d2 < best.squared_distance ||
        (d2 == best.squared_distance && tree.index[i] < best.index)) {
      best.squared_distance = d2;
      best.index = tree.index[i];
    }
  };

  struct Pending {
    std::int32_t lo;
    std::int32_t hi;
    double bound;  // lower bound of the squared distance to any point in the range
  };
  Pending stack[kKdStackSize];
  int top = 0;
  stack[top++] = Pending{0, tree.count, 0.0};
  while (top > 0) {
    const Pending p = stack[--top];
    if (p.bound > best.squared_distance) continue;
    if (p.hi - p.lo <= kKdLeafSize) {
      for (std::int32_t i = p.lo; i < p.hi; ++i) consider(i);
      continue;
    }
    const std::int32_t m = p.lo + (p.hi - p.lo) / 2;
    const int axis = tree.split[m];
    const double diff = query[axis] - tree.point[m][axis];
    consider(m);
    const double far_bound = std::max(p.bound, diff * diff);
    // Depth-first: the far side waits below the near side on the stack.
    if (diff < 0.0) {
      stack[top++] = Pending{m + 1, p.hi, far_bound};
      stack[top++] = Pending{p.lo, m, p.bound};
    } else {
      stack[top++] = Pending{p.lo, m, far_bound};
      stack[top++] = Pending{m + 1, p.hi, p.bound};
    }
  }
  return best;
}

}  // namespace tandem

