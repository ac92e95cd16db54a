// The firmware image: the link server on UART0, one controller tick per measurement frame.
// Settings from QEMU's semihosting command line (`-semihosting-config arg=...`), each
// `key=value`: watchdog_ms (default TANDEM_WATCHDOG_MS), byte_timeout_ms (default 5).
#include <cstdint>

#include "Fr3_dynamics.hpp"
#include TANDEM_TASK_HEADER
#include "clock.hpp"
#include "fr3_setup.hpp"
#include "link_server.hpp"
#include "semihosting.hpp"
#include "uart.hpp"

namespace {

using namespace tandem;
namespace task = tasks::TANDEM_TASK_NAME;

struct Mps2Board {
  static void send(const std::uint8_t* data, std::size_t size) { board::uartWrite(data, size); }
  static std::uint32_t counts() { return board::timerCounts(); }
  static std::uint32_t lock() { return board::disableInterrupts(); }
  static void unlock(std::uint32_t mask) { board::restoreInterrupts(mask); }
};

const robots::Fr3 robot;
ControllerParams<7> params;
ControllerState<7> state;
link::LinkServer<robots::Fr3, Mps2Board> server(robot, params, task::demonstration, state);

}  // namespace

extern "C" int firmware_main() {
  link::LinkConfig config;
  config.watchdog_ms = TANDEM_WATCHDOG_MS;
  board::semihostingSetting("watchdog_ms", config.watchdog_ms);
  board::semihostingSetting("byte_timeout_ms", config.byte_timeout_ms);
  if (!firmware::initializeForFr3(&task::applyParams<7>, task::demonstration, task::placement(), params,
                                  state)
           .ok()) {
    board::semihostingWrite("tandem: controller parameters rejected\n");
    return 2;
  }
  server.configure(config);
  board::uartInit();
  board::clockInit();
  board::semihostingWrite("tandem: ready\n");
  for (;;) {
    std::uint8_t byte;
    while (board::uartRead(byte)) server.receive(byte, board::milliseconds());
    server.idle(board::milliseconds());
    // Sleep until a byte or the next millisecond; an interrupt that arrives between the
    // check and WFI still wakes it (WFI returns on a pending interrupt).
    const std::uint32_t mask = board::disableInterrupts();
    if (!board::uartRead(byte))
      board::waitForInterrupt();
    else
      server.receive(byte, board::milliseconds());
    board::restoreInterrupts(mask);
  }
}
