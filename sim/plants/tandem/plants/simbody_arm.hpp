// A serial arm as a Simbody multibody system, built from a RobotDescription (the project's
// URDF), independent of the generated dynamics: one pin mobilizer per joint, the links'
// described inertia (the tool merged into the last), explicit gravity along -z, joint
// friction (the sigmoid model of ../shared/data/fr3), a reflected rotor inertia
// ("armature") on every joint, the joint torques given by the caller held over each control
// period (zero-order hold), and loads on points of the links (contacts, the human)
// evaluated on every integration stage, so that stiff contacts are integrated, not sampled.
//
// Simbody computes the multibody terms (mass matrix, Coriolis and gravity forces, the
// kinematics of every body); the time integration is a fixed-step classical Runge-Kutta
// (4th order) on `substeps` sub-intervals of each period:
//   (M(q) + diag(armature)) qddot = tau - tau_f(qdot) + sum_k J_k^T f_k - C(q, qdot) qdot - g(q)
// Why not Simbody's own integrator: Simbody has no armature element; rotors geared to the
// joints by coordinate couplers gave the right physics but cost about 0.9 ms a control
// period here (five constrained realizations of 14 bodies), far from the 10x real time the
// simulation needs; see sim/README.md.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "tandem/codegen/robot_description.hpp"
#include "tandem/types.hpp"

namespace tandem::plants {

// tau_f = phi1 / (1 + exp(-phi2 (qdot + phi3))) - phi1 / (1 + exp(-phi2 phi3)), opposing motion.
struct JointFriction {
  double phi1 = 0.0, phi2 = 1.0, phi3 = 0.0;
  double torque(double qdot) const;
};

// The Panda's identified friction (../shared/data/fr3/README.md, joint friction table).
std::array<JointFriction, 7> fr3Friction();

struct ArmOptions {
  double gravity = 9.81;                // m/s^2 along -z
  double armature = 0.1;                // kg m^2 reflected on every joint
  std::vector<JointFriction> friction;  // per joint; empty: none
  int substeps = 1;                     // Runge-Kutta steps per control period
};

// A load on a point of a link: the force (world frame, N) on the arm at that point, from
// the time and the point's position and velocity (world frame).
struct PointLoad {
  int link = 0;                 // 0 .. joints-1: the body joint `link` moves
  Vec3 station = Vec3::Zero();  // in that link's frame (m)
  std::function<Vec3(double t, const Vec3& p, const Vec3& v)> force;
};

class SimbodyArm {
 public:
  SimbodyArm(const codegen::RobotDescription& robot, const ArmOptions& options);
  ~SimbodyArm();
  SimbodyArm(const SimbodyArm&) = delete;
  SimbodyArm& operator=(const SimbodyArm&) = delete;

  int joints() const;
  double time() const;
  Eigen::VectorXd q() const;
  Eigen::VectorXd qdot() const;
  void setState(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot);

  // Loads: added once, evaluated during every step; returns the load's index.
  int addLoad(PointLoad load);
  // The load's force (world) at the current state.
  Vec3 loadForce(int index) const;
  // A point of a link: position and velocity (world).
  Vec3 pointPosition(int link, const Vec3& station) const;
  Vec3 pointVelocity(int link, const Vec3& station) const;
  // Flange frame: position, rotation (world).
  Vec3 flangePosition() const;
  Mat3 flangeRotation() const;

  // The torques that hold the arm against gravity at the current q (the robot interface's
  // gravity compensation; from this model, as the real robot uses its own).
  Eigen::VectorXd gravityTorque() const;
  // The friction torques opposing the current motion.
  Eigen::VectorXd frictionTorque() const;
  // Kinetic energy of links and rotors, potential energy of gravity (J, zero at z = 0).
  double kineticEnergy() const;
  double gravityEnergy() const;

  // Advances by `dt` with the joint torques `tau` held (motor side, before friction).
  void step(double dt, const Eigen::VectorXd& tau);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tandem::plants
