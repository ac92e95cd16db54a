// Must not compile: a release image (TANDEM_RELEASE_IMAGE) that takes the test key
// (toolchain/firmware.sh checks that the build refuses it).
#include "tandem/protocol/test_key.hpp"

extern "C" int firmware_main() { return tandem::protocol::kTestKey.id; }
