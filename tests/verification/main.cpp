// The passivity suite's plant tests (tests/verification/CMakeLists.txt runs them by group).
#include <CppUTest/CommandLineTestRunner.h>

int main(int argc, char** argv) { return CommandLineTestRunner::RunAllTests(argc, argv); }
