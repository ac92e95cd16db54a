// Figures drawn by gnuplot: `gnuplot -e "name='text'; name=number" script`, run without a
// shell, so that no value (a title, a folder) can break the command line.
#pragma once

#include <string>
#include <vector>

namespace tandem::sim {

class GnuplotCall {
 public:
  explicit GnuplotCall(std::string script) : script_(std::move(script)) {}
  GnuplotCall& text(const std::string& name, const std::string& value);  // name='value'
  GnuplotCall& number(const std::string& name, double value);            // name=value, exactly
  // Runs gnuplot; throws std::runtime_error naming the script if it cannot start or fails.
  void run() const;

 private:
  std::string script_;
  std::vector<std::string> assignments_;
};

}  // namespace tandem::sim
