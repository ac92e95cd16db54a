#include "tandem/protocol/frame.hpp"

#include "tandem/protocol/crc32.hpp"

namespace tandem::protocol {

std::size_t encodeFrame(FrameType type, std::uint32_t sequence, const std::uint8_t* payload,
                        std::size_t length, std::uint8_t* out, std::size_t capacity) {
  const std::size_t size = kHeaderSize + length + kCrcSize;
  if (length > kMaxPayload || size > capacity) return 0;
  out[0] = kSync0;
  out[1] = kSync1;
  out[2] = kVersion;
  out[3] = static_cast<std::uint8_t>(type);
  putU32(out + 4, sequence);
  putU16(out + 8, static_cast<std::uint16_t>(length));
  for (std::size_t i = 0; i < length; ++i) out[kHeaderSize + i] = payload[i];
  putU32(out + kHeaderSize + length, crc32(out + 2, kHeaderSize - 2 + length));
  return size;
}

}  // namespace tandem::protocol
