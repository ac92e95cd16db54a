// ARM semihosting: text to the host and an exit code (QEMU: -semihosting-config enable=on).
#pragma once

namespace tandem::board {

void semihostingWrite(const char* text);
// Writes `label`, the decimal `value` and a newline (no printf: no heap behind it).
void semihostingWriteNumber(const char* label, long long value);
[[noreturn]] void semihostingExit(int code);
// The command line QEMU passes (`-semihosting-config arg=...`), NUL-terminated in `text`;
// false if there is none or it does not fit.
bool semihostingCommandLine(char* text, int capacity);

}  // namespace tandem::board
