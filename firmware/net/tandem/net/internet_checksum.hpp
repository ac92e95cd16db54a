// The Internet checksum (RFC 1071): the ones' complement of the ones' complement sum of
// 16-bit big-endian words, an odd last byte padded with zero. A header that carries its
// own checksum sums to 0xFFFF, so internetChecksum over it returns 0.
#pragma once

#include <cstddef>
#include <cstdint>

namespace tandem::net {

// Adds `size` bytes to a running 32-bit sum (words big-endian; `size` may be odd only for
// the last call).
std::uint32_t checksumAdd(std::uint32_t sum, const std::uint8_t* data, std::size_t size);
// Folds the carries and complements.
std::uint16_t checksumFinish(std::uint32_t sum);
inline std::uint16_t internetChecksum(const std::uint8_t* data, std::size_t size) {
  return checksumFinish(checksumAdd(0, data, size));
}

}  // namespace tandem::net
