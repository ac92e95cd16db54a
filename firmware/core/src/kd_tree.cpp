#include "tandem/kd_tree.hpp"

#include <algorithm>
#include <limits>

namespace tandem {
namespace {

// Moves the k-th smallest of [lo, hi) along `axis` to position k (quickselect on the
// tree arrays; ties broken by original index so the build is deterministic).
void select(double (*point)[3], std::int32_t* index, std::int32_t lo, std::int32_t hi, std::int32_t k,
            int axis) {
  auto less = [&](std::int32_t a, std::int32_t b) {
    return point[a][axis] < point[b][axis] || (point[a][axis] == point[b][axis] && index[a] < index[b]);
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

KdTreeView kdBuild(const KdTreeStorage& t, std::int32_t n) {
  for (std::int32_t i = 0; i < n; ++i) t.index[i] = i;
  for (int c = 0; c < 6; ++c) t.bounds[c] = 0.0;
  const bool fits = n >= 1 && n <= kKdMaxPoints;
  KdTreeView view{t.point, t.index, t.node, t.bounds, fits ? n : 0, 0};
  if (!fits) return view;

  struct Pending {
    std::int32_t lo;
    std::int32_t hi;
    std::int32_t parent;  // node whose right child this is, or -1
  };
  Pending stack[kKdStackSize];
  int top = 0;
  stack[top++] = Pending{0, n, -1};
  std::int32_t next = 0;
  while (top > 0) {
    const Pending r = stack[--top];
    const std::int32_t k = next++;
    if (r.parent >= 0) t.node[r.parent].right = k;
    KdNode& node = t.node[k];
    node = KdNode{r.lo, r.hi, 0, 0, 0.0, 0.0, {}};
    double lower[3] = {t.point[r.lo][0], t.point[r.lo][1], t.point[r.lo][2]};
    double upper[3] = {lower[0], lower[1], lower[2]};
    for (std::int32_t i = r.lo + 1; i < r.hi; ++i) {
      for (int c = 0; c < 3; ++c) {
        lower[c] = std::min(lower[c], t.point[i][c]);
        upper[c] = std::max(upper[c], t.point[i][c]);
      }
    }
    for (int c = 0; c < 3; ++c) {
      node.box[c] = lower[c];
      node.box[c + 3] = upper[c];
    }
    if (k == 0) {
      for (int c = 0; c < 3; ++c) {
        t.bounds[c] = lower[c];
        t.bounds[c + 3] = upper[c];
      }
    }
    const std::int32_t size = r.hi - r.lo;
    if (size <= kKdLeafSize) continue;
    int axis = 0;  // the axis of largest extent
    for (int c = 1; c < 3; ++c) {
      if (upper[c] - lower[c] > upper[axis] - lower[axis]) axis = c;
    }
    // Split at the middle of the extent, within [margin, size - margin] points.
    const double middle = 0.5 * (lower[axis] + upper[axis]);
    std::int32_t left = 0;
    for (std::int32_t i = r.lo; i < r.hi; ++i) left += t.point[i][axis] < middle;
    const std::int32_t margin = std::max<std::int32_t>(kKdLeafSize / 2, size / 4);
    const std::int32_t m = r.lo + std::min(std::max(left, margin), size - margin);
    select(t.point, t.index, r.lo, r.hi, m, axis);
    double low = t.point[r.lo][axis];
    for (std::int32_t i = r.lo + 1; i < m; ++i) low = std::max(low, t.point[i][axis]);
    node.axis = axis;
    node.low = low;
    node.high = t.point[m][axis];         // the m-th smallest: smallest on the right
    stack[top++] = Pending{m, r.hi, k};   // right, visited after the left subtree
    stack[top++] = Pending{r.lo, m, -1};  // left: the next node in pre-order
  }
  view.node_count = next;
  return view;
}

const char* kdCheck(const KdTreeView& t) {
  if (t.count < 1 || t.count > kKdMaxPoints) return "kd-tree: point count out of [1, kKdMaxPoints]";
  if (!t.point || !t.index || !t.node || !t.bounds) return "kd-tree: a table is missing";
  if (t.node_count < 1 || t.node_count > kdNodeCount(t.count)) return "kd-tree: node count out of range";
  // The indices: in range and none twice (then a permutation), 64 values per scan.
  for (std::int32_t base = 0; base < t.count; base += 64) {
    std::uint64_t seen = 0;
    for (std::int32_t i = 0; i < t.count; ++i) {
      const std::int32_t j = t.index[i];
      if (j < 0 || j >= t.count) return "kd-tree: an index is out of range";
      if (j < base || j >= base + 64) continue;
      const std::uint64_t bit = std::uint64_t{1} << (j - base);
      if (seen & bit) return "kd-tree: an index appears twice";
      seen |= bit;
    }
  }
  // The nodes, walked in pre-order with the range each must cover.
  struct Expected {
    std::int32_t node;
    std::int32_t lo;
    std::int32_t hi;
    int depth;
  };
  Expected stack[kKdStackSize];
  int top = 0;
  stack[top++] = Expected{0, 0, t.count, 1};
  std::int32_t k = 0;  // the node pre-order visits next
  for (; top > 0; ++k) {
    const Expected e = stack[--top];
    if (e.node != k) return "kd-tree: a right child is not where pre-order puts it";
    const KdNode& n = t.node[k];
    if (n.lo != e.lo || n.hi != e.hi) return "kd-tree: a node's points are not its parent's part";
    for (std::int32_t i = n.lo; i < n.hi; ++i) {
      for (int c = 0; c < 3; ++c) {
        if (!(t.point[i][c] >= n.box[c] && t.point[i][c] <= n.box[c + 3])) {
          return "kd-tree: a point lies outside its node's box";
        }
      }
    }
    if (k == 0) {
      for (int c = 0; c < 6; ++c) {
        if (!(t.bounds[c] == n.box[c])) return "kd-tree: the bounds are not the root's box";
      }
    }
    if (n.right == 0) {  // a leaf: the search scans it, and its cost counts on the bound
      if (n.hi - n.lo > kKdLeafSize) return "kd-tree: a leaf holds more than kKdLeafSize points";
      continue;
    }
    if (n.axis < 0 || n.axis > 2) return "kd-tree: a split axis is out of [0, 2]";
    if (n.right <= k + 1 || n.right >= t.node_count) return "kd-tree: a right child is out of range";
    const std::int32_t m = t.node[k + 1].hi;  // the left child's end: the split
    if (m <= n.lo || m >= n.hi) return "kd-tree: a split leaves a side empty";
    if (!(n.low <= n.high)) return "kd-tree: a split's low exceeds its high";
    for (std::int32_t i = n.lo; i < n.hi; ++i) {
      const double x = t.point[i][n.axis];
      if (i < m ? !(x <= n.low) : !(x >= n.high)) return "kd-tree: a point is on the wrong side of its split";
    }
    if (e.depth + 1 > kKdStackSize || top + 2 > kKdStackSize)
      return "kd-tree: deeper than the search's stack";
    stack[top++] = Expected{n.right, m, n.hi, e.depth + 1};
    stack[top++] = Expected{k + 1, n.lo, m, e.depth + 1};
  }
  if (k != t.node_count) return "kd-tree: node_count is not the number of nodes";
  return nullptr;
}

KdNearest kdNearest(const KdTreeView& tree, const double query[3], KdStart start, int max_leaves,
                    int max_nodes) {
  KdNearest best;
  if (tree.count <= 0) return best;
  best.squared_distance = std::numeric_limits<double>::infinity();
  if (start.index >= 0 && start.point != nullptr) {
    best.index = start.index;
    best.squared_distance = kdSquaredDistance(start.point, query);
  }
  int leaves = 0;
  int nodes_left = max_nodes > 0 ? max_nodes : 2147483647;  // a countdown: one test a node
  // Pending far sides, with the squared distance to their side of the split (a cheap
  // first bound, checked before the box).
  struct Pending {
    std::int32_t node;
    double bound;
  };
  Pending stack[kKdStackSize];
  int top = 0;
  stack[top++] = Pending{0, 0.0};
  while (top > 0) {
    const Pending p = stack[--top];
    if (p.bound > best.squared_distance) continue;
    std::int32_t k = p.node;
    for (;;) {  // descend, nearer side first; the farther one waits on the stack
      const KdNode& n = tree.node[k];
      if (--nodes_left < 0) {
        best.exact = false;
        return best;
      }
      if (best.index >= 0) {  // once a point is known: skip nodes whose box is farther
        double bound = 0.0;   // squared distance to the node's box
        for (int c = 0; c < 3; ++c) {
          const double below = n.box[c] - query[c];
          const double above = query[c] - n.box[c + 3];
          const double d = below > 0.0 ? below : (above > 0.0 ? above : 0.0);
          bound += d * d;
        }
        if (bound > best.squared_distance) break;
      }
      if (n.right == 0) {  // a leaf
        if (max_leaves > 0 && leaves++ == max_leaves) {
          best.exact = false;
          return best;
        }
        for (std::int32_t i = n.lo; i < n.hi; ++i) {
          const double d2 = kdSquaredDistance(tree.point[i], query);
          if (!(d2 <= best.squared_distance)) continue;  // most points: one comparison (NaN too)
          if (d2 < best.squared_distance || tree.index[i] < best.index) {
            best.squared_distance = d2;
            best.index = tree.index[i];
          }
        }
        break;
      }
      const double to_low = query[n.axis] - n.low;
      const double to_high = query[n.axis] - n.high;
      if (to_low + to_high < 0.0) {  // nearer the left part
        const double cut = to_high < 0.0 ? to_high : 0.0;
        stack[top++] = Pending{n.right, cut * cut};
        k = k + 1;
      } else {
        const double cut = to_low > 0.0 ? to_low : 0.0;
        stack[top++] = Pending{k + 1, cut * cut};
        k = n.right;
      }
    }
  }
  return best;
}

}  // namespace tandem
