// One randomized run of the passivity campaign, drawn from its seed: controller
// parameters, plant inertias, demonstration, placement, obstacles, human and environment
// wrenches, sensor errors, sample rate and length.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tandem/controller_params.hpp"
#include "tandem/obstacle.hpp"
#include "tandem/plants/gantry.hpp"
#include "tandem/verification/environment.hpp"

namespace tandem::verification {

struct DemonstrationSource {
  std::string kind;   // "task" (a model/tasks CSV) or "lasa" (a shape file)
  std::string name;   // task folder or LASA shape
  int lasa_demo = 1;  // 1-based
  bool closed = false;
  double lasa_scale = 0.004;         // m per dataset unit
  Vec3 wrench_force = Vec3::Zero();  // LASA: a constant exerted force (N)
};

struct MovingObstacle {
  Obstacle obstacle;  // centre at t = 0
  Vec3 velocity = Vec3::Zero();
  double detected_at = 0.0;  // s
};

struct RunConfig {
  std::uint64_t seed = 0;
  double dt = 0.001;
  double duration = 2.0;
  ControllerParams<6> params;
  plants::GantryInertias inertias;
  Environment environment;
  DemonstrationSource demonstration;
  // Placement: open demonstrations go from x_start to x_goal (eqs 2-3); the goal may move.
  Vec3 start_offset = Vec3::Zero();  // from the demonstration's own start (m)
  Vec3 goal_offset = Vec3::Zero();
  Vec3 goal_motion = Vec3::Zero();         // amplitude of a sinusoidal goal motion (m)
  double goal_frequency = 0.0;             // Hz
  Vec3 closed_translation = Vec3::Zero();  // closed demonstrations: a shift of the loop (m)
  std::vector<MovingObstacle> obstacles;
  // Initial state relative to the demonstration's first sample.
  Vec3 initial_offset = Vec3::Zero();    // m
  Vec3 initial_rotation = Vec3::Zero();  // rotation vector (rad)
  Vec6 initial_twist = Vec6::Zero();
  // Sensors: bias and white noise (per sample) on w_s and w_est.
  Vec6 sensor_bias = Vec6::Zero();
  double sensor_noise = 0.0;  // N, Nm (standard deviation)
};

// The run's seed from the campaign's seed and the run's index (splitmix64).
std::uint64_t runSeed(std::uint64_t campaign_seed, std::uint64_t index);

// What a campaign draws. kDepleting: the standard draw, then the tank starts within
// 0.1 mJ-0.1 J of psi_low, the arm 2-6 cm off its reference, a human push comes in the
// first second and the reference is not pulled onto the arm (K(t) rises on the stretched
// spring when the hand lets go): the non-passive terms must be refused (zeta = 0) in most runs, which the
// standard draw exercises in few.
// kPolishing: the standard draw, then a closed demonstration followed on a surface with
// Coulomb and viscous friction and contact damping, the tool starting on it, and a tank that
// starts with a budget of 10 mJ-0.5 J above psi_low: the run's losses exceed it in most
// runs, so the tank must refuse (low impedance), and a controller whose tank does not pay
// the physical port (or no tank) is caught.
enum class Sweep { kStandard, kDepleting, kPolishing };

// Draws a run. `lasa_shapes` may be empty (then only the project's task demonstrations).
RunConfig drawRun(std::uint64_t seed, const std::vector<std::string>& lasa_shapes,
                  Sweep sweep = Sweep::kStandard);

// A one-line summary of what was drawn (for the JSON record and the report).
std::string describe(const RunConfig& c);

}  // namespace tandem::verification
