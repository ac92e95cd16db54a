// A task as Python holds it: the task file read, and what Python changed since.
#pragma once

#include <string>
#include <vector>

#include "tandem/codegen/task_file.hpp"

namespace tandem::python {

struct Task {
  codegen::TaskDescription description;
  std::vector<std::string> changed;  // the keys set from Python (and "placement"), in order
};

}  // namespace tandem::python
