// Does the campaign draw every parameter? Walks the parameter tables (the core's visit
// functions, the task keys of model/README.md) over many runs of each sweep: a key must vary
// across the draws, or be one of the keys the campaign keeps fixed (kFixedKeys, with the
// reason), and a key said fixed must not vary. A parameter added to a table fails this
// check until the campaign draws it or says why not.
#pragma once

#include <string>
#include <vector>

namespace tandem::verification {

struct FixedKey {
  const char* key;  // "section.key"
  const char* reason;
};

// The table keys the campaign does not draw.
const std::vector<FixedKey>& fixedKeys();

struct KeyCoverage {
  std::string key;
  double min = 0.0, max = 0.0;  // over the draws and the key's components
  bool varies = false;          // some draw differs from the first in some component
  const char* fixed_reason = nullptr;
  bool ok() const { return varies != (fixed_reason != nullptr); }
};

// `runs` draws of each sweep (standard, depleting, polishing), seeds as a campaign's.
std::vector<KeyCoverage> drawCoverage(long runs, const std::vector<std::string>& lasa_shapes);

}  // namespace tandem::verification
