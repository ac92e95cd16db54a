// Parameter validation results: which field, and why (static strings; no heap).
#pragma once

namespace tandem {

struct Validation {
  const char* field = nullptr;  // nullptr when valid
  const char* reason = nullptr;
  bool ok() const { return field == nullptr; }
};

inline Validation fail(const char* field, const char* reason) { return Validation{field, reason}; }

}  // namespace tandem
