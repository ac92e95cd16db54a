// A demonstration recording as a dict of numpy arrays (tandem.read_demonstration's form).
#pragma once

#include "bindings.hpp"
#include "tandem/codegen/demonstration_csv.hpp"

namespace tandem::python {

py::dict recordingDict(const codegen::DemonstrationRecording& r);

}  // namespace tandem::python
