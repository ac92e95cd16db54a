// The firmware's self-check, shared by the image and a host build of it: the core on a
// generated task and the generated Franka Research 3, ticking on a synthetic motion
// (polynomial, so that host and target feed identical inputs). Returns the number of ticks
// with a non-finite command or in the safe state; `checksum` sums every command torque.
#pragma once

#include <cstdint>

#include "tandem/controller.hpp"

namespace tandem::firmware {

template <class Robot>
int selfCheck(const Robot& robot, ControllerParams<Robot::kJoints>& params, const Demonstration& demo,
              const Placement& placement, ControllerState<Robot::kJoints>& state,
              Measurement<Robot::kJoints>& m, Command<Robot::kJoints>& cmd, double& tank_energy,
              double& checksum) {
  params.gravity_in_command = false;  // the robot's interface adds gravity
  params.null_space.posture << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785;
  ControllerModel<Robot> model;
  if (!initialize(robot, params, demo, placement, model, state).ok()) return -1;
  m.q = params.null_space.posture;
  checksum = 0.0;
  int bad = 0;
  for (std::uint32_t k = 1; k <= 1000; ++k) {
    const double s = 0.001 * k;
    m.counter = k;
    m.qdot.setConstant(0.02 * s * (1.0 - s));
    m.q += params.dt * m.qdot;
    m.w_est[1] = k > 500 && k < 700 ? 12.0 : 0.0;  // a push the arbitrator sees
    tick(model, state, m, cmd);
    bad += !cmd.tau.allFinite() || (cmd.status & kStatusSafeState) != 0;
    checksum += cmd.tau.sum();
  }
  tank_energy = cmd.tank_energy;
  return bad;
}

}  // namespace tandem::firmware
