#include "support/in_process_board.hpp"

#include "support/fixtures.hpp"
#include "tandem/app/link_server.hpp"
#include "tandem/plants/gantry.hpp"
#include "tandem/protocol/test_key.hpp"

namespace tandem::test {
namespace in_process {  // named: the board's Impl below holds its types

std::deque<std::vector<std::uint8_t>>* g_sent = nullptr;  // the live board's queue
std::uint64_t g_nonce = 0;

struct QueueingBoard {
  static bool send(const std::uint8_t* data, std::size_t size) {
    g_sent->emplace_back(data, data + size);
    return true;
  }
  static void acceptSender() {}
  static std::uint64_t nonce() { return 0xB0A4D000u + ++g_nonce; }
  static std::uint32_t counts() { return 0; }
  static std::uint32_t lock() { return 0; }
  static void unlock(std::uint32_t) {}
  static net::NetCounters netCounters() { return {}; }
  static std::uint32_t linkCost() { return 0; }
};
using Server = link::LinkServer<plants::Gantry<N>, QueueingBoard>;

}  // namespace in_process
using in_process::g_sent;
using in_process::Server;

struct InProcessBoard::Impl {
  plants::Gantry<N> robot;
  std::unique_ptr<codegen::TaskTables> tables = lineDemonstration(101, 0.3);
  ControllerParams<N> params;
  ControllerModel<plants::Gantry<N>> model;
  ControllerState<N> state;
  std::unique_ptr<Server> server;
  std::deque<std::vector<std::uint8_t>> sent;
};

InProcessBoard::InProcessBoard() : impl_(std::make_unique<Impl>()) {
  Impl& b = *impl_;
  if (!initialize(b.robot, b.params, b.tables->demonstration(), identityPlacement(b.tables->demonstration()),
                  b.model, b.state)
           .ok())
    std::abort();
  g_sent = &b.sent;
  reboot();
}

InProcessBoard::~InProcessBoard() {
  if (g_sent == &impl_->sent) g_sent = nullptr;
}

void InProcessBoard::receive(const std::uint8_t* data, std::size_t size, std::uint32_t now_ms) {
  g_sent = &impl_->sent;
  impl_->server->receive(data, size, now_ms, 0);
  impl_->server->idle(now_ms);
}

void InProcessBoard::reboot() {
  impl_->server = std::make_unique<Server>(impl_->model, impl_->state, protocol::kTestKey);
  impl_->server->configure(link::LinkConfig{});
}

std::deque<std::vector<std::uint8_t>>& InProcessBoard::sent() { return impl_->sent; }
protocol::SessionCounters InProcessBoard::counters() const { return impl_->server->counters().session; }
std::uint64_t InProcessBoard::sessionId() const { return impl_->server->sessionId(); }
std::uint32_t InProcessBoard::ticks() const { return impl_->server->ticks(); }

}  // namespace tandem::test
