#pragma once

#include <algorithm>

namespace tandem::test {

// Largest difference relative to the reference's largest entry (at least 1).
template <class A, class B>
double relativeError(const A& ours, const B& reference) {
  return (ours - reference).cwiseAbs().maxCoeff() / std::max(1.0, reference.cwiseAbs().maxCoeff());
}

}  // namespace tandem::test
