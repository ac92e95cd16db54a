// Demonstrations and parameters shared by the tests.
#pragma once

#include <cmath>
#include <memory>
#include <string>

#include "tandem/codegen/task_tables.hpp"
#include "tandem/controller.hpp"
#include "tandem/plants/gantry.hpp"

namespace tandem::test {

// The joints of the arm most tests drive: seven, as the FR3's.
constexpr int N = 7;

inline std::string sourcePath(const std::string& relative) {
  return std::string(TANDEM_SOURCE_DIR) + "/" + relative;
}

// A straight line along +x from 0 to `length` with `n` samples and constant speed; the last
// sample has zero velocity and the wrench (0, 0, -5, 0, 0, 0); orientation about z grows
// linearly to `yaw_end`.
inline std::unique_ptr<codegen::TaskTables> lineDemonstration(int n = 11, double length = 1.0,
                                                              double yaw_end = 0.0) {
  codegen::DemonstrationRecording r;
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / (n - 1);
    r.time.push_back(s * 10.0);
    r.position.push_back({s * length, 0.0, 0.0});
    const Quat q(Eigen::AngleAxisd(s * yaw_end, Vec3::UnitZ()));
    r.orientation.push_back({q.w(), q.x(), q.y(), q.z()});
    r.wrench.push_back({0, 0, i == n - 1 ? -5.0 : 0.0, 0, 0, 0});
    r.velocity.push_back({i == n - 1 ? 0.0 : 0.1, 0.0, 0.0});
    r.angular_velocity.push_back({0.0, 0.0, i == n - 1 ? 0.0 : yaw_end / 10.0});
  }
  r.has_velocities = true;
  return std::make_unique<codegen::TaskTables>(std::move(r), false);
}

// A closed circle of radius `radius` in the xy plane, counter-clockwise, n samples with
// the last repeating the first; velocities by differentiation.
inline std::unique_ptr<codegen::TaskTables> circleDemonstration(int n = 201, double radius = 0.1) {
  codegen::DemonstrationRecording r;
  for (int i = 0; i < n; ++i) {
    const double th = 2.0 * M_PI * (i % (n - 1)) / (n - 1);
    r.time.push_back(i * 0.02);
    r.position.push_back({radius * std::cos(th), radius * std::sin(th), 0.0});
    r.orientation.push_back({1, 0, 0, 0});
    r.wrench.push_back({0, 0, -2.0, 0, 0, 0});
  }
  return std::make_unique<codegen::TaskTables>(std::move(r), true);
}

inline Placement identityPlacement(const Demonstration& demo) {
  Placement p;
  p.demo_origin = samplePosition(demo, 0);
  p.world_origin = p.demo_origin;
  return p;
}

}  // namespace tandem::test
