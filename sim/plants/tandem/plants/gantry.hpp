// The gantry robot of the demo, the unit tests and the passivity suite: prismatic x, y, z,
// then a Z-Y-X wrist (revolute about z, y', x'') and, for N = 7, a redundant tool roll about
// z'''. Its links carry masses, centres of mass and inertias (GantryInertias), each drive a
// constant inertia; J, M(q), g(q) and the chain (for C(q, qdot) v) follow from them.
//   - GantryInertias{} (the suite's, randomized per run): the tool's offset centre of mass
//     couples translation and rotation and the wrist turns its inertia tensor, so the
//     task-space inertia M_x = J^-T M J^-1 is a smooth positive-definite field over the pose,
//     and the chain's Coriolis term satisfies the skew-symmetry of eq (24).
//   - GantryInertias::drivesOnly() (the default of Gantry<N>: the demo's and the unit tests'):
//     the drives' inertia and a 4 kg z carriage, so M is constant and diagonal and the arm
//     a double integrator in joint space (GantryPlant integrates it exactly).
#pragma once

#include <cmath>

#include "tandem/robot_model.hpp"

namespace tandem::plants {

struct GantryInertias {
  double carriage_mass[3] = {8.0, 5.0, 3.0};  // kg, moved by x; by x, y; by x, y, z
  double wrist_mass[3] = {0.4, 0.3, 0.0};     // kg, the inner wrist links (at the wrist point)
  Mat3 wrist_inertia[3] = {Mat3::Identity() * 2e-3, Mat3::Identity() * 1e-3, Mat3::Zero()};  // kg m^2, body
  double tool_mass = 1.5;                                                                    // kg
  Vec3 tool_com = Vec3(0.02, -0.01, 0.08);                            // m, flange frame
  Mat3 tool_inertia = Mat3::Identity() * 8e-3;                        // kg m^2, about the COM, flange frame
  double drive_inertia[7] = {1.0, 1.0, 1.0, 0.01, 0.01, 0.01, 0.01};  // kg, kg m^2 (constant)

  // Drives only: 4 kg on x, y, z (the z carriage's mass, which gravity pulls), 0.05 kg m^2 on
  // each wrist joint; no link inertia.
  static GantryInertias drivesOnly() {
    GantryInertias g;
    for (double& m : g.carriage_mass) m = 0.0;
    g.carriage_mass[2] = 4.0;
    for (int k = 0; k < 3; ++k) {
      g.wrist_mass[k] = 0.0;
      g.wrist_inertia[k].setZero();
    }
    g.tool_mass = 0.0;
    g.tool_com.setZero();
    g.tool_inertia.setZero();
    for (int i = 0; i < 7; ++i) g.drive_inertia[i] = i < 3 ? 0.0 : 0.05;
    return g;
  }
};

template <int N>
class Gantry {
  static_assert(N == 6 || N == 7, "a gantry robot has 6 or 7 joints");

 public:
  static constexpr int kJoints = N;
  static constexpr double kGravity = 9.81;

  // The demo's and the unit tests' limits: +-2 m, +-pi (the middle wrist joint +-1.3, away from
  // its gimbal lock at +-pi/2), 2 m/s and 3 rad/s, 300 N and 30 Nm, 2e4 N/s and 2e3 Nm/s.
  static RobotLimits<N> drivenLimits() {
    RobotLimits<N> l;
    for (int i = 0; i < N; ++i) {
      const bool prismatic = i < 3;
      l.q_lower[i] = prismatic ? -2.0 : -M_PI;
      l.q_upper[i] = prismatic ? 2.0 : M_PI;
      l.qdot_max[i] = prismatic ? 2.0 : 3.0;
      l.tau_max[i] = prismatic ? 300.0 : 30.0;
      l.dtau_max[i] = prismatic ? 2e4 : 2e3;
    }
    l.q_lower[4] = -1.3;
    l.q_upper[4] = 1.3;
    return l;
  }
  // The suite's: a wide workspace (+-3 m, +-7 rad; the middle wrist joint +-1.45), 5 m/s and
  // 20 rad/s, no torque limits.
  static RobotLimits<N> wideLimits() {
    RobotLimits<N> l;
    for (int i = 0; i < N; ++i) {
      const bool prismatic = i < 3;
      l.q_lower[i] = prismatic ? -3.0 : -7.0;
      l.q_upper[i] = prismatic ? 3.0 : 7.0;
      l.qdot_max[i] = prismatic ? 5.0 : 20.0;
    }
    l.q_lower[4] = -1.45;
    l.q_upper[4] = 1.45;
    return l;
  }

  explicit Gantry(const GantryInertias& inertias = GantryInertias::drivesOnly(),
                  const RobotLimits<N>& limits = drivenLimits())
      : in_(inertias), limits_(limits) {}

  const RobotLimits<N>& limits() const { return limits_; }
  RobotLimits<N>& limits() { return limits_; }  // tests: a twin without torque limits
  const GantryInertias& inertias() const { return in_; }

