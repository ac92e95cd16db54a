// yaml-cpp builds function-local statics (its scanner's patterns) on first use and frees
// them at exit; made before the tests run (call it first in main), CppUTest's leak check
// does not take them for a test's leaks.
#pragma once

#include <yaml-cpp/yaml.h>

namespace tandem::test {

inline void warmUpYaml() {
  YAML::Load("a: 1\nb: {c: [1, 2.5, -3e2], d: 'x'}\ne:\n  - {f: true}\n  - g\n# comment\n");
  try {
    YAML::Load("a: {b: [1\n");
  } catch (const YAML::Exception&) {
  }
}

}  // namespace tandem::test
