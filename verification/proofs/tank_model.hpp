// The tank's terms for the proofs: the core's kernels themselves (tank_step.hpp,
// held_work.hpp, energy_tank.hpp's latch) instantiated on z3's binary64 terms, the negative
// control the tank step's sampled-continuous rule. Nothing here models the code by hand.
#pragma once

#include "fp_model.hpp"
#include "tandem/held_work.hpp"
#include "tandem/tank_step.hpp"

namespace tandem::proofs {

struct TankTerms {
  z3::expr psi_low, psi_high, psi, dt, power_in, power_u;
};

// psi_k+1 of stepTank: the core's own kernel (tank_step.hpp) on z3's binary64 terms.
// `mutation` (--mutation): the kernel with one of its planted defects (tank_step.hpp: 1, 2;
// held_work.hpp: 3).
inline int& tankMutation() {
  static int mutation = 0;
  return mutation;
}
inline z3::expr tankNext(const FpModel& m, const TankTerms& t, TankRule rule = TankRule::kDiscrete) {
  switch (tankMutation()) {
    case 1:
      return tankStep<1>(m, rule, t.psi_low, t.psi_high, t.psi, t.dt, t.power_in, t.power_u).psi_next;
    case 2:
      return tankStep<2>(m, rule, t.psi_low, t.psi_high, t.psi, t.dt, t.power_in, t.power_u).psi_next;
    default:
      return tankStep(m, rule, t.psi_low, t.psi_high, t.psi, t.dt, t.power_in, t.power_u).psi_next;
  }
}
inline z3::expr discreteTankNext(const FpModel& m, const TankTerms& t) { return tankNext(m, t); }

// payWork (tank_books.hpp) on the tank after its step: the core's payWorkStep.
inline z3::expr payWorkNext(const FpModel& m, const TankTerms& t, const z3::expr& power) {
  return payWorkStep(m, TankRule::kDiscrete, t.psi_low, t.psi_high, t.psi, t.dt, power).psi_next;
}

// admitsUnder (held_work.hpp), the tick's admission, with the planted defect 3 under
// --mutation 3.
inline z3::expr heldAdmits(const FpModel& m, const z3::expr& psi_low, const z3::expr& psi,
                           const z3::expr& reserve, TankRule rule = TankRule::kDiscrete) {
  return tankMutation() == 3 ? admitsUnder<3>(m, rule, psi_low, psi, reserve)
                             : admitsUnder(m, rule, psi_low, psi, reserve);
}

// The continuous rule sampled (zeta = 1 iff psi_k >= psi_low): the kernel's negative-control
// branch, TankRule::kSampledContinuous.
inline z3::expr continuousRuleTankNext(const FpModel& m, const TankTerms& t) {
  return tankNext(m, t, TankRule::kSampledContinuous);
}

// What parameter validation admits (energy_tank.cpp, controller_params.cpp) and the
// invariant psi in [psi_low, psi_high] (true at psi(0) by validation of psi_initial).
inline z3::expr admittedTank(const FpModel& m, const TankTerms& t) {
  return m.finite(t.psi_low) && t.psi_low > m.val(0.0) && m.finite(t.psi_high) && t.psi_high > t.psi_low &&
         t.dt > m.val(0.0) && t.dt <= m.val(0.1) && t.psi >= t.psi_low && t.psi <= t.psi_high;
}

// The inflow edot^T Dbar edot - phi edot^T w_ref is >= 0 or NaN (proof tank-inflow-sign).
inline z3::expr nonNegativeOrNan(const FpModel& m, const z3::expr& x) { return x >= m.val(0.0) || m.nan(x); }

}  // namespace tandem::proofs
