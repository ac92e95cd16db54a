// The host's FirmwareLink against the board's link server in process (InProcessBoard: a
// transport that hands each datagram to the server and queues its answers): the host opens
// a session by itself, ignores forged and replayed commands and a forged jump far ahead,
// and after a board reboot (a new server: no session) opens a new session once three
// measurements in a row went unanswered. Deterministic: no clock but the exchange's
// deadline, which an in-process board always meets or never can.
#include <cstring>
#include <vector>

#include "support/in_process_board.hpp"
#include "tandem/host/firmware_link.hpp"
#include "tandem/protocol/test_key.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;
using namespace tandem::protocol;

namespace {

constexpr int N = 7;

// The wire: the host's datagrams to the board; before each answer, what the attacker slips
// in (a forged copy of it), at the host's next receive.
class Wire : public host::Transport {
 public:
  test::InProcessBoard board;
  bool forge_before_each_answer = false;
  bool jump_before_each_answer = false;
  std::size_t forged = 0;
  std::vector<std::uint8_t> last_genuine;  // the board's last datagram the host received
  std::vector<std::uint8_t> replay;        // given to the host once, before the next answer

  void send(const std::uint8_t* data, std::size_t size) override { board.receive(data, size, ++now_ms_); }
  std::size_t receive(std::uint8_t* data, std::size_t capacity, double) override {
    std::vector<std::uint8_t> d;
    if (!replay.empty()) {
      d.swap(replay);
    } else if (board.sent().empty()) {
      return 0;  // nothing will come: the deadline passes at once
    } else if ((forge_before_each_answer || jump_before_each_answer) && !pending_forgery_) {
      d = board.sent().front();
      if (jump_before_each_answer) putU32(d.data() + 16, getU32(d.data() + 16) + 0x80000000u);
      d[d.size() - 1] ^= 0x5A;  // a tag the attacker cannot make
      pending_forgery_ = true;
      ++forged;
    } else {
      d = board.sent().front();
      board.sent().pop_front();
      pending_forgery_ = false;
      last_genuine = d;
    }
    const std::size_t n = d.size() < capacity ? d.size() : capacity;
    std::memcpy(data, d.data(), n);
    return n;
  }

 private:
  std::uint32_t now_ms_ = 0;
  bool pending_forgery_ = false;
};

}  // namespace

TEST_GROUP(HostLink) {
  Measurement<N> m;
  Wire wire;
};

TEST(HostLink, OpensItsSessionAndTakesOnlyTheAnswerToItsLatestMeasurement) {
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
  host::FirmwareLink<N> link(wire, kTestKey);
  link.exchange(m, 1.0);
  const std::uint64_t session = link.sessionId();
  // The board reboots: no session. The host's frames are another session's.
  wire.board.reboot();
  for (int k = 0; k < host::FirmwareLink<N>::kMissesBeforeHandshake; ++k)
    CHECK_FALSE(link.tryExchange(m, 0.01));
  LONGS_EQUAL(3, wire.board.counters().wrong_session);
  // The next exchange opens a new session first, and is answered.
  const CommandMessage<N> c = link.exchange(m, 1.0);
  LONGS_EQUAL(1, c.measurement_sequence);
  LONGS_EQUAL(2, link.handshakes());
  CHECK(link.sessionId() != session);
  CHECK(link.sessionId() == wire.board.sessionId());
  LONGS_EQUAL(1, wire.board.ticks());
}
