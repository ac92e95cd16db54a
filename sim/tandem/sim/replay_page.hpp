// The run's replay page (sim/replay): the page's template, bundled at build time from
// sim/replay/src and its npm libraries, with the run's data embedded as JSON, so that the
// page opens from the file system and fetches nothing.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "tandem/sim/scenario.hpp"
#include "tandem/sim/simulation.hpp"

namespace tandem::sim {

// What the page shows of a run: the URDF (`urdf_file`'s text, as the simulator reads it),
// the scenario's world, the placed demonstration, and every `stride`-th tick (the
// trajectory.csv rows): joint angles, flange, reference, forces, alpha_h, psi, status.
nlohmann::json replayData(const Scenario& sc, const TaskSetup& task, const RunResult& run,
                          const std::string& controller, const std::string& urdf_file, std::size_t stride);

// The page: the template (TANDEM_REPLAY_TEMPLATE, built by sim/replay/build.mjs) with the data
// where it says <!--TANDEM_RUN-->; throws naming the template if it is missing or malformed.
std::string replayPage(const std::string& template_path, const nlohmann::json& data);

}  // namespace tandem::sim
