// libFuzzer target: the task file parser must reject bad input with an error, never crash.
// The task's demonstration is read relative to TANDEM_FUZZ_CORPUS (demonstration.csv there).
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "tandem_codegen/task_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const tandem::codegen::TaskModel task =
        tandem::codegen::parseTaskFile(text, std::string(TANDEM_FUZZ_CORPUS) + "/task.yaml");
    (void)tandem::codegen::taskPlacement(task);
  } catch (const std::exception&) {
  }
  return 0;
}
