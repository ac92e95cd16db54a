// The physical bounds a demonstration's samples must keep. A sample outside them is a
// mistake (wrong units, a corrupted cell), and positions near 1e308 would overflow the
// kd-tree's squared distances; so the code generator and the host tools that build tables
// at run time reject them. Defaults are the FR3's (../shared/data/fr3/README.md); a task
// file sets its own under `limits:` (model/README.md).
#pragma once

#include <array>
#include <string>

namespace tandem::codegen {

struct DemonstrationRecording;

struct DemonstrationLimits {
  // |x|, |y|, |z| in the robot's base frame (m): the FR3 reaches 0.855 m from its shoulder,
  // at most 1.19 m from its base; 2 m leaves room for a base that is not the world origin.
  double position_m = 2.0;
  double speed_m_s = 3.0;            // |v|: the FR3's Cartesian limit (specification)
  double angular_speed_rad_s = 2.5;  // |omega|: likewise
  // |f|, |tau|: above what the arm can exert (joint torques of at most 87 Nm at 0.855 m
  // reach give about 100 N; the wrist's three joints at most 12 Nm each).
  double force_N = 150.0;
  double torque_Nm = 40.0;
};

// "" if every limit is finite and > 0, else the first offending key.
std::string invalidLimit(const DemonstrationLimits& limits);

// "" if the quantity (a position coordinate, or the norm of a velocity or wrench part) is
// within its limit, else what was found and what is allowed, naming the task key. NaN is
// outside every limit.
std::string positionViolation(double coordinate, const DemonstrationLimits& limits);
std::string speedViolation(const std::array<double, 3>& v, const DemonstrationLimits& limits);
std::string angularSpeedViolation(const std::array<double, 3>& omega, const DemonstrationLimits& limits);
std::string forceViolation(const std::array<double, 6>& wrench, const DemonstrationLimits& limits);
std::string torqueViolation(const std::array<double, 6>& wrench, const DemonstrationLimits& limits);

// Checks every sample (positions, velocities, wrenches); throws std::invalid_argument naming
// the sample (index and time) and the quantity.
void checkLimits(const DemonstrationRecording& recording, const DemonstrationLimits& limits);

}  // namespace tandem::codegen
