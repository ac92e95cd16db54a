// A seeded fault injector between the host and the board: each datagram the host sends is
// dropped, corrupted (one bit of the frame's payload or CRC flipped: the CRC must catch it),
// duplicated, reordered (held back and sent after the next one) or delayed, with the
// given rates; and every `burst_every` datagrams a burst drops `burst_length` in a row
// while `burst_s` of wall time passes (the board's clock is the host's: a burst longer
// than the watchdog trips it). Counts what it did.
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <random>
#include <string>
#include <vector>

#include "tandem/host/transport.hpp"

namespace tandem::host {

struct FaultRates {
  double drop = 0, corrupt = 0, duplicate = 0, reorder = 0, delay = 0;  // probabilities per datagram
  double delay_s = 0.002;
  std::uint64_t burst_every = 0;   // 0: no bursts
  std::uint64_t burst_length = 0;  // datagrams dropped in a burst
  double burst_s = 0;              // wall time a burst lasts
  std::uint64_t seed = 1;
};
// Parses "drop=0.01,corrupt=0.001,burst_every=5000,burst_length=100,burst_s=0.2,seed=3";
// throws std::runtime_error naming the field on an unknown key or a bad value.
FaultRates parseFaultRates(const std::string& text);

struct FaultCounts {
  std::uint64_t sent = 0;  // datagrams the host asked to send
  std::uint64_t dropped = 0, corrupted = 0, duplicated = 0, reordered = 0, delayed = 0;
  std::uint64_t bursts = 0, burst_dropped = 0;
};

class FaultInjector : public Transport {
 public:
  FaultInjector(Transport& inner, const FaultRates& rates);

  void send(const std::uint8_t* data, std::size_t size) override;
  std::size_t receive(std::uint8_t* data, std::size_t capacity, double timeout_s) override;
  bool lastSendDelivered() const override { return delivered_; }
  std::string diagnostics() const override { return inner_.diagnostics(); }
  const FaultCounts& counts() const { return counts_; }
  // Off: datagrams pass untouched and uncounted (a run's closing exchange, so that the
  // board's counters in its answer include the faults of the run's last datagrams).
  void setActive(bool active) { active_ = active; }

 private:
  using Clock = std::chrono::steady_clock;
  struct Delayed {
    Clock::time_point due;
    std::vector<std::uint8_t> data;
  };
  void releaseDue();

  Transport& inner_;
  FaultRates rates_;
  std::mt19937_64 random_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  FaultCounts counts_;
  bool delivered_ = true;
  bool active_ = true;
  std::uint64_t burst_left_ = 0;
  std::vector<std::uint8_t> held_;  // reordered: goes out after the next datagram
  std::deque<Delayed> delayed_;
};

}  // namespace tandem::host
