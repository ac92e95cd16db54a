// The tank's terms for the proofs: stepTank is the core's kernel itself (tank_step.hpp)
// instantiated on z3's binary64 terms, the negative control its sampled-continuous rule;
// payWork and the latch are still modelled here by hand (cross-checked against the C++).
#pragma once

#include "fp_model.hpp"
#include "tandem/tank_step.hpp"

namespace tandem::proofs {

struct TankTerms {
  z3::expr psi_low, psi_high, psi, dt, power_in, power_u;
};

// psi_k+1 of stepTank: the core's own kernel (tank_step.hpp) on z3's binary64 terms.
// `mutation` (--mutation): the kernel with one of its planted defects (tank_step.hpp).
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

// payWork (controller.hpp): after the normal mode's or low impedance's tank step, the work
// of the torque limits (or the safe ramp) at `power`: drawn if the tank holds it above
// psi_low, else what it holds (psi ends at psi_low); credited if negative; nothing if zero
// or not finite (nothing booked, all of it flagged).
inline z3::expr payWorkNext(const FpModel& m, const TankTerms& t, const z3::expr& power) {
  const z3::expr zero = m.val(0.0);
  auto step = [&](const z3::expr& in, const z3::expr& u) {
    TankTerms s = t;
    s.power_in = in;
    s.power_u = u;
    return discreteTankNext(m, s);
  };
  const z3::expr gamma = FpModel::select(t.psi <= t.psi_high, m.val(1.0), zero);
  const z3::expr affordable = t.psi + (t.dt * (gamma * zero) - t.dt * power) >= t.psi_low;
  const z3::expr drawn = FpModel::select(affordable, step(zero, power), t.psi_low);
  return FpModel::select(
      m.finite(power),
      FpModel::select(power > zero, drawn, FpModel::select(power < zero, step(-power, zero), t.psi)), t.psi);
}

// lowImpedanceAtStart (energy_tank.hpp).
inline z3::expr lowAtStart(const z3::expr& low, const z3::expr& psi, const z3::expr& psi_resume) {
  return low && !(psi >= psi_resume);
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
