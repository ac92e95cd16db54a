// The tank's account of a run (core controller only): the energy into the tank by term
// (the core's ControllerState::tank_flows, tank_flows.hpp), summed over the run, beside the
// energy the arm lost to its joints' friction and to the tool's contacts.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "tandem/sim/simulation.hpp"

namespace tandem::sim {

// {} when the run has no tank flows (the firmware controller).
nlohmann::json tankAccount(const RunResult& run);
// t, psi, the cumulative energy of each term and the losses, every 10 ms.
std::string tankAccountCsv(const RunResult& run);

}  // namespace tandem::sim
