// The board's side of the link: datagrams in (UDP payloads), one controller tick per
// accepted measurement, one command frame out; and the watchdog.
//
// Two framings (firmware/protocol/README.md):
// - Authenticated (version 3, the product's): one frame per datagram under a session
//   (session.hpp). A datagram that is not a frame of the live session, newer than any before
//   it, changes nothing but its counter: no reply, no reply address learned, no watchdog
//   refresh. A hello is answered only while the link is unarmed or its watchdog tripped.
// - Unauthenticated (version 2, development images only: a release image's build refuses
//   it): every byte through the FrameParser, CRC-checked.
// - Each decoded measurement gives at most one tick and one command frame whose
//   measurement_sequence is the measurement's sequence number. A measurement that arrives
//   sooner than `min_tick_interval` after the last ticked one is dropped (`too_early`: a
//   flood of valid frames cannot run the tick faster), one served later than `max_age`
//   after its arrival too (`late`: a frame that sat in the queue is not fresh).
// - Watchdog: armed by the first ticked measurement. When none was ticked for more than
//   `watchdog_ms`, the controller enters its safe state (safeCommand) and the board sends a
//   heartbeat command frame (kBoardWatchdog | kBoardHeartbeat, safe torques) every
//   `watchdog_ms` until measurements return. The first measurement afterwards is ticked
//   normally: the controller leaves its safe state after `recovery_ticks` valid
//   measurements and re-anchors its reference on the measured pose (no snap back). The
//   authenticated link keeps its sequence numbers across a trip (a recorded frame stays
//   old); the unauthenticated one restarts its check (a host that restarted is accepted).
//
// `Board` provides static send(const uint8_t*, size_t) -> bool (one datagram to the
// accepted sender; false if the interface did not take it), acceptSender() (the sender of
// the datagram being received becomes the address answers go to), nonce() (a fresh random
// 64-bit number, never 0), counts() (a free-running timer), lock() / unlock(uint32_t)
// (interrupts around the tick), netCounters() (its network interface's, reported in every
// command frame) and linkCost() (timer counts it spent on the previous exchange outside the
// tick).
#pragma once

#include <cstdint>

#include "tandem/controller.hpp"
#include "tandem/protocol/frame_parser.hpp"
#include "tandem/protocol/messages.hpp"
#include "tandem/protocol/session.hpp"

namespace tandem::link {

// Whether a build may run the unauthenticated link: development builds only.
#ifdef TANDEM_RELEASE_IMAGE
constexpr bool kUnauthenticatedAllowed = false;
#else
constexpr bool kUnauthenticatedAllowed = true;
#endif

struct LinkConfig {
  std::uint32_t watchdog_ms = 20;
  std::uint32_t min_tick_interval = 0;  // timer counts between ticked measurements at least (0: any)
  std::uint32_t max_age = 0;            // timer counts from arrival to service at most (0: any)
};

template <class Robot, class Board>
class LinkServer {
 public:
  static constexpr int N = Robot::kJoints;

  // The authenticated link under `key`. The model and state are initialize()'s (made before
  // the first datagram).
  LinkServer(const ControllerModel<Robot>& model, ControllerState<N>& state,
             const protocol::ProvisionedKey& key)
      : model_(model), state_(state), session_(key.key, key.id), authenticated_(true) {}
  // The unauthenticated link (development builds only).
  template <class R = Robot>
  LinkServer(const ControllerModel<R>& model, ControllerState<N>& state)
      : model_(model), state_(state), session_(protocol::SipHashKey{}, 0), authenticated_(false) {
    static_assert(kUnauthenticatedAllowed && sizeof(R) > 0, "a release build has no unauthenticated link");
  }

  void configure(const LinkConfig& config) { config_ = config; }
  bool authenticated() const { return authenticated_; }

  // One datagram's payload, received at timer count `arrival` and served at `now_ms`.
  void receive(const std::uint8_t* data, std::size_t size, std::uint32_t now_ms, std::uint32_t arrival) {
    if (authenticated_) {
      receiveAuthenticated(data, size, now_ms, arrival);
      return;
    }
    if constexpr (kUnauthenticatedAllowed) {
      for (std::size_t i = 0; i < size; ++i) {
        bool ready = parser_.push(data[i]);
        while (ready) {
          const protocol::Frame& f = parser_.frame();
          handleMeasurement(f.type, f.sequence, f.payload, f.length, now_ms, arrival);
          ready = parser_.poll();
        }
      }
      if (parser_.partial()) parser_.expire();
    }
  }
  void receive(const std::uint8_t* data, std::size_t size, std::uint32_t now_ms) {
    receive(data, size, now_ms, Board::counts());
  }

  // Call between datagrams, at least once per pass of the service loop: the watchdog.
  void idle(std::uint32_t now_ms) {
    if (have_idle_ && now_ms - last_idle_ms_ > max_idle_gap_ms_) max_idle_gap_ms_ = now_ms - last_idle_ms_;
    have_idle_ = true;
    last_idle_ms_ = now_ms;
    if (!armed_) return;
    if (!tripped_ && now_ms - last_valid_ms_ > config_.watchdog_ms) {
      tripped_ = true;
      ++watchdog_trips_;
      if (!authenticated_) parser_.resetSequence();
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
      sendCommand();
    }
  }

