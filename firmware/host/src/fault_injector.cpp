#include "tandem/host/fault_injector.hpp"

#include "tandem/protocol/authenticated_frame.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace tandem::host {
namespace {
// The first byte a corruption may hit: a version 3 header's bytes are checked before the tag.
constexpr std::size_t kCorruptFrom = protocol::kAuthenticatedHeaderSize;
constexpr std::uint16_t kHostPortOfAnother = 7702;  // the second host's source port
}  // namespace

FaultRates parseFaultRates(const std::string& text) {
  FaultRates r;
  std::stringstream items(text);
  for (std::string item; std::getline(items, item, ',');) {
    if (item.empty()) continue;
    const std::size_t eq = item.find('=');
    const std::string key = item.substr(0, eq);
    const std::string value = eq == std::string::npos ? "" : item.substr(eq + 1);
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0' || !(v >= 0))
      throw std::runtime_error("link faults: '" + item + "': expected " + key + "=<non-negative number>");
    auto probability = [&](double& field) {
      if (v > 1) throw std::runtime_error("link faults: " + key + " is a probability (0 .. 1), got " + value);
      field = v;
    };
    if (key == "drop")
      probability(r.drop);
    else if (key == "corrupt")
      probability(r.corrupt);
    else if (key == "duplicate")
      probability(r.duplicate);
    else if (key == "reorder")
      probability(r.reorder);
    else if (key == "delay")
      probability(r.delay);
    else if (key == "delay_s")
      r.delay_s = v;
    else if (key == "burst_every")
      r.burst_every = static_cast<std::uint64_t>(v);
    else if (key == "burst_length")
      r.burst_length = static_cast<std::uint64_t>(v);
    else if (key == "burst_s")
      r.burst_s = v;
    else if (key == "seed")
      r.seed = static_cast<std::uint64_t>(v);
    else if (key == "forge")
      probability(r.forge);
    else if (key == "seq_jump")
      probability(r.seq_jump);
    else if (key == "forge_command")
      probability(r.forge_command);
    else if (key == "second_host")
      probability(r.second_host);
    else if (key == "parser_bomb")
      probability(r.parser_bomb);
    else if (key == "replay_after_trip")
      r.replay_after_trip = v != 0;
    else if (key == "flood")
      r.flood = v;
    else if (key == "ping_flood")
      r.ping_flood = v;
    else
      throw std::runtime_error(
          "link faults: unknown key '" + key +
          "' (drop, corrupt, duplicate, reorder, delay, delay_s, burst_every, burst_length, "
          "burst_s, seed, forge, seq_jump, forge_command, second_host, parser_bomb, replay_after_trip, "
          "flood, ping_flood)");
  }
  return r;
}

FaultInjector::FaultInjector(Transport& inner, const FaultRates& rates)
    : inner_(inner), rates_(rates), random_(rates.seed) {
  if (rates_.flood > 0 || rates_.ping_flood > 0) flood_thread_ = std::thread([this] { floods(); });
}

FaultInjector::~FaultInjector() {
  stop_ = true;
  if (flood_thread_.joinable()) flood_thread_.join();
}

FaultCounts FaultInjector::counts() const {
  FaultCounts c = counts_;
  c.flooded = flooded_;
  c.flood_refused = flood_refused_;
  c.pings = pings_;
  c.pings_refused = pings_refused_;
  return c;
}

void FaultInjector::sendInner(const std::uint8_t* data, std::size_t size) {
  const std::lock_guard<std::mutex> lock(wire_);
  inner_.send(data, size);
}

namespace {
// The tag (version 3) or CRC (version 2) of a copy replaced by random bytes.
void randomTag(std::vector<std::uint8_t>& d, std::uint64_t bits) {
  const std::size_t n = d.size() > 2 && d[2] == protocol::kAuthenticatedVersion ? protocol::kTagSize : 4;
  for (std::size_t i = 0; i < n && i < d.size(); ++i)
    d[d.size() - 1 - i] = static_cast<std::uint8_t>(bits >> (8 * i));
}
}  // namespace

