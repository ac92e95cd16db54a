// libFuzzer target for the board's network stack: arbitrary Ethernet frames into the
// UdpEndpoint. Checks that a delivered payload lies inside the frame and came in a datagram
// whose headers are right (as an independent re-check computes them here), that its sender
// becomes the peer only when accepted (acceptSender), and that every
// reply it builds (ARP, ICMP echo) is well-formed: checksums sum to zero, lengths fit.
#include <cstdint>
#include <cstdlib>

#include "tandem/net/internet_checksum.hpp"
#include "tandem/net/udp_endpoint.hpp"

using namespace tandem::net;

namespace {

void require(bool condition) {
  if (!condition) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  EndpointConfig c;
  c.local.mac = MacAddress{{0x02, 0x54, 0x4E, 0x44, 0x4D, 0x02}};
  c.local.ip = ipv4(10, 0, 0, 2);
  c.local.port = 7700;
  c.peer_ip = size > 0 && (data[0] & 1) ? ipv4(10, 0, 0, 1) : 0;
  static UdpEndpoint board(c);
  board = UdpEndpoint(c);
  switch (board.receive(data, size)) {
    case Received::kDatagram: {
      const std::uint8_t* ip = data + kEthernetHeader;
      const std::size_t header = 4u * (ip[0] & 0xFu);
      const std::uint8_t* udp = ip + header;
      require(board.payload() == udp + kUdpHeader);
      require(board.payload() + board.payloadSize() <= data + size);
      require(getMac(data) == c.local.mac && get16(data + 12) == kEtherTypeIpv4);
      require(internetChecksum(ip, header) == 0 && ip[9] == kProtocolUdp && get32(ip + 16) == c.local.ip);
      require(get16(udp + 2) == c.local.port && get16(udp + 4) == board.payloadSize() + kUdpHeader);
      require(get16(udp + 6) == 0 ||
              udpChecksum(get32(ip + 12), c.local.ip, udp, board.payloadSize() + kUdpHeader) == 0);
      // No address is learned from a datagram before the layer above accepts its content;
      // then the answer goes back to where it came from.
      std::uint8_t out[kMaxFrame];
      require(!board.hasPeer() && board.wrap(board.payload(), board.payloadSize(), out, sizeof out) == 0);
      board.acceptSender();
      const std::size_t n = board.wrap(board.payload(), board.payloadSize(), out, sizeof out);
      require(n >= kMinFrame && n <= kMaxFrame);
      require(internetChecksum(out + kEthernetHeader, kIpv4Header) == 0);
      require(get32(out + kEthernetHeader + 16) == get32(ip + 12));
      break;
    }
    case Received::kReply: {
      const std::uint8_t* r = board.reply();
      require(board.replySize() >= kMinFrame && board.replySize() <= kMaxFrame);
      if (get16(r + 12) == kEtherTypeIpv4) {
        const std::uint8_t* ip = r + kEthernetHeader;
        require(internetChecksum(ip, kIpv4Header) == 0);
        const std::size_t total = get16(ip + 2);
        require(total >= kIpv4Header + 8 && kEthernetHeader + total <= board.replySize());
        require(internetChecksum(ip + kIpv4Header, total - kIpv4Header) == 0 && ip[kIpv4Header] == 0);
      } else {
        require(get16(r + 12) == kEtherTypeArp && get16(r + 20) == 2);
      }
      break;
    }
    case Received::kNothing:
    case Received::kNeighbour:
      break;
  }
  const EndpointCounters& k = board.counters();
  require(k.received == 1);
  return 0;
}
