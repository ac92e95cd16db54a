// libFuzzer target for the board's authenticated link: arbitrary datagrams through the
// LinkServer under the test key (the session checks, the measurement decoder, the controller
// on a gantry robot). The oracle: a datagram that begins a session or reaches the tick is
// byte for byte one the key's holder made (a hello and measurements of the session that
// hello opens, made here with the host's HostSession: the board's nonce is fixed, so the
// session is the same every run). No mutation of them, and nothing else, may pass. The
// input is datagrams, each a 2-byte little-endian length and its bytes; length 0 advances
// the board's clock by 10 ms (watchdog, heartbeats). Every command the board sends must
// verify under the session's board-to-host key and be finite.
// With TANDEM_FUZZ_SEED=<file> it writes a seed (the hello, three measurements, a pause, a
// replay) and exits (toolchain/fuzz.sh seeds each run so).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "fp_traps.hpp"
#include "gantry_controller.hpp"
#include "tandem/app/link_server.hpp"
#include "tandem/plants/gantry.hpp"
#include "tandem/protocol/test_key.hpp"

using namespace tandem;

namespace {

constexpr int N = 7;
constexpr std::uint64_t kBoardNonce = 0x0123456789ABCDEFull;
constexpr std::uint64_t kHostNonce = 0x1122334455667788ull;

using Datagram = std::vector<std::uint8_t>;

// What the key's holder sends: the hello, then measurements 1 .. 3 of its session.
struct Genuine {
  Datagram hello;
  std::vector<Datagram> measurements;
  protocol::HostSession host{protocol::kTestKey.key, protocol::kTestKey.id};
};

struct CheckingBoard {
  static void acceptSender() {}
  static std::uint64_t nonce() { return kBoardNonce; }
  static bool send(const std::uint8_t* data, std::size_t size) {
    if (size > 3 && data[3] == static_cast<std::uint8_t>(protocol::FrameType::kWelcome)) return true;
    static const protocol::SessionKeys keys =
        protocol::deriveSessionKeys(protocol::kTestKey.key, kHostNonce, kBoardNonce);
    protocol::AuthenticatedFrame f;
    if (protocol::checkAuthenticated(keys.board_to_host, protocol::kTestKey.id, kBoardNonce, data, size, f) !=
        protocol::FrameCheck::kAccepted)
      std::abort();  // the board's frames always verify
    protocol::CommandMessage<N> c;
    if (protocol::decodeCommand(protocol::Frame{f.type, f.sequence, f.payload, f.length}, c) !=
        protocol::DecodeError::kNone)
      std::abort();
    if (!c.command.tau.allFinite() || !std::isfinite(c.command.alpha_h) ||
        !std::isfinite(c.command.tank_energy))
      std::abort();  // the controller must never output NaN
    return true;
  }
  static std::uint32_t counts() { return 0; }
  static std::uint32_t lock() { return 0; }
  static void unlock(std::uint32_t) {}
  static net::NetCounters netCounters() { return {}; }
  static std::uint32_t linkCost() { return 0; }
};

const Genuine& genuine() {
  static const Genuine g = [] {
    Genuine x;
    std::uint8_t out[protocol::kMaxAuthenticatedFrame];
    x.hello.assign(out, out + x.host.hello(kHostNonce, out, sizeof out));
    // The welcome the board will send, so that the host holds the session's keys.
    protocol::BoardSession board{protocol::kTestKey.key, protocol::kTestKey.id};
    protocol::AuthenticatedFrame f;
    if (board.receive(x.hello.data(), x.hello.size(), true, kBoardNonce, f) !=
            protocol::BoardSession::Event::kWelcome ||
        x.host.receive(board.welcome(), board.welcomeSize(), f) != protocol::HostSession::Event::kLive)
      std::abort();
    Measurement<N> m;
    std::uint8_t payload[protocol::measurementPayloadSize<N>(kMaxObstacles, true)];
    for (int k = 0; k < 3; ++k) {
      m.q[0] = 0.01 * k;
      const std::size_t n = protocol::encodeMeasurement(m, payload);
      x.measurements.emplace_back(
          out, out + x.host.seal(protocol::FrameType::kMeasurement, payload, n, out, sizeof out));
    }
    return x;
  }();
  return g;
}

bool isGenuine(const std::uint8_t* data, std::size_t size) {
  for (const Datagram& d : genuine().measurements)
    if (d.size() == size && std::memcmp(d.data(), data, size) == 0) return true;
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* path = std::getenv("TANDEM_FUZZ_SEED")) {
    std::FILE* f = std::fopen(path, "wb");
    if (f == nullptr) return 1;
    const auto put = [f](const Datagram& d) {
      std::fputc(static_cast<int>(d.size() & 0xFF), f);
      std::fputc(static_cast<int>(d.size() >> 8), f);
      std::fwrite(d.data(), 1, d.size(), f);
    };
    put(genuine().hello);
    for (const Datagram& d : genuine().measurements) put(d);
    put(Datagram{});                 // 10 ms
    put(genuine().measurements[0]);  // a replay
    std::fclose(f);
    std::exit(0);
  }
  fuzz::trapFloatingPointFaults();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::GantryController c;
  link::LinkServer<plants::Gantry<N>, CheckingBoard> server(c.model, c.state, protocol::kTestKey);
  server.configure(link::LinkConfig{});

  std::uint32_t now = 0;
  const auto deliver = [&](const std::uint8_t* d, std::size_t n) {
    const std::uint32_t ticks = server.ticks();
    const std::uint32_t handshakes = server.counters().session.handshakes;
    server.receive(d, n, now, 0);
    if (server.counters().session.handshakes != handshakes &&
        !(n == genuine().hello.size() && std::memcmp(d, genuine().hello.data(), n) == 0))
      std::abort();  // a session begun by a datagram the key's holder did not make
    if (server.ticks() != ticks && !isGenuine(d, n)) std::abort();  // a tick on a forged measurement
  };
  for (std::size_t i = 0; i + 2 <= size;) {
    std::size_t n = protocol::getU16(data + i);
    i += 2;
    if (n == 0) {
      now += 10;
      server.idle(now);
      continue;
    }
    if (n > size - i) n = size - i;
    deliver(data + i, n);
    i += n;
  }
  server.idle(now + 1000);
  return 0;
}
