// The runner of the target's test harness (CppUTest/TestHarness.h): runs every registered
// test in registration order under QEMU, prints CppUTest-like results through
// semihosting and exits with the number of failed tests. Also the C library's hooks the
// tests need: output (_write) and a heap (_sbrk over a static arena: the test fixtures
// build demonstration tables at run time, as host tools do; the firmware image has none).
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "CppUTest/TestHarness.h"
#include "tandem/board/semihosting.hpp"

namespace harness {
namespace {

TestInfo* g_first = nullptr;
TestInfo* g_last = nullptr;
std::jmp_buf g_jump;
long g_checks = 0;
alignas(16) unsigned char g_test_memory[64 * 1024];

}  // namespace

Registrar::Registrar(TestInfo* info) {
  if (g_last)
    g_last->next = info;
  else
    g_first = info;
  g_last = info;
}

void countCheck() { ++g_checks; }

bool stringsEqual(const char* a, const char* b) {
  if (a == nullptr || b == nullptr) return a == b;
  return std::strcmp(a, b) == 0;
}

void fail(const char* file, int line, const char* message) {
  std::printf("\n%s:%d: error:\n\t%s\n", file, line, message);
  std::longjmp(g_jump, 1);
}
void failLongs(const char* file, int line, long long expected, long long actual) {
  char text[96];
  std::snprintf(text, sizeof text, "expected <%lld>\n\tbut was  <%lld>", expected, actual);
  fail(file, line, text);
}
void failDoubles(const char* file, int line, double expected, double actual, double tolerance) {
  char text[128];
  std::snprintf(text, sizeof text, "expected <%.17g>\n\tbut was  <%.17g> threshold used was <%g>", expected,
                actual, tolerance);
  fail(file, line, text);
}
void failStrings(const char* file, int line, const char* expected, const char* actual) {
  char text[256];
  std::snprintf(text, sizeof text, "expected <%s>\n\tbut was  <%s>", expected ? expected : "(null)",
                actual ? actual : "(null)");
  fail(file, line, text);
}

}  // namespace harness

namespace harness {
namespace {

// One test: setup, body, teardown; false if a check failed (the longjmp lands here).
bool runTest(const TestInfo& t) {
  Utest* test = t.make(g_test_memory);
  bool passed = false;
  if (setjmp(g_jump) == 0) {
    test->setup();
    test->testBody();
    test->teardown();
    passed = true;
  }
  test->~Utest();
  return passed;
}

}  // namespace
}  // namespace harness

extern "C" int firmware_main() {
  using namespace harness;
  int tests = 0, failures = 0;
  for (TestInfo* t = g_first; t != nullptr; t = t->next) {
    ++tests;
    if (t->size > sizeof g_test_memory) {
      std::printf("\n%s:%d: error: test object too large for the harness\n", t->file, t->line);
      ++failures;
    } else if (runTest(*t)) {
      std::printf(".");
    } else {
      std::printf("Failure in TEST(%s, %s)\n", t->group, t->name);
      ++failures;
    }
  }
  if (failures == 0)
    std::printf("\nOK (%d tests, %ld checks)\n", tests, g_checks);
  else
    std::printf("\nErrors (%d failures, %d tests, %ld checks)\n", failures, tests, g_checks);
  std::fflush(stdout);
  return failures;
}

extern "C" {

void* __dso_handle = nullptr;  // crtbegin's, absent with -nostartfiles (static destructors)

int _write(int, const char* data, int size) {
  char chunk[129];
  for (int done = 0; done < size;) {
    const int n = size - done < 128 ? size - done : 128;
    std::memcpy(chunk, data + done, static_cast<std::size_t>(n));
    chunk[n] = '\0';
    tandem::board::semihostingWrite(chunk);
    done += n;
  }
  return size;
}

void* _sbrk(std::ptrdiff_t increment) {
  alignas(16) static unsigned char arena[2 * 1024 * 1024];
  static std::size_t used = 0;
  if (increment < 0 || used + static_cast<std::size_t>(increment) > sizeof arena)
    return reinterpret_cast<void*>(-1);
  void* p = arena + used;
  used += static_cast<std::size_t>(increment);
  return p;
}

}  // extern "C"
