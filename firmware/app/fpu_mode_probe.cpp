// Links like the image and leaves the FPU's mode as the settings say, then checks it as the
// image's reset does: toolchain/firmware.sh expects `flush_to_zero=1` and `rounding=1..3`
// to stop it with the FPU-mode exit code (the negative test of the board's mode check), and
// no setting to pass.
#include "tandem/board/fpu_mode.hpp"
#include "tandem/board/semihosting.hpp"

extern "C" int firmware_main() {
  using namespace tandem::board;
  std::uint32_t flush_to_zero = 0, rounding = 0;
  semihostingSetting("flush_to_zero", flush_to_zero);
  semihostingSetting("rounding", rounding);
  std::uint32_t fpscr = readFpscr() & ~kFpuModeMask;
  fpscr |= (rounding & 3u) << 22 | (flush_to_zero != 0 ? 1u << 24 : 0u);
  writeFpscr(fpscr);
  checkFpuMode();
  semihostingWrite("fpu mode probe: round to nearest, no flush-to-zero\n");
  return 0;
}
