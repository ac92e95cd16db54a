// Rounding bounds proven, not tuned: each is checked by a proof that reads it from here.
// The suite's per-interval floor (storage_check.hpp, CheckTolerance::absolute, 1e-9 J) also
// covers the storage's other roundings (the kinetic energy, U(Kbar), their sums), which are
// not bounded this way yet; this bound is the tank's share of it.
#pragma once

namespace tandem::verification {

// The largest rounding error of one tank step (stepTank's candidate and kept energies) over
// the validated ranges, 2^-44 J (5.7e-14 J): Gappa proves it
// (verification/proofs/tank_step_rounding.g, CTest verification.proof.tank-step-rounding)
// and cannot prove 2^-45 (verification.proof.tank-step-rounding-not-halved).
constexpr double kTankStepRounding = 0x1p-44;

}  // namespace tandem::verification
