// The firmware image under QEMU over its emulated Ethernet (UDP datagrams on QEMU's
// socket), on the authenticated link: rejected datagrams are counted by their reason and
// never answered, every measurement of the session is answered once, a wrong key gets no
// answer, every header the board receives is validated (and a bad one dropped and counted
// by its reason), ARP and ICMP echo are answered, the watchdog's safe state and recovery;
// the release image takes no test key and no unauthenticated link; the development link
// (version 2) still runs. The watchdog is 1 s (its range's top): a verdict never depends on
// whether it tripped on a loaded machine (heartbeats are skipped, sequence numbers live
// across a trip). Needs the firmware build (TANDEM_FIRMWARE_IMAGE).
#include "ready_measurement.hpp"
#include "tandem/host/fault_injector.hpp"
#include "tandem/host/firmware_link.hpp"
#include "tandem/host/key_file.hpp"
#include "tandem/host/qemu_board.hpp"
#include "tandem/net/internet_checksum.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include <CppUTest/TestHarness.h>

using namespace tandem;
using namespace tandem::protocol;

namespace {

Measurement<7> measurement(int k) { return test::readyMeasurement(k); }

std::size_t frame(std::uint32_t sequence, const Measurement<7>& m, std::uint8_t* out) {
  std::uint8_t payload[measurementPayloadSize<7>(kMaxObstacles, true)];
  return encodeFrame(FrameType::kMeasurement, sequence, payload, encodeMeasurement(m, payload), out,
                     kMaxFrame);
}

host::QemuOptions options(const char* watchdog) {
  host::QemuOptions o;
  o.image = TANDEM_FIRMWARE_IMAGE;
  o.settings = {watchdog};
  return o;
}

// Passes datagrams on and keeps a copy of the last one sent (to replay or alter it).
class Capture : public host::Transport {
 public:
  explicit Capture(host::Transport& inner) : inner_(inner) {}
  void send(const std::uint8_t* data, std::size_t size) override {
    last.assign(data, data + size);
    inner_.send(data, size);
  }
  std::size_t receive(std::uint8_t* data, std::size_t capacity, double timeout_s) override {
    return inner_.receive(data, capacity, timeout_s);
  }
  std::vector<std::uint8_t> last;

 private:
  host::Transport& inner_;
};

// Commands that arrive within `seconds`: none may answer a measurement (heartbeats may come).
void noAnswerWithin(host::FirmwareLink<7>& link, double seconds) {
  CommandMessage<7> extra;
  while (link.receive(extra, seconds)) CHECK((extra.board_status & kBoardHeartbeat) != 0);
}

// An Ethernet frame from the host to the board carrying measurement frame `sequence`.
std::size_t ethernetFrame(const host::QemuBoard& board, std::uint32_t sequence, int k, std::uint8_t* out) {
  std::uint8_t f[kMaxFrame];
  const std::size_t n = frame(sequence, measurement(k), f);
  return net::writeUdpFrame(board.endpoint().local(), board.endpoint().peer(), 1, f, n, out, net::kMaxFrame);
}

// Recomputes the IPv4 header checksum after an edit (so that only the edited field is wrong).
void fixIpChecksum(std::uint8_t* frame) {
  std::uint8_t* ip = frame + net::kEthernetHeader;
  net::put16(ip + 10, 0);
  net::put16(ip + 10, net::internetChecksum(ip, 4u * (ip[0] & 0xFu)));
}
void fixUdpChecksum(std::uint8_t* frame) {
  std::uint8_t* ip = frame + net::kEthernetHeader;
  std::uint8_t* udp = ip + net::kIpv4Header;
  net::put16(udp + 6, 0);
  const std::uint16_t sum =
      net::udpChecksum(net::get32(ip + 12), net::get32(ip + 16), udp, net::get16(udp + 4));
  net::put16(udp + 6, sum == 0 ? 0xFFFF : sum);
}

}  // namespace

