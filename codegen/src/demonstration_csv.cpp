#include "tandem/codegen/demonstration_csv.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "tandem/so3.hpp"

namespace tandem::codegen {
namespace {

const char* const kRequired[] = {"t", "x", "y", "z", "fx", "fy", "fz", "tx", "ty", "tz"};
const char* const kQuaternion[] = {"qw", "qx", "qy", "qz"};
const char* const kEuler[] = {"roll", "pitch", "yaw"};
const char* const kVelocity[] = {"vx", "vy", "vz", "wx", "wy", "wz"};

[[noreturn]] void error(const std::string& path, int line, const std::string& what) {
  throw std::runtime_error(path + ":" + std::to_string(line) + ": " + what);
}

std::vector<std::string> splitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    const auto b = cell.find_first_not_of(" \t\r");
    const auto e = cell.find_last_not_of(" \t\r");
    cells.push_back(b == std::string::npos ? std::string() : cell.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

}  // namespace

DemonstrationRecording readDemonstrationCsv(const std::string& path, const DemonstrationLimits& limits) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the demonstration file");
  return readDemonstrationCsv(in, path, limits);
}

DemonstrationRecording readDemonstrationCsv(std::istream& in, const std::string& path,
                                            const DemonstrationLimits& limits) {
  if (const std::string key = invalidLimit(limits); !key.empty()) {
    throw std::runtime_error(path + ": limits." + key + ": allowed: finite and > 0");
  }
  DemonstrationRecording demo;
  std::map<std::string, size_t> column;
  std::string line;
  int line_no = 0;
  size_t width = 0;
  bool euler = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    const std::vector<std::string> cells = splitCells(line);
    if (column.empty()) {  // header
      for (size_t i = 0; i < cells.size(); ++i) {
        if (!column.emplace(cells[i], i).second) error(path, line_no, "duplicate column '" + cells[i] + "'");
      }
      for (const char* name : kRequired) {
        if (!column.count(name)) error(path, line_no, std::string("missing column '") + name + "'");
      }
      size_t quaternion_columns = 0, euler_columns = 0;
      for (const char* name : kQuaternion) quaternion_columns += column.count(name);
      for (const char* name : kEuler) euler_columns += column.count(name);
      if (quaternion_columns > 0 && euler_columns > 0) {
        error(path, line_no, "orientation: give qw qx qy qz or roll pitch yaw, not both");
      }
      euler = euler_columns > 0;
      for (const char* name : kQuaternion) {
        if (!euler && !column.count(name)) error(path, line_no, std::string("missing column '") + name + "'");
      }
      for (const char* name : kEuler) {
        if (euler && !column.count(name)) error(path, line_no, std::string("missing column '") + name + "'");
      }
      size_t velocity_columns = 0;
      for (const char* name : kVelocity) velocity_columns += column.count(name);
      if (velocity_columns != 0 && velocity_columns != 6) {
        error(path, line_no, "velocity columns vx vy vz wx wy wz must all be present or all absent");
      }
      demo.has_velocities = velocity_columns == 6;
      width = 10 + (euler ? 3 : 4) + velocity_columns;
      for (const auto& entry : column) {
        bool known = false;
        for (const char* k : kRequired) known = known || entry.first == k;
        for (const char* k : kQuaternion) known = known || entry.first == k;
        for (const char* k : kEuler) known = known || entry.first == k;
        for (const char* k : kVelocity) known = known || entry.first == k;
        if (!known) error(path, line_no, "unknown column '" + entry.first + "'");
      }
      continue;
    }
    if (cells.size() != width) {
      error(path, line_no,
            "expected " + std::to_string(width) + " cells, found " + std::to_string(cells.size()));
    }
    auto value = [&](const char* name) {
      const std::string& cell = cells[column.at(name)];
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      if (cell.empty() || end != cell.c_str() + cell.size()) {
        error(path, line_no, std::string("column '") + name + "': not a number: '" + cell + "'");
      }
      if (!std::isfinite(v)) error(path, line_no, std::string("column '") + name + "': not finite");
      return v;
    };
    const double t = value("t");
    if (!demo.time.empty() && !(t > demo.time.back())) {
      error(path, line_no, "column 't': time must increase strictly (found " + cells[column.at("t")] + ")");
    }
    demo.time.push_back(t);
    for (const char* name : {"x", "y", "z"}) {
      const std::string e = positionViolation(value(name), limits);
      if (!e.empty()) error(path, line_no, std::string("column '") + name + "': " + e);
    }
    demo.position.push_back({value("x"), value("y"), value("z")});
    std::array<double, 4> q{};
    if (euler) {  // R = Rz(yaw) Ry(pitch) Rx(roll)
      const Quat e = Eigen::AngleAxisd(value("yaw"), Vec3::UnitZ()) *
                     Eigen::AngleAxisd(value("pitch"), Vec3::UnitY()) *
                     Eigen::AngleAxisd(value("roll"), Vec3::UnitX());
      q = {e.w(), e.x(), e.y(), e.z()};
    } else {
      q = {value("qw"), value("qx"), value("qy"), value("qz")};
    }
    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (std::fabs(norm - 1.0) > 1e-3) {
      error(path, line_no,
            "orientation qw qx qy qz is not a unit quaternion (norm " + std::to_string(norm) + ")");
    }
    for (double& c : q) c /= norm;
    demo.orientation.push_back(q);
    demo.wrench.push_back({value("fx"), value("fy"), value("fz"), value("tx"), value("ty"), value("tz")});
    if (const std::string e = forceViolation(demo.wrench.back(), limits); !e.empty()) {
      error(path, line_no, "columns 'fx fy fz': " + e);
    }
    if (const std::string e = torqueViolation(demo.wrench.back(), limits); !e.empty()) {
      error(path, line_no, "columns 'tx ty tz': " + e);
    }
    if (demo.has_velocities) {
      demo.velocity.push_back({value("vx"), value("vy"), value("vz")});
      demo.angular_velocity.push_back({value("wx"), value("wy"), value("wz")});
      if (const std::string e = speedViolation(demo.velocity.back(), limits); !e.empty()) {
        error(path, line_no, "columns 'vx vy vz': " + e);
      }
      if (const std::string e = angularSpeedViolation(demo.angular_velocity.back(), limits); !e.empty()) {
        error(path, line_no, "columns 'wx wy wz': " + e);
      }
    }
  }
  if (column.empty()) throw std::runtime_error(path + ": no header line");
  if (demo.time.size() < 2) {
    throw std::runtime_error(path + ": at least 2 samples are needed, found " +
                             std::to_string(demo.time.size()));
  }
  return demo;
}

