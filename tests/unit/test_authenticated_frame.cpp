// The authenticated frame (protocol version 3): a frame round-trips; every single-bit flip
// of header, payload and tag, every other datagram size, another key, key id or session and
// a frame reflected to its sender are rejected, each for its reason, and a rejected check
// leaves its output untouched; the session keys are the documented derivation and differ
// by direction and by nonce. Runs on the host and on the target.
#include <cstdint>
#include <cstring>
#include <initializer_list>

#include "tandem/protocol/authenticated_frame.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem::protocol;

namespace {

SipHashKey masterKey() {
  SipHashKey k;
  for (int i = 0; i < 16; ++i) k.bytes[i] = static_cast<std::uint8_t>(0x40 + 3 * i);
  return k;
}

bool sameKey(const SipHashKey& a, const SipHashKey& b) { return std::memcmp(a.bytes, b.bytes, 16) == 0; }

}  // namespace

TEST_GROUP(AuthenticatedFrame) {
  SessionKeys keys = deriveSessionKeys(masterKey(), 0x1122334455667788ULL, 0x99AABBCCDDEEFF00ULL);
  std::uint8_t payload[212] = {};
  std::uint8_t frame[kMaxAuthenticatedFrame] = {};
  std::size_t size = 0;
  static constexpr std::uint64_t kSession = 0x0123456789ABCDEFULL;

  void setup() override {
    for (std::size_t i = 0; i < sizeof payload; ++i) payload[i] = static_cast<std::uint8_t>(i * 7 + 1);
    size = encodeAuthenticated(keys.host_to_board, FrameType::kMeasurement, 3, kSession, 41, payload,
                               sizeof payload, frame, sizeof frame);
  }
  FrameCheck check(const std::uint8_t* data, std::size_t n, AuthenticatedFrame& out) {
    return checkAuthenticated(keys.host_to_board, 3, kSession, data, n, out);
  }
};

TEST(AuthenticatedFrame, AFrameRoundTrips) {
  LONGS_EQUAL(kAuthenticatedHeaderSize + sizeof payload + kTagSize, size);
  AuthenticatedFrame f;
  LONGS_EQUAL(static_cast<int>(FrameCheck::kAccepted), static_cast<int>(check(frame, size, f)));
  CHECK(f.type == FrameType::kMeasurement);
  LONGS_EQUAL(3, f.key_id);
  CHECK(f.session == kSession);
  LONGS_EQUAL(41, f.sequence);
  LONGS_EQUAL(sizeof payload, f.length);
  CHECK(f.payload == frame + kAuthenticatedHeaderSize);
  MEMCMP_EQUAL(payload, f.payload, sizeof payload);
  // The tag is SipHash-2-4 of everything before it, little-endian.
  const std::uint64_t tag = sipHash24(keys.host_to_board, frame, size - kTagSize);
  for (std::size_t i = 0; i < kTagSize; ++i)
    LONGS_EQUAL(static_cast<std::uint8_t>(tag >> (8 * i)), frame[size - 8 + i]);
}