TEST_GROUP(FirmwareLink){};

TEST(FirmwareLink, CountsAndDropsBadFramesAndAnswersEachValidOneOnce) {
  host::QemuBoard board(options("watchdog_ms=1000"));
  Capture wire(board);
  host::FirmwareLink<7> link(wire, board.key());
  CommandMessage<7> reply = link.exchange(measurement(1));  // sequence 1
  LONGS_EQUAL(1, reply.measurement_sequence);
  const std::vector<std::uint8_t> first = wire.last;
  reply = link.exchange(measurement(2));  // sequence 2
  std::vector<std::uint8_t> d = wire.last;
  d[40] ^= 0x40;  // a payload bit: the tag fails
  board.send(d.data(), d.size());
  d = wire.last;
  d[d.size() - 1] ^= 0x01;  // a tag bit
  board.send(d.data(), d.size());
  board.send(wire.last.data(), wire.last.size() / 2);  // truncated
  d = wire.last;
  d.push_back(0);  // one byte too many: one frame per datagram, nothing after it
  board.send(d.data(), d.size());
  board.send(wire.last.data(), wire.last.size());  // replayed (sequence 2 again)
  board.send(first.data(), first.size());          // older (sequence 1)
  reply = link.exchange(measurement(3));           // sequence 3: accepted
  LONGS_EQUAL(3, reply.measurement_sequence);
  const SessionCounters& s = reply.counters.session;
  LONGS_EQUAL(3, s.accepted);
  LONGS_EQUAL(2, s.auth_failed);
  LONGS_EQUAL(2, s.datagram_size);
  LONGS_EQUAL(1, s.replayed);
  LONGS_EQUAL(1, s.out_of_order);
  LONGS_EQUAL(0, reply.counters.parser.frames);  // the byte parser never ran
  CHECK((reply.command.status & kStatusSafeState) == 0 || reply.counters.watchdog_trips > 0);
  CHECK(reply.command.tau.allFinite());
  // Every datagram reached the link (one or more hellos, three exchanges, six attacks).
  LONGS_EQUAL(s.handshakes + s.handshake_refused + 3 + 6, reply.net.endpoint.delivered);
  LONGS_EQUAL(1, reply.net.nic.link_up);
  // No answer to any rejected datagram.
  noAnswerWithin(link, 0.3);
  LONGS_EQUAL(0, link.sessionCounters().auth_failed);  // and what the board sent verified
  LONGS_EQUAL(0, board.endpoint().counters().udp_checksum + board.endpoint().counters().ip_checksum);
}

TEST(FirmwareLink, AWrongKeyIsCountedAndNeverAnswered) {
  host::QemuBoard board(options("watchdog_ms=1000"));
  ProvisionedKey wrong = *board.key();
  wrong.key.bytes[0] ^= 0x80;
  HostSession stranger(wrong.key, wrong.id);
  std::uint8_t hello[kMaxAuthenticatedFrame];
  for (int k = 0; k < 10; ++k) {
    const std::size_t n = stranger.hello(100 + static_cast<std::uint64_t>(k), hello, sizeof hello);
    board.send(hello, n);
  }
  std::uint8_t in[2048];
  LONGS_EQUAL(0, board.receive(in, sizeof in, 0.5));  // no welcome, no reply of any kind
  host::FirmwareLink<7> link(board, board.key());
  const CommandMessage<7> reply = link.exchange(measurement(1));
  LONGS_EQUAL(10, reply.counters.session.auth_failed);
  LONGS_EQUAL(1, reply.measurement_sequence);
}

