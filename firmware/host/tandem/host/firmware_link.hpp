// The host's side of the link to a firmware image: measurement frames out, command
// frames in, through the same FrameParser the board uses.
#pragma once

#include <stdexcept>
#include <string>

#include "tandem/host/qemu_board.hpp"
#include "tandem/protocol/frame_parser.hpp"
#include "tandem/protocol/messages.hpp"

namespace tandem::host {

template <int N>
class FirmwareLink {
 public:
  explicit FirmwareLink(QemuBoard& board) : board_(board) {}

  // Sends `m` as the next measurement frame; returns its sequence number.
  std::uint32_t send(const Measurement<N>& m) {
    std::uint8_t payload[protocol::measurementPayloadSize<N>(kMaxObstacles, true)];
    const std::size_t length = protocol::encodeMeasurement(m, payload);
    std::uint8_t frame[protocol::kMaxFrame];
    const std::size_t size = protocol::encodeFrame(protocol::FrameType::kMeasurement, ++sequence_, payload,
                                                   length, frame, sizeof frame);
    board_.write(frame, size);
    return sequence_;
  }
  void sendRaw(const std::uint8_t* data, std::size_t size) { board_.write(data, size); }
  std::uint32_t nextSequence() { return ++sequence_; }

  // The next command frame within `timeout_s`; false on timeout.
  bool receive(protocol::CommandMessage<N>& out, double timeout_s) {
    for (;;) {
      while (pending_ < filled_) {
        if (parser_.push(buffer_[pending_++])) {
          if (protocol::decodeCommand(parser_.frame(), out) == protocol::DecodeError::kNone) return true;
          ++malformed_;
        }
      }
      pending_ = filled_ = 0;
      filled_ = board_.read(buffer_, sizeof buffer_, timeout_s);
      if (filled_ == 0) return false;
    }
  }

  // One measurement out, its command back; throws if none arrives within `timeout_s`.
  protocol::CommandMessage<N> exchange(const Measurement<N>& m, double timeout_s = 10.0) {
    const std::uint32_t sequence = send(m);
    protocol::CommandMessage<N> c;
    while (receive(c, timeout_s)) {
      if (c.measurement_sequence == sequence) return c;
    }
    throw std::runtime_error("no command frame for measurement " + std::to_string(sequence) +
                             " from the firmware; console: " + board_.console());
  }

  const protocol::ParserCounters& counters() const { return parser_.counters(); }
  std::uint32_t malformed() const { return malformed_; }

 private:
  QemuBoard& board_;
  protocol::FrameParser parser_;
  std::uint32_t sequence_ = 0;
  std::uint32_t malformed_ = 0;
  std::uint8_t buffer_[4096] = {};
  std::size_t filled_ = 0, pending_ = 0;
};

}  // namespace tandem::host
