// The board's link server on the authenticated link, with a recording fake board and the
// host's HostSession as the other end (its own code path: it seals and checks, the server
// only checks and seals the other direction): a session's exchange, and what an attacker on
// the network can try. Each rejected datagram must be counted by its reason and change
// nothing: no tick (the controller's state byte for byte), no reply, no address learned, no
// watchdog refresh. Runs on the host and on the target.
#include <cstring>

#include "support/fixtures.hpp"
#include "tandem/app/link_server.hpp"
#include "tandem/plants/gantry.hpp"
#include "tandem/protocol/test_key.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;
using namespace tandem::protocol;

namespace {

using test::N;

struct Datagram {
  std::uint8_t bytes[kMaxAuthenticatedFrame] = {};
  std::size_t size = 0;
};

// Keeps the last datagram the server sent; counts sends and accepted senders.
struct RecordingBoard {
  static Datagram last;
  static int sent;
  static int senders;  // acceptSender() calls
  static std::uint32_t now;
  static std::uint64_t nonces;
  static bool send(const std::uint8_t* data, std::size_t size) {
    std::memcpy(last.bytes, data, size);
    last.size = size;
    ++sent;
    return true;
  }
  static void acceptSender() { ++senders; }
  static std::uint64_t nonce() { return 1000 + ++nonces; }
  static std::uint32_t counts() { return now; }
  static std::uint32_t lock() { return 0; }
  static void unlock(std::uint32_t) {}
  static net::NetCounters netCounters() { return {}; }
  static std::uint32_t linkCost() { return 0; }
};
Datagram RecordingBoard::last;
int RecordingBoard::sent = 0;
int RecordingBoard::senders = 0;
std::uint32_t RecordingBoard::now = 0;
std::uint64_t RecordingBoard::nonces = 0;

using RecordingBoardServer = link::LinkServer<plants::Gantry<N>, RecordingBoard>;

ProvisionedKey otherKey() {
  ProvisionedKey k = kTestKey;
  k.key.bytes[15] ^= 1;
  return k;
}

}  // namespace

TEST_GROUP(AuthenticatedLink) {
  plants::Gantry<N> robot;
  std::unique_ptr<codegen::TaskTables> tables = test::lineDemonstration(101, 0.3);
  ControllerParams<N> params;
  ControllerModel<plants::Gantry<N>> model;
  ControllerState<N> state;
  Measurement<N> m;
  std::unique_ptr<RecordingBoardServer> server;
  HostSession host{kTestKey.key, kTestKey.id};
  AuthenticatedFrame frame;
  std::uint64_t host_nonce = 500;

  void setup() override {
    RecordingBoard::sent = 0;
    RecordingBoard::senders = 0;
    RecordingBoard::now = 0;
    params.input.recovery_ticks = 3;
    CHECK(initialize(robot, params, tables->demonstration(), test::identityPlacement(tables->demonstration()),
                     model, state)
              .ok());
    server = std::make_unique<RecordingBoardServer>(model, state, kTestKey);
    link::LinkConfig config;
    config.watchdog_ms = 20;
    server->configure(config);
  }

  Datagram hello(HostSession & h) {
    Datagram d;
    d.size = h.hello(++host_nonce, d.bytes, sizeof d.bytes);
    return d;
  }
  Datagram measurement(HostSession & h) {
    std::uint8_t payload[measurementPayloadSize<N>(kMaxObstacles, true)];
    Datagram d;
    d.size = h.seal(FrameType::kMeasurement, payload, encodeMeasurement(m, payload), d.bytes, sizeof d.bytes);
    CHECK(d.size > 0);
    return d;
  }
  void deliver(const Datagram& d, std::uint32_t now_ms) {
    server->receive(d.bytes, d.size, now_ms, RecordingBoard::now);
  }
  // The handshake; the host's session is live afterwards.
  void open(std::uint32_t now_ms = 0) {
    deliver(hello(host), now_ms);
    LONGS_EQUAL(static_cast<int>(HostSession::Event::kLive),
                static_cast<int>(host.receive(RecordingBoard::last.bytes, RecordingBoard::last.size, frame)));
  }
  // The command the server sent last, as the host takes it.
  CommandMessage<N> command() {
    LONGS_EQUAL(static_cast<int>(HostSession::Event::kFrame),
                static_cast<int>(host.receive(RecordingBoard::last.bytes, RecordingBoard::last.size, frame)));
    CommandMessage<N> c;
    CHECK(decodeCommand(Frame{frame.type, frame.sequence, frame.payload, frame.length}, c) ==
          DecodeError::kNone);
    return c;
  }
  // Delivers `d` and checks that nothing at all changed but the counters.
  void rejected(const Datagram& d, std::uint32_t now_ms) {
    alignas(ControllerState<N>) unsigned char before[sizeof(ControllerState<N>)];
    std::memcpy(before, &state, sizeof before);
    const int sent = RecordingBoard::sent, senders = RecordingBoard::senders;
    const std::uint32_t ticks = server->ticks();
    const bool tripped = server->tripped();
    const std::uint64_t session = server->sessionId();
    deliver(d, now_ms);
    MEMCMP_EQUAL(before, &state, sizeof before);
    LONGS_EQUAL(sent, RecordingBoard::sent);
    LONGS_EQUAL(senders, RecordingBoard::senders);
    LONGS_EQUAL(ticks, server->ticks());
    CHECK(tripped == server->tripped());
    CHECK(session == server->sessionId());
  }
};

