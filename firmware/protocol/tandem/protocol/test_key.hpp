// The fixed test key: what the tests, the simulations and development images use when no
// key file is given. Everyone has it, so it authenticates nothing; a release image's build
// refuses this header, and a release image refuses a key file holding this key or its id.
#pragma once

#ifdef TANDEM_RELEASE_IMAGE
#error "the test key is for development builds: a release image takes its key from a key file or key sector"
#endif

#include "tandem/protocol/session.hpp"

namespace tandem::protocol {

// The id 255 is the test key's; bytes "tandem test key!" in ASCII.
constexpr std::uint8_t kTestKeyId = 255;
constexpr ProvisionedKey kTestKey{
    kTestKeyId,
    {{0x74, 0x61, 0x6E, 0x64, 0x65, 0x6D, 0x20, 0x74, 0x65, 0x73, 0x74, 0x20, 0x6B, 0x65, 0x79, 0x21}}};

}  // namespace tandem::protocol
