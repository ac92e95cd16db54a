// The network layer against published and hand-worked values: the Internet checksum of
// RFC 1071's example and of a published IPv4 header; ARP and UDP frames field by field as
// the RFCs lay them out; every drop reason of the endpoint. (The frames the image sends are
// checked against an independent decoder, scapy, in firmware.PcapChecksByScapy.)
#include <cstring>

#include "tandem/net/internet_checksum.hpp"
#include "tandem/net/udp_endpoint.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem::net;

namespace {

constexpr std::size_t kMaxEthernetFrame = tandem::net::kMaxFrame;  // (protocol has a kMaxFrame too)

EndpointConfig config(std::uint8_t last, std::uint32_t ip, std::uint16_t port) {
  EndpointConfig c;
  c.local.mac = MacAddress{{0x02, 0, 0, 0, 0, last}};
  c.local.ip = ip;
  c.local.port = port;
  return c;
}

}  // namespace

TEST_GROUP(Net){};

TEST(Net, ChecksumOfRfc1071sExample) {
  // RFC 1071, section 3: the words 0001 f203 f4f5 f6f7 sum to ddf2 (carries folded);
  // the checksum is its complement, 220d.
  const std::uint8_t words[] = {0x00, 0x01, 0xF2, 0x03, 0xF4, 0xF5, 0xF6, 0xF7};
  LONGS_EQUAL(0x220D, internetChecksum(words, sizeof words));
  // An odd length pads with a zero byte: 0001 f2.. -> 0001 + f200 = f201 -> 0dfe.
  LONGS_EQUAL(0x0DFE, internetChecksum(words, 3));
}

TEST(Net, ChecksumOfAPublishedIpv4Header) {
  // The IPv4 header example of Wikipedia's "Internet checksum" article: 192.168.0.1 to
  // 192.168.0.199, UDP, total length 0x73, checksum b861.
  std::uint8_t h[] = {0x45, 0x00, 0x00, 0x73, 0x00, 0x00, 0x40, 0x00, 0x40, 0x11,
                      0x00, 0x00, 0xC0, 0xA8, 0x00, 0x01, 0xC0, 0xA8, 0x00, 0xC7};
  LONGS_EQUAL(0xB861, internetChecksum(h, sizeof h));
  h[10] = 0xB8;
  h[11] = 0x61;
  LONGS_EQUAL(0, internetChecksum(h, sizeof h));  // a header with its checksum sums to 0xffff
}

TEST(Net, UdpFrameHasTheRfcLayout) {
  Address from{MacAddress{{2, 0, 0, 0, 0, 1}}, ipv4(10, 0, 0, 1), 7701};
  Address to{MacAddress{{2, 0, 0, 0, 0, 2}}, ipv4(10, 0, 0, 2), 7700};
  const std::uint8_t payload[5] = {'h', 'e', 'l', 'l', 'o'};
  std::uint8_t f[kMaxEthernetFrame];
  const std::size_t n = writeUdpFrame(from, to, 0x1234, payload, sizeof payload, f, sizeof f);
  LONGS_EQUAL(kMinFrame, n);  // 47 bytes padded to 60
  const std::uint8_t expected_head[] = {
      2,    0,    0,    0,  0,    2,    2,    0,    0,  0, 0, 1, 0x08, 0x00,  // Ethernet
      0x45, 0x00, 0x00, 33, 0x12, 0x34, 0x40, 0x00, 64, 17};                  // IPv4 up to the protocol
  MEMCMP_EQUAL(expected_head, f, sizeof expected_head);
  const std::uint8_t addresses_and_udp[] = {10, 0, 0, 1, 10, 0, 0, 2, 0x1E, 0x15, 0x1E, 0x14, 0, 13};
  MEMCMP_EQUAL(addresses_and_udp, f + 26, sizeof addresses_and_udp);
  MEMCMP_EQUAL(payload, f + 42, sizeof payload);
  // Hand-worked IPv4 checksum: 4500+0021+1234+4000+4011+0a00+0001+0a00+0002 = eb69
  // -> complement 1496.
  LONGS_EQUAL(0x1496, get16(f + 24));
  // Hand-worked UDP checksum: pseudo-header 0a00+0001+0a00+0002+0011+000d, header
  // 1e15+1e14+000d, data 6865+6c6c+6f00 (odd byte padded): 19428 -> 9429 -> complement 6bd6.
  LONGS_EQUAL(0x6BD6, get16(f + 40));
  for (std::size_t i = 47; i < n; ++i) LONGS_EQUAL(0, f[i]);
  LONGS_EQUAL(0, writeUdpFrame(from, to, 0, payload, kMaxEthernetFrame, f, sizeof f));  // too long
}