TEST(AuthenticatedLink, AHandshakeThenEveryMeasurementGivesOneCommandOfTheSession) {
  open();
  LONGS_EQUAL(1, RecordingBoard::sent);  // the welcome
  LONGS_EQUAL(1, RecordingBoard::senders);
  CHECK(server->sessionId() == host.id());
  for (std::uint32_t k = 1; k <= 5; ++k) {
    const Datagram d = measurement(host);
    deliver(d, k);
    const CommandMessage<N> c = command();
    LONGS_EQUAL(k, c.measurement_sequence);  // the measurement's own sequence number
    LONGS_EQUAL(kBoardOk, c.board_status);
    CHECK(c.command.tau.allFinite());
  }
  LONGS_EQUAL(5, server->ticks());
  LONGS_EQUAL(5, server->counters().session.accepted);
  LONGS_EQUAL(6, RecordingBoard::sent);
}

TEST(AuthenticatedLink, AnotherKeyChangesNothingAndIsNeverAnswered) {
  HostSession stranger{otherKey().key, kTestKey.id};
  rejected(hello(stranger), 0);  // the handshake under another key
  LONGS_EQUAL(1, server->counters().session.auth_failed);
  HostSession other_id{kTestKey.key, 7};
  rejected(hello(other_id), 0);
  LONGS_EQUAL(1, server->counters().session.unknown_key);
  CHECK_FALSE(server->armed());
  // On a live session: the stranger cannot make frames of it.
  open();
  deliver(measurement(host), 1);
  const std::uint32_t ticks = server->ticks();
  HostSession forger{otherKey().key, kTestKey.id};
  rejected(hello(forger), 2);
  for (int k = 0; k < 20; ++k) {
    Datagram d = measurement(host);
    // The same frame tagged under another key (the header names the live session).
    const std::uint64_t tag = sipHash24(otherKey().key, d.bytes, d.size - kTagSize);
    putU64(d.bytes + d.size - kTagSize, tag);
    rejected(d, 2);
  }
  LONGS_EQUAL(ticks, server->ticks());
  LONGS_EQUAL(22, server->counters().session.auth_failed);
}

