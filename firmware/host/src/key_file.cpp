#include "tandem/host/key_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "tandem/codegen/files.hpp"
#include "tandem/protocol/key_text.hpp"

namespace tandem::host {
namespace {

KeyFileResult failure(const std::string& path, const std::string& what) {
  KeyFileResult r;
  r.error = path + ": " + what;
  return r;
}

}  // namespace

KeyFileResult readKeyFile(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) return failure(path, "cannot read the key file");
  if (!S_ISREG(st.st_mode)) return failure(path, "the key file is not a regular file");
  if ((st.st_mode & (S_IRWXG | S_IRWXO)) != 0) {
    return failure(path, "the key file may be read or written by others (chmod 600 it)");
  }
  std::string text;
  if (!codegen::readFile(path, text)) return failure(path, "cannot read the key file");
  const protocol::KeyTextResult t = protocol::parseKeyText(text.data(), text.size());
  if (t.error != protocol::KeyTextError::kNone) {
    std::string what = protocol::keyTextErrorText(t.error);
    if (t.error == protocol::KeyTextError::kKeyLength || t.error == protocol::KeyTextError::kHexDigit)
      what += " " + std::to_string(t.count);
    return failure(path, t.line > 0 ? "line " + std::to_string(t.line) + ": " + what : what);
  }
  KeyFileResult r;
  r.ok = true;
  r.key = t.key;
  return r;
}

void writeKeyFile(const std::string& path, const ProvisionedKey& key) {
  static const char* const kHex = "0123456789abcdef";
  std::string text = "tandem-key " + std::to_string(key.id) + " ";
  for (const std::uint8_t b : key.key.bytes) {
    text += kHex[b >> 4];
    text += kHex[b & 15];
  }
  text += "\n";
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) throw std::runtime_error(path + ": cannot create the key file: " + std::strerror(errno));
  const bool written = write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  const bool closed = close(fd) == 0;
  if (!written || !closed) {
    unlink(path.c_str());
    throw std::runtime_error(path + ": cannot write the key file");
  }
}

}  // namespace tandem::host