// The attacks that follow a datagram the host sends.
void FaultInjector::attack(const std::uint8_t* data, std::size_t size) {
  const double u_forge = uniform_(random_), u_jump = uniform_(random_), u_second = uniform_(random_),
               u_bomb = uniform_(random_);
  const std::uint64_t bits = random_();
  const std::vector<std::uint8_t> copy(data, data + size);
  if (u_forge < rates_.forge) {
    std::vector<std::uint8_t> forged = copy;
    randomTag(forged, bits);
    sendInner(forged.data(), forged.size());
    ++counts_.forged;
  }
  if (u_jump < rates_.seq_jump && size >= protocol::kAuthenticatedHeaderSize) {
    std::vector<std::uint8_t> jump = copy;
    const bool v3 = jump[2] == protocol::kAuthenticatedVersion;
    std::uint8_t* sequence = jump.data() + (v3 ? 16 : 4);
    protocol::putU32(sequence, protocol::getU32(sequence) + 0x80000000u);
    sendInner(jump.data(), jump.size());
    ++counts_.seq_jumps;
  }
  if (u_second < rates_.second_host) {
    const std::lock_guard<std::mutex> lock(wire_);
    if (inner_.trySendFrom(kHostPortOfAnother, copy.data(), copy.size())) ++counts_.second_host;
  }
  if (u_bomb < rates_.parser_bomb) {
    std::vector<std::uint8_t> bomb(1472);
    for (std::size_t i = 0; i + protocol::kHeaderSize <= bomb.size(); i += protocol::kHeaderSize) {
      bomb[i] = protocol::kSync0;
      bomb[i + 1] = protocol::kSync1;
      bomb[i + 2] = protocol::kVersion;
      bomb[i + 3] = static_cast<std::uint8_t>(protocol::FrameType::kMeasurement);
      protocol::putU16(bomb.data() + i + 8, protocol::kMaxPayload);
    }
    sendInner(bomb.data(), bomb.size());
    ++counts_.parser_bombs;
  }
}

// The floods at their rates, paced every 0.2 ms; what falls behind (the machine busy, the
// flood paused) is not sent later in a burst: at most 1 ms of it is caught up.
void FaultInjector::floods() {
  std::mt19937_64 random(rates_.seed + 1);
  const auto period = std::chrono::microseconds(200);
  double flood_owed = 0, ping_owed = 0;
  auto last = Clock::now();
  std::vector<std::uint8_t> d;
  while (!stop_) {
    std::this_thread::sleep_for(period);
    const auto now = Clock::now();
    const double dt = std::chrono::duration<double>(now - last).count();
    last = now;
    flood_owed = std::min(flood_owed + rates_.flood * dt, std::max(1.0, rates_.flood * 1e-3));
    ping_owed = std::min(ping_owed + rates_.ping_flood * dt, std::max(1.0, rates_.ping_flood * 1e-3));
    for (; flood_owed >= 1; flood_owed -= 1) {
      const std::lock_guard<std::mutex> lock(wire_);
      if (!active_ || template_.empty()) break;
      d = template_;
      randomTag(d, random());
      (inner_.trySend(d.data(), d.size()) ? flooded_ : flood_refused_)++;
    }
    for (; ping_owed >= 1; ping_owed -= 1) {
      const std::lock_guard<std::mutex> lock(wire_);
      if (!active_) break;
      (inner_.trySendEcho(static_cast<std::uint16_t>(pings_ + pings_refused_)) ? pings_ : pings_refused_)++;
    }
    if (!active_ || template_.empty()) flood_owed = ping_owed = 0;  // paused: nothing owed for the pause
  }
}

