// The board's link server built for the host, on a UDP socket of the host's own network
// stack: the same LinkServer, controller, task and FR3 dynamics as the image, reached as a
// real board would be (tested on the loopback range). Authenticated under --key-file's key
// (or the test key), or with --unauthenticated the development link. Answers the sender of
// the last accepted datagram; stops after --seconds (0: never) or on SIGTERM.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <csignal>
#include <cstring>
#include <iostream>
#include <optional>
#include <random>

#include "src/wait_readable.hpp"
#include "tandem/app/fr3_setup.hpp"
#include "tandem/app/link_server.hpp"
#include "tandem/app/link_settings.hpp"
#include "tandem/host/key_file.hpp"
#include "tandem/host/udp_socket.hpp"
#include "tandem/protocol/test_key.hpp"
#include "tandem/robots/Fr3_dynamics.hpp"
#include "tandem/tasks/button_press_task.hpp"

using namespace tandem;

namespace {

int g_socket = -1;
sockaddr_in g_peer{}, g_sender{};
bool g_have_peer = false;
std::random_device g_random;
volatile std::sig_atomic_t g_stop = 0;
const auto g_start = std::chrono::steady_clock::now();

std::uint32_t milliseconds() {
  return static_cast<std::uint32_t>(
      std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - g_start)
          .count());
}

struct HostBoard {
  static bool send(const std::uint8_t* data, std::size_t size) {
    return g_have_peer && sendto(g_socket, data, size, 0, reinterpret_cast<const sockaddr*>(&g_peer),
                                 sizeof g_peer) == static_cast<ssize_t>(size);
  }
  static void acceptSender() {
    g_peer = g_sender;
    g_have_peer = true;
  }
  static std::uint64_t nonce() {
    for (;;) {
      const std::uint64_t n = (static_cast<std::uint64_t>(g_random()) << 32) | g_random();
      if (n != 0) return n;
    }
  }
  static std::uint32_t counts() {
    return static_cast<std::uint32_t>(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - g_start)
            .count() /
        40);  // a 25 MHz timer, as the board's
  }
  static std::uint32_t lock() { return 0; }
  static void unlock(std::uint32_t) {}
  static net::NetCounters netCounters() { return {}; }  // the host's stack counts for itself
  static std::uint32_t linkCost() { return 0; }
};

}  // namespace

int main(int argc, char** argv) {
  std::string bind_address = "127.0.0.2:7700";
  link::LinkConfig config;
  double seconds = 0;
  std::string key_file;
  bool unauthenticated = false;
  CLI::App app{"The board's link server on a host UDP socket"};
  app.add_option("--bind", bind_address, "address and port to listen on (a.b.c.d:port)");
  app.add_option("--watchdog-ms", config.watchdog_ms, "watchdog time (ms)")
      ->check(CLI::Range(link::kWatchdogSetting.low, link::kWatchdogSetting.high));
  app.add_option("--key-file", key_file, "the link's key file (mode 0600; default: the test key)");
  app.add_flag("--unauthenticated", unauthenticated, "the development link without authentication");
  app.add_option("--seconds", seconds, "stop after this long (0: run until SIGTERM)")
      ->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);
  try {
    const host::SocketAddress a = host::parseSocketAddress(bind_address, "--bind");
    namespace task = tasks::button_press;
    static const robots::Fr3 robot;
    static ControllerParams<7> params;
    static ControllerState<7> state;
    static ControllerModel<robots::Fr3> model;
    const Validation c = firmware::initializeForFr3(&task::applyParams<7>, robot, task::demonstration,
                                                    task::placement(), params, model, state);
    if (!c.ok()) throw std::runtime_error(std::string("controller: ") + c.field + ": " + c.reason);
    using Server = link::LinkServer<robots::Fr3, HostBoard>;
    static std::optional<Server> server;
    if (unauthenticated) {
      server.emplace(model, state);
    } else {
      protocol::ProvisionedKey key = protocol::kTestKey;
      if (!key_file.empty()) {
        const host::KeyFileResult k = host::readKeyFile(key_file);
        if (!k.ok) throw std::runtime_error(k.error);
        key = k.key;
      }
      server.emplace(model, state, key);
    }
    server->configure(config);

    g_socket = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_in here{};
    here.sin_family = AF_INET;
    here.sin_addr.s_addr = htonl(a.ip);
    here.sin_port = htons(a.port);
    if (g_socket < 0 || bind(g_socket, reinterpret_cast<const sockaddr*>(&here), sizeof here) != 0)
      throw std::runtime_error("cannot listen on " + bind_address + ": " + std::strerror(errno));
    std::signal(SIGTERM, [](int) { g_stop = 1; });
    std::signal(SIGINT, [](int) { g_stop = 1; });
    std::cout << "tandem-link-server: listening on " << bind_address << std::endl;
    std::uint8_t datagram[2048];
    while (g_stop == 0 && (seconds <= 0 || milliseconds() < seconds * 1000.0)) {
      if (host::waitReadable(g_socket, 0.001)) {
        sockaddr_in from{};
        socklen_t length = sizeof from;
        const ssize_t n =
            recvfrom(g_socket, datagram, sizeof datagram, 0, reinterpret_cast<sockaddr*>(&from), &length);
        if (n > 0) {
          g_sender = from;
          server->receive(datagram, static_cast<std::size_t>(n), milliseconds());
        }
      }
      server->idle(milliseconds());
    }
    close(g_socket);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "tandem-link-server: " << e.what() << "\n";
    return 2;
  }
}
