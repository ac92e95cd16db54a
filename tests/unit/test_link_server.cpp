// The board's link server with a recording fake board: one tick and one command frame
// per valid measurement datagram, nothing for rejected frames, the watchdog's safe state,
// heartbeats and recovery. Runs on the host and on the target.
#include "support/fixtures.hpp"
#include "tandem/app/link_server.hpp"
#include "tandem/plants/gantry.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;
using namespace tandem::protocol;

namespace {

using test::N;

// Collects what the server sends and decodes it with the host's parser.
struct FakeBoard {
  static FrameParser* parser;
  static CommandMessage<N> last;
  static int commands;
  static std::uint32_t counts_now;
  static bool send(const std::uint8_t* data, std::size_t size) {
    for (std::size_t i = 0; i < size; ++i) {
      if (parser->push(data[i]) && decodeCommand(parser->frame(), last) == DecodeError::kNone) ++commands;
    }
    return true;
  }
  static void acceptSender() {}
  static std::uint64_t nonce() { return 77; }
  static std::uint32_t counts() { return counts_now += 1000; }
  static std::uint32_t lock() { return 7; }
  static void unlock(std::uint32_t mask) { LONGS_EQUAL(7, mask); }
  static net::NetCounters netCounters() {
    net::NetCounters n;
    n.endpoint.delivered = 41;  // a value the command frame must carry
    n.nic.link_up = 1;
    return n;
  }
  static std::uint32_t linkCost() { return 1234; }
};
FrameParser* FakeBoard::parser = nullptr;
CommandMessage<N> FakeBoard::last;
int FakeBoard::commands = 0;
std::uint32_t FakeBoard::counts_now = 0;

using FakeBoardServer = link::LinkServer<plants::Gantry<N>, FakeBoard>;

struct Wire {
  std::uint8_t data[kMaxFrame];
  std::size_t size = 0;
  void measurement(const Measurement<N>& m, std::uint32_t sequence) {
    std::uint8_t payload[measurementPayloadSize<N>(kMaxObstacles, true)];
    size = encodeFrame(FrameType::kMeasurement, sequence, payload, encodeMeasurement(m, payload), data,
                       sizeof data);
  }
  void send(FakeBoardServer& server, std::uint32_t now_ms) const { server.receive(data, size, now_ms); }
};

}  // namespace

TEST_GROUP(LinkServer) {
  plants::Gantry<N> robot;
  std::unique_ptr<codegen::TaskTables> tables = test::lineDemonstration(101, 0.3);
  ControllerParams<N> params;
  ControllerModel<plants::Gantry<N>> model;
  ControllerState<N> state;
  FrameParser host_parser;
  Measurement<N> m;

  void setup() override {
    FakeBoard::parser = &host_parser;
    FakeBoard::commands = 0;
    FakeBoard::counts_now = 0;
    params.input.recovery_ticks = 3;
    CHECK(initialize(robot, params, tables->demonstration(), test::identityPlacement(tables->demonstration()),
                     model, state)
              .ok());
  }
};

