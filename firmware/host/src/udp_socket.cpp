#include "tandem/host/udp_socket.hpp"

#include "wait_readable.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace tandem::host {
namespace {

sockaddr_in toSockaddr(const SocketAddress& a) {
  sockaddr_in s{};
  s.sin_family = AF_INET;
  s.sin_addr.s_addr = htonl(a.ip);
  s.sin_port = htons(a.port);
  return s;
}

}  // namespace

SocketAddress parseSocketAddress(const std::string& text, const std::string& what) {
  const std::size_t colon = text.rfind(':');
  in_addr ip{};
  SocketAddress a;
  if (colon == std::string::npos || inet_pton(AF_INET, text.substr(0, colon).c_str(), &ip) != 1)
    throw std::runtime_error(what + " '" + text + "' is not an IPv4 address and port (a.b.c.d:port)");
  const std::string port = text.substr(colon + 1);
  char* end = nullptr;
  const unsigned long p = std::strtoul(port.c_str(), &end, 10);
  if (port.empty() || *end != '\0' || p > 65535)
    throw std::runtime_error(what + " '" + text + "': the port must be 0 .. 65535");
  a.ip = ntohl(ip.s_addr);
  a.port = static_cast<std::uint16_t>(p);
  return a;
}

UdpSocket::UdpSocket(const std::string& board, const std::string& local) : board_(board) {
  const sockaddr_in remote = toSockaddr(parseSocketAddress(board, "board address"));
  const sockaddr_in here = toSockaddr(parseSocketAddress(local, "local address"));
  socket_ = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (socket_ < 0) throw std::runtime_error(std::string("cannot open a UDP socket: ") + std::strerror(errno));
  if (bind(socket_, reinterpret_cast<const sockaddr*>(&here), sizeof here) != 0 ||
      connect(socket_, reinterpret_cast<const sockaddr*>(&remote), sizeof remote) != 0) {
    const std::string error = std::strerror(errno);
    close(socket_);
    throw std::runtime_error("cannot reach board " + board + " from " + local + ": " + error);
  }
}

UdpSocket::~UdpSocket() { close(socket_); }

void UdpSocket::send(const std::uint8_t* data, std::size_t size) {
  // A board that is not (yet) listening answers with ICMP port unreachable, which Linux
  // reports on a later send: the datagram is lost like any other, so it is retried once.
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (::send(socket_, data, size, 0) == static_cast<ssize_t>(size)) return;
    if (errno != ECONNREFUSED && errno != EINTR) break;
  }
  if (errno == ECONNREFUSED) return;
  throw std::runtime_error("cannot send to board " + board_ + ": " + std::strerror(errno));
}

std::size_t UdpSocket::receive(std::uint8_t* data, std::size_t capacity, double timeout_s) {
  if (!waitReadable(socket_, timeout_s)) return 0;
  const ssize_t n = recv(socket_, data, capacity, 0);
  return n > 0 ? static_cast<std::size_t>(n) : 0;  // ECONNREFUSED: nothing there yet
}

}  // namespace tandem::host
