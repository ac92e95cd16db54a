// Task-space dynamics terms of eq (20) and the map of a task wrench to joint torques.
//
//   Lambda = (J M^-1 J^T)^-1                 task-space inertia M_x
//   Jbar   = M^-1 J^T Lambda                 dynamically consistent inverse
//   mu v   = Jbar^T C Jbar v - Lambda Jdot Jbar v   (C_x applied to v)
//   tau    = J^T w + (I - J^T Jbar^T) tau_null
//
// Kept as factors, never as inverses: M = L L^T, Y = L^-1 J^T, and
// J M^-1 J^T (+ regularization) = Y^T Y = K K^T. Then Lambda x = K^-T K^-1 x,
// Jbar v = L^-T Y Lambda v and Jbar^T x = Lambda Y^T L^-1 x: the tick applies them to the
// few vectors it needs (half the arithmetic of forming Lambda and Jbar).
#pragma once

#include "tandem/cholesky.hpp"
#include "tandem/robot_model.hpp"

namespace tandem {

template <int N>
struct TaskSpace {
  JointMatrix<N> l;               // M = L L^T (lower)
  Eigen::Matrix<double, N, 6> y;  // L^-1 J^T
  Mat6 k;                         // Lambda^-1 = K K^T (lower)
};

// `regularization` is added to J M^-1 J^T before the inversion (near singularities).
template <int N>
void computeTaskSpace(const RobotTerms<N>& t, double regularization, TaskSpace<N>& out) {
  choleskyFactor(t.inertia, out.l);
  out.y = t.jacobian.transpose();
  solveLower(out.l, out.y);
  Mat6 jmj;  // lower triangle of Y^T Y + regularization I
  for (int c = 0; c < 6; ++c) {
    for (int r = c; r < 6; ++r) jmj(r, c) = out.y.col(r).dot(out.y.col(c));
    jmj(c, c) += regularization;
  }
  choleskyFactor(jmj, out.k);
}

// Lambda x.
template <int N>
Vec6 applyLambda(const TaskSpace<N>& ts, Vec6 x) {
  solveLower(ts.k, x);
  solveLowerTransposed(ts.k, x);
  return x;
}

// Jbar v.
template <int N>
JointVector<N> applyJbar(const TaskSpace<N>& ts, const Vec6& v) {
  JointVector<N> q = ts.y * applyLambda(ts, v);
  solveLowerTransposed(ts.l, q);
  return q;
}

// Jbar^T x.
template <int N>
Vec6 applyJbarTransposed(const TaskSpace<N>& ts, JointVector<N> x) {
  solveLower(ts.l, x);
  return applyLambda(ts, Vec6(ts.y.transpose() * x));
}

// Lambda and Jbar as matrices (diagnostics and tests).
template <int N>
Mat6 lambdaMatrix(const TaskSpace<N>& ts) {
  Mat6 m;
  for (int c = 0; c < 6; ++c) m.col(c) = applyLambda(ts, Vec6(Vec6::Unit(c)));
  return m;
}
template <int N>
Eigen::Matrix<double, N, 6> jbarMatrix(const TaskSpace<N>& ts) {
  Eigen::Matrix<double, N, 6> m;
  for (int c = 0; c < 6; ++c) m.col(c) = applyJbar(ts, Vec6(Vec6::Unit(c)));
  return m;
}

// C_x(q, qdot) v for a task-space vector v: Lambda (Y^T L^-1 C Jbar v - Jdot Jbar v).
template <int N>
Vec6 taskCoriolis(const RobotTerms<N>& t, const TaskSpace<N>& ts, const Vec6& v) {
  const JointVector<N> joint_v = applyJbar(ts, v);
  JointVector<N> c_v;
  Vec6 jdot_v;
  chainProducts(t.chain, joint_v, c_v, jdot_v);
  solveLower(ts.l, c_v);
  return applyLambda(ts, Vec6(ts.y.transpose() * c_v - jdot_v));
}

template <int N>
JointVector<N> jointTorque(const RobotTerms<N>& t, const TaskSpace<N>& ts, const Vec6& wrench,
                           const JointVector<N>& tau_null) {
  return t.jacobian.transpose() * (wrench - applyJbarTransposed(ts, tau_null)) + tau_null;
}

}  // namespace tandem
