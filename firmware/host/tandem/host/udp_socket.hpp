// A board reached through the host's own network stack: a UDP socket connected to the
// board's address and port (for a real board; tested against tandem-link-server on the
// loopback range).
#pragma once

#include <string>

#include "tandem/host/transport.hpp"

namespace tandem::host {

class UdpSocket : public Transport {
 public:
  // `board` and `local` as "a.b.c.d:port" (local port 0: any); throws std::runtime_error
  // naming the address on a malformed one or a socket error.
  UdpSocket(const std::string& board, const std::string& local = "0.0.0.0:0");
  ~UdpSocket() override;
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  void send(const std::uint8_t* data, std::size_t size) override;
  std::size_t receive(std::uint8_t* data, std::size_t capacity, double timeout_s) override;

 private:
  int socket_ = -1;
  std::string board_;
};

// Parses "a.b.c.d:port"; throws std::runtime_error naming `what` and the text.
struct SocketAddress {
  std::uint32_t ip = 0;  // host order
  std::uint16_t port = 0;
};
SocketAddress parseSocketAddress(const std::string& text, const std::string& what);

}  // namespace tandem::host
