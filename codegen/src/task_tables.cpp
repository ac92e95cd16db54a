#include "tandem/codegen/task_tables.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "tandem/kd_tree.hpp"

static_assert(sizeof(std::array<double, 3>) == 3 * sizeof(double), "tables are cast to double[][3]");
static_assert(sizeof(std::array<double, 6>) == 6 * sizeof(double), "tables are cast to double[][6]");

namespace tandem::codegen {

TaskTables::TaskTables(DemonstrationRecording recording, bool closed, const DemonstrationLimits& limits)
    : recording_(std::move(recording)) {
  const size_t n = recording_.time.size();
  if (n < 2) throw std::invalid_argument("a demonstration needs at least 2 samples");
  if (n > static_cast<size_t>(kKdMaxPoints)) {
    throw std::invalid_argument("a demonstration of " + std::to_string(n) +
                                " samples is more than the kd-tree's " + std::to_string(kKdMaxPoints));
  }
  const bool velocities_match = !recording_.has_velocities ||
                                (recording_.velocity.size() == n && recording_.angular_velocity.size() == n);
  if (recording_.position.size() != n || recording_.orientation.size() != n ||
      recording_.wrench.size() != n || !velocities_match) {
    throw std::invalid_argument("the recording's columns differ in length from its " + std::to_string(n) +
                                " times");
  }
  if (closed) {
    const auto& a = recording_.position.front();
    const auto& b = recording_.position.back();
    const double gap = std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
    if (gap > 1e-6) {
      throw std::invalid_argument("closed demonstration does not close: last point is " +
                                  std::to_string(gap) + " m from the first");
    }
  }
  if (const std::string key = invalidLimit(limits); !key.empty()) {
    throw std::invalid_argument("limits." + key + ": allowed: finite and > 0");
  }
  if (!recording_.has_velocities) differentiate(recording_, closed);
  checkLimits(recording_, limits);

  tree_point_ = recording_.position;
  const std::int32_t count = static_cast<std::int32_t>(n);
  const auto nodes = static_cast<size_t>(kdNodeCount(count));
  tree_index_.assign(n, 0);
  tree_node_.assign(nodes, KdNode{});
  const KdTreeView tree = kdBuild(KdTreeStorage{reinterpret_cast<double(*)[3]>(tree_point_.data()),
                                                tree_index_.data(), tree_node_.data(), tree_bounds_.data()},
                                  count);

  view_.count = static_cast<std::int32_t>(n);
  view_.closed = closed;
  view_.position = reinterpret_cast<const double(*)[3]>(recording_.position.data());
  view_.velocity = reinterpret_cast<const double(*)[3]>(recording_.velocity.data());
  view_.orientation = reinterpret_cast<const double(*)[4]>(recording_.orientation.data());
  view_.angular_velocity = reinterpret_cast<const double(*)[3]>(recording_.angular_velocity.data());
  view_.wrench = reinterpret_cast<const double(*)[6]>(recording_.wrench.data());
  view_.tree = tree;
}

}  // namespace tandem::codegen
