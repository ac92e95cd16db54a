// The host's key file: a key the owner alone may read is taken (its bytes as written); one
// that others may read, a missing file and every malformed line are refused with an error
// that names the file and the line. Host only.
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <string>

#include "tandem/host/key_file.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem::host;

namespace {

constexpr const char* kHex = "00112233445566778899aabbccddeeFF";

}  // namespace

TEST_GROUP(KeyFile) {
  std::string folder;
  void setup() override {
    char name[] = "/tmp/tandem-key-XXXXXX";
    CHECK(mkdtemp(name) != nullptr);
    folder = name;
  }
  void teardown() override { std::system(("rm -rf " + folder).c_str()); }
  std::string write(const std::string& text, mode_t mode, const char* name = "link.key") {
    const std::string path = folder + "/" + name;
    std::ofstream(path) << text;
    chmod(path.c_str(), mode);
    return path;
  }
  void refused(const std::string& text, const char* reason, mode_t mode = 0600) {
    const std::string path = write(text, mode);
    const KeyFileResult r = readKeyFile(path);
    CHECK(!r.ok);
    CHECK(r.error.find(path) == 0);
    if (r.error.find(reason) == std::string::npos)
      FAIL(("expected \"" + std::string(reason) + "\" in: " + r.error).c_str());
  }
};

TEST(KeyFile, AnOwnersKeyIsTakenAsWritten) {
  for (const mode_t mode : {mode_t{0600}, mode_t{0400}}) {
    const KeyFileResult r =
        readKeyFile(write(std::string("# the bench's key\ntandem-key 7 ") + kHex + "\n", mode));
    CHECK_TRUE(r.ok);
    LONGS_EQUAL(7, r.key.id);
    const std::uint8_t expected[16] = {0x00, 0x11, 0x22, 0x33, 0x44, 0x55, 0x66, 0x77,
                                       0x88, 0x99, 0xaa, 0xbb, 0xcc, 0xdd, 0xee, 0xff};
    MEMCMP_EQUAL(expected, r.key.key.bytes, 16);
    unlink((folder + "/link.key").c_str());
  }
}

TEST(KeyFile, AKeyOthersMayReadIsRefused) {
  refused(std::string("tandem-key 7 ") + kHex + "\n", "may be read or written by others", 0644);
  refused(std::string("tandem-key 7 ") + kHex + "\n", "may be read or written by others", 0620);
  const KeyFileResult missing = readKeyFile(folder + "/none.key");
  CHECK(!missing.ok);
  CHECK(missing.error.find(folder + "/none.key") == 0);
}

TEST(KeyFile, EveryMalformedLineIsNamed) {
  refused(std::string("tandem-key 0 ") + kHex + "\n", "line 1: key id");
  refused(std::string("tandem-key 256 ") + kHex + "\n", "line 1: key id");
  refused(std::string("tandem-key x7 ") + kHex + "\n", "line 1: key id");
  refused("tandem-key 7 0011\n", "line 1: key: expected 32 hex digits, got 4");
  refused("\ntandem-key 7 00112233445566778899aabbccddeeGG\n", "line 2: key: not a hex digit at 31");
  refused(std::string("tandem-key 7 ") + kHex + " extra\n", "line 1: expected `tandem-key");
  refused(std::string("key 7 ") + kHex + "\n", "line 1: expected `tandem-key");
  refused(std::string("tandem-key 7 ") + kHex + "\ntandem-key 8 " + kHex + "\n", "line 2: a second key");
  refused("# nothing\n", "no `tandem-key` line");
}
