// Time on the mps2-an500 (25 MHz system clock):
// - SysTick interrupts every millisecond and counts milliseconds (the watchdog's time base);
// - the CMSDK APB TIMER0 runs free at 25 MHz and measures the cost of a tick. Under QEMU
//   with `-icount shift=7` one instruction takes 128 ns of virtual time = 3.2 timer counts,
//   so counts / 3.2 rounded is the exact number of executed instructions.
#pragma once

#include <cstdint>

namespace tandem::board {

constexpr std::uint32_t kSystemClockHz = 25000000;

void clockInit();              // SysTick at 1 kHz and TIMER0 free-running
std::uint32_t milliseconds();  // since clockInit(); wraps after 49 days
std::uint32_t timerCounts();   // TIMER0, counting up (wraps every 171 s)

// Masks interrupts (the tick runs unpreempted, as in a real-time interrupt); returns the
// previous PRIMASK for restoreInterrupts().
inline std::uint32_t disableInterrupts() {
  std::uint32_t primask;
  __asm volatile("mrs %0, primask\n cpsid i" : "=r"(primask)::"memory");
  return primask;
}
inline void restoreInterrupts(std::uint32_t primask) {
  __asm volatile("msr primask, %0" ::"r"(primask) : "memory");
}
// Sleeps until an interrupt is pending (also with interrupts masked: then it returns
// without taking it, so a check before it cannot miss one).
inline void waitForInterrupt() { __asm volatile("wfi" ::: "memory"); }

}  // namespace tandem::board
