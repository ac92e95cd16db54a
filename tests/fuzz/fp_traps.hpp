// Floating-point traps for the fuzz targets: invalid operation, overflow and division by
// zero raise SIGFPE at the instruction that computes them, and libFuzzer reports the input
// with that stack (a NaN or an infinity born inside the code, not passed in).
#pragma once

#include <fenv.h>

namespace tandem::fuzz {

constexpr int kTrapped = FE_INVALID | FE_OVERFLOW | FE_DIVBYZERO;

inline void trapFloatingPointFaults() {
  feclearexcept(FE_ALL_EXCEPT);
  feenableexcept(kTrapped);
}

inline void releaseFloatingPointTraps() { fedisableexcept(kTrapped); }

}  // namespace tandem::fuzz
