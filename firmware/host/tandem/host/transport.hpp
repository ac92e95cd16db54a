// How the host reaches a board: one datagram (one protocol frame) out, one in. Two
// implementations: QemuBoard (the image under QEMU, Ethernet frames on QEMU's datagram
// socket, the headers built and checked here) and UdpSocket (a plain UDP socket, as a
// real board on a network is reached); FaultInjector wraps either.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace tandem::host {

class Transport {
 public:
  virtual ~Transport() = default;
  // Sends one datagram; throws std::runtime_error if the link is gone.
  virtual void send(const std::uint8_t* data, std::size_t size) = 0;
  // The next datagram within `timeout_s`: its size, or 0 on timeout.
  virtual std::size_t receive(std::uint8_t* data, std::size_t capacity, double timeout_s) = 0;
  // Whether the last send() reached the wire intact (false only where a fault injector
  // dropped, held back or corrupted it: no answer can come, the caller need not wait).
  virtual bool lastSendDelivered() const { return true; }
  // What helps explain a silent board (the image's console), for error messages.
  virtual std::string diagnostics() const { return {}; }
};

}  // namespace tandem::host