TEST(Net, AnswersArpForItsAddressOnly) {
  UdpEndpoint board(config(2, ipv4(10, 0, 0, 2), 7700));
  UdpEndpoint host(config(1, ipv4(10, 0, 0, 1), 7701));
  std::uint8_t f[kMaxEthernetFrame];
  std::size_t n = host.arpRequest(ipv4(10, 0, 0, 2), f, sizeof f);
  CHECK(getMac(f) == kBroadcastMac);
  LONGS_EQUAL(1, get16(f + 20));  // request
  CHECK(board.receive(f, n) == Received::kReply);
  const std::uint8_t* r = board.reply();
  LONGS_EQUAL(kMinFrame, board.replySize());
  CHECK(getMac(r) == host.local().mac);
  LONGS_EQUAL(kEtherTypeArp, get16(r + 12));
  LONGS_EQUAL(2, get16(r + 20));  // reply
  CHECK(getMac(r + 22) == board.local().mac);
  LONGS_EQUAL(ipv4(10, 0, 0, 2), get32(r + 28));
  CHECK(getMac(r + 32) == host.local().mac);
  LONGS_EQUAL(ipv4(10, 0, 0, 1), get32(r + 38));
  CHECK(host.receive(r, board.replySize()) == Received::kNeighbour);
  CHECK(host.neighbour().mac == board.local().mac);
  // A request for another address: not answered.
  n = host.arpRequest(ipv4(10, 0, 0, 3), f, sizeof f);
  CHECK(board.receive(f, n) == Received::kNothing);
  LONGS_EQUAL(1, board.counters().arp);
  LONGS_EQUAL(1, board.counters().arp_replies);
}

