#include <cmath>

#include "tandem/energy_tank.hpp"
#include "tandem/held_work.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;

TEST_GROUP(EnergyTank) { TankParams p; };  // psi in [10, 100]

TEST(EnergyTank, PaysForNonPassiveActionByHand) {
  // psi = 50, P_in = 100 W, P_u = 1000 W over 1 ms: 50 + 0.1 - 1 = 49.1, eq (25).
  const TankStep s = stepTank(p, 50.0, 0.001, 100.0, 1000.0);
  DOUBLES_EQUAL(1.0, s.zeta, 0.0);
  DOUBLES_EQUAL(1.0, s.gamma, 0.0);
  DOUBLES_EQUAL(49.1, s.psi_next, 1e-12);
}

TEST(EnergyTank, RefusesWhatWouldCrossTheLowerThreshold) {
  // 10.5 + 0.1 - 1 < 10: zeta = 0 and only the dissipation flows in, eq (27).
  const TankStep s = stepTank(p, 10.5, 0.001, 100.0, 1000.0);
  DOUBLES_EQUAL(0.0, s.zeta, 0.0);
  DOUBLES_EQUAL(10.6, s.psi_next, 1e-12);
  // Exactly at the threshold it is still allowed.
  const TankStep edge = stepTank(p, 10.9, 0.001, 100.0, 1000.0);
  DOUBLES_EQUAL(1.0, edge.zeta, 0.0);
  CHECK(edge.psi_next >= p.psi_low);
}

TEST(EnergyTank, ReturnedEnergyIsAlwaysAccepted) {
  const TankStep s = stepTank(p, 10.0, 0.001, 0.0, -500.0);  // the bracket dissipates
  DOUBLES_EQUAL(1.0, s.zeta, 0.0);
  DOUBLES_EQUAL(10.5, s.psi_next, 1e-12);
}

TEST(EnergyTank, NeverExceedsTheUpperThreshold) {
  DOUBLES_EQUAL(100.0, stepTank(p, 99.99, 0.001, 100.0, 0.0).psi_next, 0.0);
  DOUBLES_EQUAL(100.0, stepTank(p, 100.0, 0.001, 0.0, -1000.0).psi_next, 0.0);
  const TankStep over = stepTank(p, 100.5, 0.001, 100.0, 0.0);  // gamma = 0 above it, eq (26)
  DOUBLES_EQUAL(0.0, over.gamma, 0.0);
  DOUBLES_EQUAL(100.0, over.psi_next, 0.0);
}

TEST(EnergyTank, BoundsHoldOverLongRandomSequences) {
  unsigned state = 12345u;
  auto rnd = [&state]() {
    state = state * 1664525u + 1013904223u;
    return (state >> 8) / 16777216.0;
  };
  double psi = p.psi_initial;
  for (int i = 0; i < 200000; ++i) {
    const double p_in = 200.0 * rnd() * rnd();
    const double p_u = 4000.0 * (rnd() - 0.4);
    const double dt = 1e-4 + 0.01 * rnd();
    psi = stepTank(p, psi, dt, p_in, p_u).psi_next;
    CHECK(psi >= p.psi_low && psi <= p.psi_high);
  }
}

TEST(EnergyTank, ValidationNamesTheField) {
  CHECK(validate(p).ok());
  TankParams bad = p;
  bad.psi_low = 0.0;
  STRCMP_EQUAL("tank.psi_low", validate(bad).field);
  bad = p;
  bad.psi_high = 5.0;
  STRCMP_EQUAL("tank.psi_high", validate(bad).field);
  bad = p;
  bad.psi_initial = 200.0;
  STRCMP_EQUAL("tank.psi_initial", validate(bad).field);
  bad.psi_initial = NAN;
  STRCMP_EQUAL("tank.psi_initial", validate(bad).field);
}

TEST(EnergyTank, NegativeControlRulesAreRejectedAndBehaveAsNamed) {
  TankParams control = p;
  control.rule = TankRule::kSampledContinuous;
  STRCMP_EQUAL("tank.rule", validate(control).field);
  // Sampled eq (27): psi_k = 10.5 >= psi_low, so zeta = 1 and psi falls below psi_low.
  TankStep s = stepTank(control, 10.5, 0.001, 100.0, 1000.0);
  DOUBLES_EQUAL(1.0, s.zeta, 0.0);
  DOUBLES_EQUAL(9.6, s.psi_next, 1e-12);
  // Below psi_low it refuses.
  s = stepTank(control, 9.6, 0.001, 100.0, 1000.0);
  DOUBLES_EQUAL(0.0, s.zeta, 0.0);
  control.rule = TankRule::kDisabled;
  STRCMP_EQUAL("tank.rule", validate(control).field);
  s = stepTank(control, 9.6, 0.001, 0.0, 1e4);
  DOUBLES_EQUAL(1.0, s.zeta, 0.0);
  DOUBLES_EQUAL(-0.4, s.psi_next, 1e-12);
}

