#include "tandem/protocol/frame_parser.hpp"

#include "tandem/protocol/crc32.hpp"

namespace tandem::protocol {

bool FrameParser::push(std::uint8_t byte) {
  if (delivered_) {
    dropBytes(delivered_size_);
    delivered_ = false;
  }
  buffer_[size_++] = byte;          // size_ < kMaxFrame: evaluate() never keeps a full buffer
  if (size_ < need_) return false;  // the candidate cannot be judged before it is complete
  return evaluate();
}

bool FrameParser::poll() {
  if (delivered_) {
    dropBytes(delivered_size_);
    delivered_ = false;
  }
  return evaluate();
}

void FrameParser::expire() {
  if (delivered_) {
    dropBytes(delivered_size_);
    delivered_ = false;
  }
  while (size_ > 0) {  // every candidate left is incomplete: each one is truncated
    if (buffer_[0] == kSync0)
      ++counters_.truncated;
    else
      ++counters_.discarded_bytes;
    dropCandidate();
  }
}

void FrameParser::dropBytes(std::size_t count) {
  for (std::size_t i = count; i < size_; ++i) buffer_[i - count] = buffer_[i];
  size_ -= count;
  need_ = 0;
}

// Drops the candidate at buffer_[0] and moves to the next possible sync byte.
void FrameParser::dropCandidate() {
  std::size_t next = 1;
  while (next < size_ && buffer_[next] != kSync0) ++next;
  counters_.discarded_bytes += static_cast<std::uint32_t>(next - 1);
  dropBytes(next);
}

bool FrameParser::evaluate() {
  for (;;) {
    if (size_ == 0) return false;
    if (buffer_[0] != kSync0) {
      ++counters_.discarded_bytes;
      dropBytes(1);
      continue;
    }
    if (size_ < 2) return false;
    if (buffer_[1] != kSync1) {
      ++counters_.discarded_bytes;
      dropBytes(1);
      continue;
    }
    if (size_ < 3) return false;
    if (buffer_[2] != kVersion) {
      ++counters_.bad_version;
      dropCandidate();
      continue;
    }
    if (size_ < kHeaderSize) return false;
    const std::size_t length = getU16(buffer_ + 8);
    if (length > kMaxPayload) {
      ++counters_.oversized;
      dropCandidate();
      continue;
    }
    const std::size_t total = kHeaderSize + length + kCrcSize;
    if (size_ < total) {
      need_ = total;  // header checked: nothing to judge until the frame is complete
      return false;
    }
    const std::uint32_t crc = getU32(buffer_ + kHeaderSize + length);
    if (crc != crc32(buffer_ + 2, kHeaderSize - 2 + length)) {
      ++counters_.corrupted;
      dropCandidate();
      continue;
    }
    const std::uint32_t sequence = getU32(buffer_ + 4);
    if (have_sequence_) {
      // Serial-number arithmetic: newer within half the number space (wraps at 2^32).
      const auto ahead = static_cast<std::int32_t>(sequence - last_sequence_);
      if (ahead <= 0) {
        if (ahead == 0)
          ++counters_.replayed;
        else
          ++counters_.out_of_order;
        dropBytes(total);
        continue;
      }
      counters_.lost += static_cast<std::uint32_t>(ahead - 1);
    }
    have_sequence_ = true;
    last_sequence_ = sequence;
    ++counters_.frames;
    frame_.type = static_cast<FrameType>(buffer_[3]);
    frame_.sequence = sequence;
    frame_.payload = buffer_ + kHeaderSize;
    frame_.length = length;
    delivered_ = true;
    delivered_size_ = total;
    return true;
  }
}

}  // namespace tandem::protocol
