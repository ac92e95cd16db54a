// A byte-at-a-time frame parser in a static buffer (no heap, no recursion, bounded work
// per byte). A frame is delivered only when its sync, version, length and CRC-32 are
// right and its sequence number is newer than the last delivered one; everything else is
// counted by reason and dropped. After a rejected candidate the parser resynchronises on
// the next sync pair inside the bytes it already holds, so a frame that follows a
// corrupted or truncated one is not lost.
#pragma once

#include <cstddef>
#include <cstdint>

#include "tandem/protocol/frame.hpp"

namespace tandem::protocol {

struct ParserCounters {
  std::uint32_t frames = 0;           // delivered
  std::uint32_t corrupted = 0;        // CRC mismatch
  std::uint32_t truncated = 0;        // the link went quiet inside a frame (expire())
  std::uint32_t oversized = 0;        // length field above kMaxPayload
  std::uint32_t bad_version = 0;      // version field not kVersion
  std::uint32_t out_of_order = 0;     // sequence number older than the last delivered one
  std::uint32_t replayed = 0;         // sequence number equal to the last delivered one
  std::uint32_t lost = 0;             // sequence numbers skipped between delivered frames
  std::uint32_t discarded_bytes = 0;  // bytes outside any frame candidate
};

class FrameParser {
 public:
  // Feeds one byte. Returns true when a valid frame is ready; frame() then describes it
  // until the next call of push(), poll() or expire().
  bool push(std::uint8_t byte);
  // Looks for another complete frame among the bytes already held (after a delivery).
  bool poll();
  // The link has been quiet for the inter-byte timeout: a partly received frame is
  // counted as truncated and dropped (the bytes after its sync are searched again).
  void expire();
  // Accept any sequence number next (after the link restarts).
  void resetSequence() { have_sequence_ = false; }

  bool partial() const { return size_ > 0 && !delivered_; }
  const Frame& frame() const { return frame_; }
  const ParserCounters& counters() const { return counters_; }

 private:
  bool evaluate();
  void dropCandidate();
  void dropBytes(std::size_t count);

  std::uint8_t buffer_[kMaxFrame] = {};
  std::size_t size_ = 0;
  std::size_t need_ = 0;    // size_ the candidate at buffer_[0] must reach before evaluate() can judge it
  bool delivered_ = false;  // buffer_ starts with the frame delivered last
  std::size_t delivered_size_ = 0;
  bool have_sequence_ = false;
  std::uint32_t last_sequence_ = 0;
  Frame frame_;
  ParserCounters counters_;
};

}  // namespace tandem::protocol
