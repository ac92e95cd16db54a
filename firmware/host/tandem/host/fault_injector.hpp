// A seeded fault injector between the host and the board: each datagram the host sends is
// dropped, corrupted (one bit of the frame's payload or CRC flipped: the CRC must catch it),
// duplicated, reordered (held back and sent after the next one) or delayed, with the
// given rates; and every `burst_every` datagrams a burst drops `burst_length` in a row
// while `burst_s` of wall time passes (the board's clock is the host's: a burst longer
// than the watchdog trips it). Counts what it did.
// And attacks, as someone on the robot's network could make them without the key: forged
// copies of the host's datagrams (a random tag), sequence jumps, forged commands to the host,
// a second host replaying the host's datagrams from another port, parser bombs, the
// datagrams before a burst replayed after it (after the watchdog tripped), and floods of
// forged datagrams and of echo requests at a rate, from a thread, beside the host's own.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <deque>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "tandem/host/transport.hpp"
#include "tandem/protocol/authenticated_frame.hpp"

namespace tandem::host {

struct FaultRates {
  double drop = 0, corrupt = 0, duplicate = 0, reorder = 0, delay = 0;  // probabilities per datagram
  double delay_s = 0.002;
  std::uint64_t burst_every = 0;   // 0: no bursts
  std::uint64_t burst_length = 0;  // datagrams dropped in a burst
  double burst_s = 0;              // wall time a burst lasts
  std::uint64_t seed = 1;
  // Attacks: probabilities per datagram the host sends (forge_command: per datagram it receives).
  double forge = 0;          // a copy with a random tag follows it
  double seq_jump = 0;       // a copy 2^31 sequence numbers ahead (its tag then fails) follows it
  double forge_command = 0;  // a forged copy of a board's datagram reaches the host before it
  double second_host = 0;    // a copy from another source port (another host) follows it
  double parser_bomb = 0;    // a 1472-byte datagram of version-2 headers announcing 512 bytes follows it
  bool replay_after_trip = false;  // after each burst, the kReplayed datagrams sent before it again
  double flood = 0;                // forged datagrams per second (copies of the latest with a random tag)
  double ping_flood = 0;           // ICMP echo requests per second
};
constexpr std::size_t kReplayed = 16;
// Parses "drop=0.01,corrupt=0.001,burst_every=5000,burst_length=100,burst_s=0.2,seed=3";
// throws std::runtime_error naming the field on an unknown key or a bad value.
FaultRates parseFaultRates(const std::string& text);

struct FaultCounts {
  std::uint64_t sent = 0;  // datagrams the host asked to send
  std::uint64_t dropped = 0, corrupted = 0, duplicated = 0, reordered = 0, delayed = 0;
  std::uint64_t bursts = 0, burst_dropped = 0;
  std::uint64_t forged = 0, seq_jumps = 0, forged_commands = 0, second_host = 0, parser_bombs = 0;
  std::uint64_t replayed_after_trip = 0;
  std::uint64_t flooded = 0, flood_refused = 0;  // taken by the wire, or refused (its queue full)
  std::uint64_t pings = 0, pings_refused = 0;

  // The counts by name (tandem-sim's link report).
  template <class Self, class Visitor>
  static void visit(Self& c, Visitor&& count) {
    count("sent", c.sent);
    count("dropped", c.dropped);
    count("corrupted", c.corrupted);
    count("duplicated", c.duplicated);
    count("reordered", c.reordered);
    count("delayed", c.delayed);
    count("bursts", c.bursts);
    count("burst_dropped", c.burst_dropped);
    count("forged", c.forged);
    count("seq_jumps", c.seq_jumps);
    count("forged_commands", c.forged_commands);
    count("second_host", c.second_host);
    count("parser_bombs", c.parser_bombs);
    count("replayed_after_trip", c.replayed_after_trip);
    count("flooded", c.flooded);
    count("flood_refused", c.flood_refused);
    count("pings", c.pings);
    count("pings_refused", c.pings_refused);
  }
};

class FaultInjector : public Transport {
 public:
  FaultInjector(Transport& inner, const FaultRates& rates);
  ~FaultInjector() override;
  FaultInjector(const FaultInjector&) = delete;
  FaultInjector& operator=(const FaultInjector&) = delete;

  void send(const std::uint8_t* data, std::size_t size) override;
  std::size_t receive(std::uint8_t* data, std::size_t capacity, double timeout_s) override;
  bool lastSendDelivered() const override { return delivered_; }
  std::string diagnostics() const override { return inner_.diagnostics(); }
  FaultCounts counts() const;
  // Off: datagrams pass untouched and uncounted, and the floods pause (a run's closing
  // exchange, so that the board's counters in its answer include the faults of the run's
  // last datagrams).
  // Once it returns false, no flood datagram follows.
  void setActive(bool active) {
    const std::lock_guard<std::mutex> lock(wire_);
    active_ = active;
  }

 private:
  using Clock = std::chrono::steady_clock;
  struct Delayed {
    Clock::time_point due;
    std::vector<std::uint8_t> data;
  };
  void releaseDue();
  void sendInner(const std::uint8_t* data, std::size_t size);
  void attack(const std::uint8_t* data, std::size_t size);
  void floods();  // the flood thread

  Transport& inner_;
  FaultRates rates_;
  std::mt19937_64 random_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  FaultCounts counts_;
  bool delivered_ = true;
  std::atomic<bool> active_{true};
  std::mutex wire_;                               // one sender on the inner transport at a time
  std::vector<std::uint8_t> template_;            // the latest datagram sent (the flood's model; under wire_)
  std::deque<std::vector<std::uint8_t>> recent_;  // the last kReplayed sent
  std::vector<std::vector<std::uint8_t>> replay_;  // the ones before a burst, to send after it
  std::vector<std::uint8_t> pending_in_;           // a received datagram held behind a forged one
  std::atomic<std::uint64_t> flooded_{0}, flood_refused_{0}, pings_{0}, pings_refused_{0};
  std::atomic<bool> stop_{false};
  std::thread flood_thread_;
  std::uint64_t burst_left_ = 0;
  std::vector<std::uint8_t> held_;  // reordered: goes out after the next datagram
  std::deque<Delayed> delayed_;
};

}  // namespace tandem::host
