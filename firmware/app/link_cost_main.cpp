// The link's cost image: the executed instructions (under QEMU with -icount shift=7: 3.2
// counts of the 25 MHz timer per instruction) of what the board does with a datagram, from
// its Ethernet frame to the reply handed to the interface, the tick left out: on the
// authenticated link and on the development one, for a measurement (endpoint, the link's
// checks, the command's encoding and tag or CRC, its UDP frame; no tick), a forged one, the
// largest frame with a wrong tag, a parser bomb; and the tag alone. The worst of
// `iterations=N` (100) of each. CTest (firmware.LinkCost) checks the budgets; toolchain/
// firmware.sh --cost writes the figures.
#include <cstdint>

#include "tandem/robots/Fr3_dynamics.hpp"
#include TANDEM_TASK_HEADER
#include "tandem/app/fr3_setup.hpp"
#include "tandem/app/link_server.hpp"
#include "tandem/board/clock.hpp"
#include "tandem/board/semihosting.hpp"
#include "tandem/net/udp_endpoint.hpp"
#include "tandem/protocol/test_key.hpp"

namespace {

using namespace tandem;
namespace task = tasks::TANDEM_TASK_NAME;

net::EndpointConfig endpointConfig(std::uint8_t last, std::uint32_t ip, std::uint16_t port,
                                   std::uint32_t peer) {
  net::EndpointConfig c;
  c.local.mac = net::MacAddress{{0x02, 0x54, 0x4E, 0x44, 0x4D, last}};
  c.local.ip = ip;
  c.local.port = port;
  c.peer_ip = peer;
  return c;
}
constexpr std::uint32_t kBoardIp = net::ipv4(10, 0, 0, 2), kHostIp = net::ipv4(10, 0, 0, 1);
net::UdpEndpoint board_endpoint(endpointConfig(2, kBoardIp, 7700, kHostIp));
net::UdpEndpoint host_endpoint(endpointConfig(1, kHostIp, 7701, kBoardIp));
std::uint8_t tx[net::kMaxFrame];
std::uint64_t nonces = 0;
std::uint32_t replies = 0;

// The board as the image's, but the reply goes no further than its Ethernet frame.
struct CostBoard {
  static bool send(const std::uint8_t* data, std::size_t size) {
    replies += board_endpoint.wrap(data, size, tx, sizeof tx) > 0 ? 1 : 0;
    return true;
  }
  static void acceptSender() { board_endpoint.acceptSender(); }
  static std::uint64_t nonce() { return 0x5EED0000u + ++nonces; }
  static std::uint32_t counts() { return board::timerCounts(); }
  static std::uint32_t lock() { return board::disableInterrupts(); }
  static void unlock(std::uint32_t mask) { board::restoreInterrupts(mask); }
  static net::NetCounters netCounters() { return {board_endpoint.counters(), {}}; }
  static std::uint32_t linkCost() { return 0; }
};
using Server = link::LinkServer<robots::Fr3, CostBoard>;

const robots::Fr3 robot;
ControllerParams<7> params;
ControllerState<7> state, dev_state;
ControllerModel<robots::Fr3> model;
Server server(model, state, protocol::kTestKey);
Server dev_server(model, dev_state);
protocol::HostSession host(protocol::kTestKey.key, protocol::kTestKey.id);
Measurement<7> m;
std::uint8_t frame[net::kMaxFrame];
std::size_t frame_size = 0;
std::uint32_t now_ms = 0;

void print(const char* label, std::uint32_t counts) {  // timer counts as instructions (/ 3.2)
  board::semihostingWriteNumber(label, (counts * 5ll + 8) / 16);
}

// The board's work on `frame`: the endpoint, then the link; the tick's own counts left out.
std::uint32_t serve(Server& s) {
  const std::uint32_t ticks = s.ticks();
  const std::uint32_t mask = board::disableInterrupts();
  const std::uint32_t start = board::timerCounts();
  if (board_endpoint.receive(frame, frame_size, now_ms) == net::Received::kDatagram)
    s.receive(board_endpoint.payload(), board_endpoint.payloadSize(), now_ms, start);
  const std::uint32_t stop = board::timerCounts();
  board::restoreInterrupts(mask);
  return stop - start - (s.ticks() != ticks ? s.lastTickCost() : 0);
}

void wrap(const std::uint8_t* datagram, std::size_t size) {
  frame_size = host_endpoint.wrap(datagram, size, frame, sizeof frame);
}

std::size_t sealedMeasurement(std::uint8_t* out) {
  std::uint8_t payload[protocol::measurementPayloadSize<7>(kMaxObstacles, true)];
  const std::size_t n = protocol::encodeMeasurement(m, payload);
  return host.seal(protocol::FrameType::kMeasurement, payload, n, out, protocol::kMaxAuthenticatedFrame);
}

void keep(std::uint32_t& worst, std::uint32_t c) { worst = c > worst ? c : worst; }

}  // namespace

