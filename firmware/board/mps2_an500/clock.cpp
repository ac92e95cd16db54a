#include "tandem/board/clock.hpp"

namespace tandem::board {
namespace {

struct SysTick {               // ARMv7-M system timer
  volatile std::uint32_t csr;  // bit 0 enable, bit 1 interrupt, bit 2 processor clock
  volatile std::uint32_t rvr;
  volatile std::uint32_t cvr;
};
struct CmsdkTimer {             // ARM CMSDK APB timer: counts down from `reload`
  volatile std::uint32_t ctrl;  // bit 0 enable
  volatile std::uint32_t value;
  volatile std::uint32_t reload;
  volatile std::uint32_t intstatus;
};

SysTick& systick() { return *reinterpret_cast<SysTick*>(0xE000E010u); }
CmsdkTimer& timer0() { return *reinterpret_cast<CmsdkTimer*>(0x40000000u); }

volatile std::uint32_t g_milliseconds = 0;

}  // namespace

void clockInit() {
  systick().rvr = kSystemClockHz / 1000 - 1;
  systick().cvr = 0;
  systick().csr = 0x7;
  timer0().reload = 0xFFFFFFFFu;
  timer0().value = 0xFFFFFFFFu;
  timer0().ctrl = 0x1;
}

std::uint32_t milliseconds() { return g_milliseconds; }
std::uint32_t timerCounts() { return 0xFFFFFFFFu - timer0().value; }

}  // namespace tandem::board

extern "C" void SysTick_Handler() { tandem::board::g_milliseconds = tandem::board::g_milliseconds + 1; }
