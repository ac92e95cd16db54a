// The board's link settings and their ranges, checked on both sides: by the image at start
// (its semihosting `key=value` arguments) and by the host before it starts QEMU
// (QemuOptions::settings). A setting out of range is refused with its name, never clipped.
//   watchdog_ms  2 .. 1000   below 2 ms a 1 kHz host trips it by jitter alone; above 1 s
//                            the arm holds a stale command too long
//   port         1 .. 65535  the board's UDP port
//   min_tick_us  0 .. 1000   a measurement sooner after the last ticked one is too_early
//                            (0: no limit); a 1 kHz host's jitter needs well below 1000
//   max_age_us   0 .. 1000000  a measurement served later after its arrival is late (0: no limit)
#pragma once

#include <cstdint>
#include <cstring>
#include <initializer_list>

namespace tandem::link {

struct SettingRange {
  const char* key;
  std::uint32_t low, high;
  const char* range;  // as the refusal writes it
};
constexpr SettingRange kWatchdogSetting{"watchdog_ms", 2, 1000, "2 .. 1000"};
constexpr SettingRange kPortSetting{"port", 1, 65535, "1 .. 65535"};
constexpr SettingRange kMinTickSetting{"min_tick_us", 0, 1000, "0 .. 1000"};
constexpr SettingRange kMaxAgeSetting{"max_age_us", 0, 1000000, "0 .. 1000000"};

// `text` as the setting's value: true (and `value`) if it is 1 to 10 decimal digits whose
// number lies in the range.
inline bool parseSetting(const char* text, const SettingRange& range, std::uint32_t& value) {
  std::uint64_t v = 0;
  int digits = 0;
  for (; text[digits] != '\0'; ++digits) {
    if (digits == 10 || text[digits] < '0' || text[digits] > '9') return false;
    v = 10 * v + static_cast<std::uint64_t>(text[digits] - '0');
  }
  if (digits == 0 || v < range.low || v > range.high) return false;
  value = static_cast<std::uint32_t>(v);
  return true;
}

// The range of a known `key=value` setting, or nullptr.
inline const SettingRange* settingRange(const char* key, std::size_t key_length) {
  for (const SettingRange* r : {&kWatchdogSetting, &kPortSetting, &kMinTickSetting, &kMaxAgeSetting}) {
    if (std::strlen(r->key) == key_length && std::strncmp(r->key, key, key_length) == 0) return r;
  }
  return nullptr;
}

}  // namespace tandem::link
