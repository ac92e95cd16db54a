#include "tandem/protocol/siphash.hpp"

#include <cstring>

#include "tandem/protocol/frame.hpp"  // getU64

namespace tandem::protocol {
namespace {

std::uint64_t rotateLeft(std::uint64_t x, int bits) { return (x << bits) | (x >> (64 - bits)); }

// A little-endian word: one unaligned load where the machine is little-endian (the M7 and
// x86-64; byte by byte it is five times slower on the M7), else byte by byte.
std::uint64_t loadWord(const std::uint8_t* p) {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  std::uint64_t v;
  __builtin_memcpy(&v, p, sizeof v);  // inlined also where the build is freestanding
  return v;
#else
  return getU64(p);
#endif
}

// SipRound: the paper's ARX network on the four state words.
void sipRound(std::uint64_t& v0, std::uint64_t& v1, std::uint64_t& v2, std::uint64_t& v3) {
  v0 += v1;
  v1 = rotateLeft(v1, 13);
  v1 ^= v0;
  v0 = rotateLeft(v0, 32);
  v2 += v3;
  v3 = rotateLeft(v3, 16);
  v3 ^= v2;
  v0 += v3;
  v3 = rotateLeft(v3, 21);
  v3 ^= v0;
  v2 += v1;
  v1 = rotateLeft(v1, 17);
  v1 ^= v2;
  v2 = rotateLeft(v2, 32);
}

}  // namespace

// Initialization: the key's two little-endian words against the constants
// "somepseudorandomlygeneratedbytes".
SipHash24::SipHash24(const SipHashKey& key) {
  const std::uint64_t k0 = getU64(key.bytes), k1 = getU64(key.bytes + 8);
  v0_ = k0 ^ 0x736f6d6570736575ULL;
  v1_ = k1 ^ 0x646f72616e646f6dULL;
  v2_ = k0 ^ 0x6c7967656e657261ULL;
  v3_ = k1 ^ 0x7465646279746573ULL;
}

// Compression of one message word: c = 2 rounds.
void SipHash24::compress(std::uint64_t word) {
  v3_ ^= word;
  sipRound(v0_, v1_, v2_, v3_);
  sipRound(v0_, v1_, v2_, v3_);
  v0_ ^= word;
}

void SipHash24::update(const std::uint8_t* data, std::size_t size) {
  length_ += size;
  std::size_t i = 0;
  for (; i < size && pending_size_ != 0; ++i) {  // complete a word begun by an earlier call
    pending_[pending_size_] = data[i];
    if (++pending_size_ == 8) {
      compress(loadWord(pending_));
      pending_size_ = 0;
    }
  }
  // Whole words in place, the state in locals: a store to it cannot alias `data`, so that
  // the compiler keeps it in registers.
  std::uint64_t v0 = v0_, v1 = v1_, v2 = v2_, v3 = v3_;
  for (; size - i >= 8; i += 8) {
    const std::uint64_t word = loadWord(data + i);
    v3 ^= word;
    sipRound(v0, v1, v2, v3);
    sipRound(v0, v1, v2, v3);
    v0 ^= word;
  }
  v0_ = v0;
  v1_ = v1;
  v2_ = v2;
  v3_ = v3;
  for (; i < size; ++i) pending_[pending_size_++] = data[i];
}

// The last word: the remaining bytes and the length's low byte in the top byte; then
// finalization, d = 4 rounds after v2 ^= 0xff.
std::uint64_t SipHash24::finish() {
  std::uint64_t last = static_cast<std::uint64_t>(length_ & 0xFFu) << 56;
  for (std::size_t i = 0; i < pending_size_; ++i) last |= static_cast<std::uint64_t>(pending_[i]) << (8 * i);
  compress(last);
  v2_ ^= 0xFFu;
  for (int r = 0; r < 4; ++r) sipRound(v0_, v1_, v2_, v3_);
  return v0_ ^ v1_ ^ v2_ ^ v3_;
}

std::uint64_t sipHash24(const SipHashKey& key, const std::uint8_t* data, std::size_t size) {
  SipHash24 h(key);
  h.update(data, size);
  return h.finish();
}

}  // namespace tandem::protocol