TEST(FirmwareLink, FramesOfAnEarlierBoardAreRejectedAndAHandshakeBringsTheLinkBack) {
  std::vector<std::uint8_t> recorded;
  {
    host::QemuBoard board(options("watchdog_ms=1000"));
    Capture wire(board);
    host::FirmwareLink<7> link(wire, board.key());
    link.exchange(measurement(1));
    recorded = wire.last;
  }
  host::QemuBoard rebooted(options("watchdog_ms=1000"));
  rebooted.send(recorded.data(), recorded.size());  // another session's: dropped
  std::uint8_t in[2048];
  LONGS_EQUAL(0, rebooted.receive(in, sizeof in, 0.3));
  host::FirmwareLink<7> link(rebooted, rebooted.key());
  const CommandMessage<7> reply = link.exchange(measurement(2));
  LONGS_EQUAL(1, reply.counters.session.wrong_session);
  LONGS_EQUAL(1, reply.counters.session.accepted);
}

TEST(FirmwareLink, TheReleaseImageTakesNoTestKeyAndNoUnauthenticatedLink) {
  auto refused = [](const host::QemuOptions& o, const char* reason) {
    try {
      host::QemuBoard board(o);
      FAIL("the release image started");
    } catch (const std::runtime_error& e) {
      if (std::string(e.what()).find(reason) == std::string::npos)
        FAIL(("expected \"" + std::string(reason) + "\" in: " + e.what()).c_str());
    }
  };
  host::QemuOptions o;
  o.image = TANDEM_FIRMWARE_RELEASE_IMAGE;
  // Its tick interval and frame age off: under QEMU on a loaded machine a frame can wait
  // longer than a real board's 1 ms (they are tested in unit.AuthenticatedLink).
  o.settings = {"min_tick_us=0", "max_age_us=0"};
  refused(o, "key id 255 is the test key's");  // QemuOptions gives the test key without a key file
  o.authenticated = false;
  refused(o, "no unauthenticated link");  // auth=off
  // With its own key it runs the authenticated link.
  char folder[] = "/tmp/tandem-release-XXXXXX";
  CHECK(mkdtemp(folder) != nullptr);
  const std::string path = std::string(folder) + "/bench.key";
  ProvisionedKey key;
  key.id = 3;
  for (int i = 0; i < 16; ++i) key.key.bytes[i] = static_cast<std::uint8_t>(17 * i + 5);
  host::writeKeyFile(path, key);
  o.authenticated = true;
  o.key_file = path;
  {
    host::QemuBoard board(o);
    host::FirmwareLink<7> link(board, board.key());
    LONGS_EQUAL(1, link.exchange(measurement(1)).measurement_sequence);
    CHECK(board.console().find("ready (authenticated)") != std::string::npos);
  }
  unlink(path.c_str());
  rmdir(folder);
}

TEST(FirmwareLink, TheDevelopmentLinkStillRuns) {
  host::QemuOptions o = options("watchdog_ms=1000");
  o.authenticated = false;
  host::QemuBoard board(o);
  host::FirmwareLink<7> link(board);
  LONGS_EQUAL(1, link.exchange(measurement(1)).measurement_sequence);
  std::uint8_t f[kMaxFrame];
  const std::size_t n = frame(link.nextSequence(), measurement(2), f);
  f[20] ^= 0x40;  // corrupted payload: the CRC catches it
  link.sendRaw(f, n);
  const CommandMessage<7> reply = link.exchange(measurement(3));
  LONGS_EQUAL(1, reply.counters.parser.corrupted);
  LONGS_EQUAL(2, reply.counters.parser.frames);
  LONGS_EQUAL(0, reply.counters.session.accepted);
}

TEST(FirmwareLink, SettingsOutOfRangeAreRefusedBeforeQemuStarts) {
  for (const char* setting : {"watchdog_ms=0", "watchdog_ms=4294967295", "watchdog_ms=1001", "port=70000",
                              "port=0", "min_tick_us=2000"}) {
    try {
      host::QemuBoard board(options(setting));
      FAIL(("started with " + std::string(setting)).c_str());
    } catch (const std::runtime_error& e) {
      const std::string key = std::string(setting).substr(0, std::string(setting).find('='));
      CHECK(std::string(e.what()).find(key) != std::string::npos);
      CHECK(std::string(e.what()).find("out of range") != std::string::npos);
    }
  }
}

