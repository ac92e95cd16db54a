// Starts the firmware image under QEMU (machine mps2-an500) with its UART0 on a Unix
// socket, and exchanges bytes with it. The image's semihosting output goes to a console
// log. The process is stopped (and its files removed) by the destructor.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace tandem::host {

struct QemuOptions {
  std::string image;                  // the .elf to run
  std::vector<std::string> settings;  // `key=value` for the image (semihosting arguments)
  bool count_instructions = false;    // -icount shift=7: exact instruction counts in tick_cost
  std::string qemu = "qemu-system-arm";
  double connect_timeout_s = 30.0;
};

class QemuBoard {
 public:
  explicit QemuBoard(const QemuOptions& options);  // throws std::runtime_error
  ~QemuBoard();
  QemuBoard(const QemuBoard&) = delete;
  QemuBoard& operator=(const QemuBoard&) = delete;

  void write(const std::uint8_t* data, std::size_t size);  // throws if the link is gone
  // Reads what is available within `timeout_s` (at least one byte unless it times out).
  std::size_t read(std::uint8_t* data, std::size_t capacity, double timeout_s);
  // The image's semihosting output so far.
  std::string console() const;
  // Stops QEMU; returns its exit status (-1 if it had to be killed).
  int stop();

 private:
  std::string directory_;
  int pid_ = -1;
  int socket_ = -1;
};

}  // namespace tandem::host