TEST(LinkServer, EveryValidMeasurementGivesOneCommandAndNothingElseDoes) {
  FakeBoardServer server(model, state);
  link::LinkConfig config;
  config.watchdog_ms = 20;
  server.configure(config);
  Wire w;
  for (std::uint32_t k = 1; k <= 5; ++k) {
    w.measurement(m, k);
    w.send(server, k);
  }
  LONGS_EQUAL(5, FakeBoard::commands);
  LONGS_EQUAL(5, FakeBoard::last.measurement_sequence);
  LONGS_EQUAL(1000, FakeBoard::last.tick_cost);  // the timer around the tick
  LONGS_EQUAL(kBoardOk, FakeBoard::last.board_status);
  CHECK(FakeBoard::last.command.tau.allFinite());
  // Replayed, corrupted and wrong-type frames: counted, no command.
  w.send(server, 6);
  w.measurement(m, 6);
  w.data[12] ^= 1;
  w.send(server, 6);
  std::uint8_t payload[8] = {};
  w.size = encodeFrame(FrameType::kCommand, 7, payload, sizeof payload, w.data, sizeof w.data);
  w.send(server, 6);
  LONGS_EQUAL(5, FakeBoard::commands);
  const LinkCounters c = server.counters();
  LONGS_EQUAL(1, c.parser.replayed);
  LONGS_EQUAL(1, c.parser.corrupted);
  LONGS_EQUAL(1, c.malformed);
  // A datagram that ends inside its frame: truncated at once (a frame is never split
  // across datagrams), not answered.
  w.measurement(m, 8);
  server.receive(w.data, w.size / 2, 7);
  LONGS_EQUAL(1, server.counters().parser.truncated);
  LONGS_EQUAL(5, FakeBoard::commands);
  // Two frames in one datagram: both ticked, in order.
  Wire second;
  w.measurement(m, 9);
  second.measurement(m, 10);
  std::uint8_t both[2 * kMaxFrame];
  for (std::size_t i = 0; i < w.size; ++i) both[i] = w.data[i];
  for (std::size_t i = 0; i < second.size; ++i) both[w.size + i] = second.data[i];
  server.receive(both, w.size + second.size, 14);
  LONGS_EQUAL(7, FakeBoard::commands);
  LONGS_EQUAL(10, FakeBoard::last.measurement_sequence);
  LONGS_EQUAL(1, FakeBoard::last.counters.parser.truncated);
  LONGS_EQUAL(1, FakeBoard::last.counters.malformed);
  // The board's network counters travel in every command frame.
  LONGS_EQUAL(41, FakeBoard::last.net.endpoint.delivered);
  LONGS_EQUAL(1234, FakeBoard::last.link_cost);
  LONGS_EQUAL(1, FakeBoard::last.net.nic.link_up);
}

TEST(LinkServer, WatchdogEntersTheSafeStateSendsHeartbeatsAndRecovers) {
  FakeBoardServer server(model, state);
  link::LinkConfig config;
  config.watchdog_ms = 20;
  server.configure(config);
  server.idle(1000);  // not armed before the first measurement
  LONGS_EQUAL(0, FakeBoard::commands);
  Wire w;
  w.measurement(m, 1);
  w.send(server, 1000);
  LONGS_EQUAL(1, FakeBoard::commands);
  server.idle(1020);
  CHECK_FALSE(server.tripped());
  server.idle(1021);  // more than 20 ms without a valid measurement
  CHECK(server.tripped());
  LONGS_EQUAL(2, FakeBoard::commands);  // the first heartbeat at once
  LONGS_EQUAL(kBoardWatchdog | kBoardHeartbeat, FakeBoard::last.board_status);
  LONGS_EQUAL(0, FakeBoard::last.measurement_sequence);
  CHECK((FakeBoard::last.command.status & kStatusSafeState) != 0);
  LONGS_EQUAL(1, FakeBoard::last.counters.watchdog_trips);
  CHECK(state.safe);
  server.idle(1030);
  LONGS_EQUAL(2, FakeBoard::commands);
  server.idle(1041);  // one heartbeat per watchdog period
  LONGS_EQUAL(3, FakeBoard::commands);
  // Frames return, numbered afresh (the sequence check restarted): accepted; the controller
  // recovers after recovery_ticks.
  for (std::uint32_t k = 1; k <= 4; ++k) {
    w.measurement(m, 100 + k);
    w.send(server, 1050 + k);
    CHECK_FALSE(server.tripped());
    LONGS_EQUAL(kBoardOk, FakeBoard::last.board_status);
    if (k < 3) CHECK((FakeBoard::last.command.status & kStatusRecovering) != 0);
  }
  CHECK((FakeBoard::last.command.status & kStatusSafeState) == 0);
  CHECK_FALSE(state.safe);
  LONGS_EQUAL(1, server.counters().watchdog_trips);
  // A second trip asks for the same run of valid measurements again.
  server.idle(1080);
  CHECK(server.tripped());
  int recovering = 0;
  for (std::uint32_t k = 1; k <= 4; ++k) {
    w.measurement(m, 200 + k);
    w.send(server, 1080 + k);
    recovering += (FakeBoard::last.command.status & kStatusRecovering) != 0 ? 1 : 0;
  }
  LONGS_EQUAL(params.input.recovery_ticks - 1, recovering);
  LONGS_EQUAL(2, server.counters().watchdog_trips);
}
