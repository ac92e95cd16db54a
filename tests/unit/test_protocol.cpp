// The link's frames, parser and messages: every rejection reason, resynchronisation, and
// that only valid, newer frames come through. Runs on the host and on the target.
#include <cstring>

#include "tandem/protocol/crc32.hpp"
#include "tandem/protocol/frame_parser.hpp"
#include "tandem/protocol/messages.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;
using namespace tandem::protocol;

namespace {

struct Bytes {
  std::uint8_t data[4 * kMaxFrame];
  std::size_t size = 0;
  void frame(std::uint32_t sequence, std::size_t length = 8, FrameType type = FrameType::kMeasurement) {
    std::uint8_t payload[kMaxPayload];
    for (std::size_t i = 0; i < length; ++i) payload[i] = static_cast<std::uint8_t>(i * 7 + sequence);
    size += encodeFrame(type, sequence, payload, length, data + size, sizeof data - size);
  }
};

// Feeds all bytes; returns the number of frames delivered and the last one's sequence.
int feed(FrameParser& parser, const Bytes& b, std::uint32_t* last = nullptr) {
  int frames = 0;
  for (std::size_t i = 0; i < b.size; ++i) {
    bool ready = parser.push(b.data[i]);
    while (ready) {
      ++frames;
      if (last) *last = parser.frame().sequence;
      ready = parser.poll();
    }
  }
  return frames;
}

}  // namespace

TEST_GROUP(Protocol){};

TEST(Protocol, Crc32HasTheStandardCheckValue) {
  const char* text = "123456789";
  LONGS_EQUAL(0xCBF43926u, crc32(reinterpret_cast<const std::uint8_t*>(text), 9));
  // Incremental equals one pass.
  const std::uint32_t first = crc32(reinterpret_cast<const std::uint8_t*>(text), 4);
  LONGS_EQUAL(0xCBF43926u, crc32(reinterpret_cast<const std::uint8_t*>(text) + 4, 5, first));
}

TEST(Protocol, DeliversValidFramesInOrderAndCountsLostOnes) {
  Bytes b;
  b.frame(1);
  b.frame(2, 0);
  b.frame(5, kMaxPayload);
  FrameParser parser;
  std::uint32_t last = 0;
  LONGS_EQUAL(3, feed(parser, b, &last));
  LONGS_EQUAL(5, last);
  LONGS_EQUAL(kMaxPayload, parser.frame().length);
  LONGS_EQUAL(3, parser.counters().frames);
  LONGS_EQUAL(2, parser.counters().lost);
  CHECK_FALSE(parser.partial());
}

TEST(Protocol, RejectsCorruptedFramesAndResynchronises) {
  for (std::size_t flip = 2; flip < 10 + 8 + 4; ++flip) {  // every byte after the sync
    Bytes b;
    b.frame(1);
    b.data[flip] ^= 0x10;
    b.frame(2);
    FrameParser parser;
    std::uint32_t last = 0;
    LONGS_EQUAL(1, feed(parser, b, &last));
    LONGS_EQUAL(2, last);
    const ParserCounters& c = parser.counters();
    LONGS_EQUAL(1, c.corrupted + c.bad_version + c.oversized);
  }
}

TEST(Protocol, RejectsOversizedAndWrongVersionFrames) {
  Bytes b;
  b.frame(1);
  b.data[8] = 0xFF;  // length 0x..FF > kMaxPayload with the next byte
  b.data[9] = 0xFF;
  b.frame(2);
  b.data[b.size - (10 + 8 + 4) + 2] = kVersion + 1;
  b.frame(3);
  FrameParser parser;
  std::uint32_t last = 0;
  LONGS_EQUAL(1, feed(parser, b, &last));
  LONGS_EQUAL(3, last);
  LONGS_EQUAL(1, parser.counters().oversized);
  LONGS_EQUAL(1, parser.counters().bad_version);
}

TEST(Protocol, RejectsReplayedAndOutOfOrderFrames) {
  Bytes b;
  b.frame(10);
  b.frame(10);  // replayed
  b.frame(9);   // older
  b.frame(11);
  FrameParser parser;
  std::uint32_t last = 0;
  LONGS_EQUAL(2, feed(parser, b, &last));
  LONGS_EQUAL(11, last);
  LONGS_EQUAL(1, parser.counters().replayed);
  LONGS_EQUAL(1, parser.counters().out_of_order);
  // Sequence numbers wrap: 0 follows 0xFFFFFFFF.
  Bytes w;
  w.frame(0xFFFFFFFFu);
  w.frame(0);
  FrameParser wrap;
  LONGS_EQUAL(2, feed(wrap, w));
  // After resetSequence() any number is accepted once.
  parser.resetSequence();
  Bytes again;
  again.frame(1);
  LONGS_EQUAL(1, feed(parser, again));
}

