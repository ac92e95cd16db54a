// The floating-point traps' own check (fp_traps.hpp): a "tick" that computes the exception
// named, once under TrappedController (must be reported: the run, the exception, where, exit
// 3) and once without (must not trap: the traps are on around the tick only).
// Usage: tandem-fp-trap-probe invalid|overflow|divide trapped|untrapped
#include <cstdio>
#include <cstring>

#include "tandem/verification/fp_traps.hpp"

namespace {

struct Faulting {
  const char* what;
  volatile double zero = 0.0, huge = 1e308;
  template <class M, class C>
  void exchange(const M&, C& out) {
    if (std::strcmp(what, "invalid") == 0) out = zero / zero;
    if (std::strcmp(what, "overflow") == 0) out = huge * huge;
    if (std::strcmp(what, "divide") == 0) out = 1.0 / zero;
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: tandem-fp-trap-probe invalid|overflow|divide trapped|untrapped\n");
    return 2;
  }
  using namespace tandem::verification;
  installTrapReport();
  setTrapRun(7);
  Faulting controller{argv[1]};
  double out = 0.0;
  if (std::strcmp(argv[2], "trapped") == 0) {
    TrappedController<Faulting> trapped{controller};
    trapped.exchange(0, out);
  } else {
    controller.exchange(0, out);
  }
  std::printf("no trap (result %g)\n", out);
  return 0;
}
