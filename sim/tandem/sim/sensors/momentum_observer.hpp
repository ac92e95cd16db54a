// The external-wrench estimate from joint torque sensing, as a Franka computes it: a
// generalized-momentum observer on the joint torques tau_J (the torque the joints deliver
// to the links after friction), with the robot's model (the generated dynamics, rotor
// inertia included):
//   p = M(q) qdot,   r_k = K_O (p_k - p_0 - sum_j (tau_J - g + C^T qdot + r_{j-1}) dt)
// so that r -> tau_ext with the time constant 1/K_O; C^T qdot = Mdot qdot - C qdot, Mdot by
// differences. Mapped to the flange with the damped pseudo-inverse of J^T:
//   w_ext = (J J^T + lambda^2 I)^-1 J r   (the wrench on the robot at the flange).
#pragma once

#include <Eigen/Cholesky>

#include "tandem/robot_model.hpp"

namespace tandem::sim {

template <class Robot>
class MomentumObserver {
 public:
  static constexpr int N = Robot::kJoints;
  double gain = 50.0;     // K_O (1/s)
  double damping = 1e-3;  // lambda of the pseudo-inverse

  // tau_j: the joint torques measured (gravity included, as the interface applies it).
  // Returns the estimated external wrench on the robot at the flange.
  Vec6 update(const Robot& robot, const JointVector<N>& q, const JointVector<N>& qdot,
              const JointVector<N>& tau_j, double dt) {
    RobotTerms<N> terms;
    robot.computeTerms(q, qdot, terms);
    JointVector<N> c_qdot;
    Vec6 unused;
    chainProducts(terms.chain, qdot, c_qdot, unused);
    const JointVector<N> p = terms.inertia * qdot;
    if (!primed_) {
      p0_ = p;
      m_previous_ = terms.inertia;
      primed_ = true;
    }
    const JointVector<N> mdot_qdot = (terms.inertia - m_previous_) * qdot / dt;
    m_previous_ = terms.inertia;
    const JointVector<N> ct_qdot = mdot_qdot - c_qdot;
    integral_ += (tau_j - terms.gravity + ct_qdot + r_) * dt;
    r_ = gain * (p - p0_ - integral_);
    const Mat6 jjt = terms.jacobian * terms.jacobian.transpose() + damping * damping * Mat6::Identity();
    return jjt.llt().solve(terms.jacobian * r_);
  }
  const JointVector<N>& externalTorque() const { return r_; }

 private:
  bool primed_ = false;
  JointVector<N> p0_ = JointVector<N>::Zero(), integral_ = JointVector<N>::Zero(),
                 r_ = JointVector<N>::Zero();
  JointMatrix<N> m_previous_ = JointMatrix<N>::Zero();
};

}  // namespace tandem::sim
