// Sessions over authenticated frames: the handshake, frames both ways, and every replay the
// link must refuse (identical, older, after a watchdog trip, from before a board reboot, a
// hello replayed on a live link, a recorded welcome), a wrong key, a reflected frame, every
// single-bit flip, and a session whose sequence numbers ran out. Runs on the host and on the
// target.
#include <cstdint>
#include <cstring>

#include "tandem/protocol/session.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem::protocol;

namespace {

SipHashKey key(std::uint8_t seed) {
  SipHashKey k;
  for (int i = 0; i < 16; ++i) k.bytes[i] = static_cast<std::uint8_t>(seed + 11 * i);
  return k;
}

struct Datagram {
  std::uint8_t bytes[kMaxAuthenticatedFrame] = {};
  std::size_t size = 0;
};

// The host with its sequence numbers at the end of the range.
struct ExhaustedHost : HostSession {
  using HostSession::HostSession;
  void exhaust() { sent_ = 0xFFFFFFFEu; }
};

}  // namespace

TEST_GROUP(Session) {
  BoardSession board{key(1), 7};
  HostSession host{key(1), 7};
  const std::uint8_t payload[4] = {1, 2, 3, 4};
  AuthenticatedFrame frame;

  // A handshake with the board allowed to take it; returns the board's event.
  BoardSession::Event handshake(std::uint64_t host_nonce, std::uint64_t board_nonce) {
    Datagram hello;
    hello.size = host.hello(host_nonce, hello.bytes, sizeof hello.bytes);
    const BoardSession::Event e = board.receive(hello.bytes, hello.size, true, board_nonce, frame);
    if (e == BoardSession::Event::kWelcome) {
      LONGS_EQUAL(static_cast<int>(HostSession::Event::kLive),
                  static_cast<int>(host.receive(board.welcome(), board.welcomeSize(), frame)));
    }
    return e;
  }
  Datagram measurement() {
    Datagram d;
    d.size = host.seal(FrameType::kMeasurement, payload, sizeof payload, d.bytes, sizeof d.bytes);
    return d;
  }
  BoardSession::Event toBoard(const Datagram& d, bool may_handshake = false, std::uint64_t nonce = 99) {
    return board.receive(d.bytes, d.size, may_handshake, nonce, frame);
  }
};

TEST(Session, AHandshakeThenFramesBothWays) {
  CHECK(!board.live() && !host.live());
  LONGS_EQUAL(static_cast<int>(BoardSession::Event::kWelcome),
              static_cast<int>(handshake(0xABCDEF, 0x123456)));
  CHECK(board.live() && host.live());
  CHECK(board.id() == 0x123456 && host.id() == 0x123456);
  for (std::uint32_t k = 1; k <= 3; ++k) {
    const Datagram m = measurement();
    LONGS_EQUAL(static_cast<int>(BoardSession::Event::kFrame), static_cast<int>(toBoard(m)));
    LONGS_EQUAL(k, frame.sequence);
    MEMCMP_EQUAL(payload, frame.payload, sizeof payload);
    Datagram c;
    c.size = board.seal(FrameType::kCommand, payload, sizeof payload, c.bytes, sizeof c.bytes);
    LONGS_EQUAL(static_cast<int>(HostSession::Event::kFrame),
                static_cast<int>(host.receive(c.bytes, c.size, frame)));
    LONGS_EQUAL(k, frame.sequence);
    CHECK(frame.type == FrameType::kCommand);
  }
  LONGS_EQUAL(3, board.counters().accepted);
  LONGS_EQUAL(1, board.counters().handshakes);
}

TEST(Session, AnotherKeyIsRefusedAndChangesNothing) {
  HostSession stranger{key(2), 7};
  Datagram hello;
  hello.size = stranger.hello(5, hello.bytes, sizeof hello.bytes);
  LONGS_EQUAL(static_cast<int>(BoardSession::Event::kDropped),
              static_cast<int>(board.receive(hello.bytes, hello.size, true, 6, frame)));
  CHECK(!board.live());
  LONGS_EQUAL(1, board.counters().auth_failed);
  // Another key id is refused before its tag is computed.
  HostSession other_id{key(1), 8};
  hello.size = other_id.hello(5, hello.bytes, sizeof hello.bytes);
  LONGS_EQUAL(static_cast<int>(BoardSession::Event::kDropped),
              static_cast<int>(board.receive(hello.bytes, hello.size, true, 6, frame)));
  LONGS_EQUAL(1, board.counters().unknown_key);
  // On a live link, a stranger's frames are dropped and the session goes on.
  handshake(1, 2);
  Datagram forged;
  forged.size = encodeAuthenticated(key(2), FrameType::kMeasurement, 7, board.id(), 1000, payload,
                                    sizeof payload, forged.bytes, sizeof forged.bytes);
  LONGS_EQUAL(static_cast<int>(BoardSession::Event::kDropped), static_cast<int>(toBoard(forged)));
  LONGS_EQUAL(2, board.counters().auth_failed);
  LONGS_EQUAL(static_cast<int>(BoardSession::Event::kFrame), static_cast<int>(toBoard(measurement())));
  LONGS_EQUAL(1, frame.sequence);  // the forged 1000 moved nothing
}

