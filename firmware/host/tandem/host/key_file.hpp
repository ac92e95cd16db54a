// The host's provisioned key: the 128-bit key its sessions with the board are derived from
// (firmware/protocol/session.hpp) and its id, read from a key file, never from a command
// line (a process's arguments are readable by every local user).
//
// The file: one line, `tandem-key <id> <32 hex digits>` (id 1 .. 255; a `#` line is a
// comment). It must be a regular file that only its owner may read or write (mode 0600 or
// 0400), or it is refused.
#pragma once

#include <cstdint>
#include <string>

#include "tandem/protocol/session.hpp"

namespace tandem::host {

using protocol::ProvisionedKey;

struct KeyFileResult {
  bool ok = false;
  ProvisionedKey key;
  std::string error;  // names the file and, where it applies, the line and what is wrong
};

KeyFileResult readKeyFile(const std::string& path);

// Writes `key` as a new key file of mode 0600 (for tests and commissioning tools); throws
// std::runtime_error naming the file if it exists or cannot be written.
void writeKeyFile(const std::string& path, const ProvisionedKey& key);

}  // namespace tandem::host
