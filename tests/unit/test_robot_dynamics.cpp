// The generated Franka Research 3 dynamics against orocos-KDL on random configurations.
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <random>

#include "support/chain_matrices.hpp"
#include "support/fixtures.hpp"
#include "support/kdl_chain.hpp"
#include "support/relative_error.hpp"
#include "tandem/plants/gantry.hpp"
#include "tandem/robots/Fr3_dynamics.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;
using test::relativeError;

namespace {

using test::N;

}  // namespace

TEST_GROUP(RobotDynamics) {
  codegen::RobotDescription description =
      codegen::readRobotDescription(test::sourcePath("model/robots/fr3.urdf"), "fr3_flange");
};

TEST(RobotDynamics, DescriptionHasThePublishedFigures) {
  LONGS_EQUAL(7, description.joints.size());
  DOUBLES_EQUAL(0.333, description.joints[0].origin_position.z(), 0.0);
  DOUBLES_EQUAL(-0.1518, description.joints[3].upper, 0.0);
  DOUBLES_EQUAL(12.0, description.joints[6].effort, 0.0);
  DOUBLES_EQUAL(0.107, description.flange_position.z(), 0.0);
  DOUBLES_EQUAL(0.6271432862 + 0.6, description.joints[6].body.mass, 1e-12);  // link 7 with the tool
  const robots::Fr3 fr3;
  DOUBLES_EQUAL(4.5169, fr3.limits().q_upper[5], 0.0);
  DOUBLES_EQUAL(1000.0, fr3.limits().dtau_max[0], 0.0);
  DOUBLES_EQUAL(0.1, robots::Fr3::kArmature, 0.0);
}

TEST(RobotDynamics, EqualsKdlOnAThousandRandomConfigurations) {
  const KDL::Chain chain = test::kdlChain(description);
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainJntToJacSolver jac(chain);
  KDL::ChainJntToJacDotSolver jac_dot(chain);
  KDL::ChainDynParam dyn(chain, KDL::Vector(0, 0, -robots::Fr3::kGravity));
  const robots::Fr3 fr3;
  std::mt19937 rng(99);
  double worst[6] = {0, 0, 0, 0, 0, 0};
  for (int trial = 0; trial < 1000; ++trial) {
    KDL::JntArray q(N), qd(N), c(N), g(N);
    JointVector<N> qe, qde;
    for (int i = 0; i < N; ++i) {
      qe[i] = std::uniform_real_distribution<double>(fr3.limits().q_lower[i], fr3.limits().q_upper[i])(rng);
      qde[i] = std::uniform_real_distribution<double>(-1.0, 1.0)(rng) * fr3.limits().qdot_max[i];
      q(i) = qe[i];
      qd(i) = qde[i];
    }
    RobotTerms<N> t;
    fr3.computeTerms(qe, qde, t);
    JointMatrix<N> coriolis;
    TaskJacobian<N> jacobian_dot;
    test::chainMatrices(t.chain, coriolis, jacobian_dot);
    KDL::Frame f;
    fk.JntToCart(q, f);
    KDL::Jacobian j(N), jd(N);
    jac.JntToJac(q, j);
    jac_dot.JntToJacDot(KDL::JntArrayVel(q, qd), jd);
    KDL::JntSpaceInertiaMatrix m(N);
    dyn.JntToMass(q, m);
    dyn.JntToCoriolis(q, qd, c);
    dyn.JntToGravity(q, g);
    Mat3 r;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) r(a, b) = f.M(a, b);
    worst[0] = std::max(worst[0], relativeError(t.flange.position, Vec3(f.p.x(), f.p.y(), f.p.z())) +
                                      relativeError(t.flange.orientation.toRotationMatrix(), r));
    worst[1] = std::max(worst[1], relativeError(t.jacobian, j.data));
    worst[2] = std::max(worst[2], relativeError(jacobian_dot, jd.data));
    // KDL models the links only: the generated M carries the rotor inertia on its diagonal.
    const JointMatrix<N> links = t.inertia - robots::Fr3::kArmature * JointMatrix<N>::Identity();
    worst[3] = std::max(worst[3], relativeError(links, m.data));
    worst[4] = std::max(worst[4], relativeError(coriolis * qde, c.data));
    worst[4] = std::max(worst[4], relativeError(test::coriolisTimesQdot(t, qde), c.data));
    worst[5] = std::max(worst[5], relativeError(t.gravity, g.data));
  }
  std::printf("\nlargest relative error vs KDL: pose %.2e, J %.2e, Jdot %.2e, M %.2e, C qdot %.2e, g %.2e\n",
              worst[0], worst[1], worst[2], worst[3], worst[4], worst[5]);
  for (double w : worst) CHECK(w <= 1e-9);
}

TEST(RobotDynamics, CoriolisMatrixMakesMdotMinusTwoCSkew) {
  const robots::Fr3 fr3;
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    JointVector<N> q, qd;
    for (int i = 0; i < N; ++i) {
      q[i] = std::uniform_real_distribution<double>(fr3.limits().q_lower[i], fr3.limits().q_upper[i])(rng);
      qd[i] = std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
    }
    RobotTerms<N> t, t1, t0;
    fr3.computeTerms(q, qd, t);
    const double h = 1e-6;
    fr3.computeTerms(q + h * qd, qd, t1);
    fr3.computeTerms(q - h * qd, qd, t0);
    const JointMatrix<N> mdot = (t1.inertia - t0.inertia) / (2 * h);
    JointMatrix<N> coriolis;
    TaskJacobian<N> jacobian_dot;
    test::chainMatrices(t.chain, coriolis, jacobian_dot);
    const JointMatrix<N> s = mdot - 2.0 * coriolis;
    CHECK((s + s.transpose()).cwiseAbs().maxCoeff() < 1e-7 * (1.0 + mdot.cwiseAbs().maxCoeff()));
  }
}

// The gravity potential P that the tank's books use (held_work.hpp): its central finite
// differences are g, which equals KDL's above; the gantry's too (its constant does not
// matter: the books take differences).
TEST(RobotDynamics, TheGravityPotentialsGradientIsGravity) {
  const robots::Fr3 fr3;
  const plants::Gantry<7> gantry;
  std::mt19937 rng(17);
  double worst = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    JointVector<N> q;
    for (int i = 0; i < N; ++i) {
      q[i] = std::uniform_real_distribution<double>(fr3.limits().q_lower[i], fr3.limits().q_upper[i])(rng);
    }
    const auto check = [&](const auto& robot, const JointVector<N>& at) {
      RobotTerms<N> t;
      robot.computeTerms(at, JointVector<N>::Zero(), t);
      JointVector<N> fd;
      const double h = 1e-6;
      for (int i = 0; i < N; ++i) {
        RobotTerms<N> plus, minus;
        JointVector<N> qp = at, qm = at;
        qp[i] += h;
        qm[i] -= h;
        robot.computeTerms(qp, JointVector<N>::Zero(), plus);
        robot.computeTerms(qm, JointVector<N>::Zero(), minus);
        fd[i] = (plus.gravity_potential - minus.gravity_potential) / (2.0 * h);
      }
      const double error = (fd - t.gravity).norm() / (1.0 + t.gravity.norm());
      worst = std::max(worst, error);
      CHECK(error < 1e-7);
    };
    check(fr3, q);
    JointVector<N> qg = q;
    qg.head<3>() *= 0.2;  // the gantry's carriages in their travel
    check(gantry, qg);
  }
  std::printf("\ngravity potential: largest relative error of its gradient against g %.2e\n", worst);
}
