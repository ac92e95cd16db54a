#include "tandem/codegen/demonstration_limits.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "tandem/codegen/demonstration_csv.hpp"

namespace tandem::codegen {
namespace {

std::string show(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

std::string beyond(double found, double limit, const char* what, const char* unit, const char* key) {
  if (found <= limit) return "";  // false for NaN
  return what + std::string(" ") + show(found) + " " + unit + ", allowed: at most " + show(limit) + " " +
         unit + " (limits." + key + ")";
}

double norm3(double a, double b, double c) { return std::sqrt(a * a + b * b + c * c); }

}  // namespace

std::string invalidLimit(const DemonstrationLimits& l) {
  const std::pair<const char*, double> keys[] = {{"position_m", l.position_m},
                                                 {"speed_m_s", l.speed_m_s},
                                                 {"angular_speed_rad_s", l.angular_speed_rad_s},
                                                 {"force_N", l.force_N},
                                                 {"torque_Nm", l.torque_Nm}};
  for (const auto& [key, value] : keys) {
    if (!(std::isfinite(value) && value > 0.0)) return key;
  }
  return "";
}

std::string positionViolation(double coordinate, const DemonstrationLimits& l) {
  return beyond(std::fabs(coordinate), l.position_m, "outside the workspace: |coordinate|", "m",
                "position_m");
}

std::string speedViolation(const std::array<double, 3>& v, const DemonstrationLimits& l) {
  return beyond(norm3(v[0], v[1], v[2]), l.speed_m_s, "speed", "m/s", "speed_m_s");
}

std::string angularSpeedViolation(const std::array<double, 3>& w, const DemonstrationLimits& l) {
  return beyond(norm3(w[0], w[1], w[2]), l.angular_speed_rad_s, "angular speed", "rad/s",
                "angular_speed_rad_s");
}

std::string forceViolation(const std::array<double, 6>& w, const DemonstrationLimits& l) {
  return beyond(norm3(w[0], w[1], w[2]), l.force_N, "force", "N", "force_N");
}

std::string torqueViolation(const std::array<double, 6>& w, const DemonstrationLimits& l) {
  return beyond(norm3(w[3], w[4], w[5]), l.torque_Nm, "torque", "Nm", "torque_Nm");
}

void checkLimits(const DemonstrationRecording& r, const DemonstrationLimits& l) {
  auto fail = [&](size_t i, const std::string& what) {
    throw std::invalid_argument("sample " + std::to_string(i) + " (t = " + show(r.time[i]) + " s): " + what);
  };
  const char* const axis[] = {"x", "y", "z"};
  for (size_t i = 0; i < r.time.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      const std::string e = positionViolation(r.position[i][c], l);
      if (!e.empty()) fail(i, std::string("position ") + axis[c] + ": " + e);
    }
    for (const std::string& e : {forceViolation(r.wrench[i], l), torqueViolation(r.wrench[i], l)}) {
      if (!e.empty()) fail(i, "wrench: " + e);
    }
    if (i < r.velocity.size()) {
      const std::string e = speedViolation(r.velocity[i], l);
      if (!e.empty()) fail(i, "velocity: " + e);
    }
    if (i < r.angular_velocity.size()) {
      const std::string e = angularSpeedViolation(r.angular_velocity[i], l);
      if (!e.empty()) fail(i, "angular velocity: " + e);
    }
  }
}

}  // namespace tandem::codegen
