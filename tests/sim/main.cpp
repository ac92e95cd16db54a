// The simulation's CppUTest programs (tests/sim/CMakeLists.txt runs them by group).
#include "support/yaml_warm_up.hpp"

#include <CppUTest/CommandLineTestRunner.h>

int main(int argc, char** argv) {
  tandem::test::warmUpYaml();
  return CommandLineTestRunner::RunAllTests(argc, argv);
}