  bool tripped() const { return tripped_; }
  bool armed() const { return armed_; }
  std::uint32_t ticks() const { return ticks_; }                     // measurements ticked
  std::uint32_t lastTickCost() const { return message_.tick_cost; }  // timer counts
  std::uint64_t sessionId() const { return session_.id(); }
  protocol::LinkCounters counters() const {
    protocol::LinkCounters c;
    c.parser = parser_.counters();
    c.malformed = malformed_;
    c.watchdog_trips = watchdog_trips_;
    c.session = session_.counters();
    c.too_early = too_early_;
    c.late = late_;
    c.send_failed = send_failed_;
    c.max_idle_gap_ms = max_idle_gap_ms_;
    return c;
  }

 private:
  void receiveAuthenticated(const std::uint8_t* data, std::size_t size, std::uint32_t now_ms,
                            std::uint32_t arrival) {
    protocol::AuthenticatedFrame f;
    const bool may_handshake = !armed_ || tripped_;
    if (may_handshake && next_nonce_ == 0) next_nonce_ = Board::nonce();  // drawn once per session
    switch (session_.receive(data, size, may_handshake, next_nonce_, f)) {
      case protocol::BoardSession::Event::kDropped:
        return;
      case protocol::BoardSession::Event::kWelcome:
        next_nonce_ = 0;
        Board::acceptSender();
        if (!Board::send(session_.welcome(), session_.welcomeSize())) ++send_failed_;
        return;
      case protocol::BoardSession::Event::kFrame:
        handleMeasurement(f.type, f.sequence, f.payload, f.length, now_ms, arrival);
        return;
    }
  }

  // A frame that passed its framing's checks; ticked if it is a measurement in time.
  void handleMeasurement(protocol::FrameType type, std::uint32_t sequence, const std::uint8_t* payload,
                         std::size_t length, std::uint32_t now_ms, std::uint32_t arrival) {
    if (protocol::decodeMeasurement(protocol::Frame{type, sequence, payload, length}, measurement_) !=
        protocol::DecodeError::kNone) {
      ++malformed_;
      return;
    }
    if (config_.max_age != 0 && Board::counts() - arrival > config_.max_age) {
      ++late_;
      return;
    }
    if (config_.min_tick_interval != 0 && ticks_ > 0 &&
        arrival - last_tick_arrival_ < config_.min_tick_interval) {
      ++too_early_;
      return;
    }
    Board::acceptSender();
    armed_ = true;
    tripped_ = false;
    last_valid_ms_ = now_ms;
    last_tick_arrival_ = arrival;
    const std::uint32_t mask = Board::lock();
    const std::uint32_t start = Board::counts();
    tick(model_, state_, measurement_, message_.command);
    const std::uint32_t stop = Board::counts();
    Board::unlock(mask);
    message_.measurement_sequence = sequence;
    message_.board_status = protocol::kBoardOk;
    message_.tick_cost = stop - start;
    ++ticks_;
    sendCommand();
  }

  void sendCommand() {
    message_.counters = counters();
    message_.net = Board::netCounters();
    message_.link_cost = Board::linkCost();
    const std::size_t length = protocol::encodeCommand(message_, payload_);
    std::size_t size = 0;
    if (authenticated_) {
      size = session_.seal(protocol::FrameType::kCommand, payload_, length, out_, sizeof out_);
    } else {
      size = protocol::encodeFrame(protocol::FrameType::kCommand, ++sequence_, payload_, length, out_,
                                   sizeof out_);
    }
    if (size == 0 || !Board::send(out_, size)) ++send_failed_;
  }

  const ControllerModel<Robot>& model_;
  ControllerState<N>& state_;
  LinkConfig config_;
  protocol::BoardSession session_;
  bool authenticated_;
  std::uint64_t next_nonce_ = 0;  // the next session's board nonce, 0 until drawn
  protocol::FrameParser parser_;
  Measurement<N> measurement_;
  protocol::CommandMessage<N> message_;
  std::uint8_t payload_[protocol::commandPayloadSize<N>()] = {};
  std::uint8_t out_[protocol::kMaxAuthenticatedFrame] = {};
  std::uint32_t sequence_ = 0;
  std::uint32_t malformed_ = 0, watchdog_trips_ = 0, ticks_ = 0;
  std::uint32_t too_early_ = 0, late_ = 0, send_failed_ = 0, max_idle_gap_ms_ = 0;
  std::uint32_t last_valid_ms_ = 0, next_heartbeat_ms_ = 0, last_idle_ms_ = 0;
  std::uint32_t last_tick_arrival_ = 0;
  bool armed_ = false, tripped_ = false, have_idle_ = false;
};

}  // namespace tandem::link
