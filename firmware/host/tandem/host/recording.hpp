// A recorded run: measurement frames as sent on the link (tandem-record writes them).
#pragma once

#include <string>
#include <vector>

#include "tandem/controller.hpp"

namespace tandem::host {

// Reads every frame of `path` through the FrameParser and decodes it as a measurement of
// 7 joints. Throws std::runtime_error naming the file and the frame index on a corrupted,
// truncated or malformed file.
std::vector<Measurement<7>> readRecording(const std::string& path);

}  // namespace tandem::host
