#include "tandem/protocol/crc32.hpp"

#include <array>

namespace tandem::protocol {
namespace {

// The reflected polynomial's remainders of every byte (1 KiB in flash): one lookup per
// byte instead of eight shifts (a 212-byte measurement and a 312-byte command per tick).
constexpr std::array<std::uint32_t, 256> table() {
  std::array<std::uint32_t, 256> t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int bit = 0; bit < 8; ++bit) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    t[i] = c;
  }
  return t;
}
constexpr std::array<std::uint32_t, 256> kTable = table();

}  // namespace

std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc) {
  crc = ~crc;
  for (std::size_t i = 0; i < size; ++i) crc = (crc >> 8) ^ kTable[(crc ^ data[i]) & 0xFFu];
  return ~crc;
}

}  // namespace tandem::protocol
