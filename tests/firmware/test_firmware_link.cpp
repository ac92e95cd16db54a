// The firmware image under QEMU over its emulated Ethernet (UDP datagrams on QEMU's
// socket): rejected frames are counted and never answered, every valid measurement is
// answered once, every header the board receives is validated (and a bad one dropped and
// counted by its reason), ARP and ICMP echo are answered, and the watchdog's safe state and
// recovery. Needs the firmware build (TANDEM_FIRMWARE_IMAGE).
#include "ready_measurement.hpp"
#include "tandem/host/firmware_link.hpp"
#include "tandem/host/qemu_board.hpp"
#include "tandem/net/internet_checksum.hpp"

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

host::QemuOptions options(const char* watchdog, const std::string& pcap = "") {
  host::QemuOptions o;
  o.image = TANDEM_FIRMWARE_IMAGE;
  o.settings = {watchdog};
  o.pcap = pcap;
  return o;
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
  host::QemuBoard board(options("watchdog_ms=10000"));
  host::FirmwareLink<7> link(board);
  CommandMessage<7> reply = link.exchange(measurement(1));  // sequence 1
  LONGS_EQUAL(1, reply.measurement_sequence);
  std::uint8_t f[kMaxFrame];
  std::size_t n = frame(2, measurement(2), f);
  f[20] ^= 0x40;  // corrupted payload
  link.sendRaw(f, n);
  n = frame(3, measurement(3), f);
  link.sendRaw(f, n / 2);  // truncated: the datagram ends inside the frame
  n = frame(4, measurement(4), f);
  f[8] = 0xFF;  // oversized length field
  f[9] = 0xFF;
  link.sendRaw(f, n);
  n = frame(1, measurement(5), f);  // replayed (sequence 1 again)
  link.sendRaw(f, n);
  reply = link.exchange(measurement(6));  // sequence 2: accepted (newer than 1)
  LONGS_EQUAL(2, reply.measurement_sequence);
  n = frame(1, measurement(7), f);  // out of order (older than 2)
  link.sendRaw(f, n);
  reply = link.exchange(measurement(8));  // sequence 3
  LONGS_EQUAL(3, reply.measurement_sequence);
  LONGS_EQUAL(3, reply.counters.parser.frames);
  LONGS_EQUAL(1, reply.counters.parser.corrupted);
  LONGS_EQUAL(1, reply.counters.parser.truncated);
  LONGS_EQUAL(1, reply.counters.parser.oversized);
  LONGS_EQUAL(1, reply.counters.parser.replayed);
  LONGS_EQUAL(1, reply.counters.parser.out_of_order);
  LONGS_EQUAL(0, reply.counters.watchdog_trips);
  CHECK((reply.command.status & kStatusSafeState) == 0);
  CHECK(reply.command.tau.allFinite());
  // The network saw 8 datagrams for the link and one ARP request; all delivered.
  LONGS_EQUAL(8, reply.net.endpoint.delivered);
  LONGS_EQUAL(1, reply.net.endpoint.arp_replies);
  LONGS_EQUAL(1, reply.net.nic.link_up);
  // Nothing else was sent: no answer to any rejected frame.
  CommandMessage<7> extra;
  CHECK_FALSE(link.receive(extra, 0.3));
  LONGS_EQUAL(0, link.counters().corrupted);  // and what the board sent was clean
  LONGS_EQUAL(0, board.endpoint().counters().udp_checksum + board.endpoint().counters().ip_checksum);
}

// Each bad header is dropped and counted by its reason; none reaches the link.
TEST(FirmwareLink, ValidatesEveryHeaderAndCountsWhatItDrops) {
  host::QemuBoard board(options("watchdog_ms=10000"));
  host::FirmwareLink<7> link(board);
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
  LONGS_EQUAL(2, c.delivered);  // only the two exchanges
  LONGS_EQUAL(2, reply.counters.parser.frames);
  LONGS_EQUAL(0, reply.counters.parser.corrupted);
}

// ARP and ICMP echo, as a host's own network stack would use them.
TEST(FirmwareLink, AnswersEchoRequests) {
  host::QemuBoard board(options("watchdog_ms=10000"));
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
  host::FirmwareLink<7> link(board);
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
