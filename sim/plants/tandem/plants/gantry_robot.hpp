// A gantry robot with a Z-Y-X wrist (and optionally a redundant tool roll): three
// prismatic axes along world x, y, z, then revolute joints about z, y', x'' (and z''').
// Joint inertia is dominated by the drives (constant, diagonal M), so the plant is a
// double integrator in joint space with nonlinear wrist kinematics: C = 0, g = [0 0 m g ...].
// Used by the closed-loop demonstration and the tests; N = 6 or 7.
#pragma once

#include <cmath>

#include "tandem/robot_model.hpp"

namespace tandem::plants {

template <int N>
class GantryRobot {
  static_assert(N == 6 || N == 7, "a gantry robot has 6 or 7 joints");

 public:
  static constexpr int kJoints = N;

  GantryRobot() {
    for (int i = 0; i < N; ++i) {
      const bool prismatic = i < 3;
      inertia_[i] = prismatic ? 4.0 : 0.05;  // kg, kg m^2
      limits_.q_lower[i] = prismatic ? -2.0 : -M_PI;
      limits_.q_upper[i] = prismatic ? 2.0 : M_PI;
      limits_.qdot_max[i] = prismatic ? 2.0 : 3.0;
      limits_.tau_max[i] = prismatic ? 300.0 : 30.0;
      limits_.dtau_max[i] = prismatic ? 2e4 : 2e3;
    }
    limits_.q_lower[4] = -1.3;  // away from the wrist's gimbal lock at +-pi/2
    limits_.q_upper[4] = 1.3;
  }

  const RobotLimits<N>& limits() const { return limits_; }
  RobotLimits<N>& limits() { return limits_; }  // tests: a twin without torque limits
  double jointInertia(int i) const { return inertia_[i]; }
  static constexpr double kGravity = 9.81;

  void computeTerms(const JointVector<N>& q, const JointVector<N>& qdot, RobotTerms<N>& t) const {
    using Eigen::AngleAxisd;
    const Mat3 r3 = AngleAxisd(q[3], Vec3::UnitZ()).toRotationMatrix();
    const Mat3 r4 = r3 * AngleAxisd(q[4], Vec3::UnitY()).toRotationMatrix();
    const Mat3 r5 = r4 * AngleAxisd(q[5], Vec3::UnitX()).toRotationMatrix();
    Vec3 axis[4] = {Vec3::UnitZ(), r3.col(1), r4.col(0), r5.col(2)};
    Mat3 flange = r5;
    if (N == 7) flange = r5 * AngleAxisd(q[N - 1], Vec3::UnitZ()).toRotationMatrix();
    t.flange.position = q.template head<3>();
    t.flange.orientation = Quat(flange);

    t.jacobian.setZero();
    t.jacobian.template block<3, 3>(0, 0).setIdentity();
    SpatialChain<N>& ch = t.chain;  // the wrist axes pass through the flange point
    for (int k = 0; k < 3; ++k) {
      ch.axis[k].setZero();
      ch.moment[k] = Vec3::Unit(k);
    }
    for (int k = 3; k < N; ++k) {
      ch.axis[k] = axis[k - 3];
      ch.moment[k] = t.flange.position.cross(axis[k - 3]);
      t.jacobian.template block<3, 1>(3, k) = axis[k - 3];
    }
    ch.flange = t.flange.position;
    chainVelocities(ch, qdot);  // link inertias stay zero: M is the drives', constant
    t.inertia.setZero();
    for (int i = 0; i < N; ++i) t.inertia(i, i) = inertia_[i];
    t.gravity.setZero();
    t.gravity[2] = inertia_[2] * kGravity;
  }

 private:
  double inertia_[N] = {};
  RobotLimits<N> limits_;
};

// The plant: M qddot + g = tau + J^T w_env, integrated exactly over a tick with the
// torque and external wrench held (zero-order hold).
template <int N>
struct GantryPlant {
  JointVector<N> q = JointVector<N>::Zero();
  JointVector<N> qdot = JointVector<N>::Zero();

  void step(const GantryRobot<N>& robot, double dt, const JointVector<N>& tau, const Vec6& w_env) {
    RobotTerms<N> t;
    robot.computeTerms(q, qdot, t);
    const JointVector<N> qddot =
        t.inertia.diagonal().cwiseInverse().cwiseProduct(tau + t.jacobian.transpose() * w_env - t.gravity);
    q += dt * qdot + 0.5 * dt * dt * qddot;
    qdot += dt * qddot;
  }
};

}  // namespace tandem::plants
