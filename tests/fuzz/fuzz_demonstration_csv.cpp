// libFuzzer target: the demonstration CSV parser must reject bad input with an error,
// never crash.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "tandem_codegen/demonstration_csv.hpp"
#include "tandem_codegen/task_tables.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    tandem::codegen::DemonstrationRecording r = tandem::codegen::readDemonstrationCsv(in, "fuzz.csv");
    const tandem::codegen::TaskTables tables(std::move(r), false);  // and build its tables
  } catch (const std::exception&) {
  }
  return 0;
}