// Each bad header is dropped and counted by its reason; none reaches the link.
TEST(FirmwareLink, ValidatesEveryHeaderAndCountsWhatItDrops) {
  host::QemuBoard board(options("watchdog_ms=1000"));
  host::FirmwareLink<7> link(board, board.key());
  link.exchange(measurement(0));  // sequence 1
  std::uint8_t e[net::kMaxFrame];
  std::uint8_t* ip = e + net::kEthernetHeader;
  std::uint8_t* udp = ip + net::kIpv4Header;
  auto fresh = [&] { return ethernetFrame(board, link.nextSequence(), 1, e); };
  std::size_t n = fresh();
  e[0] ^= 0x02;  // another unicast MAC: the controller's address filter drops it
  board.sendFrame(e, n);
  n = fresh();
  net::put16(e + 12, 0x86DD);  // IPv6
  board.sendFrame(e, n);
  n = fresh();
  ip[4] ^= 0x10;  // the IPv4 header checksum no longer matches
  board.sendFrame(e, n);
  n = fresh();
  ip[0] = 0x46;  // a 24-byte header (options): the UDP header is read 4 bytes later
  fixIpChecksum(e);
  board.sendFrame(e, n);
  n = fresh();
  net::put16(ip + 6, 0x2000);  // more fragments
  fixIpChecksum(e);
  board.sendFrame(e, n);
  n = fresh();
  net::put32(ip + 16, net::ipv4(10, 0, 0, 3));  // not the board's address
  fixIpChecksum(e);
  fixUdpChecksum(e);
  board.sendFrame(e, n);
  n = fresh();
  net::put32(ip + 12, net::ipv4(10, 0, 0, 9));  // not the configured host
  fixIpChecksum(e);
  fixUdpChecksum(e);
  board.sendFrame(e, n);
  n = fresh();
  ip[9] = 6;  // TCP
  fixIpChecksum(e);
  board.sendFrame(e, n);
  n = fresh();
  udp[20] ^= 0x01;  // payload bit: the UDP checksum catches it before the frame's CRC
  board.sendFrame(e, n);
  n = fresh();
  net::put16(udp + 2, 7800);  // another port
  fixUdpChecksum(e);
  board.sendFrame(e, n);
  n = fresh();
  net::put16(udp + 4,
             static_cast<std::uint16_t>(net::get16(udp + 4) + 1));  // UDP length beyond the IP packet
  fixUdpChecksum(e);
  board.sendFrame(e, n);
  n = fresh();
  board.sendFrame(e, 20);  // shorter than an IPv4 header
  CommandMessage<7> reply = link.exchange(measurement(2));
  const net::EndpointCounters& c = reply.net.endpoint;
  LONGS_EQUAL(0, c.mac_address);  // never reached the board's memory
  LONGS_EQUAL(reply.net.nic.rx_frames, c.received);
  LONGS_EQUAL(0, reply.net.nic.rx_dropped + reply.net.nic.rx_errors);
  LONGS_EQUAL(1, c.ethertype);
  LONGS_EQUAL(1, c.ip_checksum);
  LONGS_EQUAL(1, c.ip_fragment);
  LONGS_EQUAL(1, c.ip_address);
  LONGS_EQUAL(1, c.source);
  LONGS_EQUAL(1, c.ip_protocol);
  LONGS_EQUAL(1, c.udp_checksum);
  LONGS_EQUAL(1, c.udp_port);
  LONGS_EQUAL(2, c.udp_header);  // the length beyond the packet, and the 24-byte header's (its
                                 // UDP header read 4 bytes late has a length that does not fit)
  LONGS_EQUAL(1, c.ip_header);
  // Only the two exchanges (and the handshake) reached the link.
  const SessionCounters& s = reply.counters.session;
  LONGS_EQUAL(s.handshakes + s.handshake_refused + 2, c.delivered);
  LONGS_EQUAL(2, s.accepted);
  LONGS_EQUAL(0, s.auth_failed + s.datagram_size);
}