extern "C" int firmware_main() {
  board::clockInit();
  if (!firmware::initializeForFr3(&task::applyParams<7>, robot, task::demonstration, task::placement(),
                                  params, model, state)
           .ok())
    return 2;
  dev_state = state;
  link::LinkConfig config;
  config.watchdog_ms = 1000;
  server.configure(config);
  dev_server.configure(config);
  host_endpoint.setPeer(board_endpoint.local());
  m.q = params.null_space.posture;
  std::uint32_t iterations = 100;
  board::semihostingSetting("iterations", iterations);

  // The handshake.
  std::uint8_t datagram[protocol::kMaxAuthenticatedFrame];
  wrap(datagram, host.hello(1234, datagram, sizeof datagram));
  const std::uint32_t hello = serve(server);
  protocol::AuthenticatedFrame f;
  if (host.receive(tx + net::kEthernetHeader + net::kIpv4Header + net::kUdpHeader,
                   protocol::kAuthenticatedHeaderSize + 16 + protocol::kTagSize,
                   f) != protocol::HostSession::Event::kLive)
    return 3;

  std::uint32_t v3 = 0, v2 = 0, forged = 0, largest = 0, bomb3 = 0, bomb2 = 0, tag_m = 0, tag_c = 0;
  for (std::uint32_t k = 1; k <= iterations; ++k) {
    now_ms += 1;
    m.qdot.setConstant(0.1);
    m.q += params.dt * m.qdot;
    // A measurement, authenticated: its tag checked, the command's made.
    std::size_t n = sealedMeasurement(datagram);
    wrap(datagram, n);
    keep(v3, serve(server));
    // The same bytes with the last tag bit flipped: forged.
    datagram[n - 1] ^= 1;
    wrap(datagram, n);
    keep(forged, serve(server));
    // The tag alone over a measurement's and a command's frame.
    keep(tag_m, [&] {
      const std::uint32_t start = board::timerCounts();
      volatile std::uint64_t t =
          protocol::sipHash24(protocol::kTestKey.key, datagram, n - protocol::kTagSize);
      (void)t;
      return board::timerCounts() - start;
    }());
    keep(tag_c, [&] {
      const std::uint32_t start = board::timerCounts();
      volatile std::uint64_t t =
          protocol::sipHash24(protocol::kTestKey.key, datagram,
                              protocol::kAuthenticatedHeaderSize + protocol::commandPayloadSize<7>());
      (void)t;
      return board::timerCounts() - start;
    }());
    // The largest frame a datagram can hold, of the live session, with a wrong tag.
    std::uint8_t large[protocol::kMaxPayload] = {};
    n = host.seal(protocol::FrameType::kMeasurement, large, sizeof large, datagram, sizeof datagram);
    datagram[n - 1] ^= 1;
    wrap(datagram, n);
    keep(largest, serve(server));
    // A parser bomb: 1472 bytes of version-2 headers that announce 512 bytes each.
    std::uint8_t bomb[1472] = {};
    for (std::size_t i = 0; i + protocol::kHeaderSize <= sizeof bomb; i += protocol::kHeaderSize) {
      bomb[i] = protocol::kSync0;
      bomb[i + 1] = protocol::kSync1;
      bomb[i + 2] = protocol::kVersion;
      bomb[i + 3] = 1;
      protocol::putU16(bomb + i + 8, protocol::kMaxPayload);
    }
    wrap(bomb, sizeof bomb);
    keep(bomb3, serve(server));
    keep(bomb2, serve(dev_server));
    // A measurement on the development link (CRC-32, byte parser).
    std::uint8_t payload[protocol::measurementPayloadSize<7>(kMaxObstacles, true)];
    n = protocol::encodeFrame(protocol::FrameType::kMeasurement, k, payload,
                              protocol::encodeMeasurement(m, payload), datagram, sizeof datagram);
    wrap(datagram, n);
    keep(v2, serve(dev_server));
  }
  if (server.ticks() != iterations || dev_server.ticks() != iterations || replies != 2 * iterations + 1)
    return 4;
  print("hello: ", hello);
  print("measurement, authenticated: ", v3);
  print("measurement, development link: ", v2);
  print("forged measurement: ", forged);
  print("largest frame, wrong tag: ", largest);
  print("parser bomb, authenticated: ", bomb3);
  print("parser bomb, development link: ", bomb2);
  print("tag, measurement frame (232 B): ", tag_m);
  print("tag, command frame (400 B): ", tag_c);
  return 0;
}
