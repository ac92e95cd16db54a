#include "tandem/host/fault_injector.hpp"

#include "tandem/protocol/authenticated_frame.hpp"

#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace tandem::host {
namespace {
constexpr std::size_t kCorruptFrom =
    protocol::kAuthenticatedHeaderSize;  // the first byte a corruption may hit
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
    else
      throw std::runtime_error(
          "link faults: unknown key '" + key +
          "' (drop, corrupt, duplicate, reorder, delay, delay_s, burst_every, burst_length, "
          "burst_s, seed)");
  }
  return r;
}

FaultInjector::FaultInjector(Transport& inner, const FaultRates& rates)
    : inner_(inner), rates_(rates), random_(rates.seed) {}

void FaultInjector::send(const std::uint8_t* data, std::size_t size) {
  releaseDue();
  if (!active_) {
    inner_.send(data, size);
    delivered_ = true;
    return;
  }
  ++counts_.sent;
  delivered_ = false;
  if (burst_left_ == 0 && rates_.burst_every > 0 && counts_.sent % rates_.burst_every == 0 &&
      rates_.burst_length > 0) {
    burst_left_ = rates_.burst_length;
    ++counts_.bursts;
  }
  if (burst_left_ > 0) {
    --burst_left_;
    ++counts_.burst_dropped;
    std::this_thread::sleep_for(
        std::chrono::duration<double>(rates_.burst_s / static_cast<double>(rates_.burst_length)));
    return;
  }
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
    inner_.send(datagram.data(), size);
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
    inner_.send(data, size);
    if (u_duplicate < rates_.duplicate) {
      inner_.send(data, size);
      ++counts_.duplicated;
    }
    delivered_ = true;
    if (!held_.empty()) {  // the held one goes after this one: older than it, rejected
      inner_.send(held_.data(), held_.size());
      held_.clear();
    }
  }
}

void FaultInjector::releaseDue() {
  while (!delayed_.empty() && delayed_.front().due <= Clock::now()) {
    inner_.send(delayed_.front().data.data(), delayed_.front().data.size());
    delayed_.pop_front();
  }
}

std::size_t FaultInjector::receive(std::uint8_t* data, std::size_t capacity, double timeout_s) {
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  for (;;) {
    releaseDue();
    auto until = deadline;
    if (!delayed_.empty() && delayed_.front().due < until) until = delayed_.front().due;
    const double wait = std::chrono::duration<double>(until - Clock::now()).count();
    const std::size_t n = inner_.receive(data, capacity, wait > 0 ? wait : 0);
    if (n > 0) return n;
    if (Clock::now() >= deadline) return 0;
  }
}

}  // namespace tandem::host
