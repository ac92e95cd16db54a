#include "tandem/board/lan9118.hpp"

#include "tandem/board/clock.hpp"

namespace tandem::board {
namespace {

// System control and status registers (offsets from 0xA0000000; SMSC LAN9118 data sheet).
struct Lan9118 {
  volatile std::uint32_t rx_data[8];  // 0x00 receive data FIFO port
  volatile std::uint32_t tx_data[8];  // 0x20 transmit data FIFO port
  volatile std::uint32_t rx_status;   // 0x40 receive status FIFO (pop)
  volatile std::uint32_t rx_status_peek;
  volatile std::uint32_t tx_status;  // 0x48 transmit status FIFO (pop)
  volatile std::uint32_t tx_status_peek;
  volatile std::uint32_t id_rev;   // 0x50
  volatile std::uint32_t irq_cfg;  // 0x54
  volatile std::uint32_t int_sts;  // 0x58 write 1 to clear
  volatile std::uint32_t int_en;   // 0x5C
  volatile std::uint32_t reserved0;
  volatile std::uint32_t byte_test;    // 0x64 reads 0x87654321
  volatile std::uint32_t fifo_int;     // 0x68
  volatile std::uint32_t rx_cfg;       // 0x6C
  volatile std::uint32_t tx_cfg;       // 0x70
  volatile std::uint32_t hw_cfg;       // 0x74
  volatile std::uint32_t rx_dp_ctrl;   // 0x78
  volatile std::uint32_t rx_fifo_inf;  // 0x7C bits 23:16 status words used
  volatile std::uint32_t tx_fifo_inf;  // 0x80 bits 15:0 data bytes free, 23:16 status used
  volatile std::uint32_t pmt_ctrl;     // 0x84 bit 0 ready
  volatile std::uint32_t gpio_cfg;
  volatile std::uint32_t gpt_cfg;
  volatile std::uint32_t gpt_cnt;
  volatile std::uint32_t reserved1;
  volatile std::uint32_t word_swap;
  volatile std::uint32_t free_run;
  volatile std::uint32_t rx_drop;
  volatile std::uint32_t mac_csr_cmd;   // 0xA4 bit 31 busy, bit 30 read, bits 7:0 register
  volatile std::uint32_t mac_csr_data;  // 0xA8
};
static_assert(sizeof(Lan9118) == 0xAC, "register layout");
Lan9118& chip() { return *reinterpret_cast<Lan9118*>(0xA0000000u); }
volatile std::uint32_t* const kNvicIser = reinterpret_cast<volatile std::uint32_t*>(0xE000E100u);
volatile std::uint32_t* const kNvicIspr = reinterpret_cast<volatile std::uint32_t*>(0xE000E200u);
constexpr int kEthernetIrq = 13;

constexpr std::uint32_t kIntRxStatusLevel = 1u << 3;  // RSFL
constexpr std::uint32_t kIrqEnable = 1u << 8, kIrqActiveHigh = 1u << 4, kIrqPushPull = 1u << 0;
constexpr std::uint32_t kMacCr = 1, kMacAddrH = 2, kMacAddrL = 3, kMacMiiAcc = 6, kMacMiiData = 7;
constexpr std::uint32_t kMacTxEnable = 1u << 3, kMacRxEnable = 1u << 2, kMacFullDuplex = 1u << 20;
constexpr std::uint32_t kTxOn = 1u << 1;
constexpr std::uint32_t kErrorSummary = 1u << 15;
constexpr std::uint32_t kTxFirst = 1u << 13, kTxLast = 1u << 12;
// Every wait on the chip is bounded in time: a register access by 100 us, the soft reset by
// 100 ms (the chip's data sheet allows it far less). The PHY's link status, a slow MII read,
// is read at most every 100 ms.
constexpr std::uint32_t kAccessWait = kSystemClockHz / 10000;
constexpr std::uint32_t kResetWait = kSystemClockHz / 10;
constexpr std::uint32_t kPhyStatusPeriodMs = 100;
constexpr int kTxStatusWords = 32;  // the transmit status FIFO's depth (statuses collected per send)

// Receive buffers: the interrupt fills them in order, the main loop empties them.
constexpr std::uint32_t kSlots = 8;  // a power of two
constexpr std::size_t kSlotSize = 1536;
alignas(4) std::uint8_t g_slots[kSlots][kSlotSize];
std::uint16_t g_sizes[kSlots];
std::uint32_t g_arrivals[kSlots];   // timer counts when the interrupt took each frame
volatile std::uint32_t g_head = 0;  // written by the interrupt
volatile std::uint32_t g_tail = 0;  // written by the main loop
net::NicCounters g_counters;
volatile std::uint32_t g_interrupt_counts = 0;
bool g_have_phy_status = false;
std::uint32_t g_phy_status_ms = 0;

// Polls `done` until it holds or `counts` timer counts passed.
template <class Done>
bool waitFor(std::uint32_t counts, Done done) {
  const std::uint32_t start = timerCounts();
  do {
    if (done()) return true;
  } while (timerCounts() - start < counts);
  return done();
}
bool macWait() {
  return waitFor(kAccessWait, [] { return (chip().mac_csr_cmd & (1u << 31)) == 0; });
}
bool macWrite(std::uint32_t reg, std::uint32_t value) {
  if (!macWait()) return false;
  chip().mac_csr_data = value;
  chip().mac_csr_cmd = (1u << 31) | reg;
  return macWait();
}
bool macRead(std::uint32_t reg, std::uint32_t& value) {
  if (!macWait()) return false;
  chip().mac_csr_cmd = (1u << 31) | (1u << 30) | reg;
  if (!macWait()) return false;
  value = chip().mac_csr_data;
  return true;
}
// Reads PHY register `reg` of the internal PHY (address 1) through the MII.
bool phyRead(std::uint32_t reg, std::uint32_t& value) {
  if (!macWrite(kMacMiiAcc, (1u << 11) | (reg << 6) | 1u)) return false;
  bool failed = false;
  const bool done = waitFor(kAccessWait, [&failed] {
    std::uint32_t access = 0;
    failed = failed || !macRead(kMacMiiAcc, access);
    return failed || (access & 1u) == 0;
  });
  return done && !failed && macRead(kMacMiiData, value);
}

}  // namespace

bool ethernetInit(const net::MacAddress& mac) {
  if (chip().byte_test != 0x87654321u) return false;
  chip().hw_cfg = 1u;  // soft reset
  if (!waitFor(kResetWait, [] { return (chip().hw_cfg & 1u) == 0 && (chip().pmt_ctrl & 1u) != 0; }))
    return false;
  const std::uint8_t* m = mac.bytes;
  if (!macWrite(kMacAddrL, static_cast<std::uint32_t>(m[0] | m[1] << 8 | m[2] << 16 | m[3] << 24)) ||
      !macWrite(kMacAddrH, static_cast<std::uint32_t>(m[4] | m[5] << 8)) ||
      !macWrite(kMacCr, kMacTxEnable | kMacRxEnable | kMacFullDuplex))  // not promiscuous
    return false;
  chip().tx_cfg = kTxOn;
  chip().rx_cfg = 0;              // no offset, no end padding
  chip().fifo_int = 0x48000000u;  // interrupt at one receive status
  chip().int_sts = 0xFFFFFFFFu;
  chip().int_en = kIntRxStatusLevel;
  chip().irq_cfg = kIrqEnable | kIrqActiveHigh | kIrqPushPull;
  kNvicIser[0] = 1u << kEthernetIrq;
  return true;
}

const std::uint8_t* ethernetPeek(std::size_t& size, std::uint32_t& arrival) {
  const std::uint32_t tail = g_tail;
  if (tail == g_head) return nullptr;
  __asm volatile("dmb" ::: "memory");
  size = g_sizes[tail % kSlots];
  arrival = g_arrivals[tail % kSlots];
  return g_slots[tail % kSlots];
}

void ethernetRelease() {
  __asm volatile("dmb" ::: "memory");
  g_tail = g_tail + 1;
  // A buffer is free again: let the interrupt move what waits in the chip's FIFO.
  if ((chip().int_en & kIntRxStatusLevel) == 0) {
    chip().int_en = kIntRxStatusLevel;
    kNvicIspr[0] = 1u << kEthernetIrq;
  }
}

bool ethernetSend(const std::uint8_t* frame, std::size_t size) {
  for (int i = 0; i < kTxStatusWords && ((chip().tx_fifo_inf >> 16) & 0xFFu) != 0; ++i) {  // collect statuses
    if ((chip().tx_status & kErrorSummary) != 0) ++g_counters.tx_dropped;
  }
  const std::uint32_t words = static_cast<std::uint32_t>((size + 3) / 4);
  if (size < net::kEthernetHeader || size > net::kMaxFrame ||
      (chip().tx_fifo_inf & 0xFFFFu) < 4 * words + 8) {
    ++g_counters.tx_dropped;
    return false;
  }
  chip().tx_data[0] = kTxFirst | kTxLast | static_cast<std::uint32_t>(size);  // command A
  chip().tx_data[0] =
      (static_cast<std::uint32_t>(g_counters.tx_frames) << 16) | static_cast<std::uint32_t>(size);  // B
  const std::uint32_t whole = static_cast<std::uint32_t>(size / 4);
  for (std::uint32_t w = 0; w < whole; ++w) {
    const std::uint8_t* b = frame + 4 * w;
    chip().tx_data[0] = static_cast<std::uint32_t>(b[0] | b[1] << 8 | b[2] << 16 | b[3] << 24);
  }
  if (whole < words) {  // the last 1-3 bytes
    std::uint32_t v = 0;
    for (std::size_t i = 4 * whole; i < size; ++i) v |= static_cast<std::uint32_t>(frame[i]) << (8 * (i % 4));
    chip().tx_data[0] = v;
  }
  ++g_counters.tx_frames;
  return true;
}

std::uint32_t ethernetTakeInterruptCounts() {
  const std::uint32_t counts = g_interrupt_counts;
  g_interrupt_counts = 0;
  return counts;
}

net::NicCounters ethernetCounters() {
  g_counters.rx_dropped += chip().rx_drop;  // clears on read
  const std::uint32_t now = milliseconds();
  if (!g_have_phy_status || now - g_phy_status_ms >= kPhyStatusPeriodMs) {
    std::uint32_t status = 0;
    g_counters.link_up = phyRead(1, status) && (status & (1u << 2)) != 0 ? 1u : 0u;
    g_have_phy_status = true;
    g_phy_status_ms = now;
  }
  return g_counters;
}

}  // namespace tandem::board