  // The wrist's joint frames: r3 = Rz(q3), r4 = r3 Ry(q4), r5 = r4 Rx(q5).
  static void wristFrames(const JointVector<N>& q, Mat3& r3, Mat3& r4, Mat3& r5) {
    using Eigen::AngleAxisd;
    r3 = AngleAxisd(q[3], Vec3::UnitZ()).toRotationMatrix();
    r4 = r3 * AngleAxisd(q[4], Vec3::UnitY()).toRotationMatrix();
    r5 = r4 * AngleAxisd(q[5], Vec3::UnitX()).toRotationMatrix();
  }

  // Joint angles for a flange pose (N = 6; q4 in [-pi/2, pi/2]).
  static JointVector<6> jointsFor(const Pose& pose) {
    const Mat3 r = pose.orientation.toRotationMatrix();
    JointVector<6> q;
    q << pose.position, std::atan2(r(1, 0), r(0, 0)), std::asin(std::fmax(-1.0, std::fmin(1.0, -r(2, 0)))),
        std::atan2(r(2, 1), r(2, 2));
    return q;
  }

  void computeTerms(const JointVector<N>& q, const JointVector<N>& qdot, RobotTerms<N>& t) const {
    Mat3 r3, r4, r5;
    wristFrames(q, r3, r4, r5);
    Mat3 flange = r5;
    if (N == 7) flange = r5 * Eigen::AngleAxisd(q[N - 1], Vec3::UnitZ()).toRotationMatrix();
    const Vec3 p = q.template head<3>();
    t.flange.position = p;
    t.flange.orientation = Quat(flange);

    SpatialChain<N>& ch = t.chain;  // the wrist axes pass through the flange point
    ch.setZero();
    const Vec3 axes[4] = {Vec3::UnitZ(), r3.col(1), r4.col(0), r5.col(2)};
    for (int k = 0; k < 3; ++k) ch.moment[k] = Vec3::Unit(k);
    for (int k = 3; k < N; ++k) {
      ch.axis[k] = axes[k - 3];
      ch.moment[k] = p.cross(axes[k - 3]);
    }
    ch.flange = p;
    // Links about the world origin: carriages (no rotation), inner wrist links, the tool.
    const Vec3 carriage_com[3] = {Vec3(q[0], 0, 0), Vec3(q[0], q[1], 0), p};
    for (int k = 0; k < 3; ++k) setLink(ch, k, in_.carriage_mass[k], carriage_com[k], Mat3::Zero());
    const Mat3 frames[3] = {r3, r4, r5};
    for (int k = 0; k < N - 4; ++k) {
      setLink(ch, 3 + k, in_.wrist_mass[k], p, frames[k] * in_.wrist_inertia[k] * frames[k].transpose());
    }
    setLink(ch, N - 1, in_.tool_mass, p + flange * in_.tool_com,
            flange * in_.tool_inertia * flange.transpose());
    chainVelocities(ch, qdot);

    // J (at the flange), M = sum_k J_k^T I_k J_k + drives, g = -sum_k J_k^T f_gravity,k.
    t.jacobian.setZero();
    for (int j = 0; j < N; ++j) {
      t.jacobian.template block<3, 1>(0, j) = ch.moment[j] + ch.axis[j].cross(p);  // v_flange = v_o + w x p
      t.jacobian.template block<3, 1>(3, j) = ch.axis[j];
    }
    t.inertia.setZero();
    t.gravity.setZero();
    const Vec3 g(0, 0, -kGravity);
    t.gravity_potential = 0.0;  // P(q), g = dP/dq (0 at z = 0)
    for (int k = 0; k < N; ++k) t.gravity_potential -= g.dot(ch.first_moment[k]);
    for (int k = 0; k < N; ++k) {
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
    for (int i = 0; i < N; ++i) t.inertia(i, i) += in_.drive_inertia[i];
  }

 private:
  static void setLink(SpatialChain<N>& ch, int k, double mass, const Vec3& com, const Mat3& inertia_com) {
    Mat3 cx;
    cx << 0, -com.z(), com.y(), com.z(), 0, -com.x(), -com.y(), com.x(), 0;
    ch.mass[k] = mass;
    ch.first_moment[k] = mass * com;
    ch.rotational[k] = inertia_com - mass * cx * cx;
  }

  GantryInertias in_;
  RobotLimits<N> limits_;
};

// The plant of a drives-only gantry (constant diagonal M): M qddot + g = tau + J^T w_env,
// integrated exactly over a tick with the torque and external wrench held (zero-order hold).
template <int N>
struct GantryPlant {
  JointVector<N> q = JointVector<N>::Zero();
  JointVector<N> qdot = JointVector<N>::Zero();

  void step(const Gantry<N>& robot, double dt, const JointVector<N>& tau, const Vec6& w_env) {
    RobotTerms<N> t;
    robot.computeTerms(q, qdot, t);
    const JointVector<N> qddot =
        t.inertia.diagonal().cwiseInverse().cwiseProduct(tau + t.jacobian.transpose() * w_env - t.gravity);
    q += dt * qdot + 0.5 * dt * dt * qddot;
    qdot += dt * qddot;
  }
};

}  // namespace tandem::plants