TEST(Protocol, CountsTruncatedFramesAndFindsTheNextOne) {
  Bytes b;
  b.frame(1, 40);
  b.size -= 15;  // cut short, and the next frame follows at once
  b.frame(2);
  FrameParser parser;
  std::uint32_t last = 0;
  LONGS_EQUAL(1, feed(parser, b, &last));  // the cut frame's CRC covers the next one's start
  LONGS_EQUAL(2, last);
  // Cut short, then silence: expire() counts it as truncated.
  Bytes c;
  c.frame(3, 40);
  c.size -= 1;
  LONGS_EQUAL(0, feed(parser, c));
  CHECK(parser.partial());
  parser.expire();
  CHECK_FALSE(parser.partial());
  LONGS_EQUAL(1, parser.counters().truncated);
}

TEST(Protocol, SurvivesNoiseWithoutDeliveringGarbage) {
  // Pseudo-random bytes (with many sync bytes) never yield a frame; a valid one after them does.
  Bytes b;
  std::uint32_t x = 12345;
  for (int i = 0; i < 1500; ++i) {
    x = x * 1103515245u + 12345u;
    const std::uint8_t r = static_cast<std::uint8_t>(x >> 24);
    b.data[b.size++] = (r & 3) == 0 ? kSync0 : ((r & 3) == 1 ? kSync1 : r);
  }
  b.frame(7);
  FrameParser parser;
  std::uint32_t last = 0;
  LONGS_EQUAL(1, feed(parser, b, &last));
  LONGS_EQUAL(7, last);
  CHECK(parser.counters().discarded_bytes > 100);
}

TEST(Protocol, MeasurementRoundTripsBitExactly) {
  Measurement<7> m;
  for (int i = 0; i < 7; ++i) {
    m.q[i] = 0.1 * i - 0.3;
    m.qdot[i] = -1e-17 * i;
  }
  m.w_est << 1, 2, 3, 4, 5, 6;
  m.w_s << -1, -2, -3, 1e300, 5e-324, -0.0;
  m.obstacle_count = 2;
  m.obstacles[0] = Obstacle{Vec3(0.5, 0.1, 0.2), 0.05, true};
  m.obstacles[1] = Obstacle{Vec3(-0.5, 0.1, 0.2), 0.04, false};
  m.has_start_goal = true;
  m.x_start << 0.4, -0.2, 0.3;
  m.x_goal << 0.6, 0.2, 0.1;
  std::uint8_t payload[measurementPayloadSize<7>(kMaxObstacles, true)];
  const std::size_t length = encodeMeasurement(m, payload);
  LONGS_EQUAL(measurementPayloadSize<7>(2, true), length);
  Frame f{FrameType::kMeasurement, 42, payload, length};
  Measurement<7> d;
  CHECK(decodeMeasurement(f, d) == DecodeError::kNone);
  LONGS_EQUAL(42, d.counter);
  CHECK(d.q == m.q);
  CHECK(d.qdot == m.qdot);
  CHECK(d.w_est == m.w_est);
  CHECK(std::memcmp(d.w_s.data(), m.w_s.data(), sizeof(double) * 6) == 0);  // -0.0 and denormals too
  LONGS_EQUAL(2, d.obstacle_count);
  CHECK(d.obstacles[0].center == m.obstacles[0].center);
  CHECK(d.obstacles[0].active);
  CHECK_FALSE(d.obstacles[1].active);
  CHECK_FALSE(d.obstacles[2].active);
  CHECK(d.has_start_goal);
  CHECK(d.x_goal == m.x_goal);
}

TEST(Protocol, MalformedMeasurementsAreNamedAndLeaveTheMeasurementUnchanged) {
  Measurement<7> m;
  std::uint8_t payload[measurementPayloadSize<7>(kMaxObstacles, true)];
  const std::size_t length = encodeMeasurement(m, payload);
  Measurement<7> d;
  d.counter = 99;
  Frame f{FrameType::kCommand, 1, payload, length};
  CHECK(decodeMeasurement(f, d) == DecodeError::kType);
  f.type = FrameType::kMeasurement;
  f.length = length - 1;
  CHECK(decodeMeasurement(f, d) == DecodeError::kLength);
  f.length = length;
  payload[0] = 6;
  CHECK(decodeMeasurement(f, d) == DecodeError::kJointCount);
  payload[0] = 7;
  payload[2] = kMaxObstacles + 1;
  CHECK(decodeMeasurement(f, d) == DecodeError::kObstacleCount);
  payload[2] = 1;  // one obstacle announced, none in the payload
  CHECK(decodeMeasurement(f, d) == DecodeError::kLength);
  payload[2] = 0;
  payload[1] = 2;
  CHECK(decodeMeasurement(f, d) == DecodeError::kFlags);
  payload[1] = 0;
  payload[3] = 0xF0;
  CHECK(decodeMeasurement(f, d) == DecodeError::kFlags);
  LONGS_EQUAL(99, d.counter);
  STRCMP_EQUAL("joint count does not match the robot", toString(DecodeError::kJointCount));
  STRCMP_EQUAL("unknown flag bits", toString(DecodeError::kFlags));
  STRCMP_EQUAL("none", toString(DecodeError::kNone));
  STRCMP_EQUAL("unexpected frame type", toString(DecodeError::kType));
  STRCMP_EQUAL("payload length does not match the frame type", toString(DecodeError::kLength));
  STRCMP_EQUAL("obstacle count above the maximum", toString(DecodeError::kObstacleCount));
}

