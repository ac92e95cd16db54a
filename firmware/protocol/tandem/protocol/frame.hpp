// The frame: the unit of the board <-> host link (documented in firmware/protocol/README.md).
//
//   offset  size  field
//   0       2     sync 0xA5 0x5A
//   2       1     version (kVersion)
//   3       1     type (FrameType)
//   4       4     sequence number, little-endian; advances by one per frame and sender
//   8       2     payload length n, little-endian, at most kMaxPayload
//   10      n     payload
//   10+n    4     CRC-32 of bytes 2 .. 10+n-1 (version to the payload's end), little-endian
#pragma once

#include <cstddef>
#include <cstdint>

namespace tandem::protocol {

constexpr std::uint8_t kSync0 = 0xA5;
constexpr std::uint8_t kSync1 = 0x5A;
constexpr std::uint8_t kVersion = 2;  // 2: the command frame carries the network counters
constexpr std::size_t kHeaderSize = 10;
constexpr std::size_t kCrcSize = 4;
constexpr std::size_t kMaxPayload = 512;
constexpr std::size_t kMaxFrame = kHeaderSize + kMaxPayload + kCrcSize;

enum class FrameType : std::uint8_t {
  kMeasurement = 1,  // host -> board
  kCommand = 2,      // board -> host
  kHello = 3,        // host -> board: a session's first frame (session.hpp)
  kWelcome = 4,      // board -> host: the answer to a hello
};

// A received frame: its payload points into the parser's buffer (valid until the next byte).
struct Frame {
  FrameType type = FrameType::kMeasurement;
  std::uint32_t sequence = 0;
  const std::uint8_t* payload = nullptr;
  std::size_t length = 0;
};

// Writes a whole frame to `out`; returns its size, or 0 if it does not fit in `capacity`
// or the payload is longer than kMaxPayload.
std::size_t encodeFrame(FrameType type, std::uint32_t sequence, const std::uint8_t* payload,
                        std::size_t length, std::uint8_t* out, std::size_t capacity);

// Little-endian field access shared by the frame and the messages.
inline void putU16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
inline void putU32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
inline std::uint16_t getU16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }
inline std::uint32_t getU32(const std::uint8_t* p) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}
inline void putU64(std::uint8_t* p, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
inline std::uint64_t getU64(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

}  // namespace tandem::protocol
