#include "tandem/energy_tank.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tandem {

Validation validate(const TankParams& p) {
  if (!std::isfinite(p.psi_low) || !(p.psi_low > 0.0)) {
    return fail("tank.psi_low", "must be finite and > 0 (s(0) > 0)");
  }
  if (!std::isfinite(p.psi_high) || !(p.psi_high > p.psi_low)) {
    return fail("tank.psi_high", "must be finite and > psi_low");
  }
  if (!(p.psi_initial >= p.psi_low && p.psi_initial <= p.psi_high)) {
    return fail("tank.psi_initial", "must be in [psi_low, psi_high]");
  }
  if (!(p.psi_resume > p.psi_low && p.psi_resume <= p.psi_high)) {
    return fail("tank.psi_resume", "must be in (psi_low, psi_high]");
  }
  if (p.port != TankPort::kPhysical && p.port != TankPort::kError) {
    return fail("tank.port", "must be physical or error");
  }
  if (p.rule != TankRule::kDiscrete) {
    return fail("tank.rule", "only the discrete rule may run a robot (the others are negative controls)");
  }
  return Validation{};
}

TankStep stepTank(const TankParams& p, double psi, double dt, double power_in, double power_u) {
  TankStep step;
  if (!std::isfinite(psi) || !std::isfinite(power_in) || !std::isfinite(power_u)) {
    // NaN or +-Inf: the tank cannot know what it holds (a +Inf inflow would fill it). The
    // step says so with a NaN psi and zeta = 0; the tick's finiteness check faults on it.
    step.zeta = 0.0;
    step.psi_next = std::numeric_limits<double>::quiet_NaN();
    return step;
  }
  step.gamma = psi <= p.psi_high ? 1.0 : 0.0;  // eq (26)
  const double inflow = dt * (step.gamma * power_in);
  const double candidate = psi + (inflow - dt * power_u);
  step.zeta = candidate >= p.psi_low ? 1.0 : 0.0;  // eq (27), discrete
  if (p.rule == TankRule::kSampledContinuous) step.zeta = psi >= p.psi_low ? 1.0 : 0.0;
  if (p.rule == TankRule::kDisabled) step.zeta = 1.0;
  const double next = step.zeta == 1.0 ? candidate : psi + inflow;
  // Not std::min, which turns a NaN into psi_high (a full tank): a NaN psi or inflow stays
  // NaN with zeta = 0, and the tick's finiteness check makes it a fault.
  step.psi_next = next > p.psi_high ? p.psi_high : next;
  step.discarded = (next - step.psi_next) + (dt * power_in - inflow);
  return step;
}

}  // namespace tandem