// ARP and ICMP echo, as a host's own network stack would use them.
TEST(FirmwareLink, AnswersEchoRequests) {
  host::QemuBoard board(options("watchdog_ms=1000"));
  std::uint8_t e[net::kMaxFrame] = {};
  const net::Address& host = board.endpoint().local();
  const net::Address& target = board.endpoint().peer();
  net::putMac(e, target.mac);
  net::putMac(e + 6, host.mac);
  net::put16(e + 12, net::kEtherTypeIpv4);
  std::uint8_t* ip = e + net::kEthernetHeader;
  const std::size_t data = 56;  // as ping's default
  ip[0] = 0x45;
  net::put16(ip + 2, static_cast<std::uint16_t>(net::kIpv4Header + 8 + data));
  ip[8] = 64;
  ip[9] = net::kProtocolIcmp;
  net::put32(ip + 12, host.ip);
  net::put32(ip + 16, target.ip);
  fixIpChecksum(e);
  std::uint8_t* icmp = ip + net::kIpv4Header;
  icmp[0] = 8;
  net::put16(icmp + 4, 0x1234);  // identifier
  net::put16(icmp + 6, 7);       // sequence
  for (std::size_t i = 0; i < data; ++i) icmp[8 + i] = static_cast<std::uint8_t>(i);
  net::put16(icmp + 2, net::internetChecksum(icmp, 8 + data));
  const std::size_t size = net::kEthernetHeader + net::kIpv4Header + 8 + data;
  board.sendFrame(e, size);
  std::uint8_t r[net::kMaxFrame];
  const std::size_t got = board.receiveFrame(r, sizeof r, 2.0);
  LONGS_EQUAL(size, got);
  CHECK(net::getMac(r) == host.mac);
  const std::uint8_t* rip = r + net::kEthernetHeader;
  LONGS_EQUAL(0, net::internetChecksum(rip, net::kIpv4Header));
  LONGS_EQUAL(target.ip, net::get32(rip + 12));
  LONGS_EQUAL(host.ip, net::get32(rip + 16));
  const std::uint8_t* ricmp = rip + net::kIpv4Header;
  LONGS_EQUAL(0, ricmp[0]);  // echo reply
  LONGS_EQUAL(0, net::internetChecksum(ricmp, 8 + data));
  LONGS_EQUAL(0x1234, net::get16(ricmp + 4));
  LONGS_EQUAL(7, net::get16(ricmp + 6));
  MEMCMP_EQUAL(icmp + 8, ricmp + 8, data);
}

TEST(FirmwareLink, WatchdogHoldsTheSafeStateUntilMeasurementsReturn) {
  host::QemuBoard board(options("watchdog_ms=500"));
  host::FirmwareLink<7> link(board, board.key());
  int k = 0;
  for (; k < 5; ++k) link.exchange(measurement(k));
  // Silence: the watchdog trips and sends a heartbeat every 500 ms. Two are awaited with a
  // bound far above their period, so that a loaded machine only makes the test slower.
  CommandMessage<7> beat;
  int heartbeats = 0;
  while (heartbeats < 2 && link.receive(beat, 10.0)) {
    CHECK((beat.board_status & kBoardWatchdog) != 0);
    CHECK((beat.board_status & kBoardHeartbeat) != 0);
    CHECK((beat.command.status & kStatusSafeState) != 0);
    LONGS_EQUAL(1, beat.counters.watchdog_trips);
    ++heartbeats;
  }
  CHECK(heartbeats >= 2);
  // Measurements again: answered at once, safe until recovery_ticks valid ones, then normal.
  ControllerParams<7> p;
  int recovering = 0;
  CommandMessage<7> reply;
  for (int j = 0; j < p.input.recovery_ticks + 5; ++j, ++k) {
    reply = link.exchange(measurement(k));
    LONGS_EQUAL(kBoardOk, reply.board_status);
    recovering += (reply.command.status & kStatusRecovering) != 0 ? 1 : 0;
  }
  LONGS_EQUAL(p.input.recovery_ticks - 1, recovering);
  CHECK((reply.command.status & kStatusSafeState) == 0);
  LONGS_EQUAL(1, reply.counters.watchdog_trips);
}

