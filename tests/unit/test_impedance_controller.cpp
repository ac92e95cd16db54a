#include <cmath>

#include "tandem/impedance_controller.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;

TEST_GROUP(ImpedanceController) {
  ImpedanceParams p;
  TankParams tank;
  ImpedanceInput in;
  ImpedanceOutput out;
  Vec6 integral = Vec6::Zero();
  const double dt = 0.001;
  void setup() override { in.pose.position = Vec3(0.01, 0, 0); }
};

TEST(ImpedanceController, StiffnessTermsByHand) {
  computeImpedance(p, tank, dt, in, 50.0, integral, out);
  // w = -Kbar e + zeta (-K e) = -(50 + 800) * 0.01, eqs (21)-(22).
  DOUBLES_EQUAL(-8.5, out.wrench[0], 1e-12);
  DOUBLES_EQUAL(1.0, out.zeta, 0.0);
  DOUBLES_EQUAL(0.0, out.power_u, 0.0);
  DOUBLES_EQUAL(50.0, out.psi_next, 0.0);
  // Human authority halves K(t): -(50 + 400) * 0.01.
  in.alpha_h = 0.5;
  computeImpedance(p, tank, dt, in, 50.0, integral, out);
  DOUBLES_EQUAL(-4.5, out.wrench[0], 1e-12);
}

TEST(ImpedanceController, DampingAndTankPowerByHand) {
  in.twist.linear = Vec3(0.1, 0, 0);
  computeImpedance(p, tank, dt, in, 50.0, integral, out);
  const double d = 2.0 * std::sqrt(800.0);
  const double bracket = -8.0 - d * 0.1;
  DOUBLES_EQUAL(0.1 * bracket, out.power_u, 1e-12);
  DOUBLES_EQUAL(14.0 * 0.01, out.power_in, 1e-12);
  DOUBLES_EQUAL(50.0 + dt * (0.14 - 0.1 * bracket), out.psi_next, 1e-12);  // eq (25)
  DOUBLES_EQUAL(-0.5 - 1.4 + bracket, out.wrench[0], 1e-12);
}

TEST(ImpedanceController, ReferenceWrenchAndPhiByHand) {
  in.pose.position.setZero();
  in.w_ref = (Vec6() << 0, 0, -10, 0, 0, 0).finished();
  in.w_s = (Vec6() << 0, 0, -8, 0, 0, 0).finished();
  in.beta = 1.0;
  in.twist.linear = Vec3(0, 0, -0.01);  // edot^T w_ref = 0.1 >= 0: phi = 0
  computeImpedance(p, tank, dt, in, 50.0, integral, out);
  DOUBLES_EQUAL(0.0, out.phi, 0.0);
  const double d = 2.0 * std::sqrt(800.0);
  // -Dbar edot - D edot + w_ref + K_w (w_ref - w_s), K_i times the zero integral.
  DOUBLES_EQUAL(14.0 * 0.01 + d * 0.01 - 10.0 + 0.5 * -2.0, out.wrench[2], 1e-12);
  DOUBLES_EQUAL(-2.0 * dt, integral[2], 1e-15);  // integrated after use
  // Moving against w_ref (edot^T w_ref < 0): phi = 1, eq (28); with a large force error the
  // bracket would draw more than flows in at psi_low, so zeta = 0, but w_ref stays.
  in.twist.linear = Vec3(0, 0, 0.01);
  in.w_s[2] = -100.0;
  computeImpedance(p, tank, dt, in, tank.psi_low, integral, out);
  DOUBLES_EQUAL(1.0, out.phi, 0.0);
  DOUBLES_EQUAL(0.0, out.zeta, 0.0);
  DOUBLES_EQUAL(-14.0 * 0.01 - 10.0, out.wrench[2], 1e-12);
  DOUBLES_EQUAL(14.0 * 1e-4 + 0.1, out.power_in, 1e-12);
  DOUBLES_EQUAL(-2.0 * dt, integral[2], 1e-15);  // frozen while zeta = 0
}

TEST(ImpedanceController, IntegralAntiWindup) {
  in.w_ref = (Vec6() << 0, 0, -10, 0, 0, 0).finished();
  in.beta = 0.0;
  computeImpedance(p, tank, dt, in, 50.0, integral, out);
  DOUBLES_EQUAL(0.0, integral[2], 0.0);  // frozen while beta = 0
  in.beta = 1.0;
  for (int i = 0; i < 100000; ++i) computeImpedance(p, tank, dt, in, 50.0, integral, out);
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