TEST(AuthenticatedLink, EverySingleBitFlipIsDroppedAndTheFrameItselfTaken) {
  open();
  const Datagram d = measurement(host);
  for (std::size_t bit = 0; bit < 8 * d.size; ++bit) {
    Datagram flipped = d;
    flipped.bytes[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
    rejected(flipped, 1);
  }
  const SessionCounters c = server->counters().session;
  LONGS_EQUAL(8 * d.size, c.datagram_size + c.bad_sync + c.bad_version + c.unknown_key + c.wrong_session +
                              c.auth_failed + c.malformed);
  deliver(d, 1);  // the untouched frame: still new, taken
  LONGS_EQUAL(1, server->ticks());
}

TEST(AuthenticatedLink, ReplaysAndReflectionsAreRejected) {
  open();
  const Datagram first = measurement(host), second = measurement(host);
  deliver(first, 1);
  const Datagram reflected = RecordingBoard::last;  // the board's own command, sent back to it
  deliver(second, 2);
  rejected(second, 3);  // identical
  rejected(first, 3);   // older
  LONGS_EQUAL(1, server->counters().session.replayed);
  LONGS_EQUAL(1, server->counters().session.out_of_order);
  rejected(reflected, 3);  // checked under the host-to-board key: never verifies
  LONGS_EQUAL(1, server->counters().session.auth_failed);
  // After a watchdog trip: still old (the sequence numbers are kept across a trip).
  server->idle(100);
  CHECK(server->tripped());
  rejected(second, 101);
  rejected(first, 101);
  CHECK(server->tripped());
  // A hello replayed on the live link is refused; the session goes on.
  Datagram recorded_hello = hello(host);
  deliver(measurement(host), 102);  // the host's session is still the live one
  CHECK_FALSE(server->tripped());
  rejected(recorded_hello, 103);
  LONGS_EQUAL(1, server->counters().session.handshake_refused);
  // Frames from before a reboot: a new board with the same key knows no session.
  RecordingBoardServer rebooted(model, state, kTestKey);
  rebooted.configure(link::LinkConfig{});
  const int sent = RecordingBoard::sent;
  rebooted.receive(second.bytes, second.size, 0, 0);
  LONGS_EQUAL(1, rebooted.counters().session.wrong_session);
  LONGS_EQUAL(sent, RecordingBoard::sent);
  LONGS_EQUAL(0, rebooted.ticks());
}

TEST(AuthenticatedLink, AHelloIsTakenOnlyWhileTheLinkIsUnarmedOrTripped) {
  open();
  deliver(measurement(host), 1);
  const std::uint64_t first = server->sessionId();
  HostSession second_host{kTestKey.key, kTestKey.id};
  rejected(hello(second_host), 2);  // live and armed: refused
  server->idle(30);                 // the watchdog trips, a heartbeat in the session
  CHECK(server->tripped());
  const CommandMessage<N> beat = command();
  LONGS_EQUAL(kBoardWatchdog | kBoardHeartbeat, beat.board_status);
  // Tripped: a new session may begin (a host that rebooted), with a new board nonce.
  deliver(hello(second_host), 31);
  LONGS_EQUAL(
      static_cast<int>(HostSession::Event::kLive),
      static_cast<int>(second_host.receive(RecordingBoard::last.bytes, RecordingBoard::last.size, frame)));
  CHECK(server->sessionId() != first);
  // The old session's frames are now another session's.
  rejected(measurement(host), 32);
  LONGS_EQUAL(1, server->counters().session.wrong_session);
  deliver(measurement(second_host), 33);
  CHECK_FALSE(server->tripped());
}

TEST(AuthenticatedLink, AtMostOneTickPerIntervalAndNoneForAStaleFrame) {
  link::LinkConfig config;
  config.watchdog_ms = 20;
  config.min_tick_interval = 12500;  // 0.5 ms of a 25 MHz timer
  config.max_age = 25000;            // 1 ms
  server->configure(config);
  open();
  RecordingBoard::now = 100000;
  deliver(measurement(host), 1);
  LONGS_EQUAL(1, server->ticks());
  // A flood of valid frames (the key's holder) arriving 0.1 ms apart: one tick per 0.5 ms.
  for (int k = 1; k <= 50; ++k) {
    RecordingBoard::now = 100000 + 2500u * static_cast<std::uint32_t>(k);
    deliver(measurement(host), 1);
  }
  LONGS_EQUAL(1 + 10, server->ticks());
  LONGS_EQUAL(40, server->counters().too_early);
  // A frame that arrived at `now` but is served 1.2 ms later: late, not ticked.
  const Datagram d = measurement(host);
  const std::uint32_t arrival = RecordingBoard::now + 12500;
  RecordingBoard::now = arrival + 30000;
  server->receive(d.bytes, d.size, 2, arrival);
  LONGS_EQUAL(1, server->counters().late);
  LONGS_EQUAL(11, server->ticks());
}

TEST(AuthenticatedLink, TheIdleGapIsTheLongestTimeBetweenWatchdogChecks) {
  server->idle(10);
  server->idle(11);
  server->idle(15);
  server->idle(16);
  LONGS_EQUAL(4, server->counters().max_idle_gap_ms);
}
