#include "tandem/protocol/authenticated_frame.hpp"

namespace tandem::protocol {
namespace {

// One 64-bit half of a derived key: SipHash-2-4 under `master` of
// "tandem" || direction (1: host to board, 2: board to host) || half || host nonce || board nonce.
std::uint64_t derivedHalf(const SipHashKey& master, std::uint8_t direction, std::uint8_t half,
                          std::uint64_t host_nonce, std::uint64_t board_nonce) {
  std::uint8_t label[6 + 2 + 16] = {'t', 'a', 'n', 'd', 'e', 'm', direction, half};
  putU64(label + 8, host_nonce);
  putU64(label + 16, board_nonce);
  return sipHash24(master, label, sizeof label);
}

SipHashKey derivedKey(const SipHashKey& master, std::uint8_t direction, std::uint64_t host_nonce,
                      std::uint64_t board_nonce) {
  SipHashKey k;
  putU64(k.bytes, derivedHalf(master, direction, 0, host_nonce, board_nonce));
  putU64(k.bytes + 8, derivedHalf(master, direction, 1, host_nonce, board_nonce));
  return k;
}

}  // namespace

SessionKeys deriveSessionKeys(const SipHashKey& master, std::uint64_t host_nonce, std::uint64_t board_nonce) {
  return SessionKeys{derivedKey(master, 1, host_nonce, board_nonce),
                     derivedKey(master, 2, host_nonce, board_nonce)};
}

SessionKeys handshakeKeys(const SipHashKey& master) { return deriveSessionKeys(master, 0, 0); }

const char* frameCheckName(FrameCheck c) {
  switch (c) {
    case FrameCheck::kAccepted:
      return "accepted";
    case FrameCheck::kDatagramSize:
      return "datagram_size";
    case FrameCheck::kBadSync:
      return "bad_sync";
    case FrameCheck::kBadVersion:
      return "bad_version";
    case FrameCheck::kUnknownKey:
      return "unknown_key";
    case FrameCheck::kWrongSession:
      return "wrong_session";
    case FrameCheck::kAuthFailed:
      return "auth_failed";
  }
  return "?";
}

std::size_t encodeAuthenticated(const SipHashKey& key, FrameType type, std::uint8_t key_id,
                                std::uint64_t session, std::uint32_t sequence, const std::uint8_t* payload,
                                std::size_t length, std::uint8_t* out, std::size_t capacity) {
  const std::size_t size = kAuthenticatedHeaderSize + length + kTagSize;
  if (length > kMaxPayload || size > capacity) return 0;
  out[0] = kSync0;
  out[1] = kSync1;
  out[2] = kAuthenticatedVersion;
  out[3] = static_cast<std::uint8_t>(type);
  out[4] = key_id;
  out[5] = 0;
  putU16(out + 6, static_cast<std::uint16_t>(length));
  putU64(out + 8, session);
  putU32(out + 16, sequence);
  for (std::size_t i = 0; i < length; ++i) out[kAuthenticatedHeaderSize + i] = payload[i];
  putU64(out + kAuthenticatedHeaderSize + length, sipHash24(key, out, kAuthenticatedHeaderSize + length));
  return size;
}

bool sameTag(std::uint64_t a, std::uint64_t b) {
  std::uint64_t d = a ^ b;
  d |= d >> 32;
  d |= d >> 16;
  d |= d >> 8;
  return (d & 0xFFu) == 0;
}

// Cheapest first: the size (no byte read), the fixed bytes, the key id and the session (a
// compare each), then the tag, the only check that reads the whole frame.
FrameCheck checkAuthenticated(const SipHashKey& key, std::uint8_t key_id, std::uint64_t session,
                              const std::uint8_t* datagram, std::size_t size, AuthenticatedFrame& out) {
  if (size < kAuthenticatedHeaderSize + kTagSize || size > kMaxAuthenticatedFrame)
    return FrameCheck::kDatagramSize;
  const std::size_t length = getU16(datagram + 6);
  if (size != kAuthenticatedHeaderSize + length + kTagSize) return FrameCheck::kDatagramSize;
  if (datagram[0] != kSync0 || datagram[1] != kSync1) return FrameCheck::kBadSync;
  if (datagram[2] != kAuthenticatedVersion || datagram[5] != 0) return FrameCheck::kBadVersion;
  if (datagram[4] != key_id) return FrameCheck::kUnknownKey;
  if (getU64(datagram + 8) != session) return FrameCheck::kWrongSession;
  const std::uint64_t tag = sipHash24(key, datagram, kAuthenticatedHeaderSize + length);
  if (!sameTag(tag, getU64(datagram + kAuthenticatedHeaderSize + length))) return FrameCheck::kAuthFailed;
  out.type = static_cast<FrameType>(datagram[3]);
  out.key_id = datagram[4];
  out.session = session;
  out.sequence = getU32(datagram + 16);
  out.payload = datagram + kAuthenticatedHeaderSize;
  out.length = length;
  return FrameCheck::kAccepted;
}

}  // namespace tandem::protocol
