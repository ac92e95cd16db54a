#include "tandem/net/internet_checksum.hpp"

namespace tandem::net {

// RFC 1071's byte-order independence: the ones' complement sum of the 16-bit words taken
// little-endian is the byte swap of the sum taken big-endian. So whole 32-bit words are
// loaded in the machine's order and summed in 64 bits (no carry lost below 2^32 words),
// folded to 16 bits and swapped where the machine is little-endian: four bytes per add
// instead of two, which a datagram's checksum on the board spends most of its time on.
std::uint32_t checksumAdd(std::uint32_t sum, const std::uint8_t* data, std::size_t size) {
  std::uint64_t words = 0;
  std::size_t i = 0;
  for (; i + 4 <= size; i += 4) {
    std::uint32_t w;
    __builtin_memcpy(&w, data + i, sizeof w);  // inlined also where the build is freestanding
    words += w;
  }
  while (words >> 16) words = (words & 0xFFFFu) + (words >> 16);
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  words = ((words & 0xFFu) << 8) | (words >> 8);
#endif
  std::uint32_t rest = 0;  // the last 0 .. 3 bytes, big-endian, an odd one padded
  for (; i + 1 < size; i += 2) rest += static_cast<std::uint32_t>(data[i] << 8 | data[i + 1]);
  if (i < size) rest += static_cast<std::uint32_t>(data[i] << 8);
  sum += static_cast<std::uint32_t>(words) + rest;
  return (sum & 0xFFFFu) + (sum >> 16);  // folded once: a running sum stays far from overflow
}

std::uint16_t checksumFinish(std::uint32_t sum) {
  while (sum >> 16) sum = (sum & 0xFFFFu) + (sum >> 16);
  return static_cast<std::uint16_t>(~sum);
}

}  // namespace tandem::net
