// The physical port on the redundant Franka Research 3: every tick books exactly the work
// the previous command did to the arm's real motion over the period it was held, less the
// potentials it is entitled to (interpretation.md, "The tank's books"), with the oracle
// computed from the outside of the controller:
//   psi_k - psi_k-1 = -(tau_k-1^T (q_k - q_k-1) - (P(q_k) - P(q_k-1)) + U_k - U_k-1)
// with tau_k-1 the command the arm received (after the limits), the change of the gravity
// potential P by Simpson's rule on g(q) along the step (g = dP/dq; not the model's P) and U
// the spring's potential (springEnergy) at the samples. Ticks where the psi_high cap let
// energy go, or where the tank could not pay, are excluded (and counted).
#include <random>

#include "support/fixtures.hpp"
#include "tandem/controller.hpp"
#include "tandem/robots/Fr3_dynamics.hpp"
#include "tandem/so3.hpp"
#include "tandem/spatial_spring.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;

TEST_GROUP(TankPort) {
  const robots::Fr3 fr3;
  std::mt19937 rng{5};
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
};

TEST(TankPort, ThePhysicalTankBooksTheHeldCommandsWork) {
  auto circle = test::circleDemonstration(120, 0.1);
  const Demonstration& demo = circle->demonstration();
  long checked = 0, low = 0, limited = 0, skipped = 0;
  double worst = 0.0, sampled_error = 0.0;
  for (int run = 0; run < 20; ++run) {
    ControllerParams<7> p;
    p.tank.port = TankPort::kPhysical;
    p.tank.psi_low = 1.0;
    p.tank.psi_high = 40.0;
    p.tank.psi_resume = 2.0;
    p.tank.psi_initial = run % 2 ? 1.0 : 20.0;
    p.null_space.posture << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
    p.reference.anchor_gain = run % 3 == 0 ? 0.5 : 0.0;
    CHECK(p.gravity_in_command);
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
    bool have_previous = false;
    JointVector<7> q_previous = m.q, tau_previous = JointVector<7>::Zero();
    double u_previous = 0.0;
    for (int k = 0; k < 400; ++k) {
      m.counter = static_cast<std::uint32_t>(k + 1);
      for (int j = 0; j < 7; ++j) m.qdot[j] = drift[j] * std::sin(0.01 * k + j) + uniform(-0.05, 0.05);
      m.q += p.dt * m.qdot;
      const bool push = (k / 50) % 3 == 1;
      for (int j = 0; j < 6; ++j) {
        m.w_s[j] = uniform(-3.0, 3.0);
        m.w_est[j] = m.w_s[j] + (push ? uniform(-40.0, 40.0) : uniform(-1.0, 1.0));
      }
      const Pose reference_before = s.reference.pose;
      const bool primed = s.reference.primed;
      const double psi_before = s.psi;
      tick(model, s, m, cmd);
      LONGS_EQUAL(0, cmd.status & kStatusSafeState);
      LONGS_EQUAL(0, cmd.status & kStatusWorkUnknown);
      low += (cmd.status & kStatusTankDepleted) != 0;
      limited += (cmd.status & (kStatusTorqueLimited | kStatusRateLimited)) != 0;
      RobotTerms<7> t;
      fr3.computeTerms(m.q, m.qdot, t);
      const double u_now = primed ? springEnergy(p.impedance.k_bar, t.flange, reference_before) : 0.0;
      if (have_previous && s.tank_flows.cap == 0.0 && (cmd.status & kStatusWorkUnpaid) == 0) {
        // P(q_k) - P(q_k-1) by Simpson's rule on g along the straight step.
        const JointVector<7> dq = m.q - q_previous;
        double potential_change = 0.0;
        constexpr int kPanels = 8;
        for (int i = 0; i <= kPanels; ++i) {
          RobotTerms<7> at;
          fr3.computeTerms(JointVector<7>(q_previous + (static_cast<double>(i) / kPanels) * dq),
                           JointVector<7>::Zero(), at);
          const double weight = i == 0 || i == kPanels ? 1.0 : (i % 2 ? 4.0 : 2.0);
          potential_change += weight * at.gravity.dot(dq) / (3.0 * kPanels);
        }
        const double work = tau_previous.dot(dq) - potential_change + (u_now - u_previous);
        const double expected = psi_before - work;
        const double scale = std::fabs(work) + p.dt;
        worst = std::max(worst, std::fabs(s.psi - expected) / scale);
        DOUBLES_EQUAL(expected, s.psi, 1e-9 * scale);
        // The core's own terms add up to the change; the sampled ones miss the held work.
        DOUBLES_EQUAL(s.psi - psi_before, p.dt * s.tank_flows.sum(), 1e-12);
        sampled_error += std::fabs(p.dt * s.tank_flows.sampling);
        ++checked;
      } else {
        ++skipped;
      }
      // This tick's command goes out at this sample, its spring with the reference it used.
      have_previous = true;
      q_previous = m.q;
      tau_previous = cmd.tau;
      const Pose used = primed ? reference_before : t.flange;  // an unprimed tick anchors on the flange
      u_previous = springEnergy(p.impedance.k_bar, t.flange, used);
    }
  }
  std::printf(
      "\nphysical port: %ld ticks checked (%ld in low impedance, %ld limited), %ld skipped, "
      "worst relative error %.2e, the sampled terms missed %.3g J\n",
      checked, low, limited, skipped, worst, sampled_error);
  CHECK(checked > 6000);
  CHECK(low > 100);             // the oracle saw the low-impedance mode
  CHECK(limited > 10);          // and the limits
  CHECK(sampled_error > 1e-6);  // the held work is not the sampled power (not vacuous)
}
