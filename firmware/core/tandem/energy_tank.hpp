// The energy tank of eqs (25)-(27), in discrete time.
//
// The state is the tank energy psi = s^2 / 2 (no division by s). Per tick of length dt:
//   gamma = 1 iff psi_k <= psi_high                                          eq (26)
//   candidate = psi_k + dt (gamma P_in - P_u)                                eq (25)
//   zeta  = 1 iff candidate >= psi_low (else the bracket of eq 22 is off)    eq (27)
//   psi_k+1 = min(psi_high, psi_k + dt (gamma P_in - zeta P_u))
// with P_in = edot^T Dbar edot - phi edot^T w_ref >= 0 (dissipation flowing in) and P_u the
// power edot^T (bracket of eq 22) drawn by the non-passive terms. Deciding zeta on the
// same floating-point expression that becomes psi_k+1 keeps psi >= psi_low exactly, every
// tick; the min() discards (dissipates) energy above psi_high, which passivity allows.
#pragma once

#include "tandem/check.hpp"

namespace tandem {

// How zeta is decided. Only kDiscrete may run a robot (validate() rejects the others): they
// are the negative controls of the passivity suite (verification/), which must fail it.
enum class TankRule {
  kDiscrete,           // zeta on the candidate psi_k+1 (above): psi_low <= psi always
  kSampledContinuous,  // zeta = 1 iff psi_k >= psi_low: eq (27) sampled, psi may undershoot
  kDisabled,           // zeta = 1 always: the tank only keeps account
};

struct TankParams {
  double psi_low = 10.0;      // lower threshold of eq (27) (J), > 0
  double psi_high = 100.0;    // upper threshold of eq (26) (J), > psi_low
  double psi_initial = 50.0;  // psi(0) (J), in [psi_low, psi_high]
  TankRule rule = TankRule::kDiscrete;
};

Check validate(const TankParams& p);

struct TankStep {
  double zeta = 0.0;      // eq (27)
  double gamma = 0.0;     // eq (26)
  double psi_next = 0.0;  // tank energy after the tick
};

TankStep stepTank(const TankParams& p, double psi, double dt, double power_in, double power_u);

}  // namespace tandem