TEST(Session, ReplaysAreRefusedAndReorderingCounted) {
  handshake(10, 20);
  const Datagram first = measurement(), second = measurement(), third = measurement();
  LONGS_EQUAL(static_cast<int>(BoardSession::Event::kFrame), static_cast<int>(toBoard(second)));
  LONGS_EQUAL(static_cast<int>(BoardSession::Event::kDropped),
              static_cast<int>(toBoard(second)));  // identical
  LONGS_EQUAL(1, board.counters().replayed);
  LONGS_EQUAL(static_cast<int>(BoardSession::Event::kDropped), static_cast<int>(toBoard(first)));  // older
  LONGS_EQUAL(1, board.counters().out_of_order);
  // A watchdog trip (the caller's) does not reset the sequence: an old frame stays old.
  LONGS_EQUAL(static_cast<int>(BoardSession::Event::kDropped), static_cast<int>(toBoard(first, true)));
  LONGS_EQUAL(2, board.counters().out_of_order);
  LONGS_EQUAL(static_cast<int>(BoardSession::Event::kFrame), static_cast<int>(toBoard(third, true)));
  // The hello, replayed on a live link: refused, the session goes on.
  Datagram hello;
  HostSession recorder{key(1), 7};
  hello.size = recorder.hello(10, hello.bytes, sizeof hello.bytes);
  const std::uint64_t id = board.id();
  LONGS_EQUAL(static_cast<int>(BoardSession::Event::kDropped),
              static_cast<int>(board.receive(hello.bytes, hello.size, false, 30, frame)));
  LONGS_EQUAL(1, board.counters().handshake_refused);
  CHECK(board.id() == id);
  // A board reboot: a new session; the old session's frames are another session's.
  BoardSession rebooted{key(1), 7};
  board = rebooted;
  LONGS_EQUAL(static_cast<int>(BoardSession::Event::kDropped), static_cast<int>(toBoard(third)));
  LONGS_EQUAL(1, board.counters().wrong_session);
  const Datagram before = measurement();
  handshake(11, 21);
  LONGS_EQUAL(static_cast<int>(BoardSession::Event::kDropped), static_cast<int>(toBoard(before)));
  LONGS_EQUAL(2, board.counters().wrong_session);
  LONGS_EQUAL(static_cast<int>(BoardSession::Event::kFrame), static_cast<int>(toBoard(measurement())));
}

TEST(Session, TheHostTakesOnlyTheWelcomeToItsLatestHello) {
  Datagram hello;
  hello.size = host.hello(1, hello.bytes, sizeof hello.bytes);
  LONGS_EQUAL(static_cast<int>(BoardSession::Event::kWelcome),
              static_cast<int>(board.receive(hello.bytes, hello.size, true, 2, frame)));
  Datagram recorded;
  std::memcpy(recorded.bytes, board.welcome(), board.welcomeSize());
  recorded.size = board.welcomeSize();
  // The host has moved on to another hello: the recorded welcome answers the old one.
  hello.size = host.hello(3, hello.bytes, sizeof hello.bytes);
  LONGS_EQUAL(static_cast<int>(HostSession::Event::kDropped),
              static_cast<int>(host.receive(recorded.bytes, recorded.size, frame)));
  LONGS_EQUAL(1, host.counters().handshake_refused);
  CHECK(!host.live());
  LONGS_EQUAL(static_cast<int>(BoardSession::Event::kWelcome),
              static_cast<int>(board.receive(hello.bytes, hello.size, true, 4, frame)));
  LONGS_EQUAL(static_cast<int>(HostSession::Event::kLive),
              static_cast<int>(host.receive(board.welcome(), board.welcomeSize(), frame)));
  // Taken once: the same welcome again is refused.
  LONGS_EQUAL(static_cast<int>(HostSession::Event::kDropped),
              static_cast<int>(host.receive(board.welcome(), board.welcomeSize(), frame)));
  CHECK(host.id() == 4);
  // A zero board nonce (no random number) begins nothing.
  BoardSession fresh{key(1), 7};
  hello.size = host.hello(5, hello.bytes, sizeof hello.bytes);
  LONGS_EQUAL(static_cast<int>(BoardSession::Event::kDropped),
              static_cast<int>(fresh.receive(hello.bytes, hello.size, true, 0, frame)));
  CHECK(!fresh.live());
}

