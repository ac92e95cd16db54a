// CppUTest checks the tests share.
#pragma once

#include "tandem/types.hpp"

#include <CppUTest/TestHarness.h>

namespace tandem::test {

// Each component of `actual` within `tol` of `expected`'s.
inline void checkVec(const Vec3& expected, const Vec3& actual, double tol = 1e-12) {
  for (int k = 0; k < 3; ++k) DOUBLES_EQUAL(expected[k], actual[k], tol);
}

}  // namespace tandem::test
