// The simulation's CppUTest programs (tests/sim/CMakeLists.txt runs them by group).
#include <yaml-cpp/yaml.h>

#include <CppUTest/CommandLineTestRunner.h>

// yaml-cpp's function-local statics, made before the tests run (as tests/unit/main.cpp).
static void warmUpYaml() {
  YAML::Load("a: 1\nb: {c: [1, 2.5, -3e2], d: 'x'}\ne:\n  - {f: true}\n  - g\n# comment\n");
  try {
    YAML::Load("a: {b: [1\n");
  } catch (const YAML::Exception&) {
  }
}

int main(int argc, char** argv) {
  warmUpYaml();
  return CommandLineTestRunner::RunAllTests(argc, argv);
}
