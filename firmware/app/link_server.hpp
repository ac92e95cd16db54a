// The board's side of the link: datagrams in (UDP payloads, one frame each), one controller
// tick per valid measurement frame, one command frame out; and the watchdog.
//
// - Every byte goes through the FrameParser; rejected frames are counted and never reach
//   the controller. A valid frame that does not decode as a measurement (type, length,
//   joint count, flags) is counted as malformed and answered with nothing.
// - Each decoded measurement gives exactly one tick and one command frame whose
//   measurement_sequence is the measurement's sequence number.
// - A frame is never split across datagrams: one that a datagram leaves incomplete counts
//   as truncated (the bytes after its sync are searched again for a frame).
// - Watchdog: armed by the first valid measurement. When no valid measurement arrived for
//   more than `watchdog_ms`, the controller enters its safe state (safeCommand) and the board
//   sends a heartbeat command frame (kBoardWatchdog | kBoardHeartbeat, safe torques) every
//   `watchdog_ms` until measurements return. The sequence check restarts (a host that
//   restarted its numbering is accepted). The first measurement afterwards is ticked
//   normally: the controller leaves its safe state after `recovery_ticks` valid
//   measurements and re-anchors its reference on the measured pose (no snap back).
//
// `Board` provides static send(const uint8_t*, size_t) (one datagram to the host),
// counts() (a free-running timer), lock() / unlock(uint32_t) (interrupts around the tick)
// netCounters() (its network interface's, reported in every command frame) and linkCost()
// (timer counts it spent on the previous exchange outside the tick).
#pragma once

#include <cstdint>

#include "tandem/controller.hpp"
#include "tandem/protocol/frame_parser.hpp"
#include "tandem/protocol/messages.hpp"

namespace tandem::link {

struct LinkConfig {
  std::uint32_t watchdog_ms = 20;
};

template <class Robot, class Board>
class LinkServer {
 public:
  static constexpr int N = Robot::kJoints;

  // The model and state initialize() made (or will make before the first datagram).
  LinkServer(const ControllerModel<Robot>& model, ControllerState<N>& state) : model_(model), state_(state) {}

  void configure(const LinkConfig& config) { config_ = config; }

  // One datagram's payload.
  void receive(const std::uint8_t* data, std::size_t size, std::uint32_t now_ms) {
    for (std::size_t i = 0; i < size; ++i) {
      bool ready = parser_.push(data[i]);
      while (ready) {
        handle(parser_.frame(), now_ms);
        ready = parser_.poll();
      }
    }
    if (parser_.partial()) parser_.expire();
  }

  // Call whenever no datagram is waiting: the watchdog.
  void idle(std::uint32_t now_ms) {
    if (!armed_) return;
    if (!tripped_ && now_ms - last_valid_ms_ > config_.watchdog_ms) {
      tripped_ = true;
      ++watchdog_trips_;
      parser_.resetSequence();
      next_heartbeat_ms_ = now_ms;
    }
    if (tripped_ && static_cast<std::int32_t>(now_ms - next_heartbeat_ms_) >= 0) {
      next_heartbeat_ms_ = now_ms + config_.watchdog_ms;
      message_.measurement_sequence = 0;
      message_.board_status = protocol::kBoardWatchdog | protocol::kBoardHeartbeat;
      message_.tick_cost = 0;
      if (model_.valid()) {
        safeCommand(model_, state_, nullptr, 0, message_.command);
      } else {
        notInitializedCommand(message_.command);
      }
      send();
    }
  }

  bool tripped() const { return tripped_; }
  std::uint32_t ticks() const { return ticks_; }                     // measurements ticked
  std::uint32_t lastTickCost() const { return message_.tick_cost; }  // timer counts
  protocol::LinkCounters counters() const {
    return protocol::LinkCounters{parser_.counters(), malformed_, watchdog_trips_};
  }

 private:
  void handle(const protocol::Frame& frame, std::uint32_t now_ms) {
    if (protocol::decodeMeasurement(frame, measurement_) != protocol::DecodeError::kNone) {
      ++malformed_;
      return;
    }
    armed_ = true;
    tripped_ = false;
    last_valid_ms_ = now_ms;
    const std::uint32_t mask = Board::lock();
    const std::uint32_t start = Board::counts();
    tick(model_, state_, measurement_, message_.command);
    const std::uint32_t stop = Board::counts();
    Board::unlock(mask);
    message_.measurement_sequence = frame.sequence;
    message_.board_status = protocol::kBoardOk;
    message_.tick_cost = stop - start;
    ++ticks_;
    send();
  }

  void send() {
    message_.counters = counters();
    message_.net = Board::netCounters();
    message_.link_cost = Board::linkCost();
    const std::size_t length = protocol::encodeCommand(message_, payload_);
    const std::size_t size = protocol::encodeFrame(protocol::FrameType::kCommand, ++sequence_, payload_,
                                                   length, out_, sizeof out_);
    Board::send(out_, size);
  }

  const ControllerModel<Robot>& model_;
  ControllerState<N>& state_;
  LinkConfig config_;
  protocol::FrameParser parser_;
  Measurement<N> measurement_;
  protocol::CommandMessage<N> message_;
  std::uint8_t payload_[protocol::commandPayloadSize<N>()] = {};
  std::uint8_t out_[protocol::kHeaderSize + protocol::commandPayloadSize<N>() + protocol::kCrcSize] = {};
  std::uint32_t sequence_ = 0;
  std::uint32_t malformed_ = 0;
  std::uint32_t watchdog_trips_ = 0;
  std::uint32_t ticks_ = 0;
  std::uint32_t last_valid_ms_ = 0;
  std::uint32_t next_heartbeat_ms_ = 0;
  bool armed_ = false;
  bool tripped_ = false;
};

}  // namespace tandem::link
