#include "tandem/net/internet_checksum.hpp"

namespace tandem::net {

std::uint32_t checksumAdd(std::uint32_t sum, const std::uint8_t* data, std::size_t size) {
  std::size_t i = 0;
  for (; i + 1 < size; i += 2) {
    sum += static_cast<std::uint32_t>(data[i] << 8 | data[i + 1]);
    sum = (sum & 0xFFFFu) + (sum >> 16);  // fold as we go: no overflow for any length
  }
  if (i < size) sum += static_cast<std::uint32_t>(data[i] << 8);
  return sum;
}

std::uint16_t checksumFinish(std::uint32_t sum) {
  while (sum >> 16) sum = (sum & 0xFFFFu) + (sum >> 16);
  return static_cast<std::uint16_t>(~sum);
}

}  // namespace tandem::net
