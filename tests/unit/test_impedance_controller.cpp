#include <cmath>

#include "tandem/impedance_controller.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;

// Hand-worked values of eqs (21)-(22), (25) and (28) on the error and the physical port.
TEST_GROUP(ImpedanceController) {
  ImpedanceParams p;
  ImpedanceInput in;
  ImpedanceTerms out;
  TankFlows flows;
  Vec6 integral = Vec6::Zero();
  const double dt = 0.001;
  Pose pose, reference;  // xi and xi_ref
  void setup() override {
    pose.position = Vec3(0.01, 0, 0);
    in.xi_dot.setZero();  // the tick fills them; they have no default
    in.xi_dot_ref.setZero();
    in.w_ref.setZero();
    in.w_s.setZero();
  }
  void compute(TankPort port) {
    in.difference = poseDifference(pose, reference);
    computeImpedanceTerms(p, port, in, integral, out, flows);
  }
  Vec6 wrench() const { return out.passive + out.bracket + out.phi * in.w_ref; }
};

TEST(ImpedanceController, StiffnessTermsByHand) {
  compute(TankPort::kError);
  // w = -Kbar e + zeta (-K e) = -(50 + 800) * 0.01, eqs (21)-(22).
  DOUBLES_EQUAL(-8.5, wrench()[0], 1e-12);
  DOUBLES_EQUAL(0.0, flows.drawn(), 0.0);  // at rest nothing is drawn
  // Human authority halves K(t): -(50 + 400) * 0.01.
  in.alpha_h = 0.5;
  compute(TankPort::kError);
  DOUBLES_EQUAL(-4.5, wrench()[0], 1e-12);
  DOUBLES_EQUAL(400.0, variableStiffness(p, 0.5)[0], 0.0);
  DOUBLES_EQUAL(2.0 * std::sqrt(400.0), variableDamping(p, variableStiffness(p, 0.5))[0], 1e-12);
}

TEST(ImpedanceController, DampingAndTankPowerByHand) {
  in.xi_dot.head<3>() = Vec3(0.1, 0, 0);
  compute(TankPort::kError);
  const double d = 2.0 * std::sqrt(800.0);
  // Spring -8, damper -d 0.1 on the port velocity e_dot = 0.1.
  DOUBLES_EQUAL(-0.1 * -8.0, flows.spring, 1e-12);
  DOUBLES_EQUAL(0.1 * d * 0.1, flows.damper, 1e-12);
  DOUBLES_EQUAL(0.1 * (-8.0 - d * 0.1), flows.drawn(), 1e-12);
  DOUBLES_EQUAL(14.0 * 0.01, flows.inflow(), 1e-12);
  DOUBLES_EQUAL(-0.5 - 1.4 - 8.0 - d * 0.1, wrench()[0], 1e-12);
}

TEST(ImpedanceController, ThePhysicalPortPaysTheMovingReference) {
  // The robot at rest, the reference moving at 0.1 m/s along x with e = 0.01 m: on the
  // error port e_dot = -0.1 and the bracket draws e_dot^T (.); on the physical port the
  // robot does not move, so only the reference's Kbar, Dbar terms count.
  in.xi_dot_ref.head<3>() = Vec3(0.1, 0, 0);
  compute(TankPort::kPhysical);
  DOUBLES_EQUAL(0.0, flows.spring + flows.damper + flows.w_ref + flows.k_w + flows.k_i, 0.0);
  DOUBLES_EQUAL(14.0 * 0.01, flows.dissipation, 1e-12);
  // xi_dot_ref^T (s_bar + Dbar e_dot) = 0.1 (50 * 0.01 + 14 * -0.1)
  DOUBLES_EQUAL(0.1 * (0.5 - 1.4), flows.reference, 1e-12);
  // The flows add up to -(xi_dot^T w + e_dot^T s_bar) = -(0 + -0.1 * 0.5).
  DOUBLES_EQUAL(0.05, flows.inflow() - flows.drawn(), 1e-12);
  compute(TankPort::kError);
  DOUBLES_EQUAL(0.0, flows.reference, 0.0);
  DOUBLES_EQUAL(-0.1 * (-8.0 + 2.0 * std::sqrt(800.0) * 0.1), flows.drawn(), 1e-12);
}

