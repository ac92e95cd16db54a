#include "tandem/board/fpu_mode.hpp"

#include "tandem/board/semihosting.hpp"

namespace tandem::board {
namespace {
volatile std::uint32_t& fpdscr() { return *reinterpret_cast<volatile std::uint32_t*>(0xE000EF3Cu); }
}  // namespace

std::uint32_t readFpscr() {
  std::uint32_t value = 0;
  __asm volatile("vmrs %0, fpscr" : "=r"(value));
  return value;
}

void writeFpscr(std::uint32_t value) { __asm volatile("vmsr fpscr, %0" ::"r"(value) : "memory"); }

void checkFpuMode() {
  const std::uint32_t main = readFpscr(), handlers = fpdscr();
  if ((main & kFpuModeMask) == 0 && (handlers & kFpuModeMask) == 0) return;
  semihostingWrite(
      "board: the FPU is not in round-to-nearest without flush-to-zero; the commands would "
      "differ from the host's\n");
  semihostingWriteNumber("FPSCR: ", main);
  semihostingWriteNumber("FPDSCR: ", handlers);
  semihostingExit(kFpuModeExitCode);
}

}  // namespace tandem::board
