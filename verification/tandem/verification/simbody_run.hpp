// The campaign's runs on the simulation's Simbody Franka Research 3 (sim/plants).
#pragma once

#include "tandem/verification/campaign_run.hpp"
#include "tandem/verification/demonstration_library.hpp"

namespace tandem::verification {

RunResult runOnSimbody(const RunConfig& config, const RunOptions& options, DemonstrationLibrary& library);

}  // namespace tandem::verification
