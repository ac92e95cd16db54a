// What the emitters share: exact C++ literals for doubles and files written whole or not
// at all.
#pragma once

#include <string>

namespace tandem::codegen {

// The shortest decimal text that reads back as exactly `v` (a C++ double literal).
std::string cppDouble(double v);

// The last component of a path (what generated files name in their banners).
std::string fileName(const std::string& path);

// Writes `text` to `path` through a temporary file and a rename: no half-written output.
void writeAtomically(const std::string& path, const std::string& text);

}  // namespace tandem::codegen
