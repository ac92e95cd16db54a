#include "tandem/codegen/files.hpp"

#include <fstream>
#include <sstream>

namespace tandem::codegen {

bool readFile(const std::string& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) return false;
  text = s.str();
  return true;
}

std::string pathBeside(const std::string& beside, const std::string& path) {
  if (!path.empty() && path[0] == '/') return path;
  const auto slash = beside.find_last_of('/');
  return (slash == std::string::npos ? std::string(".") : beside.substr(0, slash)) + "/" + path;
}

}  // namespace tandem::codegen
