// The host's side of the link to a board: measurement frames out, command frames in, one
// frame per datagram, through the same FrameParser the board uses.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

#include "tandem/host/transport.hpp"
#include "tandem/protocol/frame_parser.hpp"
#include "tandem/protocol/messages.hpp"

namespace tandem::host {

template <int N>
class FirmwareLink {
 public:
  explicit FirmwareLink(Transport& transport) : transport_(transport) {}

  // Sends `m` as the next measurement frame; returns its sequence number.
  std::uint32_t send(const Measurement<N>& m) {
    std::uint8_t payload[protocol::measurementPayloadSize<N>(kMaxObstacles, true)];
    const std::size_t length = protocol::encodeMeasurement(m, payload);
    std::uint8_t frame[protocol::kMaxFrame];
    const std::size_t size = protocol::encodeFrame(protocol::FrameType::kMeasurement, ++sequence_, payload,
                                                   length, frame, sizeof frame);
    transport_.send(frame, size);
    return sequence_;
  }
  void sendRaw(const std::uint8_t* data, std::size_t size) { transport_.send(data, size); }
  std::uint32_t nextSequence() { return ++sequence_; }

  // The next command frame within `timeout_s`; false on timeout.
  bool receive(protocol::CommandMessage<N>& out, double timeout_s) {
    for (;;) {
      const std::size_t n = transport_.receive(buffer_, sizeof buffer_, timeout_s);
      if (n == 0) return false;
      bool found = false;
      for (std::size_t i = 0; i < n; ++i) {
        bool ready = parser_.push(buffer_[i]);
        while (ready) {
          if (protocol::decodeCommand(parser_.frame(), out) == protocol::DecodeError::kNone)
            found = true;
          else
            ++malformed_;
          ready = parser_.poll();
        }
      }
      if (parser_.partial()) parser_.expire();
      if (found) return true;
    }
  }

  // One measurement out, its command back within `timeout_s`. Heartbeats and answers to
  // earlier measurements on the way are skipped (the latest is kept: lastCommand()).
  // Nothing if no answer came, or none can (the transport did not deliver the measurement).
  std::optional<protocol::CommandMessage<N>> tryExchange(const Measurement<N>& m, double timeout_s) {
    const std::uint32_t sequence = send(m);
    if (!transport_.lastSendDelivered()) return std::nullopt;
    protocol::CommandMessage<N> c;
    while (receive(c, timeout_s)) {
      last_ = c;
      if ((c.board_status & protocol::kBoardHeartbeat) != 0) {
        ++heartbeats_;
      } else if (c.measurement_sequence == sequence) {
        ++answers_;
        return c;
      } else {
        ++stale_answers_;  // an answer to an earlier measurement, come late
      }
    }
    return std::nullopt;
  }

  // As tryExchange, but throws if no answer arrives within `timeout_s`.
  protocol::CommandMessage<N> exchange(const Measurement<N>& m, double timeout_s = 10.0) {
    if (auto c = tryExchange(m, timeout_s)) return *c;
    throw std::runtime_error("no command frame for measurement " + std::to_string(sequence_) +
                             " from the board; " + transport_.diagnostics());
  }

  const std::optional<protocol::CommandMessage<N>>& lastCommand() const { return last_; }
  const protocol::ParserCounters& counters() const { return parser_.counters(); }
  std::uint32_t malformed() const { return malformed_; }
  std::uint64_t answers() const { return answers_; }             // answers to the awaited measurement
  std::uint64_t staleAnswers() const { return stale_answers_; }  // answers to earlier ones
  std::uint64_t heartbeats() const { return heartbeats_; }

 private:
  Transport& transport_;
  protocol::FrameParser parser_;
  std::uint32_t sequence_ = 0;
  std::uint32_t malformed_ = 0;
  std::uint64_t answers_ = 0, stale_answers_ = 0, heartbeats_ = 0;
  std::uint8_t buffer_[2048] = {};
  std::optional<protocol::CommandMessage<N>> last_;
};

}  // namespace tandem::host
