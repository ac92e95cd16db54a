// Oracles from finite differences of a robot model's inertia matrix and Jacobian alone, for
// tests of the terms the core derives from its spatial chain (chainProducts):
//   C(q, qdot) by Christoffel symbols of the first kind, C_ij = sum_k Gamma_ijk qdot_k,
//   Gamma_ijk = (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i) / 2. C is not unique: the core's
//   (from the spatial chain) is another factorization. What every factorization with
//   Mdot - 2C skew shares, and what tests compare, is C qdot and C + C^T = Mdot;
//   Mdot(q, qdot) = dM/dt along qdot;
//   Jdot(q, qdot) = dJ/dt along qdot.
// Central differences with step h: errors O(h^2) plus rounding O(eps / h).
#pragma once

#include <array>

#include "tandem/robot_model.hpp"

namespace tandem::test {

template <class Robot, int N = Robot::kJoints>
JointMatrix<N> christoffelCoriolis(const Robot& robot, const JointVector<N>& q, const JointVector<N>& qdot,
                                   double h = 1e-6) {
  std::array<JointMatrix<N>, N> dm;  // dM/dq_k
  for (int k = 0; k < N; ++k) {
    RobotTerms<N> plus, minus;
    const JointVector<N> step = h * JointVector<N>::Unit(k);
    robot.computeTerms(JointVector<N>(q + step), qdot, plus);
    robot.computeTerms(JointVector<N>(q - step), qdot, minus);
    dm[k] = (plus.inertia - minus.inertia) / (2.0 * h);
  }
  JointMatrix<N> c = JointMatrix<N>::Zero();
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) {
      for (int k = 0; k < N; ++k) c(i, j) += 0.5 * (dm[k](i, j) + dm[j](i, k) - dm[i](j, k)) * qdot[k];
    }
  }
  return c;
}

// d/dt of a term along qdot: (term at q + h qdot - term at q - h qdot) / 2h.
template <class Robot, class Term, int N = Robot::kJoints>
auto rateAlongQdot(const Robot& robot, const JointVector<N>& q, const JointVector<N>& qdot, Term term,
                   double h) {
  RobotTerms<N> plus, minus;
  robot.computeTerms(JointVector<N>(q + h * qdot), qdot, plus);
  robot.computeTerms(JointVector<N>(q - h * qdot), qdot, minus);
  return ((term(plus) - term(minus)) / (2.0 * h)).eval();
}

template <class Robot, int N = Robot::kJoints>
JointMatrix<N> inertiaRate(const Robot& robot, const JointVector<N>& q, const JointVector<N>& qdot,
                           double h = 1e-6) {
  return rateAlongQdot(
      robot, q, qdot, [](const RobotTerms<N>& t) { return t.inertia; }, h);
}

template <class Robot, int N = Robot::kJoints>
TaskJacobian<N> jacobianRate(const Robot& robot, const JointVector<N>& q, const JointVector<N>& qdot,
                             double h = 1e-6) {
  return rateAlongQdot(
      robot, q, qdot, [](const RobotTerms<N>& t) { return t.jacobian; }, h);
}

}  // namespace tandem::test
