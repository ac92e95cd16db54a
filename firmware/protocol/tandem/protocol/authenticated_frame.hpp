// The authenticated frame (protocol version 3; firmware/protocol/README.md): exactly one
// frame per datagram, at offset 0, tagged by SipHash-2-4 (siphash.hpp) under the key of its
// direction.
//
//   offset  size  field
//   0       2     sync 0xA5 0x5A
//   2       1     version (kAuthenticatedVersion)
//   3       1     type (FrameType)
//   4       1     key id: which provisioned key the session was derived from
//   5       1     reserved, 0
//   6       2     payload length n, little-endian, at most kMaxPayload
//   8       8     session id, little-endian (0: the handshake's own frames)
//   16      4     sequence number, little-endian; strictly increasing within a session
//   20      n     payload
//   20+n    8     tag: SipHash-2-4 of bytes 0 .. 20+n-1 under the direction's key, little-endian
//
// There is no CRC: the 64-bit tag checks integrity too (noise passes it with probability
// 2^-64, where the CRC-32 let 2^-32 through), and checking both would spend time for nothing.
// Separate keys per direction (SessionKeys): a frame reflected back to its sender never
// verifies. checkAuthenticated() runs the checks cheapest first and changes no state; the
// caller's session state (sequence, watchdog, reply address) moves only on kAccepted.
#pragma once

#include <cstddef>
#include <cstdint>

#include "tandem/protocol/frame.hpp"
#include "tandem/protocol/siphash.hpp"

namespace tandem::protocol {

constexpr std::uint8_t kAuthenticatedVersion = 3;
constexpr std::size_t kAuthenticatedHeaderSize = 20;
constexpr std::size_t kTagSize = 8;
constexpr std::size_t kMaxAuthenticatedFrame = kAuthenticatedHeaderSize + kMaxPayload + kTagSize;

// A session's two keys: what the host sends is tagged under host_to_board, what the board
// sends under board_to_host.
struct SessionKeys {
  SipHashKey host_to_board;
  SipHashKey board_to_host;
};

// The session keys from a provisioned 128-bit key and the handshake's two nonces: each key
// is two SipHash-2-4 outputs under `master` of a label naming the direction and the half,
// followed by both nonces (a PRF of the nonces: a recorded session's keys are of no use in
// another).
SessionKeys deriveSessionKeys(const SipHashKey& master, std::uint64_t host_nonce, std::uint64_t board_nonce);

// The handshake's own keys (session id 0): the same derivation with both nonces 0.
SessionKeys handshakeKeys(const SipHashKey& master);

struct AuthenticatedFrame {
  FrameType type = FrameType::kMeasurement;
  std::uint8_t key_id = 0;
  std::uint64_t session = 0;
  std::uint32_t sequence = 0;
  const std::uint8_t* payload = nullptr;  // into the datagram
  std::size_t length = 0;
};

// Why a datagram was not accepted, in the order checked.
enum class FrameCheck : std::uint8_t {
  kAccepted = 0,
  kDatagramSize,  // shorter than an empty frame, longer than the largest, or not header + n + tag
  kBadSync,
  kBadVersion,
  kUnknownKey,    // the key id is not the expected one
  kWrongSession,  // another session's frame (or a stale handshake's)
  kAuthFailed,    // the tag does not verify under the expected key
};
const char* frameCheckName(FrameCheck c);

// Writes one frame; returns its size, or 0 if the payload exceeds kMaxPayload or the frame
// does not fit in `capacity`.
std::size_t encodeAuthenticated(const SipHashKey& key, FrameType type, std::uint8_t key_id,
                                std::uint64_t session, std::uint32_t sequence, const std::uint8_t* payload,
                                std::size_t length, std::uint8_t* out, std::size_t capacity);

// Checks a whole datagram as one frame of session `session` under `key` (key id `key_id`);
// fills `out` (pointing into `datagram`) only if kAccepted.
FrameCheck checkAuthenticated(const SipHashKey& key, std::uint8_t key_id, std::uint64_t session,
                              const std::uint8_t* datagram, std::size_t size, AuthenticatedFrame& out);

// The tag's words compared without an early exit (the time it takes does not say how many
// leading bytes were right).
bool sameTag(std::uint64_t a, std::uint64_t b);

}  // namespace tandem::protocol
