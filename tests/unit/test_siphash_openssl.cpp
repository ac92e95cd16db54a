// SipHash-2-4 against an independent implementation: OpenSSL's SIPHASH MAC (8-byte output,
// 2 and 4 rounds, its defaults but for the size), on random keys and messages of 0 to 300
// bytes, each updated in random pieces. Host only.
#include <openssl/core_names.h>
#include <openssl/evp.h>
#include <openssl/params.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "tandem/protocol/siphash.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem::protocol;

namespace {

std::uint64_t opensslTag(const SipHashKey& key, const std::vector<std::uint8_t>& message) {
  EVP_MAC* mac = EVP_MAC_fetch(nullptr, "SIPHASH", nullptr);
  CHECK(mac != nullptr);
  EVP_MAC_CTX* ctx = EVP_MAC_CTX_new(mac);
  std::size_t size = 8;
  const OSSL_PARAM params[] = {OSSL_PARAM_construct_size_t(OSSL_MAC_PARAM_SIZE, &size), OSSL_PARAM_END};
  CHECK(EVP_MAC_init(ctx, key.bytes, sizeof key.bytes, params) == 1);
  CHECK(EVP_MAC_update(ctx, message.data(), message.size()) == 1);
  unsigned char out[8];
  std::size_t written = 0;
  CHECK(EVP_MAC_final(ctx, out, &written, sizeof out) == 1);
  LONGS_EQUAL(8, written);
  EVP_MAC_CTX_free(ctx);
  EVP_MAC_free(mac);
  std::uint64_t tag = 0;  // the 64-bit tag, written little-endian
  for (int i = 7; i >= 0; --i) tag = (tag << 8) | out[i];
  return tag;
}

}  // namespace

TEST_GROUP(SipHashOpenSsl){};

TEST(SipHashOpenSsl, AgreesOnRandomKeysAndMessages) {
  std::mt19937_64 rng(35);
  std::uniform_int_distribution<int> byte(0, 255), length(0, 300);
  for (int trial = 0; trial < 2000; ++trial) {
    SipHashKey key;
    for (std::uint8_t& b : key.bytes) b = static_cast<std::uint8_t>(byte(rng));
    std::vector<std::uint8_t> message(static_cast<std::size_t>(length(rng)));
    for (std::uint8_t& b : message) b = static_cast<std::uint8_t>(byte(rng));
    SipHash24 h(key);
    std::size_t at = 0;
    while (at < message.size()) {
      const std::size_t piece =
          std::min<std::size_t>(message.size() - at, static_cast<std::size_t>(byte(rng) % 23));
      h.update(message.data() + at, piece);
      at += piece;
    }
    UNSIGNED_LONGLONGS_EQUAL(opensslTag(key, message), h.finish());
  }
}
