// libFuzzer target for the board's link: arbitrary bytes through the LinkServer (its
// FrameParser, the measurement decoder and the controller on a gantry robot). Checks that
// every delivered frame is intact and newer than the last, and that every command the
// board sends is finite and decodes (the controller never outputs NaN). Two bytes 0xFF in
// a row end a datagram and advance the board's clock by 10 ms (the watchdog's paths). Runs
// under floating-point traps (fp_traps.hpp): the controller must not compute a NaN or an
// infinity from whatever the link delivers.
#include <cstdint>
#include <cstdlib>

#include "fp_traps.hpp"
#include "gantry_controller.hpp"
#include "tandem/app/link_server.hpp"
#include "tandem/plants/gantry.hpp"
#include "tandem/protocol/crc32.hpp"

using namespace tandem;

namespace {

constexpr int N = 7;

struct CheckingBoard {
  static protocol::FrameParser* parser;
  static void acceptSender() {}
  static std::uint64_t nonce() { return 1; }
  static bool send(const std::uint8_t* data, std::size_t size) {
    for (std::size_t i = 0; i < size; ++i) {
      if (!parser->push(data[i])) continue;
      protocol::CommandMessage<N> c;
      if (protocol::decodeCommand(parser->frame(), c) != protocol::DecodeError::kNone) std::abort();
      if (!c.command.tau.allFinite() || !std::isfinite(c.command.alpha_h) ||
          !std::isfinite(c.command.tank_energy)) {
        std::abort();  // the controller must never output NaN
      }
    }
    return true;
  }
  static std::uint32_t counts() { return 0; }
  static std::uint32_t lock() { return 0; }
  static void unlock(std::uint32_t) {}
  static net::NetCounters netCounters() { return {}; }
  static std::uint32_t linkCost() { return 0; }
};
protocol::FrameParser* CheckingBoard::parser = nullptr;

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fuzz::trapFloatingPointFaults();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::GantryController c;
  protocol::FrameParser host_parser;
  CheckingBoard::parser = &host_parser;
  link::LinkServer<plants::Gantry<N>, CheckingBoard> server(c.model, c.state);
  server.configure(link::LinkConfig{});

  // The parser on its own: what it delivers is intact and in order.
  protocol::FrameParser parser;
  bool have = false;
  std::uint32_t last = 0;
  std::uint32_t now = 0;
  std::size_t datagram = 0;  // start of the current datagram: "FF FF" separates them
  for (std::size_t i = 0; i < size; ++i) {
    if (i > 0 && data[i] == 0xFF && data[i - 1] == 0xFF) {
      server.receive(data + datagram, i - datagram, now);
      datagram = i;
      now += 10;
      parser.expire();
      server.idle(now);
    }
    bool ready = parser.push(data[i]);
    while (ready) {
      const protocol::Frame& f = parser.frame();
      if (f.length > protocol::kMaxPayload) std::abort();
      const std::uint8_t* start = f.payload - protocol::kHeaderSize;
      if (protocol::crc32(start + 2, protocol::kHeaderSize - 2 + f.length) !=
          protocol::getU32(f.payload + f.length)) {
        std::abort();
      }
      if (have && static_cast<std::int32_t>(f.sequence - last) <= 0) std::abort();
      have = true;
      last = f.sequence;
      Measurement<N> m;
      if (protocol::decodeMeasurement(f, m) == protocol::DecodeError::kNone) {
        std::uint8_t again[protocol::measurementPayloadSize<N>(kMaxObstacles, true)];
        const std::size_t n = protocol::encodeMeasurement(m, again);
        if (n != f.length) std::abort();
      }
      ready = parser.poll();
    }
  }
  server.receive(data + datagram, size - datagram, now);
  server.idle(now + 1000);
  return 0;
}
