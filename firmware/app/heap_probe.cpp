// Links like the image but allocates: toolchain/firmware.sh expects its link to fail (the
// negative test of the heap-free link rule).
#include <cstdlib>

extern "C" int firmware_main() {
  void* p = std::malloc(16);
  std::free(p);
  return p == nullptr;
}
