// The harness must be able to fail: two of these three tests fail (a CHECK and a
// DOUBLES_EQUAL), and the runner must report them and exit with 2 (target.HarnessFails).
#include <CppUTest/TestHarness.h>

TEST_GROUP(HarnessProbe) {
  int value = 0;
  void setup() override { value = 41; }
};

TEST(HarnessProbe, PassesWhenItShould) { LONGS_EQUAL(41, value); }

TEST(HarnessProbe, FailsACheck) {
  CHECK(value == 42);
  FAIL("not reached: a failed check ends the test");
}

TEST(HarnessProbe, FailsADoublesComparison) { DOUBLES_EQUAL(1.0, 1.5, 0.25); }
