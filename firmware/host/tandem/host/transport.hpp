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

  // For the fault injector's attacks. One try, never waiting: false if the wire did not take
  // it now (a flood does not wait for room).
  virtual bool trySend(const std::uint8_t* data, std::size_t size) {
    send(data, size);
    return true;
  }
  // One datagram from another UDP source port of the same host (a second host on the
  // network); false where the transport cannot.
  virtual bool trySendFrom(std::uint16_t /*source_port*/, const std::uint8_t* /*data*/,
                           std::size_t /*size*/) {
    return false;
  }
  // One ICMP echo request to the board (56 bytes of data, as ping's); false where the
  // transport cannot or the wire did not take it now.
  virtual bool trySendEcho(std::uint16_t /*sequence*/) { return false; }
};

}  // namespace tandem::host
