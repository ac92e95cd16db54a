#include "tandem/demonstration.hpp"

#include <cmath>

namespace tandem {
namespace {

template <int N>
bool finiteRows(const double (*rows)[N], std::int32_t n) {
  for (std::int32_t i = 0; i < n; ++i) {
    for (int k = 0; k < N; ++k) {
      if (!std::isfinite(rows[i][k])) return false;
    }
  }
  return true;
}

}  // namespace

const char* demonstrationError(const Demonstration& demo) {
  if (demo.count < 1) return "no samples";
  if (demo.tree.count != demo.count) return "the kd-tree's point count is not the sample count";
  if (!demo.position || !demo.velocity || !demo.orientation || !demo.angular_velocity || !demo.wrench) {
    return "a table is missing";
  }
  if (!finiteRows(demo.position, demo.count) || !finiteRows(demo.velocity, demo.count) ||
      !finiteRows(demo.orientation, demo.count) || !finiteRows(demo.angular_velocity, demo.count) ||
      !finiteRows(demo.wrench, demo.count)) {
    return "a table entry is not finite";
  }
  for (std::int32_t i = 0; i < demo.count; ++i) {
    const double* q = demo.orientation[i];
    const double n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
    if (std::fabs(n2 - 1.0) > 1e-6) return "an orientation is not a unit quaternion";
  }
  if (const char* tree = kdCheck(demo.tree)) return tree;
  for (std::int32_t i = 0; i < demo.count; ++i) {  // kdCheck: the index is in range
    const std::int32_t j = demo.tree.index[i];
    for (int k = 0; k < 3; ++k) {
      if (demo.tree.point[i][k] != demo.position[j][k])
        return "kd-tree: a point is not its sample's position";
    }
  }
  return nullptr;
}

bool isValid(const Demonstration& demo) { return demonstrationError(demo) == nullptr; }

}  // namespace tandem
