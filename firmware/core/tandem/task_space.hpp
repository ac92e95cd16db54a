// Task-space dynamics terms of eq (20) and the map of a task wrench to joint torques.
//
//   Lambda = (J M^-1 J^T)^-1                 task-space inertia M_x
//   Jbar   = M^-1 J^T Lambda                 dynamically consistent inverse
//   C_x v  = Jbar^T C Jbar v - Lambda Jdot Jbar v   (C_x applied to v)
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

// (Jbar^T C(q, qdot) - Lambda Jdot) u for a joint-space u: Lambda (Y^T L^-1 C u - Jdot u).
// With u = qdot it is the whole Coriolis and centrifugal wrench of the task-space dynamics.
template <int N>
Vec6 taskCoriolisOfJoint(const RobotTerms<N>& t, const TaskSpace<N>& ts, const JointVector<N>& u) {
  JointVector<N> c_u;
  Vec6 jdot_u;
  chainProducts(t.chain, u, c_u, jdot_u);
  solveLower(ts.l, c_u);
  return applyLambda(ts, Vec6(ts.y.transpose() * c_u - jdot_u));
}

// C_x(q, qdot) v for a task-space vector v: the above with u = Jbar v.
template <int N>
Vec6 taskCoriolis(const RobotTerms<N>& t, const TaskSpace<N>& ts, const Vec6& v) {
  return taskCoriolisOfJoint(t, ts, applyJbar(ts, v));
}

// The Coriolis terms of eq (21) on a redundant arm: C_x xi_dot_ref plus the coupling to the
// null-space velocity v_n = (I - Jbar J) qdot, which eq (20) carries in C_x(q, qdot, v_n).
// With qdot = Jbar xi_dot + v_n and e_dot = xi_dot - xi_dot_ref the whole Coriolis wrench
// less C_x e_dot is (Jbar^T C - Lambda Jdot)(qdot - Jbar e_dot); feeding that forward leaves
// the error dynamics M_x e_ddot + C_x e_dot = ... of the paper's passivity argument, with
// Mdot_x - 2 C_x skew, and no uncompensated null-space power e_dot^T C_xn v_n.
template <int N>
Vec6 taskCoriolisFeedForward(const RobotTerms<N>& t, const TaskSpace<N>& ts, const JointVector<N>& qdot,
                             const Vec6& e_dot) {
  return taskCoriolisOfJoint(t, ts, JointVector<N>(qdot - applyJbar(ts, e_dot)));
}

// tau = J^T w + N^T tau_null with Jbar^T tau_null given (the tick also needs it for the tank).
template <int N>
JointVector<N> jointTorque(const RobotTerms<N>& t, const Vec6& wrench, const JointVector<N>& tau_null,
                           const Vec6& jbar_t_null) {
  return t.jacobian.transpose() * (wrench - jbar_t_null) + tau_null;
}

template <int N>
JointVector<N> jointTorque(const RobotTerms<N>& t, const TaskSpace<N>& ts, const Vec6& wrench,
                           const JointVector<N>& tau_null) {
  return jointTorque(t, wrench, tau_null, applyJbarTransposed(ts, tau_null));
}

}  // namespace tandem