// Moves received frames from the chip's FIFO into the buffers: each status word gives one
// frame's length (its FCS included). A frame with an error or too long for a buffer is read
// out and dropped. When every buffer is full the rest waits in the chip's FIFO (about 10 KB)
// with the interrupt masked until ethernetRelease(); only a full chip FIFO loses frames.
namespace {
void drainReceiveFifo() {
  using namespace tandem::board;
  chip().int_sts = kIntRxStatusLevel;  // first: a frame arriving while draining raises it again
  while (((chip().rx_fifo_inf >> 16) & 0xFFu) != 0) {
    const std::uint32_t head = g_head;
    if (head - g_tail >= kSlots) {
      chip().int_en = 0;
      return;
    }
    const std::uint32_t status = chip().rx_status;
    const std::size_t length = (status >> 16) & 0x3FFFu;
    const std::size_t words = (length + 3) / 4;
    if ((status & kErrorSummary) != 0 || length < 4 || length > kSlotSize) {
      for (std::size_t w = 0; w < words; ++w) (void)chip().rx_data[0];
      ++g_counters.rx_errors;
      continue;
    }
    std::uint8_t* slot = g_slots[head % kSlots];
    for (std::size_t w = 0; w < words; ++w) {
      const std::uint32_t v = chip().rx_data[0];
      for (std::size_t b = 0; b < 4; ++b) slot[4 * w + b] = static_cast<std::uint8_t>(v >> (8 * b));
    }
    g_sizes[head % kSlots] = static_cast<std::uint16_t>(length - 4);
    g_arrivals[head % kSlots] = timerCounts();
    ++g_counters.rx_frames;
    __asm volatile("dmb" ::: "memory");
    g_head = head + 1;
  }
}
}  // namespace

extern "C" void Ethernet_Handler() {
  const std::uint32_t start = tandem::board::timerCounts();
  drainReceiveFifo();
  using tandem::board::g_interrupt_counts;
  g_interrupt_counts = g_interrupt_counts + (tandem::board::timerCounts() - start);
}
