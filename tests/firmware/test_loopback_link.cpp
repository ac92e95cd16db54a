// A board reached through the host's own network stack, as a real one on a network: the
// host build of the board's link server (tandem-link-server) on a loopback address, a plain
// UDP socket (host::UdpSocket). Every command equals the image's under QEMU on the same
// measurements, bit for bit (x86-64 and Cortex-M7 builds of the same code; no core template
// is instantiated here); the fault injector works on this transport too. Both links are
// authenticated under the test key.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>

#include "ready_measurement.hpp"
#include "tandem/host/command_difference.hpp"
#include "tandem/host/fault_injector.hpp"
#include "tandem/host/firmware_link.hpp"
#include "tandem/host/qemu_board.hpp"
#include "tandem/host/udp_socket.hpp"
#include "tandem/protocol/test_key.hpp"

#include <CppUTest/TestHarness.h>

extern char** environ;

using namespace tandem;

namespace {

// Starts tandem-link-server on `address`; stops it when it goes out of scope.
class LinkServerProcess {
 public:
  explicit LinkServerProcess(const std::string& address) {
    std::string program = TANDEM_LINK_SERVER, bind = "--bind", watchdog = "--watchdog-ms", ms = "1000";
    std::string where = address;
    char* argv[] = {program.data(), bind.data(), where.data(), watchdog.data(), ms.data(), nullptr};
    if (posix_spawn(&pid_, program.c_str(), nullptr, nullptr, argv, environ) != 0)
      FAIL("cannot start tandem-link-server");
  }
  ~LinkServerProcess() {
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
  }

 private:
  pid_t pid_ = -1;
};

Measurement<7> loopbackMeasurement(int k) { return test::readyMeasurement(k, 0.05); }

// The first answer, the handshake retried while the server starts up.
protocol::CommandMessage<7> firstAnswer(host::FirmwareLink<7>& link, const Measurement<7>& m) {
  for (int attempt = 0; attempt < 200; ++attempt) {
    if (link.handshake(0.05)) return link.exchange(m, 10.0);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));  // not listening yet: refused at once
  }
  FAIL("tandem-link-server did not answer");
  return {};
}

std::string loopbackAddress() {  // a port per process: parallel test runs do not collide
  return "127.0.0.2:" + std::to_string(20000 + getpid() % 20000);
}

}  // namespace

TEST_GROUP(LoopbackLink){};

TEST(LoopbackLink, CommandsEqualTheImagesOverAPlainUdpSocket) {
  const std::string address = loopbackAddress();
  LinkServerProcess server(address);
  host::UdpSocket socket(address, "127.0.0.1:0");
  host::FirmwareLink<7> link(socket, protocol::kTestKey);
  host::QemuOptions o;
  o.image = TANDEM_FIRMWARE_IMAGE;
  o.settings = {"watchdog_ms=1000"};
  host::QemuBoard board(o);
  host::FirmwareLink<7> image(board, board.key());
  double worst = 0;
  for (int k = 0; k < 300; ++k) {
    const Measurement<7> m = loopbackMeasurement(k);
    const protocol::CommandMessage<7> reply = k == 0 ? firstAnswer(link, m) : link.exchange(m, 2.0);
    const protocol::CommandMessage<7> expected = image.exchange(m, 10.0);
    LONGS_EQUAL(expected.measurement_sequence, reply.measurement_sequence);
    worst = std::max(worst, host::commandDifference(reply.command, expected.command));
  }
  DOUBLES_EQUAL(0.0, worst, 0.0);
  CHECK(link.answers() == 300);
}

TEST(LoopbackLink, FaultsAreCountedByTheServer) {
  const std::string address = loopbackAddress();
  LinkServerProcess server(address);
  host::UdpSocket socket(address, "127.0.0.1:0");
  host::FaultRates rates = host::parseFaultRates("drop=0.1,duplicate=0.05,corrupt=0.05,reorder=0.05,seed=7");
  host::FaultInjector faults(socket, rates);
  host::FirmwareLink<7> link(faults, protocol::kTestKey);
  faults.setActive(false);
  firstAnswer(link, loopbackMeasurement(0));
  faults.setActive(true);
  for (int k = 1; k <= 400; ++k) link.tryExchange(loopbackMeasurement(k), 2.0);
  faults.setActive(false);
  const protocol::CommandMessage<7> last = link.exchange(loopbackMeasurement(401), 2.0);
  const host::FaultCounts& f = faults.counts();
  CHECK(f.dropped > 0 && f.duplicated > 0 && f.corrupted > 0 && f.reordered > 0);
  // Every corrupted frame fails its tag, every duplicate is a replay, every held-back one
  // comes out of order; the rest is taken (with the two exchanges outside the faults). A
  // watchdog trip on a loaded machine changes none of these counts: the sequence numbers
  // live across it.
  const protocol::SessionCounters& s = last.counters.session;
  LONGS_EQUAL(f.corrupted, s.auth_failed);
  LONGS_EQUAL(f.duplicated, s.replayed);
  LONGS_EQUAL(f.reordered, s.out_of_order);
  LONGS_EQUAL(400 - f.dropped - f.corrupted - f.reordered + 2, s.accepted);
  CHECK(link.staleAnswers() == 0);
}

TEST(LoopbackLink, NamesABadAddress) {
  try {
    host::UdpSocket socket("127.0.0.2", "127.0.0.1:0");
    FAIL("accepted an address without a port");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find("'127.0.0.2'") != std::string::npos);
  }
  try {
    host::parseFaultRates("drop=2");
    FAIL("accepted a probability above 1");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find("drop") != std::string::npos);
  }
  try {
    host::parseFaultRates("lose=0.1");
    FAIL("accepted an unknown key");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find("'lose'") != std::string::npos);
  }
}
