// Runs ticks of the installed core on the generated button_press task with a 6-joint
// Cartesian model (the identity Jacobian); prints the tank energy and exits 0 if all is well.
#include <cstdio>

#include "tandem/controller.hpp"
#include "tandem/tasks/button_press_task.hpp"

struct CartesianRobot {
  static constexpr int kJoints = 6;
  // Velocity limits are required on the physical port: the tank's reserve is sized on them.
  CartesianRobot() { limits_.qdot_max.setConstant(2.0); }
  tandem::RobotLimits<6> limits_;
  const tandem::RobotLimits<6>& limits() const { return limits_; }
  void computeTerms(const tandem::JointVector<6>& q, const tandem::JointVector<6>&,
                    tandem::RobotTerms<6>& t) const {
    t.flange.position = q.head<3>();
    t.jacobian.setIdentity();
  }
};

int main() {
  using namespace tandem;
  const CartesianRobot robot;
  ControllerParams<6> params;
  tasks::button_press::applyParams(params);
  ControllerState<6> state;
  ControllerModel<CartesianRobot> model;
  const Validation c = initialize(robot, params, tasks::button_press::demonstration,
                                  tasks::button_press::placement(), model, state);
  if (!c.ok()) {
    std::printf("initialize: %s: %s\n", c.field, c.reason);
    return 1;
  }
  Measurement<6> m;
  Command<6> cmd;
  m.q.head<3>() = Vec3(0.4, -0.2, 0.32);
  for (std::uint32_t k = 1; k <= 100; ++k) {
    m.counter = k;
    tick(model, state, m, cmd);
    if (cmd.status & kStatusSafeState) return 1;
  }
  std::printf("tank %.3f J, i_min %d\n", cmd.tank_energy, cmd.i_min);
  return 0;
}
