#include "tandem/protocol/session.hpp"

namespace tandem::protocol {
namespace {

// The session id field of a datagram long enough to have one (else 0, which no session has:
// the frame is then checked as a handshake frame and fails there).
std::uint64_t sessionField(const std::uint8_t* datagram, std::size_t size) {
  return size >= kAuthenticatedHeaderSize ? getU64(datagram + 8) : 0;
}

}  // namespace

void SessionLink::begin(std::uint64_t host_nonce, std::uint64_t board_nonce) {
  keys_ = deriveSessionKeys(master_, host_nonce, board_nonce);
  id_ = board_nonce;
  live_ = true;
  sent_ = 0;
  received_ = 0;
  have_received_ = false;
  ++counters_.handshakes;
}

void SessionLink::count(FrameCheck c) {
  switch (c) {
    case FrameCheck::kAccepted:
      break;
    case FrameCheck::kDatagramSize:
      ++counters_.datagram_size;
      break;
    case FrameCheck::kBadSync:
      ++counters_.bad_sync;
      break;
    case FrameCheck::kBadVersion:
      ++counters_.bad_version;
      break;
    case FrameCheck::kUnknownKey:
      ++counters_.unknown_key;
      break;
    case FrameCheck::kWrongSession:
      ++counters_.wrong_session;
      break;
    case FrameCheck::kAuthFailed:
      ++counters_.auth_failed;
      break;
  }
}

bool SessionLink::acceptSessionFrame(const SipHashKey& receive_key, const std::uint8_t* datagram,
                                     std::size_t size, AuthenticatedFrame& frame) {
  if (!live_) {
    ++counters_.wrong_session;
    return false;
  }
  AuthenticatedFrame f;
  const FrameCheck c = checkAuthenticated(receive_key, key_id_, id_, datagram, size, f);
  if (c != FrameCheck::kAccepted) {
    count(c);
    return false;
  }
  if (have_received_ && f.sequence <= received_) {
    ++(f.sequence == received_ ? counters_.replayed : counters_.out_of_order);
    return false;
  }
  have_received_ = true;
  received_ = f.sequence;
  ++counters_.accepted;
  frame = f;
  return true;
}

bool SessionLink::acceptHandshakeFrame(const SipHashKey& key, const std::uint8_t* datagram, std::size_t size,
                                       AuthenticatedFrame& frame) {
  const FrameCheck c = checkAuthenticated(key, key_id_, 0, datagram, size, frame);
  count(c);
  return c == FrameCheck::kAccepted;
}

std::size_t SessionLink::sealWith(const SipHashKey& key, FrameType type, const std::uint8_t* payload,
                                  std::size_t length, std::uint8_t* out, std::size_t capacity) {
  if (sent_ == 0xFFFFFFFFu) return 0;  // the session's numbers ran out
  const std::size_t n =
      encodeAuthenticated(key, type, key_id_, id_, sent_ + 1, payload, length, out, capacity);
  if (n > 0) ++sent_;
  return n;
}

BoardSession::Event BoardSession::receive(const std::uint8_t* datagram, std::size_t size, bool may_handshake,
                                          std::uint64_t board_nonce, AuthenticatedFrame& frame) {
  if (sessionField(datagram, size) != 0) {
    return acceptSessionFrame(keys_.host_to_board, datagram, size, frame) ? Event::kFrame : Event::kDropped;
  }
  AuthenticatedFrame hello;
  if (!acceptHandshakeFrame(handshake_.host_to_board, datagram, size, hello)) return Event::kDropped;
  if (hello.type != FrameType::kHello || hello.length != 8) {
    ++counters_.malformed;
    return Event::kDropped;
  }
  if (!may_handshake || board_nonce == 0) {  // a live link, or no random number to begin with
    ++counters_.handshake_refused;
    return Event::kDropped;
  }
  const std::uint64_t host_nonce = getU64(hello.payload);
  std::uint8_t payload[16];
  putU64(payload, host_nonce);
  putU64(payload + 8, board_nonce);
  welcome_size_ = encodeAuthenticated(handshake_.board_to_host, FrameType::kWelcome, key_id_, 0,
                                      ++handshake_sent_, payload, sizeof payload, welcome_, sizeof welcome_);
  begin(host_nonce, board_nonce);
  return Event::kWelcome;
}

std::size_t HostSession::hello(std::uint64_t host_nonce, std::uint8_t* out, std::size_t capacity) {
  std::uint8_t payload[8];
  putU64(payload, host_nonce);
  const std::size_t n = encodeAuthenticated(handshake_.host_to_board, FrameType::kHello, key_id_, 0,
                                            ++handshake_sent_, payload, sizeof payload, out, capacity);
  nonce_ = host_nonce;
  waiting_ = true;
  return n;
}

HostSession::Event HostSession::receive(const std::uint8_t* datagram, std::size_t size,
                                        AuthenticatedFrame& frame) {
  if (sessionField(datagram, size) != 0) {
    return acceptSessionFrame(keys_.board_to_host, datagram, size, frame) ? Event::kFrame : Event::kDropped;
  }
  AuthenticatedFrame welcome;
  if (!acceptHandshakeFrame(handshake_.board_to_host, datagram, size, welcome)) return Event::kDropped;
  if (welcome.type != FrameType::kWelcome || welcome.length != 16) {
    ++counters_.malformed;
    return Event::kDropped;
  }
  if (!waiting_ || getU64(welcome.payload) != nonce_) {
    ++counters_.handshake_refused;
    return Event::kDropped;
  }
  waiting_ = false;
  begin(nonce_, getU64(welcome.payload + 8));
  return Event::kLive;
}

}  // namespace tandem::protocol
