// The campaign's runs on the CVODE task-space plant (cvode_plant.hpp).
#pragma once

#include "campaign_run.hpp"
#include "demonstration_library.hpp"
#include "run_config.hpp"

namespace tandem::verification {

RunResult runOnCvode(const RunConfig& config, const RunOptions& options, DemonstrationLibrary& library);

}  // namespace tandem::verification
