// Task-space dynamics terms of eq (20) and the map of a task wrench to joint torques.
//
//   Lambda = (J M^-1 J^T)^-1                 task-space inertia M_x
//   Jbar   = M^-1 J^T Lambda                 dynamically consistent inverse
//   mu v   = Jbar^T C Jbar v - Lambda Jdot Jbar v   (C_x applied to v)
//   tau    = J^T w + (I - J^T Jbar^T) tau_null
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "tandem/robot_model.hpp"

namespace tandem {

template <int N>
struct TaskSpace {
  Mat6 lambda = Mat6::Identity();
  Eigen::Matrix<double, N, 6> jbar = Eigen::Matrix<double, N, 6>::Zero();
};

// `regularization` is added to J M^-1 J^T before the inversion (near singularities).
// Solves column by column: Eigen's matrix right-hand-side solvers carry a blocked path
// that references malloc, which the firmware's link must not contain.
template <int N>
void computeTaskSpace(const RobotTerms<N>& t, double regularization, TaskSpace<N>& out) {
  const Eigen::LLT<JointMatrix<N>> m_llt(t.inertia);
  Eigen::Matrix<double, N, 6> m_inv_jt;
  for (int c = 0; c < 6; ++c) m_inv_jt.col(c) = m_llt.solve(JointVector<N>(t.jacobian.row(c).transpose()));
  const Mat6 jmj = t.jacobian * m_inv_jt + regularization * Mat6::Identity();
  const Eigen::LLT<Mat6> jmj_llt(jmj);
  for (int c = 0; c < 6; ++c) out.lambda.col(c) = jmj_llt.solve(Vec6(Vec6::Unit(c)));
  out.jbar = m_inv_jt * out.lambda;
}

// C_x(q, qdot) v for a task-space vector v.
template <int N>
Vec6 taskCoriolis(const RobotTerms<N>& t, const TaskSpace<N>& ts, const Vec6& v) {
  const JointVector<N> joint_v = ts.jbar * v;
  JointVector<N> c_v;
  Vec6 jdot_v;
  chainProducts(t.chain, joint_v, c_v, jdot_v);
  return ts.jbar.transpose() * c_v - ts.lambda * jdot_v;
}

template <int N>
JointVector<N> jointTorque(const RobotTerms<N>& t, const TaskSpace<N>& ts, const Vec6& wrench,
                           const JointVector<N>& tau_null) {
  const JointVector<N> projected = tau_null - t.jacobian.transpose() * (ts.jbar.transpose() * tau_null);
  return t.jacobian.transpose() * wrench + projected;
}

}  // namespace tandem