TEST(ImpedanceController, ReferenceWrenchAndPhiByHand) {
  pose.position.setZero();
  in.w_ref = (Vec6() << 0, 0, -10, 0, 0, 0).finished();
  in.w_s = (Vec6() << 0, 0, -8, 0, 0, 0).finished();
  in.beta = 1.0;
  in.xi_dot.head<3>() = Vec3(0, 0, -0.01);  // v^T w_ref = 0.1 >= 0: phi = 0
  compute(TankPort::kError);
  DOUBLES_EQUAL(0.0, out.phi, 0.0);
  const double d = 2.0 * std::sqrt(800.0);
  // -Dbar edot - D edot + w_ref + K_w (w_ref - w_s), K_i times the zero integral.
  DOUBLES_EQUAL(14.0 * 0.01 + d * 0.01 - 10.0 + 0.5 * -2.0, wrench()[2], 1e-12);
  DOUBLES_EQUAL(-(-0.01 * -10.0), flows.w_ref, 1e-12);
  DOUBLES_EQUAL(-(-0.01 * 0.5 * -2.0), flows.k_w, 1e-12);
  integrateForce(p, dt, out.e_w, integral);
  DOUBLES_EQUAL(-2.0 * dt, integral[2], 1e-15);
  // Moving against w_ref (v^T w_ref < 0): phi = 1, eq (28); w_ref leaves the bracket.
  in.xi_dot.head<3>() = Vec3(0, 0, 0.01);
  compute(TankPort::kPhysical);
  DOUBLES_EQUAL(1.0, out.phi, 0.0);
  DOUBLES_EQUAL(0.1, flows.phi, 1e-12);  // -phi v^T w_ref
  DOUBLES_EQUAL(0.0, flows.w_ref, 0.0);
  DOUBLES_EQUAL(14.0 * 1e-4 + 0.1, flows.inflow(), 1e-12);
}

TEST(ImpedanceController, TheLowImpedanceWrenchDissipates) {
  in.xi_dot.head<3>() = Vec3(0.2, 0, 0.05);
  in.xi_dot_ref.head<3>() = Vec3(-0.3, 0, 0);  // ignored: the reference stands still
  in.w_ref = (Vec6() << 0, 0, -10, 0, 0, 0).finished();
  in.difference = poseDifference(pose, reference);
  const Vec6 w = lowImpedanceWrench(p, in, out, flows);
  DOUBLES_EQUAL(-50.0 * 0.01 - 14.0 * 0.2, w[0], 1e-12);
  DOUBLES_EQUAL(-14.0 * 0.05 - 10.0, w[2], 1e-12);  // moving up against w_ref: phi = 1
  DOUBLES_EQUAL(14.0 * (0.04 + 0.0025), flows.dissipation, 1e-12);
  DOUBLES_EQUAL(0.5, flows.phi, 1e-12);
  DOUBLES_EQUAL(0.2, out.e_dot[0], 0.0);
}

TEST(ImpedanceController, IntegralAntiWindupClamps) {
  in.w_ref = (Vec6() << 0, 0, -10, 0, 0, 0).finished();
  compute(TankPort::kPhysical);
  for (int i = 0; i < 100000; ++i) integrateForce(p, dt, out.e_w, integral);
  DOUBLES_EQUAL(-p.integral_limit[2], integral[2], 1e-12);  // clamped
}

TEST(ImpedanceController, ValidationNamesTheField) {
  CHECK(validate(p).ok());
  ImpedanceParams bad = p;
  bad.k_max[3] = -1.0;
  STRCMP_EQUAL("impedance.k_max", validate(bad).field);
  bad = p;
  bad.k_bar[0] = 0.0;
  STRCMP_EQUAL("impedance.k_bar", validate(bad).field);
  bad = p;
  bad.d_bar[5] = NAN;
  STRCMP_EQUAL("impedance.d_bar", validate(bad).field);
  bad = p;
  bad.damping_ratio = 0.0;
  STRCMP_EQUAL("impedance.damping_ratio", validate(bad).field);
  bad = p;
  bad.k_w[0] = -1.0;
  STRCMP_EQUAL("impedance.k_w", validate(bad).field);
  bad = p;
  bad.k_i[0] = INFINITY;
  STRCMP_EQUAL("impedance.k_i", validate(bad).field);
  bad = p;
  bad.integral_limit[0] = -1.0;
  STRCMP_EQUAL("impedance.integral_limit", validate(bad).field);
}
