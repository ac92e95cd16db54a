// Parameter validation results: which field, and why (static strings; no heap).
#pragma once

namespace tandem {

struct Check {
  const char* field = nullptr;  // nullptr when the check passed
  const char* reason = nullptr;
  bool ok() const { return field == nullptr; }
};

inline Check fail(const char* field, const char* reason) { return Check{field, reason}; }

}  // namespace tandem
