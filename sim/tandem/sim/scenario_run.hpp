// One scenario run as tandem-sim makes it (and the Python module's tandem.sim.run): the
// scenario read, its teaching run first where it has one, the controller chosen, the run,
// its metrics, and the outputs written to a folder: trajectory.csv, demonstration.csv,
// tank.csv, summary.json, replay.html and the figures.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "tandem/sim/simulation.hpp"

namespace tandem::sim {

constexpr std::size_t kTrajectoryStride = 10;  // ticks per trajectory.csv row (10 ms)

// trajectory.csv's columns: a tick record's values by name, in order.
template <class Column>
void trajectoryColumns(const TickRecord& r, Column&& column) {
  const auto vector = [&](const char* x, const char* y, const char* z, const Vec3& v) {
    column(x, v.x());
    column(y, v.y());
    column(z, v.z());
  };
  column("t", r.t);
  vector("x", "y", "z", r.x);
  vector("x_ref", "y_ref", "z_ref", r.x_ref);
  vector("f_ref_x", "f_ref_y", "f_ref_z", r.f_ref);
  vector("f_s_x", "f_s_y", "f_s_z", r.f_s);
  vector("f_est_x", "f_est_y", "f_est_z", r.f_est);
  column("f_ref", r.f_ref.norm());
  column("f_s", r.f_s.norm());
  column("f_est", r.f_est.norm());
  column("f_human", r.f_human.norm());
  column("alpha_h", r.alpha_h);
  column("psi", r.psi);
  column("status", r.status);
  column("i_min", r.i_min);
  column("button_force", r.button_force);
  column("button_travel", r.button_travel);
  column("obstacle_clearance", std::min(r.obstacle_clearance, 1.0));
  column("speed", r.xdot.norm());
}

// What a run is asked for (tandem-sim's command line).
struct RunRequest {
  std::string scenario_file, controller = "core", image = "build/firmware/firmware/tandem-firmware.elf";
  std::string link_faults, task_file, demonstration;
  std::uint32_t watchdog_ms = 200;
  double seconds = -1.0;
  bool no_figures = false;
  bool real_time = false;
  // A task already read, instead of the scenario's task file (its teaching is not run).
  std::shared_ptr<const codegen::TaskDescription> task;
  bool quiet = false;  // nothing on stdout or stderr (the progress goes to `progress` if set)
  ProgressCallback progress;
};

struct ScenarioOutcome {
  nlohmann::json summary;  // summary.json
  RunResult run;           // every tick of the run the summary describes
};

// Runs the scenario, writes its outputs to `out` and returns them. A scenario that is
// reproduced from a teaching (`teaching:`) runs the teaching first (to out/teaching) and
// reproduces the task on what it recorded, unless `task_file` names a task file to use as
// it is. Throws std::runtime_error (ScenarioError, TaskFileError) naming the file on bad input.
ScenarioOutcome simulate(const RunRequest& q, const std::string& out);

}  // namespace tandem::sim
