#include "uart.hpp"

namespace tandem::board {
namespace {

struct CmsdkUart {  // ARM CMSDK APB UART registers
  volatile std::uint32_t data;
  volatile std::uint32_t state;      // bit 0: TX buffer full, bit 1: RX buffer full
  volatile std::uint32_t ctrl;       // bit 0: TX enable, bit 1: RX enable, bit 3: RX interrupt
  volatile std::uint32_t intstatus;  // write 1 to clear; bit 1: RX
  volatile std::uint32_t bauddiv;
};
constexpr std::uint32_t kTxFull = 1u << 0, kRxFull = 1u << 1;
constexpr std::uint32_t kTxEnable = 1u << 0, kRxEnable = 1u << 1, kRxInterrupt = 1u << 3;
constexpr std::uint32_t kRxInterruptStatus = 1u << 1;
constexpr int kUart0RxIrq = 0;

CmsdkUart& uart0() { return *reinterpret_cast<CmsdkUart*>(0x40004000u); }
volatile std::uint32_t* const kNvicIser = reinterpret_cast<volatile std::uint32_t*>(0xE000E100u);

// Single producer (the interrupt), single consumer (the main loop).
constexpr std::uint32_t kRingSize = 1024;  // a power of two
std::uint8_t g_ring[kRingSize];
volatile std::uint32_t g_head = 0;  // written by the interrupt
volatile std::uint32_t g_tail = 0;  // written by the main loop
volatile std::uint32_t g_dropped = 0;

}  // namespace

void uartInit() {
  uart0().bauddiv = 16;  // the smallest divider allowed; QEMU does not throttle
  uart0().ctrl = kTxEnable | kRxEnable | kRxInterrupt;
  kNvicIser[0] = 1u << kUart0RxIrq;
}

bool uartRead(std::uint8_t& byte) {
  const std::uint32_t tail = g_tail;
  if (tail == g_head) return false;
  byte = g_ring[tail % kRingSize];
  __asm volatile("dmb" ::: "memory");
  g_tail = tail + 1;
  return true;
}

void uartWrite(const std::uint8_t* data, std::size_t size) {
  for (std::size_t i = 0; i < size; ++i) {
    while ((uart0().state & kTxFull) != 0) {
    }
    uart0().data = data[i];
  }
}

std::uint32_t uartDropped() { return g_dropped; }

void waitForInterrupt() { __asm volatile("wfi" ::: "memory"); }

}  // namespace tandem::board

extern "C" void Uart0Rx_Handler() {
  using namespace tandem::board;
  uart0().intstatus = kRxInterruptStatus;  // first: a byte arriving while draining raises it again
  while ((uart0().state & kRxFull) != 0) {
    const std::uint8_t byte = static_cast<std::uint8_t>(uart0().data);
    const std::uint32_t head = g_head;
    if (head - g_tail < kRingSize) {
      g_ring[head % kRingSize] = byte;
      __asm volatile("dmb" ::: "memory");
      g_head = head + 1;
    } else {
      g_dropped = g_dropped + 1;
    }
  }
}
