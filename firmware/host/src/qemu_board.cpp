#include "tandem/host/qemu_board.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "tandem/app/link_settings.hpp"
#include "tandem/codegen/files.hpp"
#include "tandem/host/key_file.hpp"
#include "tandem/net/internet_checksum.hpp"
#include "tandem/protocol/test_key.hpp"
#include "wait_readable.hpp"

extern char** environ;

namespace tandem::host {
namespace {

std::string readText(const std::string& path) {  // empty if it cannot be read
  std::string text;
  codegen::readFile(path, text);
  return text;
}

net::EndpointConfig hostEndpoint() {
  net::EndpointConfig c;
  c.local.mac = net::MacAddress{{0x02, 0x54, 0x4E, 0x44, 0x4D, 0x01}};
  c.local.ip = kHostIp;
  c.local.port = kHostPort;
  c.peer_ip = kBoardIp;
  c.peer_port = kBoardPort;
  return c;
}

sockaddr_un unixAddress(const std::string& path) {
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  std::snprintf(a.sun_path, sizeof a.sun_path, "%s", path.c_str());
  return a;
}

// Refuses a setting out of its range (link_settings.hpp) or one that QemuOptions sets itself.
void checkSetting(const std::string& setting) {
  const std::size_t eq = setting.find('=');
  if (eq == std::string::npos)
    throw std::runtime_error("image setting '" + setting + "': expected key=value");
  const std::string key = setting.substr(0, eq), value = setting.substr(eq + 1);
  if (key == "key_file" || key == "auth")
    throw std::runtime_error("image setting '" + setting + "': set QemuOptions::key_file or ::authenticated");
  if (value.find_first_of(", ") != std::string::npos)
    throw std::runtime_error("image setting '" + setting + "': a value has no comma or space");
  if (const link::SettingRange* r = link::settingRange(key.data(), key.size())) {
    std::uint32_t v = 0;
    if (!link::parseSetting(value.c_str(), *r, v))
      throw std::runtime_error("image setting " + key + "=" + value + ": out of range " + r->range);
  }
}

using Clock = std::chrono::steady_clock;
double secondsLeft(Clock::time_point deadline) {
  return std::chrono::duration<double>(deadline - Clock::now()).count();
}
Clock::time_point after(double seconds) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

}  // namespace

QemuBoard::QemuBoard(const QemuOptions& options) : endpoint_(hostEndpoint()) {
  if (access(options.image.c_str(), R_OK) != 0) {
    throw std::runtime_error("firmware image '" + options.image +
                             "' not found (build the firmware preset first: toolchain/firmware.sh)");
  }
  for (const std::string& setting : options.settings) checkSetting(setting);
  std::string key_file = options.key_file;
  if (options.authenticated && !key_file.empty()) {
    const KeyFileResult k = readKeyFile(key_file);
    if (!k.ok) throw std::runtime_error(k.error);
    if (key_file.find_first_of(", ") != std::string::npos)
      throw std::runtime_error(key_file + ": a key file's path for QEMU has no comma or space");
    key_ = k.key;
  }
  char pattern[] = "/tmp/tandem-qemu-XXXXXX";
  if (mkdtemp(pattern) == nullptr) throw std::runtime_error("cannot create a directory in /tmp");
  directory_ = pattern;
  const std::string host_path = directory_ + "/host.sock", board_path = directory_ + "/board.sock";
  socket_ = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  const sockaddr_un host_address = unixAddress(host_path);
  if (socket_ < 0 ||
      bind(socket_, reinterpret_cast<const sockaddr*>(&host_address), sizeof host_address) != 0)
    throw std::runtime_error("cannot bind the host's end of QEMU's socket " + host_path + ": " +
                             std::strerror(errno));

  if (options.authenticated && key_file.empty()) {
    key_file = directory_ + "/link.key";  // the folder is the user's alone (mkdtemp: 0700)
    writeKeyFile(key_file, protocol::kTestKey);
    key_ = protocol::kTestKey;
  }
  std::string semihosting = "enable=on,target=native,chardev=semi,arg=tandem";
  for (const std::string& s : options.settings) semihosting += ",arg=" + s;
  semihosting += options.authenticated ? ",arg=key_file=" + key_file : std::string(",arg=auth=off");
  std::vector<std::string> args = {
      options.qemu,
      "-M",
      "mps2-an500",
      "-display",
      "none",
      "-monitor",
      "none",
      "-serial",
      "none",
      "-chardev",
      "file,id=semi,path=" + directory_ + "/console.log",
      "-semihosting-config",
      semihosting,
      "-netdev",
      "dgram,id=n0,local.type=unix,local.path=" + board_path + ",remote.type=unix,remote.path=" + host_path,
      "-net",
      "nic,model=lan9118,netdev=n0",
      "-kernel",
      options.image};
  if (!options.pcap.empty()) {
    args.push_back("-object");
    args.push_back("filter-dump,id=dump,netdev=n0,file=" + options.pcap);
  }
  if (options.count_instructions) {
    args.push_back("-icount");
    args.push_back("shift=7,align=off,sleep=on");
  }
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string log = directory_ + "/qemu.log";
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  const int rc = posix_spawnp(&pid_, options.qemu.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    pid_ = -1;
    throw std::runtime_error("cannot start '" + options.qemu +
                             "' (install qemu-system-arm): " + std::strerror(rc));
  }

  // The image prints "tandem: ready" once its controller and NIC are set up.
  const auto deadline = after(options.start_timeout_s);
  for (;;) {
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      throw std::runtime_error("QEMU exited before the image was ready: " + readText(log) + console());
    }
    if (console().find("tandem: ready") != std::string::npos) break;
    if (secondsLeft(deadline) < 0) {
      stop();
      throw std::runtime_error("the image did not report ready within the timeout; console: " + console());
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const sockaddr_un board_address = unixAddress(board_path);
  if (connect(socket_, reinterpret_cast<const sockaddr*>(&board_address), sizeof board_address) != 0) {
    stop();
    throw std::runtime_error("QEMU's end of the network socket " + board_path +
                             " is missing: " + std::strerror(errno));
  }
  resolve(secondsLeft(deadline));
}

void QemuBoard::resolve(double timeout_s) {
  const auto deadline = after(timeout_s);
  std::uint8_t frame[net::kMaxFrame];
  while (secondsLeft(deadline) > 0) {
    const std::size_t n = endpoint_.arpRequest(kBoardIp, frame, sizeof frame);
    sendFrame(frame, n);
    const auto retry = Clock::now() + std::chrono::milliseconds(100);
    for (std::size_t got; (got = receiveFrame(frame, sizeof frame, secondsLeft(retry))) > 0;) {
      if (endpoint_.receive(frame, got) == net::Received::kNeighbour &&
          endpoint_.neighbour().ip == kBoardIp) {
        net::Address board = endpoint_.neighbour();
        board.port = kBoardPort;
        endpoint_.setPeer(board);
        return;
      }
    }
  }
  stop();
  throw std::runtime_error(
      "the board did not answer ARP for 10.0.0.2 (is the image built with its default address?); console: " +
      console());
}

QemuBoard::~QemuBoard() {
  stop();
  for (const char* name : {"/host.sock", "/board.sock", "/console.log", "/qemu.log", "/link.key"})
    std::remove((directory_ + name).c_str());
  rmdir(directory_.c_str());
}

void QemuBoard::sendFrame(const std::uint8_t* frame, std::size_t size) {
  const auto deadline = after(kSendTimeout_s);
  for (;;) {
    if (::send(socket_, frame, size, MSG_DONTWAIT) == static_cast<ssize_t>(size)) return;
    if (errno == EINTR) continue;
    if (errno == ENOBUFS || errno == EAGAIN) {  // the socket's queue is full: QEMU is busy
      if (secondsLeft(deadline) < 0)
        throw std::runtime_error("QEMU took no frame for " + std::to_string(kSendTimeout_s) + " s; " +
                                 diagnostics());
      std::this_thread::sleep_for(std::chrono::microseconds(50));
      continue;
    }
    throw std::runtime_error("QEMU's network socket is gone (" + std::string(std::strerror(errno)) + "); " +
                             diagnostics());
  }
}

std::size_t QemuBoard::receiveFrame(std::uint8_t* frame, std::size_t capacity, double timeout_s) {
  if (!waitReadable(socket_, timeout_s)) return 0;
  const ssize_t n = recv(socket_, frame, capacity, 0);
  return n > 0 ? static_cast<std::size_t>(n) : 0;
}

void QemuBoard::send(const std::uint8_t* data, std::size_t size) {
  std::uint8_t frame[net::kMaxFrame];
  const std::size_t n = endpoint_.wrap(data, size, frame, sizeof frame);
  if (n == 0)
    throw std::runtime_error("a datagram of " + std::to_string(size) + " bytes does not fit a frame");
  sendFrame(frame, n);
}

bool QemuBoard::trySendFrame(const std::uint8_t* frame, std::size_t size) {
  for (;;) {
    if (::send(socket_, frame, size, MSG_DONTWAIT) == static_cast<ssize_t>(size)) return true;
    if (errno == EINTR) continue;
    if (errno == ENOBUFS || errno == EAGAIN) return false;
    throw std::runtime_error("QEMU's network socket is gone (" + std::string(std::strerror(errno)) + "); " +
                             diagnostics());
  }
}

bool QemuBoard::trySend(const std::uint8_t* data, std::size_t size) {
  std::uint8_t frame[net::kMaxFrame];
  const std::size_t n = endpoint_.wrap(data, size, frame, sizeof frame);
  return n > 0 && trySendFrame(frame, n);
}

bool QemuBoard::trySendFrom(std::uint16_t source_port, const std::uint8_t* data, std::size_t size) {
  net::Address from = endpoint_.local();
  from.port = source_port;
  std::uint8_t frame[net::kMaxFrame];
  const std::size_t n = net::writeUdpFrame(from, endpoint_.peer(), 1, data, size, frame, sizeof frame);
  return n > 0 && trySendFrame(frame, n);
}

bool QemuBoard::trySendEcho(std::uint16_t sequence) {
  constexpr std::size_t kData = 56;
  std::uint8_t e[net::kMaxFrame] = {};
  const net::Address& host = endpoint_.local();
  const net::Address& board = endpoint_.peer();
  net::putMac(e, board.mac);
  net::putMac(e + 6, host.mac);
  net::put16(e + 12, net::kEtherTypeIpv4);
  std::uint8_t* icmp = e + net::kEthernetHeader + net::kIpv4Header;
  icmp[0] = 8;  // echo request
  net::put16(icmp + 4, 0x7467);
  net::put16(icmp + 6, sequence);
  for (std::size_t i = 0; i < kData; ++i) icmp[8 + i] = static_cast<std::uint8_t>(i);
  net::put16(icmp + 2, net::internetChecksum(icmp, net::kIcmpHeader + kData));
  net::writeIpv4Header(e + net::kEthernetHeader, host.ip, board.ip, net::kProtocolIcmp,
                       net::kIcmpHeader + kData, sequence);
  return trySendFrame(e, net::kEthernetHeader + net::kIpv4Header + net::kIcmpHeader + kData);
}

std::size_t QemuBoard::receive(std::uint8_t* data, std::size_t capacity, double timeout_s) {
  const auto deadline = after(timeout_s);
  std::uint8_t frame[net::kMaxFrame];
  for (;;) {
    const std::size_t got = receiveFrame(frame, sizeof frame, secondsLeft(deadline));
    if (got == 0) return 0;
    if (endpoint_.receive(frame, got) != net::Received::kDatagram) continue;  // counted by the endpoint
    const std::size_t n = endpoint_.payloadSize() < capacity ? endpoint_.payloadSize() : capacity;
    std::memcpy(data, endpoint_.payload(), n);
    return n;
  }
}

std::string QemuBoard::console() const { return readText(directory_ + "/console.log"); }

int QemuBoard::stop() {
  if (socket_ >= 0) close(socket_);
  socket_ = -1;
  if (pid_ < 0) return -1;
  int status = 0;
  kill(pid_, SIGTERM);
  waitpid(pid_, &status, 0);
  pid_ = -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace tandem::host
