// What the board's network interface and its UDP endpoint counted: frames in and out,
// and every dropped frame by its reason. Reported in every command frame.
#pragma once

#include <array>
#include <cstdint>

namespace tandem::net {

struct EndpointCounters {
  std::uint32_t received = 0;      // frames given to the endpoint
  std::uint32_t delivered = 0;     // UDP datagrams to our port passed to the link
  std::uint32_t arp_replies = 0;   // ARP requests for our address answered
  std::uint32_t echo_replies = 0;  // ICMP echo requests answered
  std::uint32_t sent = 0;          // datagrams wrapped for sending
  // Dropped, by reason:
  std::uint32_t frame_size = 0;    // shorter than an Ethernet header or longer than 1514 B
  std::uint32_t mac_address = 0;   // destination neither ours nor (for ARP) broadcast; multicast source
  std::uint32_t ethertype = 0;     // neither IPv4 nor ARP
  std::uint32_t arp = 0;           // malformed, or not a request for our address
  std::uint32_t ip_header = 0;     // version, header length, total length, reserved flag
  std::uint32_t ip_checksum = 0;   // header checksum wrong
  std::uint32_t ip_fragment = 0;   // a fragment (not reassembled)
  std::uint32_t ip_address = 0;    // destination not ours, or a source that is not unicast
  std::uint32_t ip_protocol = 0;   // neither ICMP nor UDP
  std::uint32_t udp_header = 0;    // length field, source port 0
  std::uint32_t udp_checksum = 0;  // checksum wrong
  std::uint32_t udp_port = 0;      // destination port not ours
  std::uint32_t icmp = 0;          // malformed, checksum wrong, or not an echo request
  std::uint32_t icmp_limited = 0;  // an echo request sooner than the echo limit allows
  std::uint32_t source = 0;        // not from the configured host
};

struct NicCounters {
  std::uint32_t rx_frames = 0;   // frames taken from the controller's receive FIFO
  std::uint32_t rx_dropped = 0;  // lost in the controller: its receive FIFO overflowed
  std::uint32_t rx_errors = 0;   // error status, or longer than a receive buffer
  std::uint32_t tx_frames = 0;   // frames written to the transmit FIFO
  // Not sent: no room in the transmit FIFO or a size out of range (refused before the chip),
  // or sent with an error (a transmit status with the chip's error summary bit). One count:
  // either way the host sees a gap in the board's answers.
  std::uint32_t tx_dropped = 0;
  std::uint32_t link_up = 0;  // the PHY's link status at the last check (0 or 1)
};

struct NetCounters {
  EndpointCounters endpoint;
  NicCounters nic;
};
constexpr int kNetCounterCount = 26;
static_assert(sizeof(NetCounters) == 4 * kNetCounterCount, "every counter is on the wire (netCounterFields)");

// The counters in their order on the wire (const or not).
template <class Counters>
auto netCounterFields(Counters& k) {
  using Field = decltype(&k.nic.link_up);
  auto& e = k.endpoint;
  auto& n = k.nic;
  const std::array<Field, kNetCounterCount> fields = {
      &e.received,     &e.delivered,   &e.arp_replies, &e.echo_replies, &e.sent,        &e.frame_size,
      &e.mac_address,  &e.ethertype,   &e.arp,         &e.ip_header,    &e.ip_checksum, &e.ip_fragment,
      &e.ip_address,   &e.ip_protocol, &e.udp_header,  &e.udp_checksum, &e.udp_port,    &e.icmp,
      &e.icmp_limited, &e.source,      &n.rx_frames,   &n.rx_dropped,   &n.rx_errors,   &n.tx_frames,
      &n.tx_dropped,   &n.link_up};
  return fields;
}

}  // namespace tandem::net
