// The payloads of the measurement and command frames (layout in firmware/protocol/README.md).
// Little-endian throughout; reals are IEEE-754 binary64. The measurement's frame sequence
// number becomes Measurement::counter, so a replayed frame could not pass as fresh input.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <initializer_list>

#include "tandem/controller.hpp"
#include "tandem/net/net_counters.hpp"
#include "tandem/protocol/frame.hpp"
#include "tandem/protocol/frame_parser.hpp"
#include "tandem/protocol/session.hpp"

namespace tandem::protocol {

// Board-side conditions carried by the command frame next to the controller's status.
enum BoardStatus : std::uint32_t {
  kBoardOk = 0,
  kBoardWatchdog = 1u << 0,   // no valid measurement within the watchdog time: safe state
  kBoardHeartbeat = 1u << 1,  // sent by the watchdog, not in answer to a measurement
};

// The board's link counters, reported in every command frame.
struct LinkCounters {
  ParserCounters parser;              // the frame parser (unauthenticated link)
  std::uint32_t malformed = 0;        // valid frame, but wrong type, length or content
  std::uint32_t watchdog_trips = 0;   // times the watchdog put the controller in its safe state
  SessionCounters session;            // the session (authenticated link), by reason
  std::uint32_t too_early = 0;        // measurements sooner than the tick interval after the last tick
  std::uint32_t late = 0;             // measurements older than the allowed age when served
  std::uint32_t send_failed = 0;      // frames the board could not hand to its interface
  std::uint32_t max_idle_gap_ms = 0;  // longest time between two watchdog checks (idle())
};
constexpr int kLinkCounterCount = 27;
static_assert(sizeof(LinkCounters) == 4 * kLinkCounterCount,
              "every counter is on the wire (linkCounterFields)");

// The counters in their order on the wire (const or not), and their names.
template <class Counters>
auto linkCounterFields(Counters& k) {
  using Field = decltype(&k.malformed);
  auto& p = k.parser;
  std::array<Field, kLinkCounterCount> fields{};
  std::size_t i = 0;
  for (Field f : {&p.frames, &p.corrupted, &p.truncated, &p.oversized, &p.bad_version, &p.out_of_order,
                  &p.replayed, &p.lost, &p.discarded_bytes, &k.malformed, &k.watchdog_trips})
    fields[i++] = f;
  for (Field f : sessionCounterFields(k.session)) fields[i++] = f;
  for (Field f : {&k.too_early, &k.late, &k.send_failed, &k.max_idle_gap_ms}) fields[i++] = f;
  return fields;
}
constexpr std::array<const char*, kLinkCounterCount> kLinkCounterNames = {"frames",
                                                                          "corrupted",
                                                                          "truncated",
                                                                          "oversized",
                                                                          "bad_version",
                                                                          "out_of_order",
                                                                          "replayed",
                                                                          "lost",
                                                                          "discarded_bytes",
                                                                          "malformed",
                                                                          "watchdog_trips",
                                                                          "session_accepted",
                                                                          "handshakes",
                                                                          "datagram_size",
                                                                          "bad_sync",
                                                                          "session_bad_version",
                                                                          "unknown_key",
                                                                          "wrong_session",
                                                                          "auth_failed",
                                                                          "session_replayed",
                                                                          "session_out_of_order",
                                                                          "handshake_refused",
                                                                          "session_malformed",
                                                                          "too_early",
                                                                          "late",
                                                                          "send_failed",
                                                                          "max_idle_gap_ms"};

// What the board answers: the controller's command plus the board's view of the link.
template <int N>
struct CommandMessage {
  std::uint32_t measurement_sequence = 0;  // the measurement this answers (0: heartbeat)
  std::uint32_t board_status = kBoardOk;
  std::uint32_t tick_cost = 0;  // timer counts of the last tick (board clock, 25 MHz)
  Command<N> command;
  LinkCounters counters;
  net::NetCounters net;         // the board's network interface and UDP endpoint
  std::uint32_t link_cost = 0;  // timer counts of the previous exchange outside its tick (board clock)
};

enum class DecodeError { kNone, kType, kLength, kJointCount, kObstacleCount, kFlags };
const char* toString(DecodeError e);

namespace detail {

inline void putF64(std::uint8_t*& p, double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  for (int i = 0; i < 8; ++i) *p++ = static_cast<std::uint8_t>(bits >> (8 * i));
}
inline double getF64(const std::uint8_t*& p) {
  std::uint64_t bits = 0;
  for (int i = 7; i >= 0; --i) bits = (bits << 8) | p[i];
  p += 8;
  double v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}
template <class Vector>
void putVector(std::uint8_t*& p, const Vector& v) {
  for (int i = 0; i < v.size(); ++i) putF64(p, v[i]);
}
template <class Vector>
void getVector(const std::uint8_t*& p, Vector& v) {
  for (int i = 0; i < v.size(); ++i) v[i] = getF64(p);
}

}  // namespace detail

// Measurement payload: joint count, flags (bit 0: start/goal present), obstacle count k,
// active-obstacle mask; q, qdot (N each), w_est, w_s (6 each); then k x (centre, radius);
// then x_start, x_goal if flag 0 is set. Its length follows from the first three bytes.
template <int N>
constexpr std::size_t measurementPayloadSize(int obstacles = 0, bool start_goal = false) {
  return 4 + 8 * (2 * N + 12) + 32 * static_cast<std::size_t>(obstacles) + (start_goal ? 48 : 0);
}

// Command payload: measurement sequence, board status, tick cost, controller status,
// i_min, joint count (+3 reserved); tau (N), alpha_h, tank energy, x_ref (3), w_ref (6);
// the link counters; the network counters; the link cost.
template <int N>
constexpr std::size_t commandPayloadSize() {
  return 24 + 8 * (N + 11) + 4 * kLinkCounterCount + 4 * net::kNetCounterCount + 4;
}

template <int N>
std::size_t encodeMeasurement(const Measurement<N>& m, std::uint8_t* out) {
  std::uint8_t* p = out;
  *p++ = static_cast<std::uint8_t>(N);
  *p++ = m.has_start_goal ? 1 : 0;
  *p++ = static_cast<std::uint8_t>(m.obstacle_count);
  std::uint8_t active = 0;
  for (int k = 0; k < kMaxObstacles; ++k) active |= static_cast<std::uint8_t>(m.obstacles[k].active << k);
  *p++ = active;
  detail::putVector(p, m.q);
  detail::putVector(p, m.qdot);
  detail::putVector(p, m.w_est);
  detail::putVector(p, m.w_s);
  const int count =
      m.obstacle_count < 0 ? 0 : (m.obstacle_count > kMaxObstacles ? kMaxObstacles : m.obstacle_count);
  out[2] = static_cast<std::uint8_t>(count);
  for (int k = 0; k < count; ++k) {
    detail::putVector(p, m.obstacles[k].center);
    detail::putF64(p, m.obstacles[k].radius);
  }
  if (m.has_start_goal) {
    detail::putVector(p, m.x_start);
    detail::putVector(p, m.x_goal);
  }
  return static_cast<std::size_t>(p - out);
}

// Decodes a measurement frame; the frame's sequence number becomes m.counter. On an error
// `m` is left unchanged.
template <int N>
DecodeError decodeMeasurement(const Frame& f, Measurement<N>& m) {
  if (f.type != FrameType::kMeasurement) return DecodeError::kType;
  if (f.length < measurementPayloadSize<N>()) return DecodeError::kLength;
  const std::uint8_t* p = f.payload;
  if (p[0] != N) return DecodeError::kJointCount;
  if (p[1] > 1) return DecodeError::kFlags;
  if (p[2] > kMaxObstacles) return DecodeError::kObstacleCount;
  if (p[3] >= (1u << kMaxObstacles)) return DecodeError::kFlags;
  if (f.length != measurementPayloadSize<N>(p[2], p[1] == 1)) return DecodeError::kLength;
  m.counter = f.sequence;
  m.has_start_goal = p[1] == 1;
  m.obstacle_count = p[2];
  const std::uint8_t active = p[3];
  p += 4;
  detail::getVector(p, m.q);
  detail::getVector(p, m.qdot);
  detail::getVector(p, m.w_est);
  detail::getVector(p, m.w_s);
  for (int k = 0; k < kMaxObstacles; ++k) {
    if (k < m.obstacle_count) {
      detail::getVector(p, m.obstacles[k].center);
      m.obstacles[k].radius = detail::getF64(p);
    }
    m.obstacles[k].active = k < m.obstacle_count && ((active >> k) & 1u) != 0;
  }
  if (m.has_start_goal) {
    detail::getVector(p, m.x_start);
    detail::getVector(p, m.x_goal);
  }
  return DecodeError::kNone;
}

template <int N>
std::size_t encodeCommand(const CommandMessage<N>& c, std::uint8_t* out) {
  std::uint8_t* p = out;
  const std::uint32_t head[5] = {c.measurement_sequence, c.board_status, c.tick_cost, c.command.status,
                                 static_cast<std::uint32_t>(c.command.i_min)};
  for (std::uint32_t v : head) {
    putU32(p, v);
    p += 4;
  }
  *p++ = static_cast<std::uint8_t>(N);
  *p++ = 0;
  *p++ = 0;
  *p++ = 0;
  detail::putVector(p, c.command.tau);
  detail::putF64(p, c.command.alpha_h);
  detail::putF64(p, c.command.tank_energy);
  detail::putVector(p, c.command.x_ref);
  detail::putVector(p, c.command.w_ref);
  for (const std::uint32_t* v : linkCounterFields(c.counters)) {
    putU32(p, *v);
    p += 4;
  }
  for (const std::uint32_t* v : net::netCounterFields(c.net)) {
    putU32(p, *v);
    p += 4;
  }
  putU32(p, c.link_cost);
  p += 4;
  return static_cast<std::size_t>(p - out);
}

template <int N>
DecodeError decodeCommand(const Frame& f, CommandMessage<N>& c) {
  if (f.type != FrameType::kCommand) return DecodeError::kType;
  if (f.length != commandPayloadSize<N>()) return DecodeError::kLength;
  const std::uint8_t* p = f.payload;
  if (p[20] != N) return DecodeError::kJointCount;
  c.measurement_sequence = getU32(p);
  c.board_status = getU32(p + 4);
  c.tick_cost = getU32(p + 8);
  c.command.status = getU32(p + 12);
  c.command.i_min = static_cast<std::int32_t>(getU32(p + 16));
  p += 24;
  detail::getVector(p, c.command.tau);
  c.command.alpha_h = detail::getF64(p);
  c.command.tank_energy = detail::getF64(p);
  detail::getVector(p, c.command.x_ref);
  detail::getVector(p, c.command.w_ref);
  for (std::uint32_t* v : linkCounterFields(c.counters)) {
    *v = getU32(p);
    p += 4;
  }
  for (std::uint32_t* v : net::netCounterFields(c.net)) {
    *v = getU32(p);
    p += 4;
  }
  c.link_cost = getU32(p);
  return DecodeError::kNone;
}

}  // namespace tandem::protocol
