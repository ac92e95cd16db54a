// The tick's first step: the measurement screened before anything computes on it. NaN/Inf,
// ranges (joint limits + margin, velocity, wrench, obstacle and start/goal coordinates,
// obstacle count and radius) and staleness (the counter must change); each failure is a
// status flag (types.hpp), and any of them gives the safe command (safe_command.hpp).
#pragma once

#include <cstdint>

#include "tandem/controller_params.hpp"
#include "tandem/controller_state.hpp"
#include "tandem/robot_model.hpp"

namespace tandem {
namespace detail {

// The screen's bounds on a finite joint state: q within the joint limits and their margin
// (beyond them is not a place the arm can be), |qdot| within velocity_factor * qdot_max.
template <int N>
bool positionWithinBounds(const ControllerParams<N>& p, const RobotLimits<N>& limits,
                          const JointVector<N>& q) {
  const double margin = p.input.joint_margin;
  return (q.array() >= limits.q_lower.array() - margin).all() &&
         (q.array() <= limits.q_upper.array() + margin).all();
}

template <int N>
bool velocityWithinBounds(const ControllerParams<N>& p, const RobotLimits<N>& limits,
                          const JointVector<N>& qdot) {
  return (qdot.cwiseAbs().array() <= p.input.velocity_factor * limits.qdot_max.array()).all();
}

template <int N>
std::uint32_t measurementFaults(const ControllerParams<N>& p, const RobotLimits<N>& limits,
                                const Measurement<N>& m, const ControllerState<N>& s) {
  std::uint32_t status = 0;
  if (s.have_counter && m.counter == s.last_counter) status |= kStatusInputStale;
  bool finite = allFinite(m.q) && allFinite(m.qdot) && allFinite(m.w_est) && allFinite(m.w_s);
  const bool count_ok = m.obstacle_count >= 0 && m.obstacle_count <= kMaxObstacles;
  if (!count_ok) status |= kStatusInputOutOfRange;
  const int obstacles = count_ok ? m.obstacle_count : 0;
  for (int k = 0; k < obstacles; ++k) {
    finite = finite && allFinite(m.obstacles[k].center) && isFinite(m.obstacles[k].radius);
  }
  if (m.has_start_goal) finite = finite && allFinite(m.x_start) && allFinite(m.x_goal);
  if (!finite) return status | kStatusInputNonFinite;
  // Compared only once finite: an ordered comparison with a NaN raises an invalid operation.
  const double pmax = p.input.position_max;
  bool in_range = positionWithinBounds(p, limits, m.q) && velocityWithinBounds(p, limits, m.qdot) &&
                  m.w_est.cwiseAbs().maxCoeff() <= p.input.wrench_max &&
                  m.w_s.cwiseAbs().maxCoeff() <= p.input.wrench_max;
  for (int k = 0; k < obstacles; ++k) {
    const Obstacle& o = m.obstacles[k];
    in_range = in_range && o.radius >= 0.0 && o.center.cwiseAbs().maxCoeff() <= pmax;
  }
  if (m.has_start_goal) {
    in_range = in_range && m.x_start.cwiseAbs().maxCoeff() <= pmax && m.x_goal.cwiseAbs().maxCoeff() <= pmax;
  }
  if (!in_range) status |= kStatusInputOutOfRange;
  return status;
}

// The faults of m (0: none), and its counter recorded: the next measurement's must differ.
template <int N>
std::uint32_t screenMeasurement(const ControllerParams<N>& p, const RobotLimits<N>& limits,
                                const Measurement<N>& m, ControllerState<N>& s) {
  const std::uint32_t faults = measurementFaults(p, limits, m, s);
  s.last_counter = m.counter;
  s.have_counter = true;
  return faults;
}

}  // namespace detail
}  // namespace tandem
