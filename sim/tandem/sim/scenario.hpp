// A simulation scenario (YAML, sim/scenarios/*.yaml; every key in sim/README.md): the task,
// the duration, the plant, the sensors, the world (button, table, obstacles), the human's
// actions, and which metrics to compute. readScenario validates everything; an error names
// the file, the line and the key.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "tandem/plants/simbody_arm.hpp"
#include "tandem/sim/world/button.hpp"
#include "tandem/sim/world/human.hpp"
#include "tandem/sim/world/sphere_obstacle.hpp"
#include "tandem/sim/world/table.hpp"

namespace tandem::sim {

class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct WristSensorSpec {
  Vec6 bias = Vec6::Zero(), stddev = Vec6::Zero();
  double cutoff_hz = 0.0;
};

struct JointTorqueSpec {
  double stddev = 0.0;          // Nm, on every joint
  double observer_gain = 50.0;  // 1/s
  double cutoff_hz = 0.0;       // of the estimated wrench
};

enum class MetricsKind { kNone, kButton, kObstacle, kPolish, kTeaching };

struct Scenario {
  std::string name;
  std::string task;  // task file (resolved against the scenario's folder)
  // A teaching scenario (resolved likewise) that records the task's demonstration: it runs
  // first, and the task is reproduced on what it recorded (at its own start and goal).
  std::string teaching;
  double duration = 10.0;     // s
  Eigen::VectorXd initial_q;  // default: the null-space posture
  plants::ArmOptions plant;
  WristSensorSpec wrist;
  JointTorqueSpec joint_torque;
  unsigned seed = 1;
  std::optional<Button> button;
  std::optional<Table> table;
  std::vector<SphereObstacle> obstacles;
  std::vector<HumanAction> human;
  MetricsKind metrics = MetricsKind::kNone;
  // Path-comparison run (obstacle metrics): the same scenario without obstacles.
  bool compare_unobstructed = false;
  // Kinesthetic teaching: the arm in guiding mode (gravity compensated by the interface, a
  // light joint damping, no controller) while the human guides it; the run is recorded as
  // a demonstration (model/ format) while a human acts, every `record_period`.
  // The rotations may be locked, as a Franka's guiding mode can lock roll, pitch and yaw
  // (libfranka's setGuidingMode): the interface then holds the flange's orientation at the
  // start with a rotational spring and damper (the demonstrator guides the position only).
  bool guiding = false;
  double guiding_damping = 1.0;             // Nm s/rad
  double guiding_rotation_stiffness = 0.0;  // Nm/rad; 0: the rotations are free
  double guiding_rotation_damping = 0.0;    // Nm s/rad
  std::string record_file;                  // in the output folder; empty: no recording
  double record_period = 0.005;             // s
};

Scenario readScenario(const std::string& path);
Scenario parseScenario(const std::string& text, const std::string& path);

}  // namespace tandem::sim
