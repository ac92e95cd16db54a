// The project's own CppUTest-compatible harness for the target (CppUTest itself cannot be
// cross-compiled here): the same test sources build against real CppUTest on the host and
// against this header under QEMU. TEST_GROUP (with setup/teardown), TEST, CHECK,
// CHECK_TRUE, CHECK_FALSE, LONGS_EQUAL, UNSIGNED_LONGS_EQUAL, DOUBLES_EQUAL, STRCMP_EQUAL,
// FAIL. Static registration, no heap of its own; a failed check ends its test (longjmp)
// and the runner's exit code is the number of failed tests.
#pragma once

#include <cmath>
#include <cstddef>
#include <new>

namespace harness {

struct Utest {
  virtual ~Utest() = default;
  virtual void setup() {}
  virtual void teardown() {}
  virtual void testBody() {}
};

struct TestInfo {
  const char* group;
  const char* name;
  const char* file;
  int line;
  Utest* (*make)(void* memory);
  std::size_t size;
  TestInfo* next;
};

struct Registrar {
  Registrar(TestInfo* info);
};

// Record a failure of the running test and leave it.
[[noreturn]] void fail(const char* file, int line, const char* message);
[[noreturn]] void failLongs(const char* file, int line, long long expected, long long actual);
[[noreturn]] void failDoubles(const char* file, int line, double expected, double actual, double tolerance);
[[noreturn]] void failStrings(const char* file, int line, const char* expected, const char* actual);
bool stringsEqual(const char* a, const char* b);
void countCheck();

}  // namespace harness

#define TEST_GROUP(group) struct TEST_GROUP_CppUTestGroup##group : public ::harness::Utest

#define TEST(group, name)                                                                               \
  struct TEST_##group##_##name##_Test : public TEST_GROUP_CppUTestGroup##group {                       \
    void testBody() override;                                                                           \
  };                                                                                                    \
  static ::harness::TestInfo TEST_##group##_##name##_info = {                                           \
      #group, #name, __FILE__, __LINE__,                                                                \
      [](void* memory) -> ::harness::Utest* { return new (memory) TEST_##group##_##name##_Test(); },  \
      sizeof(TEST_##group##_##name##_Test), nullptr};                                                   \
  static ::harness::Registrar TEST_##group##_##name##_registrar(&TEST_##group##_##name##_info);         \
  void TEST_##group##_##name##_Test::testBody()

#define CHECK(condition)                                                            \
  do {                                                                              \
    ::harness::countCheck();                                                        \
    if (!(condition)) ::harness::fail(__FILE__, __LINE__, "CHECK(" #condition ") failed"); \
  } while (0)
#define CHECK_TRUE(condition) CHECK(condition)
#define CHECK_FALSE(condition)                                                            \
  do {                                                                                    \
    ::harness::countCheck();                                                              \
    if (condition) ::harness::fail(__FILE__, __LINE__, "CHECK_FALSE(" #condition ") failed"); \
  } while (0)
#define LONGS_EQUAL(expected, actual)                                                                   \
  do {                                                                                                  \
    ::harness::countCheck();                                                                            \
    const long long e_ = static_cast<long long>(expected), a_ = static_cast<long long>(actual);         \
    if (e_ != a_) ::harness::failLongs(__FILE__, __LINE__, e_, a_);                                     \
  } while (0)
#define UNSIGNED_LONGS_EQUAL(expected, actual) LONGS_EQUAL(expected, actual)
#define UNSIGNED_LONGLONGS_EQUAL(expected, actual) LONGS_EQUAL(expected, actual)  // compared modulo 2^64
#define DOUBLES_EQUAL(expected, actual, tolerance)                                                      \
  do {                                                                                                  \
    ::harness::countCheck();                                                                            \
    const double e_ = (expected), a_ = (actual), t_ = (tolerance);                                      \
    if (!(std::fabs(e_ - a_) <= t_)) ::harness::failDoubles(__FILE__, __LINE__, e_, a_, t_);            \
  } while (0)
#define STRCMP_EQUAL(expected, actual)                                                                  \
  do {                                                                                                  \
    ::harness::countCheck();                                                                            \
    const char *e_ = (expected), *a_ = (actual);                                                        \
    if (!::harness::stringsEqual(e_, a_)) ::harness::failStrings(__FILE__, __LINE__, e_, a_);           \
  } while (0)
#define MEMCMP_EQUAL(expected, actual, size)                                                            \
  do {                                                                                                  \
    ::harness::countCheck();                                                                            \
    const unsigned char *e_ = reinterpret_cast<const unsigned char*>(expected),                          \
                        *a_ = reinterpret_cast<const unsigned char*>(actual);                            \
    for (std::size_t i_ = 0; i_ < static_cast<std::size_t>(size); ++i_)                                 \
      if (e_[i_] != a_[i_]) {                                                                           \
        ::harness::fail(__FILE__, __LINE__, "MEMCMP_EQUAL: the bytes differ");                          \
        break;                                                                                          \
      }                                                                                                 \
  } while (0)
#define FAIL(text) ::harness::fail(__FILE__, __LINE__, text)
