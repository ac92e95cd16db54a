#include "tandem/host/recording.hpp"

#include <stdexcept>

#include "tandem/codegen/files.hpp"
#include "tandem/protocol/frame_parser.hpp"
#include "tandem/protocol/messages.hpp"

namespace tandem::host {

std::vector<Measurement<7>> readRecording(const std::string& path) {
  std::string bytes;
  if (!codegen::readFile(path, bytes)) throw std::runtime_error(path + ": cannot open the recording");
  protocol::FrameParser parser;
  std::vector<Measurement<7>> out;
  for (char c : bytes) {
    if (!parser.push(static_cast<std::uint8_t>(c))) continue;
    Measurement<7> m;
    const protocol::DecodeError e = protocol::decodeMeasurement(parser.frame(), m);
    if (e != protocol::DecodeError::kNone) {
      throw std::runtime_error(path + ": frame " + std::to_string(out.size() + 1) + ": " +
                               protocol::toString(e));
    }
    out.push_back(m);
  }
  parser.expire();
  const protocol::ParserCounters& k = parser.counters();
  const std::uint32_t rejected = k.corrupted + k.truncated + k.oversized + k.bad_version + k.out_of_order +
                                 k.replayed + k.discarded_bytes;
  if (rejected != 0 || out.empty()) {
    throw std::runtime_error(path + ": not a clean recording (" + std::to_string(out.size()) + " frames, " +
                             std::to_string(k.corrupted) + " corrupted, " + std::to_string(k.truncated) +
                             " truncated, " + std::to_string(k.discarded_bytes) + " stray bytes, " +
                             std::to_string(k.out_of_order + k.replayed) + " out of sequence)");
  }
  return out;
}

}  // namespace tandem::host
