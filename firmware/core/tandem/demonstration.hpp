// The demonstration tables the motion generator reads (eq 1's f is built from them).
//
// Plain `const` arrays, so that generated code can put them in flash. All in the
// demonstration's own frame, SI units: positions x_d (m), linear velocities xdot_d (m/s),
// orientations as unit quaternions (w, x, y, z), angular velocities omega_d (rad/s,
// world frame), wrenches W_d exerted by the robot on the environment (N, Nm).
#pragma once

#include <cstdint>

#include "tandem/kd_tree.hpp"
#include "tandem/types.hpp"

namespace tandem {

struct Demonstration {
  std::int32_t count = 0;  // T_d
  bool closed = false;     // closed loop: the successor of the last sample is the first
  const double (*position)[3] = nullptr;
  const double (*velocity)[3] = nullptr;
  const double (*orientation)[4] = nullptr;
  const double (*angular_velocity)[3] = nullptr;
  const double (*wrench)[6] = nullptr;
  KdTreeView tree;  // built over `position`
};

// nullptr if the tables are present, finite, their orientations unit quaternions, and the
// kd-tree valid (kdCheck) and built over `position`; else what is wrong.
const char* demonstrationError(const Demonstration& demo);

// Sample i's position x_d^i, in the demonstration's frame.
inline Vec3 samplePosition(const Demonstration& demo, std::int32_t i) {
  return Vec3(demo.position[i][0], demo.position[i][1], demo.position[i][2]);
}

// demonstrationError(demo) == nullptr.
bool isValid(const Demonstration& demo);

}  // namespace tandem
