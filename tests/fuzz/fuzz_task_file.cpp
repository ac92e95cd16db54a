// libFuzzer target: the task file parser must reject bad input with an error, never crash.
// The task's demonstration is read relative to TANDEM_FUZZ_CORPUS (demonstration.csv there).
// The placement is computed under floating-point traps (fp_traps.hpp): what the parser
// accepts must not make it compute a NaN or an infinity.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "fp_traps.hpp"
#include "tandem/codegen/task_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const tandem::codegen::TaskDescription task =
        tandem::codegen::parseTaskFile(text, std::string(TANDEM_FUZZ_CORPUS) + "/task.yaml");
    tandem::fuzz::trapFloatingPointFaults();
    (void)tandem::codegen::taskPlacement(task);
  } catch (const std::exception&) {
  }
  tandem::fuzz::releaseFloatingPointTraps();
  return 0;
}
