// The CVODE plant against what it must equal, for both of its methods: the double integrator
// the drives-only gantry is (a closed form, interval by interval under the zero-order hold),
// and on the coupled gantry in contact the other method and the arm's energy balance
// recomputed here from the gantry's terms.
#include <CppUTest/TestHarness.h>

#include <cmath>

#include "tandem/plants/gantry.hpp"
#include "tandem/verification/cvode_plant.hpp"

using tandem::JointVector;
using tandem::RobotTerms;
using tandem::Vec6;
using tandem::plants::Gantry;
using tandem::plants::GantryInertias;
using tandem::verification::CvodeMethod;
using tandem::verification::CvodePlant;
using tandem::verification::CvodeTolerances;
using tandem::verification::Environment;
using tandem::verification::HeldInput;
using tandem::verification::WrenchEvent;

namespace {

constexpr double kDt = 1e-3;  // s, the sample interval
constexpr CvodeMethod kMethods[] = {CvodeMethod::kAdams, CvodeMethod::kBdf};

JointVector<6> vec(double a, double b, double c, double d, double e, double f) {
  JointVector<6> v;
  v << a, b, c, d, e, f;
  return v;
}

// The held torque of sample k: two torques in turn, so that every sample is a discontinuity.
JointVector<6> alternating(long k) {
  return k % 2 == 0 ? vec(3.0, -2.0, 45.0, 0.02, -0.01, 0.03) : vec(-1.0, 4.0, 35.0, -0.03, 0.02, 0.0);
}

// A stiff PD law about q_star with gravity compensated, from the gantry's own terms.
JointVector<6> pd(const Gantry<6>& robot, const JointVector<6>& q, const JointVector<6>& qdot,
                  const JointVector<6>& q_star) {
  RobotTerms<6> t;
  robot.computeTerms(q, qdot, t);
  const JointVector<6> k = vec(400.0, 400.0, 400.0, 4.0, 4.0, 4.0), d = vec(20.0, 20.0, 20.0, 0.2, 0.2, 0.2);
  return k.cwiseProduct(q_star - q) - d.cwiseProduct(qdot) + t.gravity;
}

double kinetic(const Gantry<6>& robot, const JointVector<6>& q, const JointVector<6>& qdot) {
  RobotTerms<6> t;
  robot.computeTerms(q, qdot, t);
  return 0.5 * qdot.dot(t.inertia * qdot);
}

double potential(const Gantry<6>& robot, const JointVector<6>& q) {
  RobotTerms<6> t;
  robot.computeTerms(q, JointVector<6>::Zero(), t);
  return t.gravity_potential;
}

}  // namespace

TEST_GROUP(CvodePlant){};

// Drives only: M = diag(4, 4, 4, 0.05, 0.05, 0.05), gravity 4 kg * 9.81 on z and nothing
// else (gantry.hpp), so over each interval q(t) = q + qdot h + a h^2 / 2 with a = M^-1 (tau - g).
TEST(CvodePlant, DrivesOnlyGantryIsTheDoubleIntegratorInClosedForm) {
  const Gantry<6> robot;  // GantryInertias::drivesOnly()
  const Environment nothing;
  const JointVector<6> mass = vec(4.0, 4.0, 4.0, 0.05, 0.05, 0.05),
                       gravity = vec(0.0, 0.0, 4.0 * 9.81, 0, 0, 0);
  for (CvodeMethod method : kMethods) {
    CvodePlant plant(robot, nothing, CvodeTolerances{}, method);
    JointVector<6> q = vec(0.1, -0.2, 0.3, 0.1, 0.2, -0.1), qdot = vec(0.05, 0.1, -0.2, 0.3, -0.1, 0.2);
    plant.reset(0.0, q, qdot);
    for (long k = 0; k < 300; ++k) {
      HeldInput in;
      in.tau = alternating(k);
      plant.advance(kDt, in);
      const JointVector<6> a = (in.tau - gravity).cwiseQuotient(mass);
      q += qdot * kDt + 0.5 * a * kDt * kDt;
      qdot += a * kDt;
    }
    DOUBLES_EQUAL(0.3, plant.time(), 1e-12);
    for (int i = 0; i < 6; ++i) {
      DOUBLES_EQUAL(q[i], plant.q()[i], 1e-8);  // m, rad: the position error adds up over the restarts
      DOUBLES_EQUAL(qdot[i], plant.qdot()[i], 1e-12);
    }
    // Nothing outside acts: no supply on either port; the energy balance's residual is the
    // integrator's error alone.
    DOUBLES_EQUAL(0.0, plant.energy().physical_supplied, 1e-15);
    DOUBLES_EQUAL(0.0, plant.energy().supplied, 1e-15);
    CHECK(plant.energy().integration_residual < 1e-7);  // J, over 300 intervals
  }
}