void FaultInjector::send(const std::uint8_t* data, std::size_t size) {
  releaseDue();
  {
    const std::lock_guard<std::mutex> lock(wire_);
    template_.assign(data, data + size);
  }
  if (!active_) {
    sendInner(data, size);
    delivered_ = true;
    return;
  }
  recent_.emplace_back(data, data + size);
  if (recent_.size() > kReplayed) recent_.pop_front();
  ++counts_.sent;
  delivered_ = false;
  if (burst_left_ == 0 && rates_.burst_every > 0 && counts_.sent % rates_.burst_every == 0 &&
      rates_.burst_length > 0) {
    burst_left_ = rates_.burst_length;
    ++counts_.bursts;
  }
  if (burst_left_ > 0) {
    if (burst_left_ == rates_.burst_length && rates_.replay_after_trip)  // what went before it
      replay_.assign(recent_.begin(), recent_.end() - 1);
    --burst_left_;
    ++counts_.burst_dropped;
    std::this_thread::sleep_for(
        std::chrono::duration<double>(rates_.burst_s / static_cast<double>(rates_.burst_length)));
    return;
  }
  for (const std::vector<std::uint8_t>& d : replay_) {  // the burst is over: the recorded ones again
    sendInner(d.data(), d.size());
    ++counts_.replayed_after_trip;
  }
  replay_.clear();
  // One draw per fault, in a fixed order, so that a seed gives the same faults.
  const double u_drop = uniform_(random_), u_corrupt = uniform_(random_), u_duplicate = uniform_(random_),
               u_reorder = uniform_(random_), u_delay = uniform_(random_);
  const std::uint64_t bit = random_();
  // A copy only where the datagram is changed or kept: the untouched path sends it as it is.
  if (u_drop < rates_.drop) {
    ++counts_.dropped;
  } else if (u_corrupt < rates_.corrupt && size > kCorruptFrom) {
    std::vector<std::uint8_t> datagram(data, data + size);
    // A bit of the payload or of the CRC (version 2) or tag (version 3).
    const std::size_t from = size > 2 && data[2] == protocol::kAuthenticatedVersion ? kCorruptFrom : 10;
    const std::size_t at = from + static_cast<std::size_t>(bit % (8 * (size - from))) / 8;
    datagram[at] ^= static_cast<std::uint8_t>(1u << (bit % 8));
    sendInner(datagram.data(), size);
    ++counts_.corrupted;
  } else if (u_reorder < rates_.reorder && held_.empty()) {
    held_.assign(data, data + size);
    ++counts_.reordered;
  } else if (u_delay < rates_.delay) {
    delayed_.push_back({Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(rates_.delay_s)),
                        std::vector<std::uint8_t>(data, data + size)});
    ++counts_.delayed;
    delivered_ = true;
  } else {
    sendInner(data, size);
    if (u_duplicate < rates_.duplicate) {
      sendInner(data, size);
      ++counts_.duplicated;
    }
    delivered_ = true;
    if (!held_.empty()) {  // the held one goes after this one: older than it, rejected
      sendInner(held_.data(), held_.size());
      held_.clear();
    }
  }
  if (rates_.forge > 0 || rates_.seq_jump > 0 || rates_.second_host > 0 || rates_.parser_bomb > 0)
    attack(data, size);
}

void FaultInjector::releaseDue() {
  while (!delayed_.empty() && delayed_.front().due <= Clock::now()) {
    sendInner(delayed_.front().data.data(), delayed_.front().data.size());
    delayed_.pop_front();
  }
}

std::size_t FaultInjector::receive(std::uint8_t* data, std::size_t capacity, double timeout_s) {
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  if (!pending_in_.empty()) {  // the board's datagram, held behind a forged copy
    const std::size_t n = std::min(capacity, pending_in_.size());
    std::memcpy(data, pending_in_.data(), n);
    pending_in_.clear();
    return n;
  }
  for (;;) {
    releaseDue();
    auto until = deadline;
    if (!delayed_.empty() && delayed_.front().due < until) until = delayed_.front().due;
    const double wait = std::chrono::duration<double>(until - Clock::now()).count();
    const std::size_t n = inner_.receive(data, capacity, wait > 0 ? wait : 0);
    if (n > 0 && active_ && rates_.forge_command > 0 && uniform_(random_) < rates_.forge_command) {
      pending_in_.assign(data, data + n);  // a forged copy reaches the host first
      std::vector<std::uint8_t> forged(data, data + n);
      randomTag(forged, random_());
      std::memcpy(data, forged.data(), n);
      ++counts_.forged_commands;
      return n;
    }
    if (n > 0) return n;
    if (Clock::now() >= deadline) return 0;
  }
}

}  // namespace tandem::host
