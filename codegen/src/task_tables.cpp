#include "tandem_codegen/task_tables.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "tandem/kd_tree.hpp"

static_assert(sizeof(std::array<double, 3>) == 3 * sizeof(double), "tables are cast to double[][3]");
static_assert(sizeof(std::array<double, 6>) == 6 * sizeof(double), "tables are cast to double[][6]");

namespace tandem::codegen {

TaskTables::TaskTables(DemonstrationRecording recording, bool closed) : recording_(std::move(recording)) {
  const size_t n = recording_.time.size();
  if (n < 2) throw std::invalid_argument("a demonstration needs at least 2 samples");
  if (closed) {
    const auto& a = recording_.position.front();
    const auto& b = recording_.position.back();
    const double gap = std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
    if (gap > 1e-6) {
      throw std::invalid_argument("closed demonstration does not close: last point is " +
                                  std::to_string(gap) + " m from the first");
    }
  }
  if (!recording_.has_velocities) differentiate(recording_, closed);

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
