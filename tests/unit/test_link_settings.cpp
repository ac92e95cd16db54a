// The board's settings: every value in range is taken, and a value out of range, too long,
// empty or not decimal is refused, at both ends of each range. Runs on the host and on the
// target.
#include <cstdint>
#include <cstring>
#include <initializer_list>

#include "tandem/app/link_settings.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem::link;

TEST_GROUP(LinkSettings){};

TEST(LinkSettings, EachRangeIsTakenToItsEndsAndNoFurther) {
  for (const SettingRange* r : {&kWatchdogSetting, &kPortSetting}) {
    const std::uint32_t inside[] = {r->low, r->low + 1, r->high - 1, r->high};
    for (const std::uint32_t v : inside) {
      char text[16];
      int n = 0;
      char digits[16];
      for (std::uint32_t x = v; x > 0 || n == 0; x /= 10) digits[n++] = static_cast<char>('0' + x % 10);
      for (int i = 0; i < n; ++i) text[i] = digits[n - 1 - i];
      text[n] = '\0';
      std::uint32_t value = 0;
      CHECK(parseSetting(text, *r, value));
      LONGS_EQUAL(v, value);
    }
  }
  std::uint32_t value = 7;
  for (const char* bad : {"0", "1", "1001", "4294967295", "99999999999", "", "20ms", "-5", " 20", "2.5"}) {
    CHECK(!parseSetting(bad, kWatchdogSetting, value));
  }
  for (const char* bad : {"0", "65536", "70000", "x"}) CHECK(!parseSetting(bad, kPortSetting, value));
  LONGS_EQUAL(7, value);  // a refused setting leaves the value
  CHECK(settingRange("watchdog_ms", 11) == &kWatchdogSetting);
  CHECK(settingRange("port", 4) == &kPortSetting);
  CHECK(settingRange("ports", 5) == nullptr);
  CHECK(settingRange("ip", 2) == nullptr);
}
