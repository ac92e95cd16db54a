// The robot's model terms, as the controller needs them.
//
// A robot model is any type with
//   static constexpr int kJoints;
//   const RobotLimits<kJoints>& limits() const;
//   void computeTerms(const JointVector<N>& q, const JointVector<N>& qdot,
//                     RobotTerms<N>& terms) const;   // every field of RobotTerms
// It is a template parameter of the tick (no virtual calls). Generated robot dynamics
// and vendor libraries plug in behind it. On the tank's physical port the limits' qdot_max
// must be finite (the tank's reserve, held_work.hpp) and a robot whose command carries
// gravity must give its potential (gravity_potential: the tank books its change).
#pragma once

#include "tandem/spatial_chain.hpp"
#include "tandem/types.hpp"

namespace tandem {

template <int N>
using JointVector = Eigen::Matrix<double, N, 1>;
template <int N>
using JointMatrix = Eigen::Matrix<double, N, N>;
template <int N>
using TaskJacobian = Eigen::Matrix<double, 6, N>;

template <int N>
struct RobotTerms {
  Pose flange;                                          // flange pose, world frame
  TaskJacobian<N> jacobian = TaskJacobian<N>::Zero();   // geometric J: [v; omega] = J qdot
  JointMatrix<N> inertia = JointMatrix<N>::Identity();  // M(q)
  JointVector<N> gravity = JointVector<N>::Zero();      // g(q)
  double gravity_potential = 0.0;                       // P(q) with g = dP/dq (J; any constant)
  // The chain at (q, qdot): C(q, qdot) v and Jdot v for any v (chainProducts), with
  // Mdot - 2C skew-symmetric. Robots whose M is not that of their links (drive inertia)
  // leave the link inertias zero and keep Mdot = 0.
  SpatialChain<N> chain;
};

template <int N>
struct RobotLimits {
  JointVector<N> q_lower = JointVector<N>::Constant(-1e300);
  JointVector<N> q_upper = JointVector<N>::Constant(1e300);
  JointVector<N> qdot_max = JointVector<N>::Constant(1e300);
  JointVector<N> tau_max = JointVector<N>::Constant(1e300);   // |tau| (Nm or N)
  JointVector<N> dtau_max = JointVector<N>::Constant(1e300);  // |dtau/dt| (Nm/s)
};

}  // namespace tandem
