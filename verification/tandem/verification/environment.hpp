// What acts on the plant from outside: a human's wrench profile on the arm and a stiff
// surface the tool may touch. Deterministic functions of time and state (the integrator
// evaluates them between samples), built from a run's seed.
#pragma once

#include <vector>

#include "tandem/types.hpp"

namespace tandem::verification {

// A wrench that rises over `rise`, holds, and falls over `rise` (a smooth push), or with
// rise = 0 a rectangular pulse or step (duration huge).
struct WrenchEvent {
  double start = 0.0;     // s
  double duration = 0.0;  // s, the hold
  double rise = 0.0;      // s
  Vec6 wrench = Vec6::Zero();
};

// Band-limited noise: a sum of sines per component (smooth, so the integrator sees it).
struct WrenchNoise {
  Vec6 amplitude = Vec6::Zero();
  double frequency[4] = {3.0, 11.0, 29.0, 71.0};  // Hz
  double phase[4][6] = {};
};

// A horizontal surface below the tool: spring-damper normal force while penetrating (never
// pulling), viscous and (smoothed) Coulomb tangential friction. Passive.
struct Surface {
  bool present = false;
  double height = 0.0;              // m, world z
  double stiffness = 1e4;           // N/m
  double damping = 20.0;            // N s/m
  double friction = 5.0;            // N s/m, tangential
  double coulomb = 0.0;             // mu: mu N tanh(|v_t| / coulomb_velocity) against the tangential velocity
  double coulomb_velocity = 0.005;  // m/s
};

struct EnvironmentWrench {
  Vec6 human = Vec6::Zero();    // on the arm (the wrist sensor does not see it)
  Vec6 contact = Vec6::Zero();  // on the tool (the wrist sensor sees it)
};

struct Environment {
  std::vector<WrenchEvent> human_events;
  WrenchNoise human_noise;
  Surface surface;

  // Wrenches on the robot at the flange ([force; torque], world), at time t.
  EnvironmentWrench evaluate(double t, const Vec3& flange, const Vec6& flange_twist) const;
};

}  // namespace tandem::verification
