// ARM semihosting: text to the host and an exit code (QEMU: -semihosting-config enable=on).
#pragma once

#include <cstdint>

namespace tandem::board {

void semihostingWrite(const char* text);
// Writes `label`, the decimal `value` and a newline (no printf: no heap behind it).
void semihostingWriteNumber(const char* label, long long value);
[[noreturn]] void semihostingExit(int code);
// The command line QEMU passes (`-semihosting-config arg=...`), NUL-terminated in `text`;
// false if there is none or it does not fit.
bool semihostingCommandLine(char* text, int capacity);
// The text of `key=...` on that command line (up to the next space) into `value`, NUL-
// terminated; false if the key is absent or its value does not fit.
bool semihostingText(const char* key, char* value, int capacity);
// Reads up to `capacity` bytes of the host's file `path`: the count read, or -1 if it cannot
// be opened or read.
int semihostingReadFile(const char* path, std::uint8_t* data, int capacity);
// Reads `key=<decimal>` from that command line into `value`; false (value unchanged) if
// the key is absent.
bool semihostingSetting(const char* key, std::uint32_t& value);
// Reads `key=a.b.c.d` into `ip` (host order); false (ip unchanged) if absent or malformed.
bool semihostingIpv4(const char* key, std::uint32_t& ip);

}  // namespace tandem::board
