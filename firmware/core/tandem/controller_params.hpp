// All constant parameters of the controller, validated once before the first tick.
#pragma once

#include <type_traits>

#include "tandem/authority_arbitrator.hpp"
#include "tandem/energy_tank.hpp"
#include "tandem/impedance_controller.hpp"
#include "tandem/motion_generator.hpp"
#include "tandem/reference_integrator.hpp"
#include "tandem/robot_model.hpp"
#include "tandem/validation.hpp"

namespace tandem {

// Null-space posture: tau_null = K_n (q_n - q) - D_n qdot, projected (dynamically consistent).
template <int N>
struct NullSpaceParams {
  JointVector<N> stiffness = JointVector<N>::Constant(5.0);  // (Nm/rad), >= 0
  JointVector<N> damping = JointVector<N>::Constant(1.0);    // (Nm s/rad), >= 0
  JointVector<N> posture = JointVector<N>::Zero();           // q_n (rad)
};

// Admitted ranges of the measurement; outside them the tick takes the safe state.
struct InputLimits {
  double joint_margin = 0.05;    // beyond the joint limits (rad or m), >= 0
  double velocity_factor = 1.5;  // |qdot| <= factor * qdot_max, > 0
  double wrench_max = 500.0;     // |each wrench component| (N, Nm), > 0
  double position_max = 10.0;    // |obstacle centre, start, goal component| (m), > 0
  int recovery_ticks = 10;       // valid ticks needed to leave the safe state, >= 1
};

template <int N>
struct ControllerParams {
  double dt = 0.001;  // tick period (s), in (0, 0.1]
  MotionParams motion;
  ArbitratorParams arbitrator;
  ImpedanceParams impedance;
  TankParams tank;
  ReferenceParams reference;
  NullSpaceParams<N> null_space;
  InputLimits input;
  double task_regularization = 1e-9;  // added to J M^-1 J^T before inversion, >= 0
  bool gravity_in_command = true;     // false where the robot adds gravity itself (Franka)
};

// The sections of a task file, each a parameter struct with its table: `P::visit(params,
// key)` calls key(name, field) for each task key in order (Self: P or const P). The task
// reader and the emitter (codegen), the test of model/README.md and the suite's draw check
// (tandem-verify --draws) walk them. For ControllerParams and codegen's TaskParams, which
// have these members.
template <class Params, class Visitor>
void visitTaskSections(Params& p, Visitor&& section) {
  section("motion", p.motion);
  section("arbitrator", p.arbitrator);
  section("impedance", p.impedance);
  section("tank", p.tank);
  section("reference", p.reference);
}

// Every task key's field, flattened: key(section, name, field) for each key of each section
// in order (the task key is "<section>.<name>"). For the host's walkers of the tables.
template <class Params, class Visitor>
void visitTaskKeys(Params& p, Visitor&& key) {
  visitTaskSections(p, [&key](const char* section, auto& params) {
    std::decay_t<decltype(params)>::visit(params,
                                          [&](const char* name, auto& field) { key(section, name, field); });
  });
}

Validation validate(const MotionParams& p);
Validation validate(const InputLimits& p);
Validation validateCommon(double dt, double task_regularization);

template <int N>
Validation validate(const ControllerParams<N>& p) {
  Validation c = validateCommon(p.dt, p.task_regularization);
  if (c.ok()) c = validate(p.motion);
  if (c.ok()) c = validate(p.arbitrator);
  if (c.ok()) c = validate(p.impedance);
  if (c.ok()) c = validate(p.tank);
  if (c.ok()) c = validate(p.reference);
  if (c.ok()) c = validate(p.input);
  if (!c.ok()) return c;
  const auto& n = p.null_space;
  if (!n.stiffness.allFinite() || !(n.stiffness.array() >= 0.0).all()) {
    return fail("null_space.stiffness", "must be finite and >= 0");
  }
  if (!n.damping.allFinite() || !(n.damping.array() >= 0.0).all()) {
    return fail("null_space.damping", "must be finite and >= 0");
  }
  if (!n.posture.allFinite()) return fail("null_space.posture", "must be finite");
  return Validation{};
}

}  // namespace tandem