TEST(Net, DeliversDatagramsAndDropsEveryBadHeader) {
  EndpointConfig bc = config(2, ipv4(10, 0, 0, 2), 7700);
  bc.peer_ip = ipv4(10, 0, 0, 1);
  UdpEndpoint board(bc);
  UdpEndpoint host(config(1, ipv4(10, 0, 0, 1), 7701));
  host.setPeer(board.local());
  const std::uint8_t payload[40] = {1, 2, 3};
  std::uint8_t f[kMaxEthernetFrame];
  std::uint8_t* ip = f + kEthernetHeader;
  std::uint8_t* udp = ip + kIpv4Header;
  auto fresh = [&] { return host.wrap(payload, sizeof payload, f, sizeof f); };
  auto refreshIp = [&] {
    put16(ip + 10, 0);
    put16(ip + 10, internetChecksum(ip, kIpv4Header));
  };
  std::size_t n = fresh();
  CHECK(board.receive(f, n) == Received::kDatagram);
  LONGS_EQUAL(sizeof payload, board.payloadSize());
  MEMCMP_EQUAL(payload, board.payload(), sizeof payload);
  LONGS_EQUAL(7701, board.sender().port);
  CHECK(board.sender().mac == host.local().mac);
  // The sender is not the peer until the link above accepts what it sent.
  CHECK_FALSE(board.hasPeer());
  board.acceptSender();
  CHECK(board.hasPeer());
  LONGS_EQUAL(7701, board.peer().port);
  CHECK(board.peer().mac == host.local().mac);
  // Checksum 0 means "none" in IPv4: accepted.
  n = fresh();
  put16(udp + 6, 0);
  CHECK(board.receive(f, n) == Received::kDatagram);

  struct Case {
    void (*edit)(std::uint8_t* frame);
    std::uint32_t EndpointCounters::*reason;
  };
  const Case cases[] = {
      {[](std::uint8_t* e) { e[5] ^= 1; }, &EndpointCounters::mac_address},
      {[](std::uint8_t* e) { e[6] |= 1; }, &EndpointCounters::mac_address},  // multicast source
      {[](std::uint8_t* e) { put16(e + 12, 0x86DD); }, &EndpointCounters::ethertype},
      {[](std::uint8_t* e) { e[14] = 0x65; }, &EndpointCounters::ip_header},         // version 6
      {[](std::uint8_t* e) { e[14] = 0x44; }, &EndpointCounters::ip_header},         // 16-byte header
      {[](std::uint8_t* e) { put16(e + 16, 2000); }, &EndpointCounters::ip_header},  // longer than the frame
      {[](std::uint8_t* e) { e[22] ^= 1; }, &EndpointCounters::ip_checksum},         // TTL changed
  };
  for (const Case& c : cases) {
    n = fresh();
    c.edit(f);
    const std::uint32_t before = board.counters().*c.reason;
    CHECK(board.receive(f, n) == Received::kNothing);
    LONGS_EQUAL(before + 1, board.counters().*c.reason);
  }
  // Edits with the IP checksum recomputed: only the edited field is wrong.
  const Case ip_cases[] = {
      {[](std::uint8_t* e) { put16(e + 20, 0x2000); }, &EndpointCounters::ip_fragment},  // more fragments
      {[](std::uint8_t* e) { put16(e + 20, 0x0001); }, &EndpointCounters::ip_fragment},  // an offset
      {[](std::uint8_t* e) { put16(e + 20, 0x8000); }, &EndpointCounters::ip_header},    // reserved flag
      {[](std::uint8_t* e) { put32(e + 30, ipv4(10, 0, 0, 3)); }, &EndpointCounters::ip_address},
      {[](std::uint8_t* e) { put32(e + 26, ipv4(224, 0, 0, 1)); }, &EndpointCounters::ip_address},
      {[](std::uint8_t* e) { e[23] = 6; }, &EndpointCounters::ip_protocol},
  };
  for (const Case& c : ip_cases) {
    n = fresh();
    c.edit(f);
    refreshIp();
    const std::uint32_t before = board.counters().*c.reason;
    CHECK(board.receive(f, n) == Received::kNothing);
    LONGS_EQUAL(before + 1, board.counters().*c.reason);
  }
  n = fresh();
  udp[8] ^= 0x80;  // a payload bit
  CHECK(board.receive(f, n) == Received::kNothing);
  LONGS_EQUAL(1, board.counters().udp_checksum);
  n = fresh();
  put16(udp + 4, 7);  // shorter than a UDP header
  CHECK(board.receive(f, n) == Received::kNothing);
  LONGS_EQUAL(1, board.counters().udp_header);
  n = fresh();
  put16(udp + 2, 7800);  // another port
  put16(udp + 6, 0);
  CHECK(board.receive(f, n) == Received::kNothing);
  LONGS_EQUAL(1, board.counters().udp_port);
  // From another host (the board takes measurements only from its configured one).
  UdpEndpoint stranger(config(9, ipv4(10, 0, 0, 9), 7701));
  stranger.setPeer(board.local());
  n = stranger.wrap(payload, sizeof payload, f, sizeof f);
  CHECK(board.receive(f, n) == Received::kNothing);
  LONGS_EQUAL(1, board.counters().source);
  CHECK(board.receive(f, 13) == Received::kNothing);
  LONGS_EQUAL(1, board.counters().frame_size);
  CHECK(board.receive(f, kMaxEthernetFrame + 1) == Received::kNothing);
  LONGS_EQUAL(2, board.counters().frame_size);
  LONGS_EQUAL(2, board.counters().delivered);
}

