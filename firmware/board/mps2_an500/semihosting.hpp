// ARM semihosting: text to the host and an exit code (QEMU: -semihosting-config enable=on).
#pragma once

namespace tandem::board {

void semihostingWrite(const char* text);
[[noreturn]] void semihostingExit(int code);

}  // namespace tandem::board
