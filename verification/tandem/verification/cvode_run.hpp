// The campaign's runs on the CVODE task-space plant (cvode_plant.hpp).
#pragma once

#include "tandem/verification/campaign_run.hpp"
#include "tandem/verification/demonstration_library.hpp"
#include "tandem/verification/run_config.hpp"

namespace tandem::verification {

RunResult runOnCvode(const RunConfig& config, const RunOptions& options, DemonstrationLibrary& library);

}  // namespace tandem::verification
