// Rounding bounds proven or derived, not tuned: each says where it comes from.
#pragma once

namespace tandem::verification {

// The largest rounding error of one tank step (stepTank's candidate and kept energies) over
// the validated ranges, 2^-44 J (5.7e-14 J): Gappa proves it
// (verification/proofs/tank_step_rounding.g, CTest verification.proof.tank-step-rounding)
// and cannot prove 2^-45 (verification.proof.tank-step-rounding-not-halved).
constexpr double kTankStepRounding = 0x1p-44;

// The unit roundoff of binary64 (round to nearest, types.hpp pins it).
constexpr double kUnitRoundoff = 0x1p-53;

// The physical port's per-interval floor (storage_account.hpp): what rounding alone can put
// between the storage's change and the supply when both balance exactly, for storages and
// supplies of magnitude `magnitude` (the sum of |T|, |U|, |psi|, |S| and the gravity
// potential |P| at both ends). Each of T = 1/2 qdot^T M qdot (N^2 + N products and sums,
// N <= 7), U (spatial_spring.hpp: under 20 operations), psi (one rounding per booking,
// bookWork, and P's difference), their sums and the check's differences is a chain of fewer
// than 64 roundings, each at most u of a partial result no larger than `magnitude`, so the
// floor is gamma_64 magnitude (Higham, "Accuracy and Stability of Numerical Algorithms",
// 2nd ed., Lemma 3.1: gamma_n = n u / (1 - n u)).
constexpr double kStorageRoundings = 64.0;
inline double storageRoundingFloor(double magnitude) {
  const double nu = kStorageRoundings * kUnitRoundoff;
  return nu / (1.0 - nu) * magnitude;
}

}  // namespace tandem::verification
