// The board's link server (authenticated, under the test key) on a 7-joint gantry, in
// process, for the host link's tests. It is built without exceptions, as all of the core's
// code in the tests is (so that the core's coverage counts no landing pads), and reached
// through this plain interface by tests that need exceptions (the host's FirmwareLink).
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <vector>

#include "tandem/protocol/session.hpp"

namespace tandem::test {

class InProcessBoard {
 public:
  InProcessBoard();
  ~InProcessBoard();
  InProcessBoard(const InProcessBoard&) = delete;
  InProcessBoard& operator=(const InProcessBoard&) = delete;

  // One datagram from the host at board time `now_ms` (the watchdog runs after it); what
  // the board answers is queued in sent().
  void receive(const std::uint8_t* data, std::size_t size, std::uint32_t now_ms);
  // The board restarts: a new link server, no session (the controller as it was).
  void reboot();
  std::deque<std::vector<std::uint8_t>>& sent();  // the board's datagrams, oldest first
  protocol::SessionCounters counters() const;
  std::uint64_t sessionId() const;
  std::uint32_t ticks() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tandem::test
