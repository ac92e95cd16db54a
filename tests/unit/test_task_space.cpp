#include <random>

#include "plants/gantry_robot.hpp"
#include "tandem/task_space.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;

TEST_GROUP(TaskSpace) {
  sim::GantryRobot<7> robot;
  std::mt19937 rng{4};
  JointVector<7> randomJoints(double scale) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    JointVector<7> q;
    for (int i = 0; i < 7; ++i) q[i] = scale * u(rng);
    return q;
  }
};

TEST(TaskSpace, GantryJacobianAndItsDerivativeMatchFiniteDifferences) {
  for (int trial = 0; trial < 100; ++trial) {
    const JointVector<7> q = randomJoints(1.2), qdot = randomJoints(1.0);
    RobotTerms<7> t, t1, t0;
    robot.computeTerms(q, qdot, t);
    const double h = 1e-6;
    robot.computeTerms(q + h * qdot, qdot, t1);
    robot.computeTerms(q - h * qdot, qdot, t0);
    // Position rate equals J_v qdot; orientation rate equals J_w qdot (world frame).
    const Vec3 v = (t1.flange.position - t0.flange.position) / (2 * h);
    const Eigen::AngleAxisd d(t1.flange.orientation * t0.flange.orientation.conjugate());
    const Vec3 w = d.angle() * d.axis() / (2 * h);
    const Vec6 twist = t.jacobian * qdot;
    CHECK((v - twist.head<3>()).norm() < 1e-8);
    CHECK((w - twist.tail<3>()).norm() < 1e-6);
    // Jdot u of the chain equals the finite-difference rate of J, times u; C u = 0.
    const JointVector<7> u = randomJoints(1.0);
    JointVector<7> c_u;
    Vec6 jdot_u;
    chainProducts(t.chain, u, c_u, jdot_u);
    CHECK((jdot_u - (t1.jacobian - t0.jacobian) / (2 * h) * u).cwiseAbs().maxCoeff() < 1e-6);
    CHECK(c_u.norm() == 0.0);
  }
}

TEST(TaskSpace, NullSpaceTorqueCausesNoTaskAcceleration) {
  for (int trial = 0; trial < 100; ++trial) {
    RobotTerms<7> t;
    robot.computeTerms(randomJoints(1.2), randomJoints(1.0), t);
    TaskSpace<7> ts;
    computeTaskSpace(t, 0.0, ts);
    const JointVector<7> tau_null = randomJoints(10.0);
    const JointVector<7> tau = jointTorque(t, ts, Vec6::Zero(), tau_null);
    const Vec6 task_acceleration = t.jacobian * t.inertia.llt().solve(tau);
    CHECK(task_acceleration.norm() < 1e-9 * tau_null.norm());
    CHECK(tau.norm() > 1e-6);  // it does act, in the null space
    // A task wrench produces exactly that wrench's task acceleration Lambda^-1 w.
    const Vec6 w = (Vec6() << 1, -2, 3, 0.1, -0.2, 0.3).finished();
    const Vec6 a =
        t.jacobian * t.inertia.llt().solve(jointTorque(t, ts, w, JointVector<7>(JointVector<7>::Zero())));
    CHECK((lambdaMatrix(ts) * a - w).norm() < 1e-9);
  }
}

TEST(TaskSpace, SquareJacobianGivesTheClassicalTerms) {
  sim::GantryRobot<6> r6;
  RobotTerms<6> t;
  JointVector<6> q;
  q << 0.1, 0.2, 0.3, 0.4, -0.5, 0.6;
  JointVector<6> qdot;
  qdot << 0.1, -0.1, 0.2, 0.3, 0.2, -0.4;
  r6.computeTerms(q, qdot, t);
  TaskSpace<6> ts;
  computeTaskSpace(t, 0.0, ts);
  const Mat6 j_inv = t.jacobian.inverse();
  CHECK((lambdaMatrix(ts) - j_inv.transpose() * t.inertia * j_inv).cwiseAbs().maxCoeff() < 1e-9);
  CHECK((jbarMatrix(ts) - j_inv).cwiseAbs().maxCoeff() < 1e-9);
  // C = 0 here, so C_x v = -Lambda Jdot J^-1 v.
  const Vec6 v = (Vec6() << 0.1, 0.2, -0.3, 0.4, 0.5, -0.6).finished();
  JointVector<6> c_u;
  Vec6 jdot_u;
  chainProducts(t.chain, JointVector<6>(j_inv * v), c_u, jdot_u);
  CHECK((taskCoriolis(t, ts, v) + lambdaMatrix(ts) * jdot_u).norm() < 1e-9);
}
