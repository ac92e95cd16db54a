// Built only in the sanitizer build (TANDEM_SANITIZE): the defects the unit tests run there
// to catch, planted, so that a build in which the sanitizers were silently off fails.
// `probe bounds`: a read one past the end of an array; `probe overflow`: a signed overflow.
#include <cstdio>
#include <cstring>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: probe bounds|overflow\n");
    return 2;
  }
  if (std::strcmp(argv[1], "overflow") == 0) {
    volatile int largest = 2147483647;
    const int sum = largest + argc;
    return sum == 0 ? 1 : 0;
  }
  int* table = new int[4]{1, 2, 3, 4};
  volatile int index = 4;
  const int past_end = table[index];
  delete[] table;
  return past_end;
}
