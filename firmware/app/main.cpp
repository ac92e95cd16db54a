// The firmware image: the link server on UDP over the LAN9118 Ethernet controller, one
// controller tick per accepted measurement. The board answers ARP for its address and ICMP
// echo (in the authenticated link at most one echo per 100 ms), and takes datagrams only
// from the configured host.
//
// Settings from QEMU's semihosting command line (`-semihosting-config arg=...`), each
// `key=value`; a numeric setting out of its range (link_settings.hpp) stops the image with
// its name:
//   key_file     the host file holding the link's key (`tandem-key <id> <hex>`, read through
//                semihosting; on a real board, the key sector written at commissioning).
//                Without it a development image uses the test key (test_key.hpp); a
//                release image (TANDEM_RELEASE_IMAGE) refuses to start, and refuses the
//                test key.
//   auth=off     the unauthenticated link (version 2): development images only
//   watchdog_ms, min_tick_us, max_age_us, port, ip, host_ip (a.b.c.d; host_ip 0.0.0.0
//                accepts any host); defaults TANDEM_WATCHDOG_MS, 0, 0 (development) or 500,
//                1000 (release), TANDEM_BOARD_PORT, TANDEM_BOARD_IP, TANDEM_HOST_IP.
// The board's nonces come from 16 bytes of the host's /dev/urandom read at start (a real
// board: its hardware random number generator).
#include <cstdint>
#include <optional>

#include "tandem/robots/Fr3_dynamics.hpp"
#include TANDEM_TASK_HEADER
#include "tandem/app/fr3_setup.hpp"
#include "tandem/app/link_server.hpp"
#include "tandem/app/link_settings.hpp"
#include "tandem/board/clock.hpp"
#include "tandem/board/lan9118.hpp"
#include "tandem/board/semihosting.hpp"
#include "tandem/net/udp_endpoint.hpp"
#include "tandem/protocol/key_text.hpp"
#ifndef TANDEM_RELEASE_IMAGE
#include "tandem/protocol/test_key.hpp"
#endif

namespace {

using namespace tandem;
namespace task = tasks::TANDEM_TASK_NAME;

#ifdef TANDEM_RELEASE_IMAGE
constexpr std::uint32_t kDefaultMinTickUs = 500;
constexpr std::uint32_t kDefaultMaxAgeUs = 1000;
#else
constexpr std::uint32_t kDefaultMinTickUs = 0;
constexpr std::uint32_t kDefaultMaxAgeUs = 0;
#endif
constexpr int kFramesPerPass = 4;  // frames served before the watchdog runs again

// A numeric setting in its range; false (after saying why) if it is out of range.
bool rangedSetting(const link::SettingRange& range, std::uint32_t& value) {
  char text[16];
  if (!board::semihostingText(range.key, text, sizeof text)) return true;  // absent: the default
  if (link::parseSetting(text, range, value)) return true;
  board::semihostingWrite("tandem: setting ");
  board::semihostingWrite(range.key);
  board::semihostingWrite(" out of range ");
  board::semihostingWrite(range.range);
  board::semihostingWrite("\n");
  return false;
}

bool authenticatedSetting() {
  char text[8];
  return !board::semihostingText("auth", text, sizeof text) || !(text[0] == 'o' && text[1] == 'f');
}

net::EndpointConfig networkConfig() {
  net::EndpointConfig c;
  c.local.mac = net::MacAddress{{TANDEM_BOARD_MAC}};
  c.local.ip = TANDEM_BOARD_IP;
  c.local.port = TANDEM_BOARD_PORT;
  c.peer_ip = TANDEM_HOST_IP;
  c.echo_interval_ms = authenticatedSetting() ? 100 : 0;
  board::semihostingIpv4("ip", c.local.ip);
  board::semihostingIpv4("host_ip", c.peer_ip);
  return c;
}

std::optional<net::UdpEndpoint> endpoint;
std::uint8_t tx_frame[net::kMaxFrame];
std::uint32_t link_cost = 0;  // timer counts of the last exchange outside its tick
protocol::SipHashKey nonce_key;
std::uint64_t nonce_count = 0;

struct Mps2Board {
  static bool send(const std::uint8_t* data, std::size_t size) {
    const std::size_t n = endpoint->wrap(data, size, tx_frame, sizeof tx_frame);
    return n > 0 && board::ethernetSend(tx_frame, n);
  }
  static void acceptSender() { endpoint->acceptSender(); }
  static std::uint64_t nonce() {  // SipHash-2-4 as a PRF of a counter under the start's random key
    for (;;) {
      std::uint8_t count[8];
      protocol::putU64(count, ++nonce_count);
      const std::uint64_t n = protocol::sipHash24(nonce_key, count, sizeof count);
      if (n != 0) return n;
    }
  }
  static std::uint32_t counts() { return board::timerCounts(); }
  static std::uint32_t lock() { return board::disableInterrupts(); }
  static void unlock(std::uint32_t mask) { board::restoreInterrupts(mask); }
  static net::NetCounters netCounters() { return {endpoint->counters(), board::ethernetCounters()}; }
  static std::uint32_t linkCost() { return link_cost; }
};
using Server = link::LinkServer<robots::Fr3, Mps2Board>;

const robots::Fr3 robot;
ControllerParams<7> params;
ControllerState<7> state;
ControllerModel<robots::Fr3> model;
std::optional<Server> server;

// The link's key: the key file's, or (development images) the test key. False after saying why.
bool provisionedKey(protocol::ProvisionedKey& key) {
  char path[200];
  if (!board::semihostingText("key_file", path, sizeof path)) {
#ifdef TANDEM_RELEASE_IMAGE
    board::semihostingWrite("tandem: no key_file (a release image has no test key)\n");
    return false;
#else
    key = protocol::kTestKey;
    return true;
#endif
  }
  char text[256];
  const int n = board::semihostingReadFile(path, reinterpret_cast<std::uint8_t*>(text), sizeof text);
  if (n < 0 || n == static_cast<int>(sizeof text)) {
    board::semihostingWrite("tandem: key_file: cannot read it, or it is longer than 255 bytes\n");
    return false;
  }
  const protocol::KeyTextResult r = protocol::parseKeyText(text, static_cast<std::size_t>(n));
  if (r.error != protocol::KeyTextError::kNone) {
    board::semihostingWriteNumber("tandem: key_file: error at line ", r.line);
    board::semihostingWrite(protocol::keyTextErrorText(r.error));
    board::semihostingWrite("\n");
    return false;
  }
  key = r.key;
#ifdef TANDEM_RELEASE_IMAGE
  if (key.id == 255) {  // protocol::kTestKeyId, the test key's
    board::semihostingWrite("tandem: key_file: key id 255 is the test key's (refused in a release image)\n");
    return false;
  }
#endif
  return true;
}

// Up to kFramesPerPass frames from the receive buffers: ARP and echo answered, datagrams
// to the link. An exchange's link cost: the receive interrupt, the endpoint, the link's
// checks, the command's encoding and its transmission; everything but the tick (reported
// in the next command).
void serviceNetwork() {
  std::size_t size = 0;
  std::uint32_t arrival = 0;
  for (int k = 0; k < kFramesPerPass; ++k) {
    const std::uint8_t* frame = board::ethernetPeek(size, arrival);
    if (frame == nullptr) return;
    const std::uint32_t start = board::timerCounts();
    const std::uint32_t ticks = server->ticks();
    switch (endpoint->receive(frame, size, board::milliseconds())) {
      case net::Received::kReply:
        board::ethernetSend(endpoint->reply(), endpoint->replySize());
        break;
      case net::Received::kDatagram:
        server->receive(endpoint->payload(), endpoint->payloadSize(), board::milliseconds(), arrival);
        break;
      case net::Received::kNothing:
      case net::Received::kNeighbour:
        break;
    }
    board::ethernetRelease();
    if (server->ticks() != ticks) {
      const std::uint32_t mask = board::disableInterrupts();
      const std::uint32_t interrupt = board::ethernetTakeInterruptCounts();
      board::restoreInterrupts(mask);
      link_cost = board::timerCounts() - start - server->lastTickCost() + interrupt;
    }
  }
}

}  // namespace

