#include "support/yaml_warm_up.hpp"

#include <CppUTest/CommandLineTestRunner.h>

int main(int argc, char** argv) {
  tandem::test::warmUpYaml();
  return CommandLineTestRunner::RunAllTests(argc, argv);
}