TEST(Net, AnswersEchoWithTheSameIdentifierSequenceAndData) {
  UdpEndpoint board(config(2, ipv4(10, 0, 0, 2), 7700));
  std::uint8_t f[kMaxEthernetFrame] = {};
  putMac(f, board.local().mac);
  putMac(f + 6, MacAddress{{2, 0, 0, 0, 0, 1}});
  put16(f + 12, kEtherTypeIpv4);
  std::uint8_t* ip = f + kEthernetHeader;
  ip[0] = 0x45;
  put16(ip + 2, 20 + 8 + 4);
  ip[8] = 64;
  ip[9] = kProtocolIcmp;
  put32(ip + 12, ipv4(10, 0, 0, 1));
  put32(ip + 16, ipv4(10, 0, 0, 2));
  put16(ip + 10, internetChecksum(ip, 20));
  std::uint8_t* icmp = ip + 20;
  const std::uint8_t request[] = {8, 0, 0, 0, 0xAB, 0xCD, 0x00, 0x05, 'p', 'i', 'n', 'g'};
  std::memcpy(icmp, request, sizeof request);
  put16(icmp + 2, internetChecksum(icmp, sizeof request));
  CHECK(board.receive(f, kMinFrame) == Received::kReply);  // padded frame: the IP length ends it
  const std::uint8_t* r = board.reply() + kEthernetHeader + 20;
  LONGS_EQUAL(0, r[0]);
  LONGS_EQUAL(0xABCD, get16(r + 4));
  LONGS_EQUAL(5, get16(r + 6));
  MEMCMP_EQUAL("ping", r + 8, 4);
  // Reply checksum by hand: type 0 changes only the first word: ~(~c0 - 0x0800).
  LONGS_EQUAL(0, internetChecksum(r, sizeof request));
  // The reply's IPv4 header (the one writer of the UDP frames' too: writeIpv4Header): the
  // addresses swapped, no options, don't fragment; RFC 1071: the one's-complement sum of its
  // words, the checksum included, is 0xFFFF (summed here by hand).
  const std::uint8_t* h = board.reply() + kEthernetHeader;
  LONGS_EQUAL(0x45, h[0]);
  LONGS_EQUAL(20 + sizeof request, get16(h + 2));
  LONGS_EQUAL(0x4000, get16(h + 6));
  LONGS_EQUAL(kProtocolIcmp, h[9]);
  CHECK(get32(h + 12) == ipv4(10, 0, 0, 2));
  CHECK(get32(h + 16) == ipv4(10, 0, 0, 1));
  std::uint32_t sum = 0;
  for (int k = 0; k < 20; k += 2) sum += static_cast<std::uint32_t>(h[k] << 8 | h[k + 1]);
  while (sum >> 16) sum = (sum & 0xFFFF) + (sum >> 16);
  LONGS_EQUAL(0xFFFF, sum);
  icmp[0] = 13;  // a timestamp request: not answered
  put16(icmp + 2, 0);
  put16(icmp + 2, internetChecksum(icmp, sizeof request));
  CHECK(board.receive(f, kMinFrame) == Received::kNothing);
  LONGS_EQUAL(1, board.counters().icmp);
}

TEST(Net, RateLimitsEchoReplies) {
  EndpointConfig c = config(2, ipv4(10, 0, 0, 2), 7700);
  c.echo_interval_ms = 100;
  UdpEndpoint board(c);
  std::uint8_t f[kMaxEthernetFrame] = {};
  putMac(f, board.local().mac);
  putMac(f + 6, MacAddress{{2, 0, 0, 0, 0, 1}});
  put16(f + 12, kEtherTypeIpv4);
  std::uint8_t* ip = f + kEthernetHeader;
  ip[0] = 0x45;
  put16(ip + 2, 20 + 8);
  ip[8] = 64;
  ip[9] = kProtocolIcmp;
  put32(ip + 12, ipv4(10, 0, 0, 1));
  put32(ip + 16, ipv4(10, 0, 0, 2));
  put16(ip + 10, internetChecksum(ip, 20));
  std::uint8_t* icmp = ip + 20;
  icmp[0] = 8;
  put16(icmp + 2, internetChecksum(icmp, 8));
  // A flood of 1,000 requests over 1 s (one per ms) is answered 10 times: one per 100 ms.
  int replies = 0;
  for (std::uint32_t ms = 5000; ms < 6000; ++ms)
    replies += board.receive(f, kMinFrame, ms) == Received::kReply;
  LONGS_EQUAL(10, replies);
  LONGS_EQUAL(990, board.counters().icmp_limited);
  LONGS_EQUAL(10, board.counters().echo_replies);
}

// The word-wise sum against RFC 1071's definition summed here byte pair by byte pair, on
// random data of every length up to 70 at every alignment, split into two calls (the UDP
// pseudo-header's way) at every even point.
TEST(Net, ChecksumEqualsItsDefinitionAtEveryLengthAndAlignment) {
  std::uint8_t data[80];
  std::uint32_t x = 12345;
  for (std::uint8_t& b : data) b = static_cast<std::uint8_t>((x = x * 1103515245u + 12345u) >> 24);
  for (std::size_t offset = 0; offset < 4; ++offset) {
    for (std::size_t size = 0; size <= 70; ++size) {
      const std::uint8_t* p = data + offset;
      std::uint32_t sum = 0;
      for (std::size_t i = 0; i < size; i += 2)
        sum += static_cast<std::uint32_t>(p[i] << 8 | (i + 1 < size ? p[i + 1] : 0));
      while (sum >> 16) sum = (sum & 0xFFFFu) + (sum >> 16);
      const std::uint16_t expected = static_cast<std::uint16_t>(~sum);
      LONGS_EQUAL(expected, internetChecksum(p, size));
      for (std::size_t split = 0; split <= size; split += 2)
        LONGS_EQUAL(expected, checksumFinish(checksumAdd(checksumAdd(0, p, split), p + split, size - split)));
    }
  }
}
