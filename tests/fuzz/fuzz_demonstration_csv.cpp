// libFuzzer target: the demonstration CSV parser must reject bad input with an error,
// never crash. The tables are built under floating-point traps (fp_traps.hpp): what the
// parser accepts must not make them compute a NaN or an infinity. (Parsing itself runs
// without: strtod raises overflow on "1e999", which the parser then rejects.)
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "fp_traps.hpp"
#include "tandem/codegen/demonstration_csv.hpp"
#include "tandem/codegen/task_tables.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    tandem::codegen::DemonstrationRecording r = tandem::codegen::readDemonstrationCsv(in, "fuzz.csv");
    tandem::fuzz::trapFloatingPointFaults();
    const tandem::codegen::TaskTables tables(std::move(r), false);  // and build its tables
  } catch (const std::exception&) {
  }
  tandem::fuzz::releaseFloatingPointTraps();
  return 0;
}
