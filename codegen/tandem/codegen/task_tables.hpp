// Host-side owner of a demonstration's tables and kd-tree: what code generation emits as
// `const` arrays, built at run time so that host tools load any demonstration.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "tandem/codegen/demonstration_csv.hpp"
#include "tandem/demonstration.hpp"

namespace tandem::codegen {

class TaskTables {
 public:
  // Builds the tables (velocities by differentiation when the recording has none).
  // Throws std::invalid_argument if a closed demonstration does not close, or if a sample
  // (its differentiated velocities included) is outside the limits, naming it.
  TaskTables(DemonstrationRecording recording, bool closed, const DemonstrationLimits& limits = {});

  // A view for the core; valid while this object lives (not copyable for that reason).
  const Demonstration& demonstration() const { return view_; }
  const DemonstrationRecording& recording() const { return recording_; }

  TaskTables(const TaskTables&) = delete;
  TaskTables& operator=(const TaskTables&) = delete;

 private:
  DemonstrationRecording recording_;
  std::vector<std::array<double, 3>> tree_point_;
  std::vector<std::int32_t> tree_index_;
  std::vector<KdNode> tree_node_;
  std::array<double, 6> tree_bounds_{};
  Demonstration view_;
};

}  // namespace tandem::codegen