// The suite's coupled gantry pressed into the surface and pushed by a hand: the two methods
// agree, and each one's arm balances its energy as recomputed here,
//   T(end) - T(0) + P(end) - P(0) = sum_k tau_k^T (q_k+1 - q_k) + S_physical.
TEST(CvodePlant, MethodsAgreeAndBalanceTheArmsEnergyInContact) {
  const Gantry<6> robot(GantryInertias{}, Gantry<6>::wideLimits());
  Environment world;
  world.surface.present = true;
  world.surface.height = 0.27;  // m: the tool reaches it after about 0.15 s
  world.surface.coulomb = 0.3;
  WrenchEvent push;
  push.start = 0.05;
  push.duration = 0.1;
  push.rise = 0.02;
  push.wrench << 8.0, -5.0, -10.0, 0.3, 0.2, -0.4;
  world.human_events.push_back(push);
  const JointVector<6> q0 = vec(0.1, -0.2, 0.3, 0.1, 0.2, -0.1), qdot0 = vec(0.05, 0.1, -0.2, 0.3, -0.1, 0.2);
  const JointVector<6> q_star = vec(0.15, -0.15, 0.2, 0.0, 0.1, 0.0);  // below the surface: pressing

  JointVector<6> q_end[2], qdot_end[2];
  double supplied[2] = {0.0, 0.0};
  long evaluations[2] = {0, 0};
  for (int m = 0; m < 2; ++m) {
    CvodePlant plant(robot, world, CvodeTolerances{}, kMethods[m]);
    plant.reset(0.0, q0, qdot0);
    double held_work = 0.0, deepest = q0[2];
    for (long k = 0; k < 400; ++k) {
      HeldInput in;
      in.tau = pd(robot, plant.q(), plant.qdot(), q_star);
      const JointVector<6> q_before = plant.q();
      plant.advance(kDt, in);
      held_work += in.tau.dot(plant.q() - q_before);
      deepest = std::fmin(deepest, plant.q()[2]);
    }
    CHECK(deepest < world.surface.height);  // the tool touched the surface
    const double balance = kinetic(robot, plant.q(), plant.qdot()) - kinetic(robot, q0, qdot0) +
                           potential(robot, plant.q()) - potential(robot, q0) - held_work -
                           plant.energy().physical_supplied;
    // J, against about 1 J supplied by the hand and the surface.
    DOUBLES_EQUAL(0.0, balance, 5e-7);
    CHECK(std::fabs(plant.energy().physical_supplied) > 1e-3);  // the hand and the surface did work
    q_end[m] = plant.q();
    qdot_end[m] = plant.qdot();
    supplied[m] = plant.energy().physical_supplied;
    evaluations[m] = plant.rhsEvaluations();
  }
  for (int i = 0; i < 6; ++i) {
    DOUBLES_EQUAL(q_end[1][i], q_end[0][i], 1e-8);
    DOUBLES_EQUAL(qdot_end[1][i], qdot_end[0][i], 1e-7);
  }
  DOUBLES_EQUAL(supplied[1], supplied[0], 1e-8);
  // Adams needs no Jacobian: fewer right-hand sides than BDF's difference quotients and
  // Newton iterations (the reason it is the default).
  CHECK(evaluations[0] < evaluations[1]);
}
