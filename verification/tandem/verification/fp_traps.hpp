// Floating-point traps around the tick (tandem-verify --fp-traps): an invalid operation, an
// overflow or a division by zero inside the tick raises SIGFPE at the instruction that
// computes it, and the report names the run, the exception and that instruction (function
// and offset in the executable, for addr2line or gdb). The plants compute with the traps
// off: CVODE's trial steps may overflow and recover, Simbody's may too.
#pragma once

#include <fenv.h>

namespace tandem::verification {

constexpr int kTrappedExceptions = FE_INVALID | FE_OVERFLOW | FE_DIVBYZERO;

// Installs the SIGFPE report (once, before the first run); `reproduce` is printed after it.
void installTrapReport();
// The run the report names.
void setTrapRun(long index);

// A controller (plants::InProcessController) whose exchange runs with the traps on.
template <class Controller>
struct TrappedController {
  Controller& inner;
  template <class M, class C>
  void exchange(const M& m, C& cmd) {
    feclearexcept(FE_ALL_EXCEPT);
    feenableexcept(kTrappedExceptions);
    inner.exchange(m, cmd);
    fedisableexcept(kTrappedExceptions);
  }
};

}  // namespace tandem::verification
