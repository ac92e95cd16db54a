// One UDP endpoint on Ethernet with a static address: the board's network stack, and the
// host's end of QEMU's socket. It answers ARP requests for its address and ICMP echo
// requests, passes on UDP datagrams to its port, and drops (and counts by reason)
// everything else after validating every header: sizes, addresses, checksums, ports.
// Fixed buffers, no heap, bounded work per frame.
#pragma once

#include <cstddef>
#include <cstdint>

#include "tandem/net/headers.hpp"
#include "tandem/net/net_counters.hpp"

namespace tandem::net {

struct EndpointConfig {
  Address local;                       // our MAC, IP and UDP port
  std::uint32_t peer_ip = 0;           // accept datagrams only from this IP (0: any unicast)
  std::uint16_t peer_port = 0;         // ... and this port (0: any)
  std::uint32_t echo_interval_ms = 0;  // at most one echo reply per this many ms (0: no limit)
};

enum class Received {
  kNothing,    // dropped (counted) or nothing to do
  kReply,      // reply() holds an ARP reply or ICMP echo reply to transmit
  kDatagram,   // payload() holds a UDP payload for us, from sender()
  kNeighbour,  // an ARP reply to us: neighbour() is its sender
};

class UdpEndpoint {
 public:
  explicit UdpEndpoint(const EndpointConfig& config) : config_(config) {}

  // Validates one Ethernet frame (without its FCS), received at `now_ms` (for the echo limit).
  Received receive(const std::uint8_t* frame, std::size_t size, std::uint32_t now_ms = 0);
  // Wraps `payload` in Ethernet, IPv4 and UDP to the peer; returns the frame's size, or 0
  // without a peer or if it does not fit.
  std::size_t wrap(const std::uint8_t* payload, std::size_t length, std::uint8_t* out, std::size_t capacity);
  // An ARP request for `ip` (broadcast), to learn its MAC.
  std::size_t arpRequest(std::uint32_t ip, std::uint8_t* out, std::size_t capacity) const;

  void setPeer(const Address& peer) {
    peer_ = peer;
    has_peer_ = true;
  }
  // The last datagram's sender becomes the peer (once the datagram's content is accepted:
  // an address is never learned from a datagram that is dropped above this layer).
  void acceptSender() { setPeer(sender_); }
  const Address& sender() const { return sender_; }
  bool hasPeer() const { return has_peer_; }
  const Address& peer() const { return peer_; }
  const Address& local() const { return config_.local; }
  const Address& neighbour() const { return neighbour_; }
  const std::uint8_t* payload() const { return payload_; }
  std::size_t payloadSize() const { return payload_size_; }
  const std::uint8_t* reply() const { return reply_; }
  std::size_t replySize() const { return reply_size_; }
  const EndpointCounters& counters() const { return counters_; }

 private:
  Received receiveArp(const std::uint8_t* frame, std::size_t size);
  Received receiveIpv4(const std::uint8_t* frame, std::size_t size);
  Received receiveIcmp(const std::uint8_t* frame, const std::uint8_t* ip, std::size_t header,
                       std::size_t total);
  Received drop(std::uint32_t& reason) {
    ++reason;
    return Received::kNothing;
  }

  EndpointConfig config_;
  Address peer_;
  Address sender_;
  bool has_peer_ = false;
  std::uint32_t now_ms_ = 0;
  std::uint32_t last_echo_ms_ = 0;
  bool have_echo_ = false;
  Address neighbour_;
  std::uint16_t ip_id_ = 0;
  const std::uint8_t* payload_ = nullptr;
  std::size_t payload_size_ = 0;
  std::uint8_t reply_[kMaxFrame] = {};
  std::size_t reply_size_ = 0;
  EndpointCounters counters_;
};

}  // namespace tandem::net