TEST(AuthenticatedFrame, EverySingleBitFlipIsRejectedAndChangesNothing) {
  int by_reason[8] = {};
  for (std::size_t bit = 0; bit < 8 * size; ++bit) {
    frame[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
    AuthenticatedFrame f;
    f.sequence = 12345;
    const FrameCheck c = check(frame, size, f);
    CHECK(c != FrameCheck::kAccepted);
    LONGS_EQUAL(12345, f.sequence);  // untouched
    CHECK(f.payload == nullptr);
    ++by_reason[static_cast<int>(c)];
    frame[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
  }
  // Sync, version and reserved, key id and session bits each have their reason; the length
  // field's give another size; type, sequence, payload and tag are the tag's to catch.
  LONGS_EQUAL(16, by_reason[static_cast<int>(FrameCheck::kBadSync)]);
  LONGS_EQUAL(16, by_reason[static_cast<int>(FrameCheck::kBadVersion)]);
  LONGS_EQUAL(8, by_reason[static_cast<int>(FrameCheck::kUnknownKey)]);
  LONGS_EQUAL(64, by_reason[static_cast<int>(FrameCheck::kWrongSession)]);
  LONGS_EQUAL(16, by_reason[static_cast<int>(FrameCheck::kDatagramSize)]);
  LONGS_EQUAL(8 * (1 + 4 + sizeof payload + kTagSize), by_reason[static_cast<int>(FrameCheck::kAuthFailed)]);
  AuthenticatedFrame f;
  LONGS_EQUAL(static_cast<int>(FrameCheck::kAccepted), static_cast<int>(check(frame, size, f)));
}

TEST(AuthenticatedFrame, EveryOtherDatagramSizeIsRejected) {
  std::uint8_t longer[kMaxAuthenticatedFrame + 16] = {};
  std::memcpy(longer, frame, size);
  for (std::size_t n = 0; n < sizeof longer; ++n) {
    if (n == size) continue;
    AuthenticatedFrame f;
    LONGS_EQUAL(static_cast<int>(FrameCheck::kDatagramSize), static_cast<int>(check(longer, n, f)));
  }
  // The largest and the smallest frame are sizes like any other.
  static std::uint8_t big[kMaxPayload] = {};
  std::uint8_t out[kMaxAuthenticatedFrame];
  for (const std::size_t length : {std::size_t{0}, kMaxPayload}) {
    const std::size_t n = encodeAuthenticated(keys.host_to_board, FrameType::kMeasurement, 3, kSession, 1,
                                              big, length, out, sizeof out);
    AuthenticatedFrame f;
    LONGS_EQUAL(static_cast<int>(FrameCheck::kAccepted), static_cast<int>(check(out, n, f)));
  }
  LONGS_EQUAL(0, encodeAuthenticated(keys.host_to_board, FrameType::kMeasurement, 3, kSession, 1, big,
                                     kMaxPayload + 1, out, sizeof out));
  LONGS_EQUAL(
      0, encodeAuthenticated(keys.host_to_board, FrameType::kMeasurement, 3, kSession, 1, big, 10, out, 37));
}

TEST(AuthenticatedFrame, AnotherKeyKeyIdOrSessionAndAReflectedFrameAreRejected) {
  AuthenticatedFrame f;
  SipHashKey other = keys.host_to_board;
  other.bytes[15] ^= 0x80;
  LONGS_EQUAL(static_cast<int>(FrameCheck::kAuthFailed),
              static_cast<int>(checkAuthenticated(other, 3, kSession, frame, size, f)));
  LONGS_EQUAL(static_cast<int>(FrameCheck::kUnknownKey),
              static_cast<int>(checkAuthenticated(keys.host_to_board, 4, kSession, frame, size, f)));
  LONGS_EQUAL(static_cast<int>(FrameCheck::kWrongSession),
              static_cast<int>(checkAuthenticated(keys.host_to_board, 3, kSession + 1, frame, size, f)));
  // The board checks what it receives under host_to_board: its own frame sent back fails.
  const std::size_t n = encodeAuthenticated(keys.board_to_host, FrameType::kCommand, 3, kSession, 41, payload,
                                            sizeof payload, frame, sizeof frame);
  LONGS_EQUAL(static_cast<int>(FrameCheck::kAuthFailed), static_cast<int>(check(frame, n, f)));
  LONGS_EQUAL(static_cast<int>(FrameCheck::kAccepted),
              static_cast<int>(checkAuthenticated(keys.board_to_host, 3, kSession, frame, n, f)));
}

TEST(AuthenticatedFrame, SessionKeysAreTheDocumentedDerivation) {
  // Each half: SipHash-2-4 under the master key of "tandem", direction, half, both nonces.
  const std::uint64_t host_nonce = 0x1122334455667788ULL, board_nonce = 0x99AABBCCDDEEFF00ULL;
  for (int direction = 1; direction <= 2; ++direction) {
    const SipHashKey& k = direction == 1 ? keys.host_to_board : keys.board_to_host;
    for (int half = 0; half < 2; ++half) {
      std::uint8_t label[24] = {'t',
                                'a',
                                'n',
                                'd',
                                'e',
                                'm',
                                static_cast<std::uint8_t>(direction),
                                static_cast<std::uint8_t>(half)};
      for (int i = 0; i < 8; ++i) {
        label[8 + i] = static_cast<std::uint8_t>(host_nonce >> (8 * i));
        label[16 + i] = static_cast<std::uint8_t>(board_nonce >> (8 * i));
      }
      const std::uint64_t expected = sipHash24(masterKey(), label, sizeof label);
      for (int i = 0; i < 8; ++i)
        LONGS_EQUAL(static_cast<std::uint8_t>(expected >> (8 * i)), k.bytes[8 * half + i]);
    }
  }
  CHECK(!sameKey(keys.host_to_board, keys.board_to_host));
  const SessionKeys again = deriveSessionKeys(masterKey(), host_nonce, board_nonce);
  CHECK(sameKey(again.host_to_board, keys.host_to_board));
  const SessionKeys other_host = deriveSessionKeys(masterKey(), host_nonce + 1, board_nonce);
  const SessionKeys other_board = deriveSessionKeys(masterKey(), host_nonce, board_nonce ^ (1ULL << 63));
  CHECK(!sameKey(other_host.host_to_board, keys.host_to_board));
  CHECK(!sameKey(other_board.board_to_host, keys.board_to_host));
  const SessionKeys handshake = handshakeKeys(masterKey());
  CHECK(!sameKey(handshake.host_to_board, keys.host_to_board));
  CHECK(!sameKey(handshake.host_to_board, handshake.board_to_host));
}

TEST(AuthenticatedFrame, TagsCompareEqualOnlyWhenEveryBitIs) {
  const std::uint64_t tag = 0xA129CA6149BE45E5ULL;
  CHECK(sameTag(tag, tag));
  for (int bit = 0; bit < 64; ++bit) CHECK(!sameTag(tag, tag ^ (1ULL << bit)));
  STRCMP_EQUAL("auth_failed", frameCheckName(FrameCheck::kAuthFailed));
  STRCMP_EQUAL("unknown_key", frameCheckName(FrameCheck::kUnknownKey));
}
