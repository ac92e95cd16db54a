// One run of a scenario: the Simbody arm, the robot interface, the sensors, the world and
// the human, closed at the control rate (1 kHz, zero-order hold) with a controller.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "tandem/sim/controllers.hpp"
#include "tandem/sim/scenario.hpp"

namespace tandem::sim {

// What happened on one tick (world frame; forces exerted by the robot on its environment,
// as the controller's convention; N, m, s).
struct TickRecord {
  double t = 0.0;
  JointVector<7> q = JointVector<7>::Zero();  // the arm's joints (rad)
  Vec3 x = Vec3::Zero(), xdot = Vec3::Zero(), x_ref = Vec3::Zero();
  Quat orientation = Quat::Identity();  // of the flange
  Vec6 w_s = Vec6::Zero();              // the wrist sensor's reading
  Vec3 f_ref = Vec3::Zero(), f_s = Vec3::Zero(), f_est = Vec3::Zero();
  Vec3 f_human = Vec3::Zero();  // the human's force on the arm (sum of actions)
  double alpha_h = 0.0, psi = 0.0;
  std::uint32_t status = 0;
  std::int32_t i_min = -1;
  double button_travel = 0.0, button_force = 0.0;  // the button's force on the tool (N, up)
  double obstacle_clearance = 1e9;                 // to the nearest detected sphere surface (m)
  bool human_active = false;
  Command<7> command;
  bool has_tank_flows = false;        // the controller exposes them (core)
  TankFlows tank_flows;               // W into the tank, by term, this tick
  double joint_friction_power = 0.0;  // W dissipated by the joints' friction
  double tool_contact_power = 0.0;    // W the tool's contacts (table, button) take from the arm
};

struct RunResult {
  std::vector<TickRecord> ticks;
  double wall_seconds = 0.0;
  double realTimeFactor() const;  // simulated time / wall time
  int rate_limited = 0, effort_limited = 0;
};

// Called every simulated second and at the end: the run's label, the time simulated and the
// run's duration (s).
using ProgressCallback = std::function<void(const std::string& label, double simulated_s, double duration_s)>;

struct RunOptions {
  double duration = -1.0;  // <= 0: the scenario's
  bool without_obstacles = false;
  bool progress = true;          // a progress line on stderr
  ProgressCallback on_progress;  // and/or this
  std::string label = "tandem-sim";
};

// The robot description the simulated arm is built from (and the replay page draws).
inline std::string robotDescriptionFile() {
  return std::string(TANDEM_SOURCE_DIR) + "/model/robots/fr3.urdf";
}

RunResult runScenario(const Scenario& sc, const TaskSetup& task, Controller& controller, const RunOptions& o);

}  // namespace tandem::sim
