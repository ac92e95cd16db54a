#include "tandem/host/qemu_board.hpp"

#include <fcntl.h>
#include <poll.h>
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
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace tandem::host {
namespace {

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

QemuBoard::QemuBoard(const QemuOptions& options) {
  if (access(options.image.c_str(), R_OK) != 0) {
    throw std::runtime_error("firmware image '" + options.image +
                             "' not found (build the firmware preset first)");
  }
  char pattern[] = "/tmp/tandem-qemu-XXXXXX";
  if (mkdtemp(pattern) == nullptr) throw std::runtime_error("cannot create a directory in /tmp");
  directory_ = pattern;
  const std::string socket_path = directory_ + "/link.sock";
  std::string semihosting = "enable=on,target=native,chardev=semi,arg=tandem";
  for (const std::string& s : options.settings) semihosting += ",arg=" + s;
  std::vector<std::string> args = {options.qemu,
                                   "-M",
                                   "mps2-an500",
                                   "-display",
                                   "none",
                                   "-monitor",
                                   "none",
                                   "-chardev",
                                   "file,id=semi,path=" + directory_ + "/console.log",
                                   "-semihosting-config",
                                   semihosting,
                                   "-chardev",
                                   "socket,id=link,path=" + socket_path + ",server=on,wait=on",
                                   "-serial",
                                   "chardev:link",
                                   "-kernel",
                                   options.image};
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
    throw std::runtime_error("cannot start '" + options.qemu + "': " + std::strerror(rc));
  }

  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(options.connect_timeout_s);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::snprintf(address.sun_path, sizeof address.sun_path, "%s", socket_path.c_str());
  for (;;) {
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      throw std::runtime_error("QEMU exited before the link connected: " + readText(log));
    }
    socket_ = socket(AF_UNIX, SOCK_STREAM, 0);
    if (connect(socket_, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0) break;
    close(socket_);
    socket_ = -1;
    if (std::chrono::steady_clock::now() > deadline) {
      stop();
      throw std::runtime_error("QEMU's serial socket did not accept a connection within the timeout");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

QemuBoard::~QemuBoard() {
  stop();
  for (const char* name : {"/link.sock", "/console.log", "/qemu.log"})
    std::remove((directory_ + name).c_str());
  rmdir(directory_.c_str());
}

void QemuBoard::write(const std::uint8_t* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = send(socket_, data, size, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      throw std::runtime_error("the link to QEMU is closed (" + std::string(std::strerror(errno)) + ")");
    data += n;
    size -= static_cast<std::size_t>(n);
  }
}

std::size_t QemuBoard::read(std::uint8_t* data, std::size_t capacity, double timeout_s) {
  pollfd p{socket_, POLLIN, 0};
  const int ready = poll(&p, 1, static_cast<int>(timeout_s * 1000.0));
  if (ready <= 0) return 0;
  const ssize_t n = recv(socket_, data, capacity, 0);
  if (n <= 0) throw std::runtime_error("the link to QEMU closed; console: " + console());
  return static_cast<std::size_t>(n);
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