TEST(Protocol, CommandRoundTrips) {
  CommandMessage<7> c;
  c.measurement_sequence = 77;
  c.board_status = kBoardWatchdog | kBoardHeartbeat;
  c.tick_cost = 123456;
  c.command.tau << 1, -2, 3, -4, 5, -6, 7.5;
  c.command.alpha_h = 0.25;
  c.command.tank_energy = 42.5;
  c.command.status = kStatusSafeState | kStatusTorqueLimited;
  c.command.i_min = -1;
  c.command.x_ref << 0.5, -0.25, 0.125;
  c.command.w_ref << 0, 0, -15, 0.5, 0, 0;
  c.counters.parser.corrupted = 3;
  c.counters.watchdog_trips = 2;
  c.counters.session.auth_failed = 5;
  c.counters.max_idle_gap_ms = 6;
  c.net.endpoint.received = 9;
  c.net.endpoint.source = 4;
  c.net.nic.link_up = 1;
  c.link_cost = 4321;
  std::uint8_t payload[commandPayloadSize<7>()];
  LONGS_EQUAL(commandPayloadSize<7>(), encodeCommand(c, payload));
  CommandMessage<7> d;
  CHECK(decodeCommand(Frame{FrameType::kCommand, 1, payload, sizeof payload}, d) == DecodeError::kNone);
  LONGS_EQUAL(77, d.measurement_sequence);
  LONGS_EQUAL(c.board_status, d.board_status);
  LONGS_EQUAL(123456, d.tick_cost);
  CHECK(d.command.tau == c.command.tau);
  DOUBLES_EQUAL(0.25, d.command.alpha_h, 0.0);
  DOUBLES_EQUAL(42.5, d.command.tank_energy, 0.0);
  LONGS_EQUAL(c.command.status, d.command.status);
  LONGS_EQUAL(-1, d.command.i_min);
  CHECK(d.command.x_ref == c.command.x_ref);
  CHECK(d.command.w_ref == c.command.w_ref);
  // The README's layout: 24 bytes of head, 18 reals, 27 link and 26 network counters, the link cost.
  constexpr std::size_t kCounters = 24 + 8 * 18;
  LONGS_EQUAL(kCounters + 4 * 27 + 4 * 26 + 4, sizeof payload);
  LONGS_EQUAL(3, d.counters.parser.corrupted);
  LONGS_EQUAL(2, d.counters.watchdog_trips);
  LONGS_EQUAL(5, d.counters.session.auth_failed);
  LONGS_EQUAL(5, getU32(payload + kCounters + 4 * 18));  // the 19th link counter
  LONGS_EQUAL(6, d.counters.max_idle_gap_ms);
  LONGS_EQUAL(6, getU32(payload + kCounters + 4 * 26));  // the last link counter
  LONGS_EQUAL(9, d.net.endpoint.received);
  LONGS_EQUAL(4, d.net.endpoint.source);  // the last endpoint counter
  LONGS_EQUAL(1, d.net.nic.link_up);      // the last on the wire
  LONGS_EQUAL(1, getU32(payload + kCounters + 4 * 27 + 4 * 25));
  LONGS_EQUAL(4321, d.link_cost);
  LONGS_EQUAL(4321, getU32(payload + kCounters + 4 * 27 + 4 * 26));
  CHECK(decodeCommand(Frame{FrameType::kMeasurement, 1, payload, sizeof payload}, d) == DecodeError::kType);
  CHECK(decodeCommand(Frame{FrameType::kCommand, 1, payload, sizeof payload - 4}, d) == DecodeError::kLength);
  payload[20] = 6;
  CHECK(decodeCommand(Frame{FrameType::kCommand, 1, payload, sizeof payload}, d) == DecodeError::kJointCount);
  // encodeFrame refuses what does not fit.
  std::uint8_t small[16];
  LONGS_EQUAL(0, encodeFrame(FrameType::kCommand, 1, payload, sizeof payload, small, sizeof small));
  LONGS_EQUAL(0, encodeFrame(FrameType::kCommand, 1, payload, kMaxPayload + 1, small, sizeof small));
}
