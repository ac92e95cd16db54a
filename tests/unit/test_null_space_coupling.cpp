// Eq (20) on the redundant Franka Research 3: the task-space error dynamics the paper's
// passivity argument uses, M_x e_ddot + C_x e_dot = (wrench beyond the feed-forward), hold
// for the joint-space arm when the controller feeds forward taskCoriolisFeedForward, and
// Mdot_x - 2 C_x is skew for the core's C_x.
#include <random>

#include "support/finite_difference_terms.hpp"
#include "tandem/robots/Fr3_dynamics.hpp"
#include "tandem/task_space.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;

TEST_GROUP(NullSpaceCoupling) {
  const robots::Fr3 fr3;
  std::mt19937 rng{11};
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  JointVector<7> randomPosture() {
    JointVector<7> q;
    for (int i = 0; i < 7; ++i) q[i] = 0.8 * uniform(fr3.limits().q_lower[i], fr3.limits().q_upper[i]);
    return q;
  }
  Vec6 randomVector(double scale) {
    Vec6 v;
    for (int i = 0; i < 6; ++i) v[i] = uniform(-scale, scale);
    return v;
  }
  // M_x (xi_ddot - xi_ddot_ref) + C_x e_dot of the arm driven by `wrench` (no gravity, no
  // null-space torque): zero when the wrench cancels the model terms of eq (20) exactly. The
  // arm's own acceleration comes from oracles independent of the core's chain products: its
  // Coriolis vector C qdot from Christoffel symbols of finite differences of M, and
  // xi_ddot = J qddot + Jdot qdot with Jdot from finite differences of J.
  Vec6 errorDynamicsResidual(const RobotTerms<7>& t, const TaskSpace<7>& ts, const JointVector<7>& q,
                             const JointVector<7>& qdot, const Vec6& xi_ddot_ref, const Vec6& e_dot,
                             const Vec6& wrench) {
    const JointVector<7> tau = jointTorque(t, ts, wrench, JointVector<7>(JointVector<7>::Zero()));
    const JointVector<7> coriolis_qdot = test::christoffelCoriolis(fr3, q, qdot) * qdot;
    const JointVector<7> qddot = t.inertia.llt().solve(JointVector<7>(tau - coriolis_qdot));
    const Vec6 xi_ddot = t.jacobian * qddot + test::jacobianRate(fr3, q, qdot) * qdot;
    return lambdaMatrix(ts) * (xi_ddot - xi_ddot_ref) + taskCoriolis(t, ts, e_dot);
  }
};

TEST(NullSpaceCoupling, TheFeedForwardLeavesThePapersErrorDynamics) {
  double worst_with = 0.0, smallest_without = 1e300;
  for (int trial = 0; trial < 100; ++trial) {
    const JointVector<7> q = randomPosture();
    JointVector<7> qdot;
    for (int i = 0; i < 7; ++i) qdot[i] = uniform(-1.0, 1.0);
    RobotTerms<7> t;
    fr3.computeTerms(q, qdot, t);
    TaskSpace<7> ts;
    computeTaskSpace(t, 0.0, ts);
    // The null-space velocity is not small: the coupling has something to act on.
    const JointVector<7> v_n = qdot - applyJbar(ts, Vec6(t.jacobian * qdot));
    CHECK(v_n.norm() > 1e-3 * qdot.norm());
    const Vec6 xi_dot_ref = randomVector(0.3), xi_ddot_ref = randomVector(1.0);
    const Vec6 e_dot = t.jacobian * qdot - xi_dot_ref;
    const Vec6 feed_forward = lambdaMatrix(ts) * xi_ddot_ref + taskCoriolisFeedForward(t, ts, qdot, e_dot);
    const Vec6 r = errorDynamicsResidual(t, ts, q, qdot, xi_ddot_ref, e_dot, feed_forward);
    worst_with = std::max(worst_with, r.norm() / (1.0 + feed_forward.norm()));
    // C_x xi_dot_ref alone (the coupling to v_n left out) does not cancel them.
    const Vec6 without = lambdaMatrix(ts) * xi_ddot_ref + taskCoriolis(t, ts, xi_dot_ref);
    smallest_without =
        std::min(smallest_without, errorDynamicsResidual(t, ts, q, qdot, xi_ddot_ref, e_dot, without).norm());
  }
  CHECK(worst_with < 1e-6);  // the finite differences' error
  CHECK(smallest_without > 1e-4);
}

TEST(NullSpaceCoupling, MdotxMinusTwoCxIsSkew) {
  for (int trial = 0; trial < 100; ++trial) {
    const JointVector<7> q = randomPosture();
    JointVector<7> qdot;
    for (int i = 0; i < 7; ++i) qdot[i] = uniform(-1.0, 1.0);
    RobotTerms<7> t, t1, t0;
    const double h = 1e-6;
    fr3.computeTerms(q, qdot, t);
    fr3.computeTerms(q + h * qdot, qdot, t1);
    fr3.computeTerms(q - h * qdot, qdot, t0);
    TaskSpace<7> ts, ts1, ts0;
    computeTaskSpace(t, 0.0, ts);
    computeTaskSpace(t1, 0.0, ts1);
    computeTaskSpace(t0, 0.0, ts0);
    const Mat6 lambda_dot = (lambdaMatrix(ts1) - lambdaMatrix(ts0)) / (2 * h);
    const Vec6 v = randomVector(1.0);
    const double quadratic = v.dot(lambda_dot * v) - 2.0 * v.dot(taskCoriolis(t, ts, v));
    CHECK(std::abs(quadratic) < 1e-6 * (1.0 + lambda_dot.norm() * v.squaredNorm()));
  }
}
