// SipHash-2-4 (J.-P. Aumasson and D. J. Bernstein, "SipHash: a fast short-input PRF",
// INDOCRYPT 2012): the link's 64-bit frame tag under a 128-bit key. Written from the paper's
// definition (2 compression rounds per 8-byte word, 4 finalization rounds); unit.SipHash
// checks the paper's test vectors (on the host and on the M7) and, on the host, OpenSSL's
// SIPHASH MAC on random keys and messages. Incremental, so that a tag can cover pieces that
// do not lie side by side (session, header, payload). No heap, no table.
#pragma once

#include <cstddef>
#include <cstdint>

namespace tandem::protocol {

struct SipHashKey {
  std::uint8_t bytes[16] = {};
};

class SipHash24 {
 public:
  explicit SipHash24(const SipHashKey& key);
  void update(const std::uint8_t* data, std::size_t size);
  // The tag of everything updated so far (the state is spent: construct anew for another).
  std::uint64_t finish();

 private:
  void compress(std::uint64_t word);
  std::uint64_t v0_, v1_, v2_, v3_;
  std::uint8_t pending_[8] = {};  // the bytes of the word under way
  std::size_t pending_size_ = 0;
  std::size_t length_ = 0;  // bytes in all; its low byte ends the last word
};

std::uint64_t sipHash24(const SipHashKey& key, const std::uint8_t* data, std::size_t size);

}  // namespace tandem::protocol
