// The figures of a run, by scenario kind, as JSON (nlohmann::json): what the issue and the
// paper measure, each with its definition in sim/README.md and the paper's real-robot
// figure beside it where the paper gives one.
#pragma once

#include <nlohmann/json.hpp>

#include "tandem/sim/simulation.hpp"

namespace tandem::sim {

// The demonstration placed in the world (the controller's initial placement).
std::vector<Vec3> placedDemonstration(const TaskSetup& task);

nlohmann::json buttonMetrics(const Scenario& sc, const RunResult& run);
// `unobstructed`: the same scenario without obstacles (for the path-length ratio).
nlohmann::json obstacleMetrics(const TaskSetup& task, const RunResult& run, const RunResult* unobstructed);
nlohmann::json polishMetrics(const TaskSetup& task, const RunResult& run);
// Kinesthetic teaching: the largest force the wrist sensor measured (exerted by the robot),
// and how far the flange ended from the hand's last waypoint.
nlohmann::json teachingMetrics(const Scenario& sc, const RunResult& run);

// The largest difference between two runs' commands (tick by tick) and flange positions.
nlohmann::json agreement(const RunResult& a, const RunResult& b);

}  // namespace tandem::sim
