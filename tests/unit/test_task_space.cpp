#include <algorithm>
#include <random>

#include "support/chain_matrices.hpp"
#include "support/finite_difference_terms.hpp"
#include "tandem/plants/gantry.hpp"
#include "tandem/robots/Fr3_dynamics.hpp"
#include "tandem/task_space.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;

TEST_GROUP(TaskSpace) {
  plants::Gantry<7> robot;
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
  plants::Gantry<6> r6;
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
  // The gantry's M is constant, so C = 0 and C_x v = -Lambda Jdot J^-1 v, with Jdot from
  // finite differences of J along qdot (not from the chain).
  const Vec6 v = (Vec6() << 0.1, 0.2, -0.3, 0.4, 0.5, -0.6).finished();
  const TaskJacobian<6> jdot = test::jacobianRate(r6, q, qdot);
  CHECK(jdot.norm() > 0.01);  // not vacuous
  const Vec6 expected = -(j_inv.transpose() * t.inertia * j_inv) * jdot * j_inv * v;
  CHECK((taskCoriolis(t, ts, v) - expected).norm() < 1e-8 * (1.0 + expected.norm()));
}

// On the FR3 (M depends on q, J is not square), against finite differences of M and J alone
// (C is not unique, so what every factorization with Mdot - 2C skew shares): the chain's
// C qdot equals the Christoffel symbols' C qdot, C + C^T equals Mdot, Jdot equals dJ/dt; and
// the task-space Coriolis wrench of the arm's own motion, (Jbar^T C - Lambda Jdot) qdot,
// equals Jbar^T (C qdot) - Lambda (Jdot qdot) with Lambda, Jbar by dense Eigen algebra.
TEST(TaskSpace, Fr3CoriolisTermsEqualFiniteDifferencesOfMAndJ) {
  const robots::Fr3 fr3;
  double worst_c = 0.0, worst_sym = 0.0, worst_jdot = 0.0, worst_task = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    JointVector<7> q;
    std::uniform_real_distribution<double> u(0.1, 0.9);
    for (int i = 0; i < 7; ++i) {
      const double lo = fr3.limits().q_lower[i], hi = fr3.limits().q_upper[i];
      q[i] = lo + u(rng) * (hi - lo);
    }
    const JointVector<7> qdot = randomJoints(1.0);
    RobotTerms<7> t;
    fr3.computeTerms(q, qdot, t);
    TaskSpace<7> ts;
    computeTaskSpace(t, 0.0, ts);
    JointMatrix<7> c;
    TaskJacobian<7> jdot;
    test::chainMatrices(t.chain, c, jdot);
    const JointVector<7> c_qdot = test::christoffelCoriolis(fr3, q, qdot) * qdot;
    const JointMatrix<7> m_dot = test::inertiaRate(fr3, q, qdot);
    const TaskJacobian<7> jdot_fd = test::jacobianRate(fr3, q, qdot);
    worst_c = std::max(worst_c, (c * qdot - c_qdot).norm() / (1e-3 + c_qdot.norm()));
    worst_sym = std::max(worst_sym, (c + c.transpose() - m_dot).norm() / (1e-3 + m_dot.norm()));
    worst_jdot = std::max(worst_jdot, (jdot - jdot_fd).norm() / (1e-3 + jdot_fd.norm()));
    const JointMatrix<7> m_inv = t.inertia.inverse();
    const Mat6 lambda = (t.jacobian * m_inv * t.jacobian.transpose()).inverse();
    const Eigen::Matrix<double, 7, 6> jbar = m_inv * t.jacobian.transpose() * lambda;
    const Vec6 expected = jbar.transpose() * c_qdot - lambda * (jdot_fd * qdot);
    worst_task =
        std::max(worst_task, (taskCoriolisOfJoint(t, ts, qdot) - expected).norm() / (1e-3 + expected.norm()));
  }
  CHECK(worst_c < 1e-6);
  CHECK(worst_sym < 1e-6);
  CHECK(worst_jdot < 1e-6);
  CHECK(worst_task < 1e-6);
}