// A flood of forged datagrams beside the link, then the host falls silent: the board's
// watchdog still trips and its heartbeats come (the service loop runs idle() after a bounded
// number of frames); the flood stops, and the link takes measurements again in the same
// session. Under the flood QEMU's LAN9118 may drop a frame when its receive FIFO is full
// (uncounted: the model has no RX_DROP), the host's too: so the flood phase asks for 50
// answers, not for every measurement answered. The heartbeats' spacing and the answered
// share are printed (figures: they depend on QEMU's speed).
TEST(FirmwareLink, AFloodStopsNeitherTheWatchdogNorTheLink) {
  host::QemuBoard board(options("watchdog_ms=50"));
  host::FaultInjector flood(board, host::parseFaultRates("flood=5000,seed=3"));
  host::FirmwareLink<7> link(flood, board.key());
  int k = 0;
  for (; link.answers() < 50 && k < 5000; ++k) link.tryExchange(measurement(k), 1.0);
  LONGS_EQUAL(50, link.answers());
  CommandMessage<7> beat;
  int heartbeats = 0;
  double longest_s = 0;
  auto last = std::chrono::steady_clock::now();
  while (heartbeats < 10 && link.receive(beat, 10.0)) {
    if ((beat.board_status & kBoardHeartbeat) == 0) continue;  // an answer that came late
    const auto now = std::chrono::steady_clock::now();
    if (heartbeats > 0) longest_s = std::max(longest_s, std::chrono::duration<double>(now - last).count());
    last = now;
    CHECK((beat.command.status & kStatusSafeState) != 0);
    ++heartbeats;
  }
  LONGS_EQUAL(10, heartbeats);
  flood.setActive(false);
  const std::uint64_t session = link.sessionId();
  ControllerParams<7> p;
  CommandMessage<7> reply;
  for (int j = 0; j < p.input.recovery_ticks + 2; ++j, ++k) reply = link.exchange(measurement(k));
  CHECK((reply.command.status & kStatusSafeState) == 0);
  CHECK(link.sessionId() == session);
  CHECK(reply.counters.session.auth_failed > 0);
  LONGS_EQUAL(0, reply.counters.session.handshake_refused);
  LONGS_EQUAL(0, link.sessionCounters().auth_failed);
  std::printf(
      "\n  flood: 50 answers in %d measurements; %llu forged datagrams taken by the wire, %u failed their "
      "tag at the board; heartbeats every 50 ms, the longest gap %.1f ms; the board's longest pass "
      "between watchdog checks %u ms\n",
      k - p.input.recovery_ticks - 2, static_cast<unsigned long long>(flood.counts().flooded),
      reply.counters.session.auth_failed, 1e3 * longest_s, reply.counters.max_idle_gap_ms);
}

TEST(FirmwareLink, NamesAMissingImage) {
  host::QemuOptions o;
  o.image = "/nonexistent/tandem-firmware.elf";
  try {
    host::QemuBoard board(o);
    FAIL("started without an image");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find("/nonexistent/tandem-firmware.elf") != std::string::npos);
  }
}

TEST(FirmwareLink, NamesAMissingQemu) {
  host::QemuOptions o;
  o.image = TANDEM_FIRMWARE_IMAGE;
  o.qemu = "/nonexistent/qemu-system-arm";
  try {
    host::QemuBoard board(o);
    FAIL("started without QEMU");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find("/nonexistent/qemu-system-arm") != std::string::npos);
  }
}
