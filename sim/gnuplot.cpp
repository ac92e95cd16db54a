#include "tandem/sim/gnuplot.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <stdexcept>

#include "tandem/codegen/output.hpp"

extern char** environ;

namespace tandem::sim {

GnuplotCall& GnuplotCall::text(const std::string& name, const std::string& value) {
  std::string quoted;  // gnuplot's single-quoted string: a quote is written twice
  for (char c : value) quoted += c == '\'' ? std::string("''") : std::string(1, c);
  assignments_.push_back(name + "='" + quoted + "'");
  return *this;
}

GnuplotCall& GnuplotCall::number(const std::string& name, double value) {
  assignments_.push_back(name + "=" + codegen::cppDouble(value));
  return *this;
}

void GnuplotCall::run() const {
  std::string program;
  for (const std::string& a : assignments_) program += (program.empty() ? "" : "; ") + a;
  std::string gnuplot = "gnuplot", e = "-e", script = script_;
  char* argv[] = {gnuplot.data(), e.data(), program.data(), script.data(), nullptr};
  pid_t pid = 0;
  if (posix_spawnp(&pid, "gnuplot", nullptr, nullptr, argv, environ) != 0) {
    throw std::runtime_error(script_ + ": gnuplot could not be started");
  }
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error(script_ + ": gnuplot failed (gnuplot -e \"" + program + "\" " + script_ + ")");
  }
}

}  // namespace tandem::sim
