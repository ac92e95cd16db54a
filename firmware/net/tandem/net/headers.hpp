// Ethernet II, ARP, IPv4, ICMP and UDP header layouts (big-endian on the wire) and the
// writers both ends of the link use. Only what the link needs: no IP options on send,
// no fragments, no VLAN tags.
#pragma once

#include <cstddef>
#include <cstdint>

namespace tandem::net {

struct MacAddress {
  std::uint8_t bytes[6] = {};
  bool operator==(const MacAddress& o) const {
    for (int i = 0; i < 6; ++i)
      if (bytes[i] != o.bytes[i]) return false;
    return true;
  }
  bool operator!=(const MacAddress& o) const { return !(*this == o); }
  bool multicast() const { return (bytes[0] & 1u) != 0; }  // includes broadcast
};
constexpr MacAddress kBroadcastMac = {{0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF}};

// One end of a UDP conversation. `ip` in host order (10.0.0.2 is 0x0A000002).
struct Address {
  MacAddress mac;
  std::uint32_t ip = 0;
  std::uint16_t port = 0;
};

constexpr std::uint32_t ipv4(int a, int b, int c, int d) {
  return static_cast<std::uint32_t>(a) << 24 | static_cast<std::uint32_t>(b) << 16 |
         static_cast<std::uint32_t>(c) << 8 | static_cast<std::uint32_t>(d);
}
// A source a frame may come from: not 0.0.0.0, not broadcast, not multicast or class E.
constexpr bool unicastIpv4(std::uint32_t ip) { return ip != 0 && (ip >> 28) < 0xE; }

constexpr std::size_t kEthernetHeader = 14;
constexpr std::size_t kIpv4Header = 20;  // without options
constexpr std::size_t kUdpHeader = 8;
constexpr std::size_t kIcmpHeader = 8;
constexpr std::size_t kArpPacket = 28;
constexpr std::size_t kMinFrame = 60;    // the shortest Ethernet frame without its FCS
constexpr std::size_t kMaxFrame = 1514;  // a 1500-byte MTU plus the Ethernet header
constexpr std::size_t kUdpOverhead = kEthernetHeader + kIpv4Header + kUdpHeader;

constexpr std::uint16_t kEtherTypeIpv4 = 0x0800;
constexpr std::uint16_t kEtherTypeArp = 0x0806;
constexpr std::uint8_t kProtocolIcmp = 1;
constexpr std::uint8_t kProtocolUdp = 17;
constexpr std::uint8_t kTtl = 64;

inline void put16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v >> 8);
  p[1] = static_cast<std::uint8_t>(v);
}
inline void put32(std::uint8_t* p, std::uint32_t v) {
  put16(p, static_cast<std::uint16_t>(v >> 16));
  put16(p + 2, static_cast<std::uint16_t>(v));
}
inline std::uint16_t get16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] << 8 | p[1]); }
inline std::uint32_t get32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(get16(p)) << 16 | get16(p + 2);
}
inline void putMac(std::uint8_t* p, const MacAddress& m) {
  for (int i = 0; i < 6; ++i) p[i] = m.bytes[i];
}
inline MacAddress getMac(const std::uint8_t* p) {
  MacAddress m;
  for (int i = 0; i < 6; ++i) m.bytes[i] = p[i];
  return m;
}

// The UDP checksum over the IPv4 pseudo-header and the datagram (its checksum field
// included: 0 when the datagram's checksum is right). A computed 0 is sent as 0xFFFF.
std::uint16_t udpChecksum(std::uint32_t source, std::uint32_t destination, const std::uint8_t* udp,
                          std::size_t length);

// Writes an IPv4 header without options at `ip` (version 4, don't fragment, kTtl) for a
// payload of `payload_length` bytes of `protocol`, with its header checksum.
void writeIpv4Header(std::uint8_t* ip, std::uint32_t source, std::uint32_t destination, std::uint8_t protocol,
                     std::size_t payload_length, std::uint16_t ip_id);

// Writes Ethernet + IPv4 + UDP around `payload` from `from` to `to`, padded to kMinFrame;
// returns the frame's size, or 0 if it does not fit in `capacity` or kMaxFrame.
std::size_t writeUdpFrame(const Address& from, const Address& to, std::uint16_t ip_id,
                          const std::uint8_t* payload, std::size_t length, std::uint8_t* out,
                          std::size_t capacity);

// Writes an ARP packet (request: operation 1, reply: 2) in an Ethernet frame to `eth_to`;
// returns kMinFrame, or 0 if `capacity` is too small.
std::size_t writeArp(std::uint16_t operation, const Address& sender, const MacAddress& target_mac,
                     std::uint32_t target_ip, const MacAddress& eth_to, std::uint8_t* out,
                     std::size_t capacity);

}  // namespace tandem::net
