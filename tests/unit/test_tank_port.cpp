// The physical port on the redundant Franka Research 3: every tick, the tank's change is
// exactly what the command delivers to the arm's real motion, less the storage rate of the
// Kbar spring, with the oracle computed from the outside of the controller:
//   psi_k+1 - psi_k = -dt (qdot^T (tau - g(q)) + dU/dt)
// with tau the command the arm receives (after the limits), g from the robot model and dU/dt
// a central finite difference of the spring's potential (springEnergy) along the measured
// and the reference motion. Ticks where the psi_high cap let energy go, or where the tank
// could not pay the limits, are excluded (and counted).
#include <random>

#include "Fr3_dynamics.hpp"
#include "support/fixtures.hpp"
#include "tandem/controller.hpp"
#include "tandem/so3.hpp"
#include "tandem/spatial_spring.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;

namespace {

Pose moved(const Pose& p, const Vec3& v, const Vec3& w, double h) {
  Pose out;
  out.position = p.position + h * v;
  out.orientation = (expMap(h * w) * p.orientation).normalized();
  return out;
}

}  // namespace

TEST_GROUP(TankPort) {
  const robots::Fr3 fr3;
  std::mt19937 rng{5};
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
};

TEST(TankPort, ThePhysicalTankPaysExactlyWhatTheCommandDelivers) {
  auto circle = test::circleDemonstration(120, 0.1);
  const Demonstration& demo = circle->demonstration();
  long checked = 0, low = 0, limited = 0, skipped = 0;
  double worst = 0.0;
  for (int run = 0; run < 20; ++run) {
    ControllerParams<7> p;
    p.tank.port = TankPort::kPhysical;
    p.tank.psi_low = 1.0;
    p.tank.psi_high = 40.0;
    p.tank.psi_resume = 2.0;
    p.tank.psi_initial = run % 2 ? 1.0 : 20.0;
    p.null_space.posture << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
    p.reference.anchor_gain = run % 3 == 0 ? 0.5 : 0.0;
    ControllerState<7> s;
    Placement placement = test::identityPlacement(demo);
    placement.world_origin = Vec3(0.45, 0.0, 0.45);
    ControllerModel<robots::Fr3> model;
    CHECK(initialize(fr3, p, demo, placement, model, s).ok());
    Measurement<7> m;
    Command<7> cmd;
    m.q = p.null_space.posture;
    JointVector<7> drift;
    for (int j = 0; j < 7; ++j) drift[j] = uniform(-0.3, 0.3);
    for (int k = 0; k < 400; ++k) {
      m.counter = static_cast<std::uint32_t>(k + 1);
      for (int j = 0; j < 7; ++j) m.qdot[j] = drift[j] * std::sin(0.01 * k + j) + uniform(-0.05, 0.05);
      m.q += p.dt * m.qdot;
      const bool push = (k / 50) % 3 == 1;
      for (int j = 0; j < 6; ++j) {
        m.w_s[j] = uniform(-3.0, 3.0);
        m.w_est[j] = m.w_s[j] + (push ? uniform(-40.0, 40.0) : 0.0);
      }
      const Pose reference_before = s.reference.pose;
      const bool primed = s.reference.primed;
      const double psi_before = s.psi;
      tick(model, s, m, cmd);
      LONGS_EQUAL(0, cmd.status & kStatusSafeState);
      low += (cmd.status & kStatusTankDepleted) != 0;
      limited += (cmd.status & (kStatusTorqueLimited | kStatusRateLimited)) != 0;
      if (!primed || s.tank_flows.cap != 0.0 || (cmd.status & kStatusLimiterUnpaid) != 0) {
        ++skipped;
        continue;
      }
      RobotTerms<7> t;
      fr3.computeTerms(m.q, m.qdot, t);
      const Vec6 xi_dot = t.jacobian * m.qdot;
      // The reference's velocity this tick: the twist the tick used, or in low impedance the pull.
      const Twist v_ref = s.low_impedance ? s.reference.twist : s.reference_twist;
      const double h = 1e-6;
      const double du_dt =
          (springEnergy(p.impedance.k_bar, moved(t.flange, xi_dot.head<3>(), xi_dot.tail<3>(), h),
                        moved(reference_before, v_ref.linear, v_ref.angular, h)) -
           springEnergy(p.impedance.k_bar, moved(t.flange, xi_dot.head<3>(), xi_dot.tail<3>(), -h),
                        moved(reference_before, v_ref.linear, v_ref.angular, -h))) /
          (2.0 * h);
      const double delivered = m.qdot.dot(JointVector<7>(cmd.tau - t.gravity)) + du_dt;
      const double expected = psi_before - p.dt * delivered;
      const double error = std::abs(s.psi - expected);
      worst = std::max(worst, error / (p.dt * (std::abs(delivered) + 1.0)));
      DOUBLES_EQUAL(expected, s.psi, 1e-7 * p.dt * (std::abs(delivered) + 1.0));
      // And the core's own terms add up to the change.
      DOUBLES_EQUAL(s.psi - psi_before, p.dt * s.tank_flows.sum(), 1e-12);
      ++checked;
    }
  }
  std::printf(
      "\nphysical port: %ld ticks checked (%ld in low impedance, %ld limited), %ld skipped, "
      "worst relative error %.2e\n",
      checked, low, limited, skipped, worst);
  CHECK(checked > 6000);
  CHECK(low > 100);     // the oracle saw the low-impedance mode
  CHECK(limited > 10);  // and the limits' difference
}
