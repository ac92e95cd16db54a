#ifdef TANDEM_TESTS_USE_YAML
#include "support/yaml_warm_up.hpp"
#endif

#include <CppUTest/CommandLineTestRunner.h>

int main(int argc, char** argv) {
#ifdef TANDEM_TESTS_USE_YAML
  tandem::test::warmUpYaml();
#endif
  return CommandLineTestRunner::RunAllTests(argc, argv);
}