TEST(Session, AReflectedFrameAndEveryBitFlipAreDropped) {
  handshake(40, 50);
  Datagram own;
  own.size = board.seal(FrameType::kCommand, payload, sizeof payload, own.bytes, sizeof own.bytes);
  LONGS_EQUAL(static_cast<int>(BoardSession::Event::kDropped), static_cast<int>(toBoard(own)));
  LONGS_EQUAL(1, board.counters().auth_failed);
  Datagram m = measurement();
  for (std::size_t bit = 0; bit < 8 * m.size; ++bit) {
    m.bytes[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
    CHECK(toBoard(m) != BoardSession::Event::kFrame);
    CHECK(board.live());
    m.bytes[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
  }
  LONGS_EQUAL(0, board.counters().accepted);
  LONGS_EQUAL(static_cast<int>(BoardSession::Event::kFrame), static_cast<int>(toBoard(m)));
  LONGS_EQUAL(1, frame.sequence);
}

TEST(Session, ASessionWhoseNumbersRanOutTakesNoMoreFrames) {
  ExhaustedHost tired{key(1), 7};
  Datagram hello;
  hello.size = tired.hello(60, hello.bytes, sizeof hello.bytes);
  board.receive(hello.bytes, hello.size, true, 70, frame);
  LONGS_EQUAL(static_cast<int>(HostSession::Event::kLive),
              static_cast<int>(tired.receive(board.welcome(), board.welcomeSize(), frame)));
  tired.exhaust();
  Datagram last;
  last.size = tired.seal(FrameType::kMeasurement, payload, sizeof payload, last.bytes, sizeof last.bytes);
  CHECK(last.size > 0);
  LONGS_EQUAL(static_cast<int>(BoardSession::Event::kFrame), static_cast<int>(toBoard(last)));
  CHECK(frame.sequence == 0xFFFFFFFFu);
  Datagram none;
  LONGS_EQUAL(0, tired.seal(FrameType::kMeasurement, payload, sizeof payload, none.bytes, sizeof none.bytes));
}

TEST(Session, AForgedFrameFarAheadDoesNotSilenceTheHost) {
  handshake(21, 31);
  Datagram first;
  first.size = board.seal(FrameType::kCommand, payload, sizeof payload, first.bytes, sizeof first.bytes);
  Datagram jump = first;
  putU32(jump.bytes + 16, 0x80000001u);  // sequence 2^31 + 1: its tag no longer verifies
  LONGS_EQUAL(static_cast<int>(HostSession::Event::kDropped),
              static_cast<int>(host.receive(jump.bytes, jump.size, frame)));
  LONGS_EQUAL(1, host.counters().auth_failed);
  // The board's frames go on being taken.
  LONGS_EQUAL(static_cast<int>(HostSession::Event::kFrame),
              static_cast<int>(host.receive(first.bytes, first.size, frame)));
  Datagram second;
  second.size = board.seal(FrameType::kCommand, payload, sizeof payload, second.bytes, sizeof second.bytes);
  LONGS_EQUAL(static_cast<int>(HostSession::Event::kFrame),
              static_cast<int>(host.receive(second.bytes, second.size, frame)));
  LONGS_EQUAL(2, frame.sequence);
}

TEST(Session, AHelloOnALiveLinkLeavesTheHostsSessionUntilItsWelcome) {
  handshake(41, 51);
  Datagram hello;
  hello.size = host.hello(42, hello.bytes, sizeof hello.bytes);
  CHECK(host.live());  // the old session goes on while the hello is out
  LONGS_EQUAL(static_cast<int>(BoardSession::Event::kDropped), static_cast<int>(toBoard(hello)));  // refused
  LONGS_EQUAL(static_cast<int>(BoardSession::Event::kFrame), static_cast<int>(toBoard(measurement())));
  // Taken where the board may begin a session: both sides move to the new one.
  LONGS_EQUAL(static_cast<int>(BoardSession::Event::kWelcome), static_cast<int>(toBoard(hello, true, 52)));
  LONGS_EQUAL(static_cast<int>(HostSession::Event::kLive),
              static_cast<int>(host.receive(board.welcome(), board.welcomeSize(), frame)));
  CHECK(host.id() == 52 && board.id() == 52);
  LONGS_EQUAL(static_cast<int>(BoardSession::Event::kFrame), static_cast<int>(toBoard(measurement())));
  LONGS_EQUAL(1, frame.sequence);
}
