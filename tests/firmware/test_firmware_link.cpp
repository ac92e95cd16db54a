// The firmware image under QEMU over its serial socket: rejected frames are counted and
// never answered, every valid measurement is answered once, and the watchdog's safe state
// and recovery. Needs the firmware build (TANDEM_FIRMWARE_IMAGE).
#include <chrono>
#include <thread>

#include "fr3_setup.hpp"
#include "tandem/host/firmware_link.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;
using namespace tandem::protocol;

namespace {

// A valid measurement near the FR3's ready posture, moving slowly.
Measurement<7> measurement(int k) {
  ControllerParams<7> p;
  firmware::configureForFr3(p);
  Measurement<7> m;
  m.qdot.setConstant(0.01);
  m.q = p.null_space.posture + 0.001 * k * m.qdot;
  return m;
}

std::size_t frame(std::uint32_t sequence, const Measurement<7>& m, std::uint8_t* out) {
  std::uint8_t payload[measurementPayloadSize<7>(kMaxObstacles, true)];
  return encodeFrame(FrameType::kMeasurement, sequence, payload, encodeMeasurement(m, payload), out,
                     kMaxFrame);
}

void sleepMs(int ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }

host::QemuOptions options(const char* watchdog) {
  host::QemuOptions o;
  o.image = TANDEM_FIRMWARE_IMAGE;
  o.settings = {watchdog};
  return o;
}

}  // namespace

TEST_GROUP(FirmwareLink){};

TEST(FirmwareLink, CountsAndDropsBadFramesAndAnswersEachValidOneOnce) {
  host::QemuBoard board(options("watchdog_ms=10000"));
  host::FirmwareLink<7> link(board);
  CommandMessage<7> reply = link.exchange(measurement(1));  // sequence 1
  LONGS_EQUAL(1, reply.measurement_sequence);
  std::uint8_t f[kMaxFrame];
  std::size_t n = frame(2, measurement(2), f);
  f[20] ^= 0x40;  // corrupted payload
  link.sendRaw(f, n);
  n = frame(3, measurement(3), f);
  link.sendRaw(f, n / 2);  // truncated: half, then silence
  sleepMs(50);
  n = frame(4, measurement(4), f);
  f[8] = 0xFF;  // oversized length field
  f[9] = 0xFF;
  link.sendRaw(f, n);
  n = frame(1, measurement(5), f);  // replayed (sequence 1 again)
  link.sendRaw(f, n);
  reply = link.exchange(measurement(6));  // sequence 2: accepted (newer than 1)
  LONGS_EQUAL(2, reply.measurement_sequence);
  n = frame(1, measurement(7), f);  // out of order (older than 2)
  link.sendRaw(f, n);
  reply = link.exchange(measurement(8));  // sequence 3
  LONGS_EQUAL(3, reply.measurement_sequence);
  LONGS_EQUAL(3, reply.counters.parser.frames);
  // The half frame counts as truncated when the board saw the 5 ms of silence after it;
  // if QEMU delivered the next bytes before that (a loaded host), it absorbed them and
  // counts as corrupted. (LinkServer's unit test covers the timeout deterministically.)
  LONGS_EQUAL(2, reply.counters.parser.corrupted + reply.counters.parser.truncated);
  CHECK(reply.counters.parser.truncated <= 1);
  LONGS_EQUAL(1, reply.counters.parser.oversized);
  LONGS_EQUAL(1, reply.counters.parser.replayed);
  LONGS_EQUAL(1, reply.counters.parser.out_of_order);
  LONGS_EQUAL(0, reply.counters.watchdog_trips);
  CHECK((reply.command.status & kStatusSafeState) == 0);
  CHECK(reply.command.tau.allFinite());
  // Nothing else was sent: no answer to any rejected frame.
  CommandMessage<7> extra;
  CHECK_FALSE(link.receive(extra, 0.3));
  LONGS_EQUAL(0, link.counters().corrupted);  // and what the board sent was clean
}

TEST(FirmwareLink, WatchdogHoldsTheSafeStateUntilMeasurementsReturn) {
  host::QemuBoard board(options("watchdog_ms=500"));
  host::FirmwareLink<7> link(board);
  int k = 0;
  for (; k < 5; ++k) link.exchange(measurement(k));
  sleepMs(1700);  // silence: the watchdog trips and sends heartbeats
  CommandMessage<7> beat;
  int heartbeats = 0;
  while (link.receive(beat, 0.05)) {
    CHECK((beat.board_status & kBoardWatchdog) != 0);
    CHECK((beat.board_status & kBoardHeartbeat) != 0);
    CHECK((beat.command.status & kStatusSafeState) != 0);
    LONGS_EQUAL(1, beat.counters.watchdog_trips);
    ++heartbeats;
  }
  CHECK(heartbeats >= 2);
  // Measurements again: answered at once, safe until recovery_ticks valid ones, then normal.
  ControllerParams<7> p;
  int recovering = 0;
  CommandMessage<7> reply;
  for (int j = 0; j < p.input.recovery_ticks + 5; ++j, ++k) {
    reply = link.exchange(measurement(k));
    LONGS_EQUAL(kBoardOk, reply.board_status);
    recovering += (reply.command.status & kStatusRecovering) != 0 ? 1 : 0;
  }
  LONGS_EQUAL(p.input.recovery_ticks - 1, recovering);
  CHECK((reply.command.status & kStatusSafeState) == 0);
  LONGS_EQUAL(1, reply.counters.watchdog_trips);
}

TEST(FirmwareLink, NamesAMissingImage) {
  host::QemuOptions o;
  o.image = "/nonexistent/tandem-firmware.elf";
  try {
    host::QemuBoard board(o);
    FAIL("started without an image");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find("/nonexistent/tandem-firmware.elf") != std::string::npos);
  }
}
