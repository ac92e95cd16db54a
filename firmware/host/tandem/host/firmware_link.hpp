// The host's side of the link to a board: measurement frames out, command frames in, one
// frame per datagram.
//
// - Authenticated (version 3, given a key): a session (protocol/session.hpp) opened by a
//   handshake before the first measurement, and again after `kMissesBeforeHandshake`
//   delivered measurements in a row went unanswered (a board that rebooted takes only a hello; a board
//   whose session lives refuses it, and the old session goes on). Only a command of the live
//   session that answers the latest measurement is taken: a forged, replayed or reflected
//   frame never verifies, and a late answer to an earlier measurement is counted, not used.
// - Unauthenticated (version 2, development): through the FrameParser; after an exchange
//   without an answer its sequence check restarts (a board that rebooted numbers afresh).
// Every wait has a deadline: datagrams that are not the answer cannot keep the host waiting.
#pragma once

#include <chrono>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>

#include "tandem/host/transport.hpp"
#include "tandem/protocol/frame_parser.hpp"
#include "tandem/protocol/messages.hpp"
#include "tandem/protocol/session.hpp"

namespace tandem::host {

template <int N>
class FirmwareLink {
 public:
  static constexpr int kMissesBeforeHandshake = 3;

  // `key`: the authenticated link under it; none: the unauthenticated link.
  explicit FirmwareLink(Transport& transport,
                        const std::optional<protocol::ProvisionedKey>& key = std::nullopt)
      : transport_(transport) {
    if (key) session_.emplace(key->key, key->id);
  }

  bool authenticated() const { return session_.has_value(); }

  // Opens a session (authenticated link): hellos every 50 ms until the welcome, within
  // `timeout_s`. False on timeout (a live session then goes on).
  bool handshake(double timeout_s) {
    const auto deadline = Clock::now() + seconds(timeout_s);
    while (Clock::now() < deadline) {
      std::uint8_t hello[protocol::kMaxAuthenticatedFrame];
      const std::size_t n = session_->hello(randomNonce(), hello, sizeof hello);
      transport_.send(hello, n);
      const auto retry = std::min(deadline, Clock::now() + std::chrono::milliseconds(50));
      for (;;) {
        const std::size_t got = transport_.receive(buffer_, sizeof buffer_, secondsUntil(retry));
        if (got == 0) break;
        protocol::AuthenticatedFrame f;
        if (session_->receive(buffer_, got, f) == protocol::HostSession::Event::kLive) {
          ++handshakes_;
          return true;
        }
      }
    }
    return false;
  }

  // Sends `m` as the next measurement frame (authenticated: opening a session first where
  // needed); returns its sequence number.
  std::uint32_t send(const Measurement<N>& m) {
    std::uint8_t payload[protocol::measurementPayloadSize<N>(kMaxObstacles, true)];
    const std::size_t length = protocol::encodeMeasurement(m, payload);
    std::uint8_t frame[protocol::kMaxAuthenticatedFrame];
    if (!session_) {
      const std::size_t size = protocol::encodeFrame(protocol::FrameType::kMeasurement, ++sequence_, payload,
                                                     length, frame, sizeof frame);
      transport_.send(frame, size);
      return sequence_;
    }
    if (!session_->live()) {
      if (!handshake(kHandshakeTimeout_s))
        throw std::runtime_error("no session with the board: no welcome to the hello within " +
                                 std::to_string(kHandshakeTimeout_s) + " s; " + transport_.diagnostics());
    } else if (misses_ >= kMissesBeforeHandshake && handshake(kRehandshakeTimeout_s)) {
      misses_ = 0;  // the board had lost the session (a reboot): a new one
    }
    std::size_t size =
        session_->seal(protocol::FrameType::kMeasurement, payload, length, frame, sizeof frame);
    if (size == 0) {  // the session's sequence numbers ran out: a new one
      if (!handshake(kHandshakeTimeout_s)) throw std::runtime_error("no new session with the board");
      size = session_->seal(protocol::FrameType::kMeasurement, payload, length, frame, sizeof frame);
    }
    sequence_ = protocol::getU32(frame + 16);
    transport_.send(frame, size);
    return sequence_;
  }
  void sendRaw(const std::uint8_t* data, std::size_t size) { transport_.send(data, size); }
  std::uint32_t nextSequence() { return ++sequence_; }

  // The next command frame within `timeout_s` (one deadline for all datagrams on the way);
  // false on timeout.
  bool receive(protocol::CommandMessage<N>& out, double timeout_s) {
    const auto deadline = Clock::now() + seconds(timeout_s);
    for (;;) {
      const std::size_t n = transport_.receive(buffer_, sizeof buffer_, secondsUntil(deadline));
      if (n == 0) return false;
      if (session_) {
        protocol::AuthenticatedFrame f;
        if (session_->receive(buffer_, n, f) != protocol::HostSession::Event::kFrame) continue;
        if (protocol::decodeCommand(protocol::Frame{f.type, f.sequence, f.payload, f.length}, out) ==
            protocol::DecodeError::kNone)
          return true;
        ++malformed_;
        continue;
      }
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
    if (!transport_.lastSendDelivered()) return std::nullopt;  // a fault injector's: no answer can come
    const auto deadline = Clock::now() + seconds(timeout_s);
    protocol::CommandMessage<N> c;
    while (receive(c, secondsUntil(deadline))) {
      last_ = c;
      if ((c.board_status & protocol::kBoardHeartbeat) != 0) {
        ++heartbeats_;
      } else if (c.measurement_sequence == sequence) {
        ++answers_;
        misses_ = 0;
        return c;
      } else {
        ++stale_answers_;  // an answer to an earlier measurement, come late
      }
    }
    ++misses_;
    if (!session_) parser_.resetSequence();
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
  // The session's counters (authenticated link; zero otherwise).
  protocol::SessionCounters sessionCounters() const {
    return session_ ? session_->counters() : protocol::SessionCounters{};
  }
  std::uint64_t sessionId() const { return session_ ? session_->id() : 0; }
  std::uint32_t malformed() const { return malformed_; }
  std::uint64_t answers() const { return answers_; }             // answers to the awaited measurement
  std::uint64_t staleAnswers() const { return stale_answers_; }  // answers to earlier ones
  std::uint64_t heartbeats() const { return heartbeats_; }
  std::uint64_t handshakes() const { return handshakes_; }

 private:
  using Clock = std::chrono::steady_clock;
  static constexpr double kHandshakeTimeout_s = 5.0;     // the first session
  static constexpr double kRehandshakeTimeout_s = 0.05;  // a hello after misses (the old session goes on)
  static Clock::duration seconds(double s) {
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s > 0 ? s : 0));
  }
  static double secondsUntil(Clock::time_point t) {
    const double s = std::chrono::duration<double>(t - Clock::now()).count();
    return s > 0 ? s : 0;
  }
  std::uint64_t randomNonce() {
    for (;;) {
      const std::uint64_t n = (static_cast<std::uint64_t>(random_()) << 32) | random_();
      if (n != 0) return n;
    }
  }

  Transport& transport_;
  std::optional<protocol::HostSession> session_;
  std::random_device random_;
  protocol::FrameParser parser_;
  std::uint32_t sequence_ = 0;
  std::uint32_t malformed_ = 0;
  int misses_ = 0;  // exchanges in a row without an answer
  std::uint64_t answers_ = 0, stale_answers_ = 0, heartbeats_ = 0, handshakes_ = 0;
  std::uint8_t buffer_[2048] = {};
  std::optional<protocol::CommandMessage<N>> last_;
};

}  // namespace tandem::host
