// The discrete tank update of firmware/core/src/energy_tank.cpp (stepTank), as z3 terms,
// and the continuous-time switching rule of eq (27) alone (the negative control).
#pragma once

#include "fp_model.hpp"

namespace tandem::proofs {

struct TankTerms {
  z3::expr psi_low, psi_high, psi, dt, power_in, power_u;
};

// psi_k+1 of stepTank: gamma, the candidate, zeta decided on the candidate, the cap at
// psi_high (a comparison that keeps a NaN, not std::min).
inline z3::expr capAtHigh(const TankTerms& t, const z3::expr& next) {
  return FpModel::select(next > t.psi_high, t.psi_high, next);
}

inline z3::expr discreteTankNext(const FpModel& m, const TankTerms& t) {
  const z3::expr one = m.val(1.0), zero = m.val(0.0);
  const z3::expr gamma = FpModel::select(t.psi <= t.psi_high, one, zero);  // eq (26)
  const z3::expr inflow = t.dt * (gamma * t.power_in);
  const z3::expr candidate = t.psi + (inflow - t.dt * t.power_u);
  const z3::expr zeta = candidate >= t.psi_low;  // eq (27), decided on the candidate
  const z3::expr next = FpModel::select(zeta, candidate, t.psi + inflow);
  return capAtHigh(t, next);
}

// payWork (controller.hpp): after the normal mode's or low impedance's tank step, the work
// of the torque limits (or the safe ramp) at `power`: drawn if the tank holds it above
// psi_low, else what it holds (psi ends at psi_low); credited if negative; nothing if zero
// or NaN.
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
  return FpModel::select(power > zero, drawn, FpModel::select(power < zero, step(-power, zero), t.psi));
}

// lowImpedanceAtStart (energy_tank.hpp).
inline z3::expr lowAtStart(const z3::expr& low, const z3::expr& psi, const z3::expr& psi_resume) {
  return low && !(psi >= psi_resume);
}

// The continuous rule sampled: zeta = 1 iff psi_k >= psi_low, then one Euler step.
inline z3::expr continuousRuleTankNext(const FpModel& m, const TankTerms& t) {
  const z3::expr one = m.val(1.0), zero = m.val(0.0);
  const z3::expr gamma = FpModel::select(t.psi <= t.psi_high, one, zero);
  const z3::expr zeta = FpModel::select(t.psi >= t.psi_low, one, zero);
  const z3::expr next = t.psi + t.dt * (gamma * t.power_in - zeta * t.power_u);
  return capAtHigh(t, next);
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
