// The firmware image: the link server on UDP over the LAN9118 Ethernet controller, one
// controller tick per measurement datagram. The board answers ARP for its address and ICMP
// echo, and takes measurements only from the configured host.
// Settings from QEMU's semihosting command line (`-semihosting-config arg=...`), each
// `key=value`: watchdog_ms (default TANDEM_WATCHDOG_MS), ip, host_ip (a.b.c.d; host_ip
// 0.0.0.0 accepts any host), port (defaults TANDEM_BOARD_IP, TANDEM_HOST_IP,
// TANDEM_BOARD_PORT).
#include <cstdint>

#include "Fr3_dynamics.hpp"
#include TANDEM_TASK_HEADER
#include "clock.hpp"
#include "fr3_setup.hpp"
#include "lan9118.hpp"
#include "link_server.hpp"
#include "semihosting.hpp"
#include "tandem/net/udp_endpoint.hpp"

namespace {

using namespace tandem;
namespace task = tasks::TANDEM_TASK_NAME;

net::EndpointConfig networkConfig() {
  net::EndpointConfig c;
  c.local.mac = net::MacAddress{{TANDEM_BOARD_MAC}};
  c.local.ip = TANDEM_BOARD_IP;
  c.local.port = TANDEM_BOARD_PORT;
  c.peer_ip = TANDEM_HOST_IP;
  std::uint32_t port = c.local.port;
  board::semihostingIpv4("ip", c.local.ip);
  board::semihostingIpv4("host_ip", c.peer_ip);
  if (board::semihostingSetting("port", port)) c.local.port = static_cast<std::uint16_t>(port);
  return c;
}

net::UdpEndpoint endpoint(networkConfig());
std::uint8_t tx_frame[net::kMaxFrame];
std::uint32_t link_cost = 0;  // timer counts of the last exchange outside its tick

struct Mps2Board {
  static void send(const std::uint8_t* data, std::size_t size) {
    const std::size_t n = endpoint.wrap(data, size, tx_frame, sizeof tx_frame);
    if (n > 0) board::ethernetSend(tx_frame, n);
  }
  static std::uint32_t counts() { return board::timerCounts(); }
  static std::uint32_t lock() { return board::disableInterrupts(); }
  static void unlock(std::uint32_t mask) { board::restoreInterrupts(mask); }
  static net::NetCounters netCounters() { return {endpoint.counters(), board::ethernetCounters()}; }
  static std::uint32_t linkCost() { return link_cost; }
};

const robots::Fr3 robot;
ControllerParams<7> params;
ControllerState<7> state;
ControllerModel<robots::Fr3> model;
link::LinkServer<robots::Fr3, Mps2Board> server(model, state);

// Every frame waiting in the receive buffers: ARP and echo answered, datagrams to the link.
// An exchange's link cost: the receive interrupt, the endpoint, the parser, the command's
// encoding and its transmission; everything but the tick (reported in the next command).
void serviceNetwork() {
  std::size_t size = 0;
  while (const std::uint8_t* frame = board::ethernetPeek(size)) {
    const std::uint32_t start = board::timerCounts();
    const std::uint32_t ticks = server.ticks();
    switch (endpoint.receive(frame, size)) {
      case net::Received::kReply:
        board::ethernetSend(endpoint.reply(), endpoint.replySize());
        break;
      case net::Received::kDatagram:
        server.receive(endpoint.payload(), endpoint.payloadSize(), board::milliseconds());
        break;
      case net::Received::kNothing:
      case net::Received::kNeighbour:
        break;
    }
    board::ethernetRelease();
    if (server.ticks() != ticks) {
      const std::uint32_t mask = board::disableInterrupts();
      const std::uint32_t interrupt = board::ethernetTakeInterruptCounts();
      board::restoreInterrupts(mask);
      link_cost = board::timerCounts() - start - server.lastTickCost() + interrupt;
    }
  }
}

}  // namespace

extern "C" int firmware_main() {
  link::LinkConfig config;
  config.watchdog_ms = TANDEM_WATCHDOG_MS;
  board::semihostingSetting("watchdog_ms", config.watchdog_ms);
  if (!firmware::initializeForFr3(&task::applyParams<7>, robot, task::demonstration, task::placement(),
                                  params, model, state)
           .ok()) {
    board::semihostingWrite("tandem: controller parameters rejected\n");
    return 2;
  }
  server.configure(config);
  if (!board::ethernetInit(endpoint.local().mac)) {
    board::semihostingWrite("tandem: the LAN9118 Ethernet controller does not answer\n");
    return 4;
  }
  board::clockInit();
  board::semihostingWrite("tandem: ready\n");
  for (;;) {
    serviceNetwork();
    server.idle(board::milliseconds());
    // Sleep until a frame or the next millisecond; an interrupt that arrives between the
    // check and WFI still wakes it (WFI returns on a pending interrupt).
    const std::uint32_t mask = board::disableInterrupts();
    std::size_t size = 0;
    if (board::ethernetPeek(size) == nullptr) board::waitForInterrupt();
    board::restoreInterrupts(mask);
  }
}
