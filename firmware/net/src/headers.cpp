#include "tandem/net/headers.hpp"

#include "tandem/net/internet_checksum.hpp"

namespace tandem::net {

std::uint16_t udpChecksum(std::uint32_t source, std::uint32_t destination, const std::uint8_t* udp,
                          std::size_t length) {
  std::uint8_t pseudo[12];
  put32(pseudo, source);
  put32(pseudo + 4, destination);
  pseudo[8] = 0;
  pseudo[9] = kProtocolUdp;
  put16(pseudo + 10, static_cast<std::uint16_t>(length));
  return checksumFinish(checksumAdd(checksumAdd(0, pseudo, sizeof pseudo), udp, length));
}

void writeIpv4Header(std::uint8_t* ip, std::uint32_t source, std::uint32_t destination, std::uint8_t protocol,
                     std::size_t payload_length, std::uint16_t ip_id) {
  ip[0] = 0x45;  // version 4, 5 words
  ip[1] = 0;     // DSCP, ECN
  put16(ip + 2, static_cast<std::uint16_t>(kIpv4Header + payload_length));
  put16(ip + 4, ip_id);
  put16(ip + 6, 0x4000);  // don't fragment
  ip[8] = kTtl;
  ip[9] = protocol;
  put16(ip + 10, 0);
  put32(ip + 12, source);
  put32(ip + 16, destination);
  put16(ip + 10, internetChecksum(ip, kIpv4Header));
}

std::size_t writeUdpFrame(const Address& from, const Address& to, std::uint16_t ip_id,
                          const std::uint8_t* payload, std::size_t length, std::uint8_t* out,
                          std::size_t capacity) {
  const std::size_t size = kUdpOverhead + length;
  const std::size_t padded = size < kMinFrame ? kMinFrame : size;
  if (size > kMaxFrame || padded > capacity) return 0;
  putMac(out, to.mac);
  putMac(out + 6, from.mac);
  put16(out + 12, kEtherTypeIpv4);
  std::uint8_t* ip = out + kEthernetHeader;
  writeIpv4Header(ip, from.ip, to.ip, kProtocolUdp, kUdpHeader + length, ip_id);
  std::uint8_t* udp = ip + kIpv4Header;
  put16(udp, from.port);
  put16(udp + 2, to.port);
  put16(udp + 4, static_cast<std::uint16_t>(kUdpHeader + length));
  put16(udp + 6, 0);
  for (std::size_t i = 0; i < length; ++i) udp[kUdpHeader + i] = payload[i];
  const std::uint16_t sum = udpChecksum(from.ip, to.ip, udp, kUdpHeader + length);
  put16(udp + 6, sum == 0 ? 0xFFFF : sum);
  for (std::size_t i = size; i < padded; ++i) out[i] = 0;
  return padded;
}

std::size_t writeArp(std::uint16_t operation, const Address& sender, const MacAddress& target_mac,
                     std::uint32_t target_ip, const MacAddress& eth_to, std::uint8_t* out,
                     std::size_t capacity) {
  if (capacity < kMinFrame) return 0;
  putMac(out, eth_to);
  putMac(out + 6, sender.mac);
  put16(out + 12, kEtherTypeArp);
  std::uint8_t* a = out + kEthernetHeader;
  put16(a, 1);  // Ethernet
  put16(a + 2, kEtherTypeIpv4);
  a[4] = 6;
  a[5] = 4;
  put16(a + 6, operation);
  putMac(a + 8, sender.mac);
  put32(a + 14, sender.ip);
  putMac(a + 18, target_mac);
  put32(a + 24, target_ip);
  for (std::size_t i = kEthernetHeader + kArpPacket; i < kMinFrame; ++i) out[i] = 0;
  return kMinFrame;
}

}  // namespace tandem::net
