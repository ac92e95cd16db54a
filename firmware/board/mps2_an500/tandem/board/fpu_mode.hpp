// The floating-point mode the board computes in: round to nearest and no flush-to-zero, the
// IEEE 754 default the host's core computes in (so that the board's commands equal the
// host's bit for bit), in the main program (FPSCR) and in handlers (FPDSCR, the mode an
// exception entry loads into FPSCR).
#pragma once

#include <cstdint>

namespace tandem::board {

// FPSCR's (and FPDSCR's) rounding-mode field (bits 23:22, 0: to nearest) and flush-to-zero
// bit (24).
constexpr std::uint32_t kFpuModeMask = (3u << 22) | (1u << 24);
constexpr int kFpuModeExitCode = 4;

std::uint32_t readFpscr();
void writeFpscr(std::uint32_t value);

// Unless both registers are in that mode: the register and its value on the console, then
// QEMU exits with kFpuModeExitCode (on a board: the image does not start).
void checkFpuMode();

}  // namespace tandem::board
