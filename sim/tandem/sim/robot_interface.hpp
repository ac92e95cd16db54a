// What the robot's own interface does to a commanded torque before it reaches the motors,
// as a Franka Research 3's does: it adds gravity compensation from its own model (here:
// the plant's, so gravity cancels as on the real robot, where the controller's torques are
// "without gravity"), limits the rate of the commanded torque (1000 Nm/s on the FR3) and the motors'
// torque (the effort limits). The joint torque sensors then read what the joints deliver
// to the links after friction.
#pragma once

#include <Eigen/Core>

namespace tandem::sim {

struct RobotInterface {
  Eigen::VectorXd effort;                    // Nm, per joint
  Eigen::VectorXd torque_rate;               // Nm/s, per joint, of the commanded torque
  Eigen::VectorXd previous;                  // the last commanded torque after its rate limit
  int rate_limited = 0, effort_limited = 0;  // ticks on which a limit acted

  // The motor torques for the controller's `tau` (without gravity) and the gravity
  // torque `g` of the interface's model.
  Eigen::VectorXd motorTorque(const Eigen::VectorXd& tau, const Eigen::VectorXd& g, double dt) {
    if (previous.size() != tau.size()) previous = Eigen::VectorXd::Zero(tau.size());
    const Eigen::ArrayXd step = torque_rate.array() * dt;
    const Eigen::VectorXd limited =
        tau.array().max(previous.array() - step).min(previous.array() + step).matrix();
    if ((limited - tau).cwiseAbs().maxCoeff() > 0.0) ++rate_limited;
    previous = limited;
    const Eigen::VectorXd motor = limited + g;
    const Eigen::VectorXd out = motor.cwiseMax(-effort).cwiseMin(effort);
    if ((out - motor).cwiseAbs().maxCoeff() > 0.0) ++effort_limited;
    return out;
  }
};

}  // namespace tandem::sim
