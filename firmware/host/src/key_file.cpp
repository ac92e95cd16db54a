#include "tandem/host/key_file.hpp"

#include <sys/stat.h>

#include <cctype>
#include <fstream>
#include <sstream>

namespace tandem::host {
namespace {

KeyFileResult failure(const std::string& path, const std::string& what) {
  KeyFileResult r;
  r.error = path + ": " + what;
  return r;
}

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  const char lower = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower >= 'a' && lower <= 'f') return lower - 'a' + 10;
  return -1;
}

}  // namespace

KeyFileResult readKeyFile(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) return failure(path, "cannot read the key file");
  if (!S_ISREG(st.st_mode)) return failure(path, "the key file is not a regular file");
  if ((st.st_mode & (S_IRWXG | S_IRWXO)) != 0) {
    return failure(path, "the key file may be read or written by others (chmod 600 it)");
  }
  std::ifstream in(path);
  if (!in) return failure(path, "cannot read the key file");
  std::string line;
  int number = 0;
  bool found = false;
  KeyFileResult r;
  while (std::getline(in, line)) {
    ++number;
    const std::string where = "line " + std::to_string(number) + ": ";
    std::istringstream fields(line);
    std::string word, id, hex, rest;
    if (!(fields >> word) || word[0] == '#') continue;
    if (found) return failure(path, where + "a second key (one key per file)");
    if (word != "tandem-key" || !(fields >> id >> hex) || (fields >> rest)) {
      return failure(path, where + "expected `tandem-key <id> <32 hex digits>`");
    }
    int id_value = 0;
    for (const char c : id) {
      if (!std::isdigit(static_cast<unsigned char>(c)) || id_value > 255) {
        return failure(path, where + "key id: expected 1 .. 255");
      }
      id_value = 10 * id_value + (c - '0');
    }
    if (id_value < 1 || id_value > 255) return failure(path, where + "key id: expected 1 .. 255");
    if (hex.size() != 32)
      return failure(path, where + "key: expected 32 hex digits, got " + std::to_string(hex.size()));
    for (int i = 0; i < 16; ++i) {
      const int high = hexDigit(hex[2 * i]), low = hexDigit(hex[2 * i + 1]);
      if (high < 0 || low < 0)
        return failure(path, where + "key: not a hex digit at " + std::to_string(2 * i + (high < 0 ? 1 : 2)));
      r.key.key.bytes[i] = static_cast<std::uint8_t>(16 * high + low);
    }
    r.key.id = static_cast<std::uint8_t>(id_value);
    found = true;
  }
  if (!found) return failure(path, "no `tandem-key` line");
  r.ok = true;
  return r;
}

}  // namespace tandem::host
