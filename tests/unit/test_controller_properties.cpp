#include <random>

#include "support/fixtures.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;

namespace {

using test::N;

double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// Parameters drawn inside the ranges that validation admits.
ControllerParams<N> randomParams(std::mt19937& rng) {
  ControllerParams<N> p;
  p.dt = uniform(rng, 2e-4, 4e-3);
  p.motion.lambda_linear = Vec3::Constant(uniform(rng, 0.1, 10.0));
  p.motion.lambda_angular = Vec3::Constant(uniform(rng, 0.1, 10.0));
  p.motion.v_th = uniform(rng, 0.01, 1.0);
  p.motion.omega_th = uniform(rng, 0.01, 2.0);
  p.motion.w_th = uniform(rng, 0.0, 0.2);
  p.motion.k_obs = uniform(rng, 0.0, 0.05);
  p.motion.rho = uniform(rng, 0.01, 0.5);
  p.motion.v_dir = Vec3(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
  p.arbitrator.a = uniform(rng, 0.1, 10.0);
  p.arbitrator.b = uniform(rng, 0.0, 10.0);
  p.arbitrator.c1 = uniform(rng, 0.0, 2.0);
  p.arbitrator.c2 = uniform(rng, 0.01, 2.0);
  p.arbitrator.g_plus = uniform(rng, 1e-4, 1.0);
  p.arbitrator.g_minus = uniform(rng, 1e-4, 0.5);
  for (int k = 0; k < 6; ++k) {
    const double scale = k < 3 ? 1.0 : 0.05;
    p.impedance.k_max[k] = scale * uniform(rng, 0.0, 3000.0);
    p.impedance.k_bar[k] = scale * uniform(rng, 1.0, 300.0);
    p.impedance.d_bar[k] = scale * uniform(rng, 1.0, 100.0);
    p.impedance.k_w[k] = uniform(rng, 0.0, 2.0);
    p.impedance.k_i[k] = uniform(rng, 0.0, 20.0);
  }
  p.tank.psi_low = uniform(rng, 0.1, 20.0);
  p.tank.psi_high = p.tank.psi_low + uniform(rng, 0.1, 100.0);
  p.tank.psi_initial =
      uniform(rng, 0.0, 1.0) < 0.3 ? p.tank.psi_low : uniform(rng, p.tank.psi_low, p.tank.psi_high);
  p.tank.psi_resume = uniform(rng, p.tank.psi_low, p.tank.psi_high);
  if (!(p.tank.psi_resume > p.tank.psi_low)) p.tank.psi_resume = p.tank.psi_high;
  p.tank.port = uniform(rng, 0.0, 1.0) < 0.5 ? TankPort::kPhysical : TankPort::kError;
  p.reference.pull_gain = uniform(rng, 0.0, 50.0);
  return p;
}

}  // namespace

TEST_GROUP(ControllerProperties){};

// 100 runs of 1,000 ticks; in the coverage build (-O0 with gcov, some 300 times slower) 10
// runs, which reach the same branches: the sanitizer build and the target run all 100.
#ifdef TANDEM_COVERAGE_BUILD
constexpr int kRandomRuns = 10;
#else
constexpr int kRandomRuns = 100;
#endif

TEST(ControllerProperties, BoundsHoldOverOneThousandRandomTicksPerRun) {
  std::mt19937 rng(2024);
  const plants::Gantry<N> robot;
  auto line = test::lineDemonstration(50, 0.4, 0.5);
  auto circle = test::circleDemonstration(120, 0.15);
  int ticks = 0, depleted = 0, human = 0, low_overdrawn = 0;
  double low_unpaid = 0.0;
  for (int run = 0; run < kRandomRuns; ++run) {
    const ControllerParams<N> p = randomParams(rng);
    const Demonstration& demo = (run % 2 ? circle : line)->demonstration();
    ControllerState<N> s;
    ControllerModel<plants::Gantry<N>> model;
    CHECK(initialize(robot, p, demo, test::identityPlacement(demo), model, s).ok());
    Measurement<N> m;
    Command<N> cmd;
    for (int i = 0; i < 3; ++i) m.q[i] = uniform(rng, -0.5, 0.5);
    // Half the runs are white noise; the others a steady motion against a steady contact
    // force (the force loop then draws power from the tank all along).
    const bool steady = run % 4 >= 2;
    JointVector<N> drift;
    Vec6 bias;
    for (int j = 0; j < N; ++j) drift[j] = uniform(rng, -0.3, 0.3);
    for (int j = 0; j < 6; ++j) bias[j] = uniform(rng, -40.0, 40.0);
    for (int k = 0; k < 1000; ++k) {
      m.counter = static_cast<std::uint32_t>(k + 1);
      for (int j = 0; j < N; ++j) {
        m.qdot[j] = steady ? drift[j] + uniform(rng, -0.01, 0.01) : uniform(rng, -1.0, 1.0);
        m.q[j] = std::min(std::max(m.q[j] + p.dt * m.qdot[j], robot.limits().q_lower[j]),
                          robot.limits().q_upper[j]);
      }
      const bool push = (k / 100) % 3 == 1;  // human pushes in some stretches
      for (int j = 0; j < 6; ++j) {
        m.w_s[j] = steady ? bias[j] : uniform(rng, -20.0, 20.0);
        m.w_est[j] = m.w_s[j] + (push ? uniform(rng, -60.0, 60.0) : uniform(rng, -1.0, 1.0));
      }
      m.obstacle_count = k % 200 < 100 ? 2 : 0;
      m.obstacles[0] =
          Obstacle{m.q.head<3>() + Vec3(uniform(rng, -0.2, 0.2), 0.05, 0.0), uniform(rng, 0.0, 0.1), true};
      m.obstacles[1] = Obstacle{m.q.head<3>(), 0.05, true};  // the robot inside an obstacle
      const bool was_low = s.low_impedance;
      const double psi_before = s.psi;
      tick(model, s, m, cmd);
      ++ticks;
      // The latch: low impedance never ends below psi_resume, on the tank that decides (held
      // work: after the period's booking, which is the command's psi; sampled: before).
      const double deciding = p.tank.port == TankPort::kPhysical ? cmd.tank_energy : psi_before;
      if (was_low && deciding < p.tank.psi_resume) CHECK(cmd.status & kStatusTankDepleted);
      CHECK(cmd.tau.allFinite());
      CHECK(cmd.tank_energy >= p.tank.psi_low && cmd.tank_energy <= p.tank.psi_high);
      // Admission: a period of an admitted command within the velocity bound never overdraws
      // the tank. Low impedance is not admitted (it is the floor): on this white-noise motion
      // its held dampers can do work (counted).
      LONGS_EQUAL(0, cmd.status & kStatusWorkUnknown);
      if (p.tank.port == TankPort::kPhysical && !was_low) LONGS_EQUAL(0, cmd.status & kStatusWorkUnpaid);
      if ((cmd.status & kStatusWorkUnpaid) != 0) {
        ++low_overdrawn;
        low_unpaid += s.unpaid_work;
      }
      CHECK(cmd.alpha_h >= 0.0 && cmd.alpha_h <= 1.0);
      CHECK(s.motion.xdot_ref.norm() <= p.motion.v_th * (1.0 + 1e-12));
      CHECK(s.motion.omega_ref.norm() <= p.motion.omega_th * (1.0 + 1e-12));
      LONGS_EQUAL(0, cmd.status & kStatusSafeState);
      depleted += s.impedance.zeta == 0.0;
      human += cmd.alpha_h > 0.5;
    }
  }
  std::printf("\nheld work: %d low-impedance periods overdrew the tank on white noise, by %.3g J in all\n",
              low_overdrawn, low_unpaid);
  CHECK(ticks >= 1000 * kRandomRuns);
  CHECK(depleted > 0);  // the sweep did reach the tank's lower threshold
  CHECK(human > 0);     // and human authority
}
