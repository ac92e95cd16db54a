// A serial robot as a plant, from a robot model's terms (M, and C qdot from the chain):
//   M(q) qddot + C(q, qdot) qdot + g(q) = tau + g_comp(q) + tau_ext - D qdot
// The robot's interface adds gravity compensation to the commanded torque (as a Franka's
// does), so g cancels; D is a viscous joint friction. Semi-implicit Euler on `substeps`
// sub-intervals of each controller period, torque held (zero-order hold).
#pragma once

#include <Eigen/Cholesky>

#include "tandem/robot_model.hpp"

namespace tandem::plants {

template <class Robot>
struct RigidBodyPlant {
  static constexpr int N = Robot::kJoints;
  JointVector<N> q = JointVector<N>::Zero();
  JointVector<N> qdot = JointVector<N>::Zero();
  JointVector<N> viscous = JointVector<N>::Constant(0.5);  // Nm s/rad
  int substeps = 10;

  void step(const Robot& robot, double dt, const JointVector<N>& tau, const JointVector<N>& tau_ext) {
    const double h = dt / substeps;
    for (int k = 0; k < substeps; ++k) {
      RobotTerms<N> t;
      robot.computeTerms(q, qdot, t);
      JointVector<N> c;
      Vec6 jdot_qdot;
      chainProducts(t.chain, qdot, c, jdot_qdot);
      const JointVector<N> qddot = t.inertia.llt().solve(tau + tau_ext - c - viscous.cwiseProduct(qdot));
      qdot += h * qddot;
      q += h * qdot;
    }
  }
};

}  // namespace tandem::plants
