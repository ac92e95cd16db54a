#include "tandem/board/semihosting.hpp"

#include <cstdint>

namespace tandem::board {
namespace {

std::uint32_t call(std::uint32_t op, const void* arg) {
  register std::uint32_t r0 __asm("r0") = op;
  register const void* r1 __asm("r1") = arg;
  __asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

}  // namespace

void semihostingWrite(const char* text) { call(0x04, text); }  // SYS_WRITE0

void semihostingWriteNumber(const char* label, long long value) {
  char text[96];
  int n = 0;
  for (const char* c = label; *c && n < 64; ++c) text[n++] = *c;
  unsigned long long magnitude = value < 0 ? 0ull - static_cast<unsigned long long>(value) : value;
  if (value < 0) text[n++] = '-';
  char digits[24];
  int d = 0;
  do {
    digits[d++] = static_cast<char>('0' + magnitude % 10);
    magnitude /= 10;
  } while (magnitude > 0);
  while (d > 0) text[n++] = digits[--d];
  text[n++] = '\n';
  text[n] = '\0';
  semihostingWrite(text);
}

bool semihostingCommandLine(char* text, int capacity) {
  struct {
    char* text;
    int capacity;
  } block = {text, capacity};
  return call(0x15, &block) == 0;  // SYS_GET_CMDLINE
}

namespace {
// The value of `key=` on the command line (NUL-terminated at the next space), or nullptr.
const char* settingValue(const char* key, char* line, int capacity) {
  if (!semihostingCommandLine(line, capacity)) return nullptr;
  for (char* p = line; *p; ++p) {
    if (p != line && p[-1] != ' ') continue;  // keys start a word
    const char* k = key;
    char* q = p;
    while (*k && *q == *k) ++k, ++q;
    if (*k || *q != '=') continue;
    char* end = ++q;
    while (*end && *end != ' ') ++end;
    *end = '\0';
    return q;
  }
  return nullptr;
}
}  // namespace

bool semihostingText(const char* key, char* value, int capacity) {
  char line[256];
  const char* q = settingValue(key, line, sizeof line);
  if (q == nullptr) return false;
  int n = 0;
  for (; q[n] != '\0'; ++n) {
    if (n + 1 >= capacity) return false;
    value[n] = q[n];
  }
  value[n] = '\0';
  return true;
}

int semihostingReadFile(const char* path, std::uint8_t* data, int capacity) {
  int length = 0;
  while (path[length] != '\0') ++length;
  const std::uint32_t open_block[3] = {reinterpret_cast<std::uint32_t>(path), 1u,  // mode "rb"
                                       static_cast<std::uint32_t>(length)};
  const std::uint32_t handle = call(0x01, open_block);  // SYS_OPEN
  if (handle == 0xFFFFFFFFu) return -1;
  const std::uint32_t read_block[3] = {handle, reinterpret_cast<std::uint32_t>(data),
                                       static_cast<std::uint32_t>(capacity)};
  const std::uint32_t left = call(0x06, read_block);  // SYS_READ: the bytes not read
  call(0x02, &handle);                                // SYS_CLOSE
  if (left > static_cast<std::uint32_t>(capacity)) return -1;
  return capacity - static_cast<int>(left);
}

bool semihostingSetting(const char* key, std::uint32_t& value) {
  char line[256];
  const char* q = settingValue(key, line, sizeof line);
  if (q == nullptr) return false;
  std::uint32_t v = 0;
  for (; *q >= '0' && *q <= '9'; ++q) v = 10 * v + static_cast<std::uint32_t>(*q - '0');
  value = v;
  return true;
}

bool semihostingIpv4(const char* key, std::uint32_t& ip) {
  char line[256];
  const char* q = settingValue(key, line, sizeof line);
  if (q == nullptr) return false;
  std::uint32_t v = 0;
  for (int octet = 0; octet < 4; ++octet) {
    std::uint32_t o = 0;
    int digits = 0;
    for (; *q >= '0' && *q <= '9' && digits < 4; ++q, ++digits)
      o = 10 * o + static_cast<std::uint32_t>(*q - '0');
    if (digits == 0 || o > 255 || *q != (octet < 3 ? '.' : '\0')) return false;
    if (octet < 3) ++q;
    v = v << 8 | o;
  }
  ip = v;
  return true;
}

void semihostingExit(int code) {
  // SYS_EXIT_EXTENDED with ADP_Stopped_ApplicationExit and the code.
  const std::uint32_t block[2] = {0x20026u, static_cast<std::uint32_t>(code)};
  call(0x20, block);
  for (;;) {
  }
}

}  // namespace tandem::board

// What newlib would otherwise bring in (with malloc behind it): failing loudly instead.
extern "C" {
void __assert_func(const char*, int, const char*, const char*) { tandem::board::semihostingExit(134); }
void abort() { tandem::board::semihostingExit(134); }
void _exit(int code) { tandem::board::semihostingExit(code); }
}
