// Starts the firmware image under QEMU (machine mps2-an500) with its LAN9118 on QEMU's
// datagram socket (`-netdev dgram`, Unix sockets: one datagram is one Ethernet frame; no
// root, no tap, no IP traffic on the machine) and is the host's end of that wire: it
// builds and checks the Ethernet, IPv4 and UDP headers itself (net::UdpEndpoint, as
// 10.0.0.1), finds the board's MAC by ARP, and passes protocol frames in UDP datagrams.
// The image's semihosting output goes to a console log. The destructor stops QEMU and
// removes its files.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tandem/host/transport.hpp"
#include "tandem/net/udp_endpoint.hpp"
#include "tandem/protocol/session.hpp"

namespace tandem::host {

struct QemuOptions {
  std::string image;                  // the .elf to run
  std::vector<std::string> settings;  // `key=value` for the image (semihosting arguments), range-checked
  // The link: authenticated under the key of `key_file` (mode 0600, read by the image
  // through semihosting: never a key on QEMU's command line, which every local user can
  // read) or, without one, under the test key (written to the run's private folder);
  // `authenticated = false` runs the development images' unauthenticated link (auth=off).
  bool authenticated = true;
  std::string key_file;
  bool count_instructions = false;  // -icount shift=7: exact instruction counts in tick_cost
  std::string pcap;                 // if set: every frame on the wire, as QEMU saw it (filter-dump)
  std::string qemu = "qemu-system-arm";
  double start_timeout_s = 30.0;
};

// The addresses on QEMU's wire: the board's are the image's defaults (firmware/CMakeLists.txt).
constexpr std::uint32_t kHostIp = net::ipv4(10, 0, 0, 1);
constexpr std::uint32_t kBoardIp = net::ipv4(10, 0, 0, 2);
constexpr std::uint16_t kHostPort = 7701;
constexpr std::uint16_t kBoardPort = 7700;

class QemuBoard : public Transport {
 public:
  explicit QemuBoard(const QemuOptions& options);  // throws std::runtime_error naming what is missing
  ~QemuBoard() override;
  QemuBoard(const QemuBoard&) = delete;
  QemuBoard& operator=(const QemuBoard&) = delete;

  void send(const std::uint8_t* data, std::size_t size) override;
  std::size_t receive(std::uint8_t* data, std::size_t capacity, double timeout_s) override;
  std::string diagnostics() const override { return "console: " + console(); }
  bool trySend(const std::uint8_t* data, std::size_t size) override;
  bool trySendFrom(std::uint16_t source_port, const std::uint8_t* data, std::size_t size) override;
  bool trySendEcho(std::uint16_t sequence) override;

  // One raw Ethernet frame out (throws if QEMU takes none for kSendTimeout_s); the next
  // frame in within `timeout_s` (0: none), whatever it is.
  static constexpr double kSendTimeout_s = 2.0;
  void sendFrame(const std::uint8_t* frame, std::size_t size);
  std::size_t receiveFrame(std::uint8_t* frame, std::size_t capacity, double timeout_s);
  // The image's semihosting output so far.
  std::string console() const;
  const net::UdpEndpoint& endpoint() const { return endpoint_; }
  // The key the image was given (none: the unauthenticated link), for the host's FirmwareLink.
  const std::optional<protocol::ProvisionedKey>& key() const { return key_; }
  // Stops QEMU; returns its exit status (-1 if it had to be killed).
  int stop();

 private:
  void resolve(double timeout_s);  // ARP for the board's MAC

  bool trySendFrame(const std::uint8_t* frame, std::size_t size);  // one non-blocking try

  std::string directory_;
  std::optional<protocol::ProvisionedKey> key_;
  int pid_ = -1;
  int socket_ = -1;
  net::UdpEndpoint endpoint_;
};

}  // namespace tandem::host
