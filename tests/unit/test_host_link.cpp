// The host's FirmwareLink against the board's link server in process (a transport that
// hands each datagram to the server and queues its answers): the host opens a session by
// itself, ignores forged and replayed commands and a forged jump far ahead, and after a
// board reboot (a new server: no session) opens a new session once three measurements in a
// row went unanswered. Deterministic: no clock but the exchange's deadline, which an
// in-process board always meets or never can.
#include <cstring>
#include <deque>
#include <vector>

#include "link_server.hpp"
#include "support/fixtures.hpp"
#include "tandem/host/firmware_link.hpp"
#include "tandem/plants/gantry.hpp"
#include "tandem/protocol/test_key.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;
using namespace tandem::protocol;

namespace {

constexpr int N = 7;
std::deque<std::vector<std::uint8_t>> g_to_host;  // what the board sent, not yet received
std::uint64_t g_nonce = 0;

struct InProcessBoard {
  static bool send(const std::uint8_t* data, std::size_t size) {
    g_to_host.emplace_back(data, data + size);
    return true;
  }
  static void acceptSender() {}
  static std::uint64_t nonce() { return 0xB0A4D000u + ++g_nonce; }
  static std::uint32_t counts() { return 0; }
  static std::uint32_t lock() { return 0; }
  static void unlock(std::uint32_t) {}
  static net::NetCounters netCounters() { return {}; }
  static std::uint32_t linkCost() { return 0; }
};
using Server = link::LinkServer<plants::Gantry<N>, InProcessBoard>;

// The wire: the host's datagrams to the server; before each answer, what the attacker
// slips in (forged copies of it), at the host's next receive.
class Wire : public host::Transport {
 public:
  Server* server = nullptr;
  std::uint32_t now_ms = 0;
  bool forge_before_each_answer = false;
  bool jump_before_each_answer = false;
  std::size_t forged = 0;
  std::vector<std::uint8_t> last_genuine;  // the board's last datagram the host received
  std::vector<std::uint8_t> replay;        // given to the host once, before the next answer

  void send(const std::uint8_t* data, std::size_t size) override {
    server->receive(data, size, ++now_ms, 0);
    server->idle(now_ms);
  }
  std::size_t receive(std::uint8_t* data, std::size_t capacity, double) override {
    if (!replay.empty()) {
      const std::size_t n = replay.size() < capacity ? replay.size() : capacity;
      std::memcpy(data, replay.data(), n);
      replay.clear();
      return n;
    }
    if (g_to_host.empty()) return 0;  // nothing will come: the deadline passes at once
    std::vector<std::uint8_t> d = g_to_host.front();
    if ((forge_before_each_answer || jump_before_each_answer) && !pending_forgery_) {
      if (jump_before_each_answer) putU32(d.data() + 16, getU32(d.data() + 16) + 0x80000000u);
      d[d.size() - 1] ^= 0x5A;  // a tag the attacker cannot make
      pending_forgery_ = true;
      ++forged;
    } else {
      g_to_host.pop_front();
      pending_forgery_ = false;
      last_genuine = d;
    }
    const std::size_t n = d.size() < capacity ? d.size() : capacity;
    std::memcpy(data, d.data(), n);
    return n;
  }

 private:
  bool pending_forgery_ = false;
};

}  // namespace

TEST_GROUP(HostLink) {
  plants::Gantry<N> robot;
  std::unique_ptr<codegen::TaskTables> tables = test::lineDemonstration(101, 0.3);
  ControllerParams<N> params;
  ControllerModel<plants::Gantry<N>> model;
  ControllerState<N> state;
  Measurement<N> m;
  Wire wire;

  void setup() override {
    g_to_host.clear();
    CHECK(initialize(robot, params, tables->demonstration(), test::identityPlacement(tables->demonstration()),
                     model, state)
              .ok());
  }
  void teardown() override { g_to_host.clear(); }
};

TEST(HostLink, OpensItsSessionAndTakesOnlyTheAnswerToItsLatestMeasurement) {
  Server server(model, state, kTestKey);
  server.configure(link::LinkConfig{});
  wire.server = &server;
  host::FirmwareLink<N> link(wire, kTestKey);
  for (std::uint32_t k = 1; k <= 3; ++k) LONGS_EQUAL(k, link.exchange(m, 1.0).measurement_sequence);
  LONGS_EQUAL(1, link.handshakes());
  // Forged commands before every answer, then forged jumps far ahead: dropped, the real
  // answers taken.
  wire.forge_before_each_answer = true;
  for (std::uint32_t k = 4; k <= 6; ++k) LONGS_EQUAL(k, link.exchange(m, 1.0).measurement_sequence);
  wire.forge_before_each_answer = false;
  wire.jump_before_each_answer = true;
  for (std::uint32_t k = 7; k <= 9; ++k) LONGS_EQUAL(k, link.exchange(m, 1.0).measurement_sequence);
  LONGS_EQUAL(6, wire.forged);
  LONGS_EQUAL(6, link.sessionCounters().auth_failed);
  LONGS_EQUAL(9, link.answers());
  CHECK(link.staleAnswers() == 0);
  // A command replayed to the host before the answer: refused as old, the answer taken.
  wire.jump_before_each_answer = false;
  wire.replay = wire.last_genuine;
  LONGS_EQUAL(10, link.exchange(m, 1.0).measurement_sequence);
  LONGS_EQUAL(1, link.sessionCounters().replayed);
  CHECK(link.staleAnswers() == 0);
}

TEST(HostLink, ABoardThatRebootedGetsANewSessionAfterThreeMissedAnswers) {
  auto first = std::make_unique<Server>(model, state, kTestKey);
  first->configure(link::LinkConfig{});
  wire.server = first.get();
  host::FirmwareLink<N> link(wire, kTestKey);
  link.exchange(m, 1.0);
  const std::uint64_t session = link.sessionId();
  // The board reboots: a new server, no session. The host's frames are another session's.
  Server rebooted(model, state, kTestKey);
  rebooted.configure(link::LinkConfig{});
  wire.server = &rebooted;
  for (int k = 0; k < host::FirmwareLink<N>::kMissesBeforeHandshake; ++k)
    CHECK_FALSE(link.tryExchange(m, 0.01));
  LONGS_EQUAL(3, rebooted.counters().session.wrong_session);
  // The next exchange opens a new session first, and is answered.
  const CommandMessage<N> c = link.exchange(m, 1.0);
  LONGS_EQUAL(1, c.measurement_sequence);
  LONGS_EQUAL(2, link.handshakes());
  CHECK(link.sessionId() != session);
  CHECK(link.sessionId() == rebooted.sessionId());
  LONGS_EQUAL(1, rebooted.ticks());
}
