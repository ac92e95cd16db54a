// The torque limits every command goes out through: |tau| <= tau_max, then
// |tau - tau_previous| <= dt dtau_max against the last command.
#pragma once

#include <cstdint>

#include "tandem/robot_model.hpp"
#include "tandem/types.hpp"

namespace tandem {
namespace detail {

// Torque and torque-rate limits; sets the status flags of what was clipped.
template <int N>
JointVector<N> limitTorque(const RobotLimits<N>& limits, double dt, const JointVector<N>& tau,
                           const JointVector<N>& previous, std::uint32_t& status) {
  JointVector<N> out = tau.cwiseMax(-limits.tau_max).cwiseMin(limits.tau_max);
  if ((out.array() != tau.array()).any()) status |= kStatusTorqueLimited;
  const JointVector<N> step = dt * limits.dtau_max;
  JointVector<N> limited = out.cwiseMax(previous - step).cwiseMin(previous + step);
  if ((limited.array() != out.array()).any()) status |= kStatusRateLimited;
  return limited;
}

}  // namespace detail
}  // namespace tandem