TEST(EnergyTank, ANaNNeverFillsTheTank) {
  // std::min(psi_high, NaN) is psi_high: a NaN psi or inflow would have become a full tank.
  const TankStep nan_psi = stepTank(p, NAN, 0.001, 100.0, 10.0);
  DOUBLES_EQUAL(0.0, nan_psi.zeta, 0.0);
  CHECK(std::isnan(nan_psi.psi_next));
  const TankStep nan_in = stepTank(p, 50.0, 0.001, NAN, 10.0);
  DOUBLES_EQUAL(0.0, nan_in.zeta, 0.0);
  CHECK(std::isnan(nan_in.psi_next));
  // A NaN draw is a fault too: zeta = 0 and a NaN psi (a step that only refused the draw
  // would read as an empty tank, and the tick would go on in low impedance).
  const TankStep nan_u = stepTank(p, 50.0, 0.001, 100.0, NAN);
  DOUBLES_EQUAL(0.0, nan_u.zeta, 0.0);
  CHECK(std::isnan(nan_u.psi_next));
}

// The held command's books by hand (held_work.hpp), psi in [10, 100].
TEST(EnergyTank, TheHeldWorkIsBookedCappedAndFloored) {
  const DoubleArithmetic a;
  BookingOf<double> b = bookWork(a, 10.0, 100.0, 50.0, 2.5);  // the command did 2.5 J
  DOUBLES_EQUAL(47.5, b.psi_next, 0.0);
  DOUBLES_EQUAL(0.0, b.discarded + b.unpaid, 0.0);
  b = bookWork(a, 10.0, 100.0, 99.0, -3.0);  // the dampers took 3 J: 2 J above psi_high go
  DOUBLES_EQUAL(100.0, b.psi_next, 0.0);
  DOUBLES_EQUAL(2.0, b.discarded, 0.0);
  b = bookWork(a, 10.0, 100.0, 11.0, 1.5);  // 0.5 J more than the tank held: flagged
  DOUBLES_EQUAL(10.0, b.psi_next, 0.0);
  DOUBLES_EQUAL(0.5, b.unpaid, 0.0);
  for (double unknown : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {  // not known: psi kept, all of it unpaid
    b = bookWork(a, 10.0, 100.0, 30.0, unknown);
    DOUBLES_EQUAL(30.0, b.psi_next, 0.0);
    CHECK(std::isinf(b.unpaid));
  }
  // The negative controls' rules keep account only: no floor at psi_low.
  b = bookWork(a, 10.0, 100.0, 11.0, 1.5, TankRule::kDisabled);
  DOUBLES_EQUAL(9.5, b.psi_next, 0.0);
  DOUBLES_EQUAL(0.0, b.unpaid, 0.0);
  CHECK(admits(a, 10.0, 10.5, 0.5));
  CHECK(!admits(a, 10.0, 10.5, 0.5000001));
  CHECK(!admits(a, 10.0, 50.0, std::nan("")));
  TankParams sampled = p;
  sampled.booking = TankBooking::kSampledPower;
  STRCMP_EQUAL("tank.booking", validate(sampled).field);
}

// The reserve by hand: one joint, 2 Nm beyond gravity and the spring, 3 rad/s, 1 ms, a unit
// Jacobian column and no spring: 6 mJ.
TEST(EnergyTank, TheReserveIsTheWorstWorkOfOnePeriod) {
  JointVector<1> tau_nc, v_max;
  tau_nc << -2.0;
  v_max << 3.0;
  TaskJacobian<1> j = TaskJacobian<1>::Zero();
  j(0, 0) = 1.0;
  DOUBLES_EQUAL(0.006, periodReserve(0.001, tau_nc, v_max, j, Vec6::Zero(), Vec6::Zero(), Vec6::Zero()),
                1e-15);
  // A 1000 N/m spring at 4 N with the reference moving away at 0.5 m/s: + 2 mJ first order,
  // + 1/2 (1 ms)^2 1000 (3 + 0.5)^2 = 6.125 mJ second order.
  Vec6 k = Vec6::Zero(), s = Vec6::Zero(), v = Vec6::Zero();
  k[0] = 1000.0;
  s[0] = 4.0;
  v[0] = 0.5;
  DOUBLES_EQUAL(0.006 + 0.002 + 0.006125, periodReserve(0.001, tau_nc, v_max, j, k, s, v), 1e-15);
}
