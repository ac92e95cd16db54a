// The key file's text, as the host and the board both read it (no heap, no exceptions):
// one line `tandem-key <id> <32 hex digits>` (id 1 .. 255); blank lines and lines whose
// first word starts with `#` are skipped; anything else is an error naming its line.
#pragma once

#include <cstddef>

#include "tandem/protocol/session.hpp"

namespace tandem::protocol {

enum class KeyTextError {
  kNone,
  kForm,       // not `tandem-key <id> <hex>` (a word missing or one too many)
  kKeyId,      // the id is not 1 .. 255
  kKeyLength,  // the key is not 32 characters (`count` says how many)
  kHexDigit,   // a character of the key is not a hex digit (`count`: its position, from 1)
  kSecondKey,  // a second key line
  kNoKey,      // no key line at all
};

struct KeyTextResult {
  KeyTextError error = KeyTextError::kNone;
  int line = 0;   // of the error, from 1 (0 for kNoKey)
  int count = 0;  // see KeyTextError
  ProvisionedKey key;
};

KeyTextResult parseKeyText(const char* text, std::size_t size);

// What an error means, as an error message writes it after "line N: " (without the count).
const char* keyTextErrorText(KeyTextError e);

}  // namespace tandem::protocol