extern "C" int firmware_main() {
  link::LinkConfig config;
  config.watchdog_ms = TANDEM_WATCHDOG_MS;
  std::uint32_t port = TANDEM_BOARD_PORT, min_tick_us = kDefaultMinTickUs, max_age_us = kDefaultMaxAgeUs;
  if (!rangedSetting(link::kWatchdogSetting, config.watchdog_ms) ||
      !rangedSetting(link::kPortSetting, port) || !rangedSetting(link::kMinTickSetting, min_tick_us) ||
      !rangedSetting(link::kMaxAgeSetting, max_age_us))
    return 2;
  config.min_tick_interval = min_tick_us * (board::kSystemClockHz / 1000000);
  config.max_age = max_age_us * (board::kSystemClockHz / 1000000);
  if (!firmware::initializeForFr3(&task::applyParams<7>, robot, task::demonstration, task::placement(),
                                  params, model, state)
           .ok()) {
    board::semihostingWrite("tandem: controller parameters rejected\n");
    return 2;
  }
  if (authenticatedSetting()) {
    protocol::ProvisionedKey key;
    if (!provisionedKey(key)) return 2;
    if (board::semihostingReadFile("/dev/urandom", nonce_key.bytes, sizeof nonce_key.bytes) !=
        static_cast<int>(sizeof nonce_key.bytes)) {
      board::semihostingWrite("tandem: no random numbers for the session nonces (/dev/urandom)\n");
      return 2;
    }
    server.emplace(model, state, key);
  } else {
#ifdef TANDEM_RELEASE_IMAGE
    board::semihostingWrite("tandem: auth=off: a release image has no unauthenticated link\n");
    return 2;
#else
    server.emplace(model, state);
#endif
  }
  server->configure(config);
  net::EndpointConfig network = networkConfig();
  network.local.port = static_cast<std::uint16_t>(port);
  endpoint.emplace(network);
  board::clockInit();
  if (!board::ethernetInit(endpoint->local().mac)) {
    board::semihostingWrite("tandem: the LAN9118 Ethernet controller does not answer\n");
    return 4;
  }
  board::semihostingWrite(server->authenticated() ? "tandem: ready (authenticated)\n" : "tandem: ready\n");
  for (;;) {
    serviceNetwork();
    server->idle(board::milliseconds());
    // Sleep until a frame or the next millisecond; an interrupt that arrives between the
    // check and WFI still wakes it (WFI returns on a pending interrupt).
    const std::uint32_t mask = board::disableInterrupts();
    std::size_t size = 0;
    std::uint32_t arrival = 0;
    if (board::ethernetPeek(size, arrival) == nullptr) board::waitForInterrupt();
    board::restoreInterrupts(mask);
  }
}
