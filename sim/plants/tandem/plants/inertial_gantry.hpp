// The task-space plant of eq (20) as a robot: a gantry (prismatic x, y, z) with a Z-Y-X
// wrist whose links carry mass and inertia. For this non-redundant arm the task-space
// inertia M_x = J^-T M(q) J^-1 is a smooth positive-definite field over the pose (the
// tool's offset centre of mass couples translation and rotation, and the wrist turns its
// inertia tensor), and the Coriolis term from the chain satisfies the skew-symmetry of
// eq (24). Link masses, centres of mass and inertias are randomized per run.
#pragma once

#include <cmath>

#include "tandem/robot_model.hpp"

namespace tandem::plants {

struct GantryInertias {
  double carriage_mass[3] = {8.0, 5.0, 3.0};  // kg, moved by x; by x, y; by x, y, z
  double wrist_mass[2] = {0.4, 0.3};          // kg, the two inner wrist links (at the wrist point)
  Mat3 wrist_inertia[2] = {Mat3::Identity() * 2e-3, Mat3::Identity() * 1e-3};  // kg m^2, body frame
  double tool_mass = 1.5;                                                      // kg
  Vec3 tool_com = Vec3(0.02, -0.01, 0.08);                                     // m, flange frame
  Mat3 tool_inertia = Mat3::Identity() * 8e-3;                  // kg m^2, about the COM, flange frame
  double drive_inertia[6] = {1.0, 1.0, 1.0, 0.01, 0.01, 0.01};  // kg, kg m^2 (constant)
};

class InertialGantry {
 public:
  static constexpr int kJoints = 6;
  static constexpr double kGravity = 9.81;

  explicit InertialGantry(const GantryInertias& inertias = {}) : in_(inertias) {
    for (int i = 0; i < 6; ++i) {
      const bool prismatic = i < 3;
      limits_.q_lower[i] = prismatic ? -3.0 : -7.0;
      limits_.q_upper[i] = prismatic ? 3.0 : 7.0;
      limits_.qdot_max[i] = prismatic ? 5.0 : 20.0;
    }
    limits_.q_lower[4] = -1.45;  // away from the wrist's gimbal lock at +-pi/2
    limits_.q_upper[4] = 1.45;
  }

  const RobotLimits<6>& limits() const { return limits_; }
  const GantryInertias& inertias() const { return in_; }

  // Flange orientation R = Rz(q3) Ry(q4) Rx(q5) and the wrist's joint frames.
  static void wristFrames(const JointVector<6>& q, Mat3& r3, Mat3& r4, Mat3& r5) {
    using Eigen::AngleAxisd;
    r3 = AngleAxisd(q[3], Vec3::UnitZ()).toRotationMatrix();
    r4 = r3 * AngleAxisd(q[4], Vec3::UnitY()).toRotationMatrix();
    r5 = r4 * AngleAxisd(q[5], Vec3::UnitX()).toRotationMatrix();
  }

  // Joint angles for a flange pose (inverse kinematics; q4 in [-pi/2, pi/2]).
  static JointVector<6> jointsFor(const Pose& pose) {
    const Mat3 r = pose.orientation.toRotationMatrix();
    JointVector<6> q;
    q << pose.position, std::atan2(r(1, 0), r(0, 0)), std::asin(std::fmax(-1.0, std::fmin(1.0, -r(2, 0)))),
        std::atan2(r(2, 1), r(2, 2));
    return q;
  }

  void computeTerms(const JointVector<6>& q, const JointVector<6>& qdot, RobotTerms<6>& t) const {
    Mat3 r3, r4, r5;
    wristFrames(q, r3, r4, r5);
    const Vec3 p = q.head<3>();
    t.flange.position = p;
    t.flange.orientation = Quat(r5);

    SpatialChain<6>& ch = t.chain;
    ch.setZero();
    const Vec3 axes[3] = {Vec3::UnitZ(), r3.col(1), r4.col(0)};
    for (int k = 0; k < 3; ++k) ch.moment[k] = Vec3::Unit(k);
    for (int k = 3; k < 6; ++k) {
      ch.axis[k] = axes[k - 3];
      ch.moment[k] = p.cross(axes[k - 3]);
    }
    ch.flange = p;
    // Links about the world origin: carriages (no rotation), wrist links, the tool.
    const Vec3 carriage_com[3] = {Vec3(q[0], 0, 0), Vec3(q[0], q[1], 0), p};
    for (int k = 0; k < 3; ++k) setLink(ch, k, in_.carriage_mass[k], carriage_com[k], Mat3::Zero());
    const Mat3 frames[2] = {r3, r4};
    for (int k = 0; k < 2; ++k) {
      setLink(ch, 3 + k, in_.wrist_mass[k], p, frames[k] * in_.wrist_inertia[k] * frames[k].transpose());
    }
    setLink(ch, 5, in_.tool_mass, p + r5 * in_.tool_com, r5 * in_.tool_inertia * r5.transpose());
    chainVelocities(ch, qdot);

    // J (at the flange), M = sum_k J_k^T I_k J_k + drives, g = -sum_k J_k^T f_gravity,k.
    t.jacobian.setZero();
    for (int j = 0; j < 6; ++j) {
      t.jacobian.block<3, 1>(0, j) = ch.moment[j] + ch.axis[j].cross(p);  // v_flange = v_o + w x p
      t.jacobian.block<3, 1>(3, j) = ch.axis[j];
    }
    t.inertia.setZero();
    t.gravity.setZero();
    const Vec3 g(0, 0, -kGravity);
    for (int k = 0; k < 6; ++k) {
      const double m = ch.mass[k];
      const Vec3& h = ch.first_moment[k];
      const Vec3 f_moment = h.cross(g), f_force = m * g;  // gravity wrench about the origin
      for (int i = 0; i <= k; ++i) {
        // I_k S_i: angular Ibar w + h x v, linear m v - h x w.
        const Vec3 lw = ch.rotational[k] * ch.axis[i] + h.cross(ch.moment[i]);
        const Vec3 lv = m * ch.moment[i] - h.cross(ch.axis[i]);
        for (int j = 0; j <= k; ++j) t.inertia(j, i) += ch.axis[j].dot(lw) + ch.moment[j].dot(lv);
        t.gravity[i] -= ch.axis[i].dot(f_moment) + ch.moment[i].dot(f_force);
      }
    }
    for (int i = 0; i < 6; ++i) t.inertia(i, i) += in_.drive_inertia[i];
  }

 private:
  static void setLink(SpatialChain<6>& ch, int k, double mass, const Vec3& com, const Mat3& inertia_com) {
    Mat3 cx;
    cx << 0, -com.z(), com.y(), com.z(), 0, -com.x(), -com.y(), com.x(), 0;
    ch.mass[k] = mass;
    ch.first_moment[k] = mass * com;
    ch.rotational[k] = inertia_com - mass * cx * cx;
  }

  GantryInertias in_;
  RobotLimits<6> limits_;
};

}  // namespace tandem::plants