void differentiate(DemonstrationRecording& demo, bool closed, int half_width) {
  const auto n = static_cast<std::ptrdiff_t>(demo.time.size());
  demo.velocity.assign(static_cast<size_t>(n), {0, 0, 0});
  demo.angular_velocity.assign(static_cast<size_t>(n), {0, 0, 0});
  if (n < 2) return;
  const bool wrap = closed && n > 2;
  const std::ptrdiff_t period = n - 1;  // closed: sample n-1 repeats sample 0
  const double duration = demo.time.back() - demo.time.front();
  // Sample and time of index j, unrolled around a closed loop.
  auto sample = [&](std::ptrdiff_t j) { return static_cast<size_t>(((j % period) + period) % period); };
  auto time = [&](std::ptrdiff_t j) {
    const std::ptrdiff_t turns = j >= 0 ? j / period : -((-j + period - 1) / period);
    return demo.time[sample(j)] + static_cast<double>(turns) * duration;
  };
  const std::ptrdiff_t k = std::max(1, half_width);
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    size_t a = 0, b = 0;
    double dt = 0.0;
    if (wrap) {
      const std::ptrdiff_t c = i == n - 1 ? 0 : i;  // the repeated last sample is the first
      a = sample(c - k);
      b = sample(c + k);
      dt = time(c + k) - time(c - k);
    } else {
      a = static_cast<size_t>(std::max<std::ptrdiff_t>(0, i - k));
      b = static_cast<size_t>(std::min<std::ptrdiff_t>(n - 1, i + k));
      dt = demo.time[b] - demo.time[a];
    }
    for (int c = 0; c < 3; ++c)
      demo.velocity[static_cast<size_t>(i)][c] = (demo.position[b][c] - demo.position[a][c]) / dt;
    const auto& qa = demo.orientation[a];
    const auto& qb = demo.orientation[b];
    const Quat rel = Quat(qb[0], qb[1], qb[2], qb[3]) * Quat(qa[0], qa[1], qa[2], qa[3]).conjugate();
    const Vec3 w = logMap(rel) / dt;  // world-frame angular velocity
    demo.angular_velocity[static_cast<size_t>(i)] = {w.x(), w.y(), w.z()};
  }
}

}  // namespace tandem::codegen
