// SipHash-2-4, the link's frame tag: the published test vectors (key 00 01 .. 0f, message
// 00 01 .. n-1; Aumasson and Bernstein's reference implementation, vectors.h), the same tag
// however the message is split, and a different tag for every single-bit change of key or
// message. Runs on the host and on the target.
#include <cstdint>

#include "tandem/protocol/siphash.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem::protocol;

namespace {

// SipHash-2-4 of 00 01 .. n-1 under the key 00 01 .. 0f, n = 0 .. 26: every length of the
// last word, and messages of one, two and three words before it.
constexpr std::uint64_t kVectors[] = {
    0x726fdb47dd0e0e31ULL, 0x74f839c593dc67fdULL, 0x0d6c8009d9a94f5aULL, 0x85676696d7fb7e2dULL,
    0xcf2794e0277187b7ULL, 0x18765564cd99a68dULL, 0xcbc9466e58fee3ceULL, 0xab0200f58b01d137ULL,
    0x93f5f5799a932462ULL, 0x9e0082df0ba9e4b0ULL, 0x7a5dbbc594ddb9f3ULL, 0xf4b32f46226bada7ULL,
    0x751e8fbc860ee5fbULL, 0x14ea5627c0843d90ULL, 0xf723ca908e7af2eeULL, 0xa129ca6149be45e5ULL,
    0x3f2acc7f57c29bdbULL, 0x699ae9f52cbe4794ULL, 0x4bc1b3f0968dd39cULL, 0xbb6dc91da77961bdULL,
    0xbed65cf21aa2ee98ULL, 0xd0f2cbb02e3b67c7ULL, 0x93536795e3a33e88ULL, 0xa80c038ccd5ccec8ULL,
    0xb8ad50c6f649af94ULL, 0xbce192de8a85b8eaULL, 0x17d835b85bbb15f3ULL};
constexpr int kVectorCount = sizeof kVectors / sizeof kVectors[0];

SipHashKey sequentialKey() {
  SipHashKey k;
  for (int i = 0; i < 16; ++i) k.bytes[i] = static_cast<std::uint8_t>(i);
  return k;
}

}  // namespace

TEST_GROUP(SipHash){};

TEST(SipHash, ThePublishedVectors) {
  std::uint8_t message[kVectorCount];
  for (int i = 0; i < kVectorCount; ++i) message[i] = static_cast<std::uint8_t>(i);
  for (int n = 0; n < kVectorCount; ++n) {
    UNSIGNED_LONGLONGS_EQUAL(kVectors[n], sipHash24(sequentialKey(), message, static_cast<std::size_t>(n)));
  }
}

TEST(SipHash, TheTagDoesNotDependOnHowTheMessageIsSplit) {
  std::uint8_t message[kVectorCount];
  for (int i = 0; i < kVectorCount; ++i) message[i] = static_cast<std::uint8_t>(i);
  for (int n = 0; n < kVectorCount; ++n) {
    for (int first = 0; first <= n; ++first) {
      for (int second = first; second <= n; ++second) {
        SipHash24 h(sequentialKey());
        h.update(message, static_cast<std::size_t>(first));
        h.update(message + first, static_cast<std::size_t>(second - first));
        h.update(message + second, static_cast<std::size_t>(n - second));
        UNSIGNED_LONGLONGS_EQUAL(kVectors[n], h.finish());
      }
    }
  }
}

TEST(SipHash, EverySingleBitOfKeyAndMessageChangesTheTag) {
  std::uint8_t message[kVectorCount];
  for (int i = 0; i < kVectorCount; ++i) message[i] = static_cast<std::uint8_t>(i);
  const std::size_t n = kVectorCount;
  const std::uint64_t tag = sipHash24(sequentialKey(), message, n);
  for (std::size_t bit = 0; bit < 8 * n; ++bit) {
    message[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
    CHECK(sipHash24(sequentialKey(), message, n) != tag);
    message[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
  }
  for (int bit = 0; bit < 128; ++bit) {
    SipHashKey k = sequentialKey();
    k.bytes[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
    CHECK(sipHash24(k, message, n) != tag);
  }
  // A message one zero byte longer is another message (the length ends the last word).
  std::uint8_t longer[kVectorCount + 1] = {};
  for (int i = 0; i < kVectorCount; ++i) longer[i] = message[i];
  CHECK(sipHash24(sequentialKey(), longer, n + 1) != tag);
}
