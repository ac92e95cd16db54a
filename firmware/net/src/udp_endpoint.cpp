#include "tandem/net/udp_endpoint.hpp"

#include "tandem/net/internet_checksum.hpp"

namespace tandem::net {

Received UdpEndpoint::receive(const std::uint8_t* frame, std::size_t size, std::uint32_t now_ms) {
  ++counters_.received;
  now_ms_ = now_ms;
  if (size < kEthernetHeader || size > kMaxFrame) return drop(counters_.frame_size);
  const MacAddress destination = getMac(frame);
  if (getMac(frame + 6).multicast()) return drop(counters_.mac_address);
  const std::uint16_t type = get16(frame + 12);
  if (type == kEtherTypeArp) {
    if (destination != config_.local.mac && destination != kBroadcastMac) return drop(counters_.mac_address);
    return receiveArp(frame, size);
  }
  if (destination != config_.local.mac) return drop(counters_.mac_address);
  if (type != kEtherTypeIpv4) return drop(counters_.ethertype);
  return receiveIpv4(frame, size);
}

Received UdpEndpoint::receiveArp(const std::uint8_t* frame, std::size_t size) {
  if (size < kEthernetHeader + kArpPacket) return drop(counters_.arp);
  const std::uint8_t* a = frame + kEthernetHeader;
  if (get16(a) != 1 || get16(a + 2) != kEtherTypeIpv4 || a[4] != 6 || a[5] != 4) return drop(counters_.arp);
  Address sender;
  sender.mac = getMac(a + 8);
  sender.ip = get32(a + 14);
  const std::uint32_t target = get32(a + 24);
  if (target != config_.local.ip || sender.mac.multicast() || sender.mac != getMac(frame + 6) ||
      !unicastIpv4(sender.ip))
    return drop(counters_.arp);
  const std::uint16_t operation = get16(a + 6);
  if (operation == 2) {
    if (getMac(a + 18) != config_.local.mac) return drop(counters_.arp);
    neighbour_ = sender;
    return Received::kNeighbour;
  }
  if (operation != 1) return drop(counters_.arp);
  reply_size_ = writeArp(2, config_.local, sender.mac, sender.ip, sender.mac, reply_, sizeof reply_);
  ++counters_.arp_replies;
  return Received::kReply;
}

Received UdpEndpoint::receiveIpv4(const std::uint8_t* frame, std::size_t size) {
  const std::uint8_t* ip = frame + kEthernetHeader;
  const std::size_t available = size - kEthernetHeader;
  if (available < kIpv4Header || (ip[0] >> 4) != 4) return drop(counters_.ip_header);
  const std::size_t header = 4u * (ip[0] & 0xFu);
  const std::size_t total = get16(ip + 2);
  // Frames shorter than 60 bytes are padded: the IP length, not the frame's, ends the packet.
  if (header < kIpv4Header || total < header || total > available) return drop(counters_.ip_header);
  if ((get16(ip + 6) & 0x8000u) != 0) return drop(counters_.ip_header);
  if (internetChecksum(ip, header) != 0) return drop(counters_.ip_checksum);
  if ((get16(ip + 6) & 0x3FFFu) != 0) return drop(counters_.ip_fragment);  // MF or an offset
  const std::uint32_t source = get32(ip + 12);
  if (get32(ip + 16) != config_.local.ip || !unicastIpv4(source)) return drop(counters_.ip_address);
  if (ip[9] == kProtocolIcmp) return receiveIcmp(frame, ip, header, total);
  if (ip[9] != kProtocolUdp) return drop(counters_.ip_protocol);

  const std::uint8_t* udp = ip + header;
  const std::size_t length = total - header;
  if (length < kUdpHeader || get16(udp + 4) != length || get16(udp) == 0) return drop(counters_.udp_header);
  if (get16(udp + 6) != 0 && udpChecksum(source, config_.local.ip, udp, length) != 0)
    return drop(counters_.udp_checksum);
  if (get16(udp + 2) != config_.local.port) return drop(counters_.udp_port);
  const std::uint16_t source_port = get16(udp);
  if ((config_.peer_ip != 0 && source != config_.peer_ip) ||
      (config_.peer_port != 0 && source_port != config_.peer_port))
    return drop(counters_.source);
  sender_.mac = getMac(frame + 6);
  sender_.ip = source;
  sender_.port = source_port;
  payload_ = udp + kUdpHeader;
  payload_size_ = length - kUdpHeader;
  ++counters_.delivered;
  return Received::kDatagram;
}

Received UdpEndpoint::receiveIcmp(const std::uint8_t* frame, const std::uint8_t* ip, std::size_t header,
                                  std::size_t total) {
  const std::uint8_t* icmp = ip + header;
  const std::size_t length = total - header;
  if (length < kIcmpHeader || icmp[0] != 8 || icmp[1] != 0 || internetChecksum(icmp, length) != 0)
    return drop(counters_.icmp);
  if (config_.echo_interval_ms != 0 && have_echo_ && now_ms_ - last_echo_ms_ < config_.echo_interval_ms)
    return drop(counters_.icmp_limited);
  have_echo_ = true;
  last_echo_ms_ = now_ms_;
  // The reply: addresses swapped, type 0, the identifier, sequence and data as received;
  // no IP options.
  const std::size_t size = kEthernetHeader + kIpv4Header + length;
  putMac(reply_, getMac(frame + 6));
  putMac(reply_ + 6, config_.local.mac);
  put16(reply_ + 12, kEtherTypeIpv4);
  std::uint8_t* out = reply_ + kEthernetHeader;
  writeIpv4Header(out, config_.local.ip, get32(ip + 12), kProtocolIcmp, length, ip_id_++);
  std::uint8_t* echo = out + kIpv4Header;
  for (std::size_t i = 0; i < length; ++i) echo[i] = icmp[i];
  echo[0] = 0;
  put16(echo + 2, 0);
  put16(echo + 2, internetChecksum(echo, length));
  reply_size_ = size;
  for (; reply_size_ < kMinFrame; ++reply_size_) reply_[reply_size_] = 0;
  ++counters_.echo_replies;
  return Received::kReply;
}

std::size_t UdpEndpoint::wrap(const std::uint8_t* payload, std::size_t length, std::uint8_t* out,
                              std::size_t capacity) {
  if (!has_peer_) return 0;
  const std::size_t size = writeUdpFrame(config_.local, peer_, ip_id_, payload, length, out, capacity);
  if (size == 0) return 0;
  ++ip_id_;
  ++counters_.sent;
  return size;
}

std::size_t UdpEndpoint::arpRequest(std::uint32_t ip, std::uint8_t* out, std::size_t capacity) const {
  return writeArp(1, config_.local, MacAddress{}, ip, kBroadcastMac, out, capacity);
}

}  // namespace tandem::net
