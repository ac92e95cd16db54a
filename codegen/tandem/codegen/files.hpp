// Files read whole, and the paths a file names beside itself (what every reader of task,
// scenario, recording and key files shares; writing is output.hpp's).
#pragma once

#include <string>

namespace tandem::codegen {

// The whole content of `path`, byte for byte; false if it cannot be opened or read.
bool readFile(const std::string& path, std::string& text);

// A path that the file `beside` names: kept if absolute, else taken from beside's folder.
std::string pathBeside(const std::string& beside, const std::string& path);

}  // namespace tandem::codegen
