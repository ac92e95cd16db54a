// Sessions over authenticated frames (authenticated_frame.hpp): the handshake, the session's
// keys and strictly increasing sequence numbers, for the board and for the host.
//
// The handshake (session id 0, under handshakeKeys(master)):
//   host -> board  kHello:   the host's nonce (8 bytes)
//   board -> host  kWelcome: the host's nonce echoed, the board's nonce (8 + 8 bytes)
// Both then hold deriveSessionKeys(master, host nonce, board nonce), and the session id is
// the board's nonce. The board takes a hello only while the caller allows it (the link
// unarmed or its watchdog tripped): a hello replayed on a live link changes nothing. The
// host takes only the welcome that echoes its latest nonce: a recorded welcome is of no use.
// Within a session every frame's sequence number must exceed the last accepted one's; a
// watchdog trip does not reset it, and a frame of another session (one before a reboot, a
// recorded one) has another session id. A session whose sequence numbers run out (2^32 - 1
// frames) takes no more: a new handshake.
// A rejected datagram changes nothing but its counter.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "tandem/protocol/authenticated_frame.hpp"

namespace tandem::protocol {

// A provisioned key: the 128-bit key a link's sessions are derived from, and its id (1 .. 255)
// as frames carry it.
struct ProvisionedKey {
  std::uint8_t id = 0;
  SipHashKey key;
};

// Datagrams dropped, by reason, and what was accepted.
struct SessionCounters {
  std::uint32_t accepted = 0;       // session frames delivered
  std::uint32_t handshakes = 0;     // sessions begun (board: hellos answered; host: welcomes taken)
  std::uint32_t datagram_size = 0;  // FrameCheck's reasons
  std::uint32_t bad_sync = 0;
  std::uint32_t bad_version = 0;
  std::uint32_t unknown_key = 0;
  std::uint32_t wrong_session = 0;
  std::uint32_t auth_failed = 0;
  std::uint32_t replayed = 0;           // a sequence number equal to the last accepted one
  std::uint32_t out_of_order = 0;       // an older one (reordered or replayed)
  std::uint32_t handshake_refused = 0;  // board: a hello on a live link; host: a welcome to another nonce
  std::uint32_t malformed = 0;          // a verified frame of a type or size the receiver does not take
};
constexpr int kSessionCounterCount = 12;
static_assert(sizeof(SessionCounters) == 4 * kSessionCounterCount,
              "every counter is listed (sessionCounterFields)");

// The counters in their order (on the wire, in reports), const or not, and their names.
template <class Counters>
auto sessionCounterFields(Counters& s) {
  using Field = decltype(&s.accepted);
  const std::array<Field, kSessionCounterCount> fields = {
      &s.accepted,    &s.handshakes,   &s.datagram_size,     &s.bad_sync,
      &s.bad_version, &s.unknown_key,  &s.wrong_session,     &s.auth_failed,
      &s.replayed,    &s.out_of_order, &s.handshake_refused, &s.malformed};
  return fields;
}
constexpr std::array<const char*, kSessionCounterCount> kSessionCounterNames = {
    "accepted",      "handshakes",  "datagram_size", "bad_sync",     "bad_version",       "unknown_key",
    "wrong_session", "auth_failed", "replayed",      "out_of_order", "handshake_refused", "malformed"};

// One session's keys and sequence numbers, either side.
class SessionLink {
 public:
  bool live() const { return live_; }
  std::uint64_t id() const { return id_; }
  const SessionCounters& counters() const { return counters_; }

 protected:
  SessionLink(const SipHashKey& master, std::uint8_t key_id)
      : master_(master), handshake_(handshakeKeys(master)), key_id_(key_id) {}
  void begin(std::uint64_t host_nonce, std::uint64_t board_nonce);
  // Checks a session frame under `receive_key`; counts and returns false if it is not one.
  bool acceptSessionFrame(const SipHashKey& receive_key, const std::uint8_t* datagram, std::size_t size,
                          AuthenticatedFrame& frame);
  // Checks a handshake frame (session id 0) under `key`.
  bool acceptHandshakeFrame(const SipHashKey& key, const std::uint8_t* datagram, std::size_t size,
                            AuthenticatedFrame& frame);
  std::size_t sealWith(const SipHashKey& key, FrameType type, const std::uint8_t* payload, std::size_t length,
                       std::uint8_t* out, std::size_t capacity);
  void count(FrameCheck c);

  SipHashKey master_;
  SessionKeys handshake_;
  SessionKeys keys_{};
  std::uint8_t key_id_;
  bool live_ = false;
  std::uint64_t id_ = 0;
  std::uint32_t sent_ = 0;      // the last sequence number sent under keys_
  std::uint32_t received_ = 0;  // the last accepted
  bool have_received_ = false;
  std::uint32_t handshake_sent_ = 0;  // sequence numbers of the handshake's own frames
  SessionCounters counters_;
};

class BoardSession : public SessionLink {
 public:
  BoardSession(const SipHashKey& master, std::uint8_t key_id) : SessionLink(master, key_id) {}

  enum class Event { kDropped, kWelcome, kFrame };
  // One datagram as received. kWelcome: a new session is live and welcome() is the datagram
  // to answer with; kFrame: `frame` is a frame of the live session, newer than any before.
  // `may_handshake`: the link is unarmed or tripped; `board_nonce`: fresh for every call
  // that may begin a session (a hardware random number on the board), never 0 (a hello is
  // then refused: 0 is the handshake's own session id).
  Event receive(const std::uint8_t* datagram, std::size_t size, bool may_handshake, std::uint64_t board_nonce,
                AuthenticatedFrame& frame);
  const std::uint8_t* welcome() const { return welcome_; }
  std::size_t welcomeSize() const { return welcome_size_; }
  // A frame of the live session, board to host; 0 without one or once its numbers ran out.
  std::size_t seal(FrameType type, const std::uint8_t* payload, std::size_t length, std::uint8_t* out,
                   std::size_t capacity) {
    return live_ ? sealWith(keys_.board_to_host, type, payload, length, out, capacity) : 0;
  }

 private:
  std::uint8_t welcome_[kAuthenticatedHeaderSize + 16 + kTagSize] = {};
  std::size_t welcome_size_ = 0;
};

class HostSession : public SessionLink {
 public:
  HostSession(const SipHashKey& master, std::uint8_t key_id) : SessionLink(master, key_id) {}

  // Begins a handshake with a fresh random nonce: the hello to send (its size). A live
  // session goes on until the welcome to this hello (a board whose session lives refuses
  // the hello, and the two carry on).
  std::size_t hello(std::uint64_t host_nonce, std::uint8_t* out, std::size_t capacity);
  enum class Event { kDropped, kLive, kFrame };
  // One datagram as received. kLive: the welcome to the latest hello; the session is live.
  // kFrame: `frame` is a frame of the live session, newer than any before.
  Event receive(const std::uint8_t* datagram, std::size_t size, AuthenticatedFrame& frame);
  // A frame of the live session, host to board; 0 without one or once its numbers ran out.
  std::size_t seal(FrameType type, const std::uint8_t* payload, std::size_t length, std::uint8_t* out,
                   std::size_t capacity) {
    return live_ ? sealWith(keys_.host_to_board, type, payload, length, out, capacity) : 0;
  }

 private:
  std::uint64_t nonce_ = 0;
  bool waiting_ = false;  // a hello is out
};

}  // namespace tandem::protocol
