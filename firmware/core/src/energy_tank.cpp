#include "tandem/energy_tank.hpp"

#include "tandem/tank_step.hpp"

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
  if (p.booking != TankBooking::kHeldWork) {
    return fail("tank.booking",
                "only the held command's work may run a robot (sampled power is a negative control)");
  }
  return Validation{};
}

TankStep stepTank(const TankParams& p, double psi, double dt, double power_in, double power_u) {
  const TankStepOf<double> t =
      tankStep(DoubleArithmetic{}, p.rule, p.psi_low, p.psi_high, psi, dt, power_in, power_u);
  TankStep step;
  step.zeta = t.zeta;
  step.gamma = t.gamma;
  step.psi_next = t.psi_next;
  step.discarded = t.discarded;
  return step;
}

}  // namespace tandem
