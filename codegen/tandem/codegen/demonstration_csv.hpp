// Reads a demonstration recording (CSV) into host-side tables.
//
// Columns, by header name, in any order (SI units):
//   t                  time (s), strictly increasing
//   x y z              position (m)
//   qw qx qy qz        orientation, unit quaternion (normalized on load if |q| is within 1e-3 of 1),
//   or roll pitch yaw  as Euler angles (rad), R = Rz(yaw) Ry(pitch) Rx(roll)
//   fx fy fz tx ty tz  wrench exerted by the robot on the environment (N, Nm)
//   vx vy vz wx wy wz  optional: linear (m/s) and angular (rad/s, world frame) velocity
// Lines starting with '#' and blank lines are ignored. When velocities are absent they come
// from a smoothing differentiator: the central difference over +-half_width samples (the
// slope of the chord from i - k to i + k; one-sided near the ends of an open demonstration,
// wrapping around a closed one).
// Every sample must keep the limits given (positions, the velocity columns, wrenches; by
// default the FR3's, see demonstration_limits.hpp).
// Errors throw std::runtime_error naming the file, line and field.
#pragma once

#include <array>
#include <istream>
#include <string>
#include <vector>

#include "tandem/codegen/demonstration_limits.hpp"

namespace tandem::codegen {

struct DemonstrationRecording {
  std::vector<double> time;
  std::vector<std::array<double, 3>> position;
  std::vector<std::array<double, 4>> orientation;  // w, x, y, z
  std::vector<std::array<double, 6>> wrench;
  std::vector<std::array<double, 3>> velocity;
  std::vector<std::array<double, 3>> angular_velocity;
  bool has_velocities = false;  // as read from the file
};

DemonstrationRecording readDemonstrationCsv(const std::string& path, const DemonstrationLimits& limits = {});

// The same from a stream; `name` is the file named in error messages.
DemonstrationRecording readDemonstrationCsv(std::istream& in, const std::string& name,
                                            const DemonstrationLimits& limits = {});

// Fills velocity and angular_velocity by the smoothing differentiator above (closed: the
// last sample repeats the first and the window wraps around).
constexpr int kDifferentiatorHalfWidth = 2;
void differentiate(DemonstrationRecording& demo, bool closed, int half_width = kDifferentiatorHalfWidth);

}  // namespace tandem::codegen
