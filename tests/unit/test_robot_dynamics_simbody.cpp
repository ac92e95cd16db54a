// The generated Franka Research 3 dynamics against Simbody built from the same description
// (Simbody's headers need exceptions: this file is built with them, and reaches the
// generated model only through support/fr3_terms.hpp).
#include <random>

#include "support/fixtures.hpp"
#include "support/fr3_terms.hpp"
#include "support/relative_error.hpp"
#include "support/simbody_robot.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;
using test::relativeError;

namespace {
using test::N;
}

TEST_GROUP(RobotDynamicsSimbody) {
  codegen::RobotDescription description =
      codegen::readRobotDescription(test::sourcePath("model/robots/fr3.urdf"), "fr3_flange");
};

TEST(RobotDynamicsSimbody, EqualsOnAThousandRandomConfigurations) {
  test::SimbodyRobot simbody(description);
  const RobotLimits<N> limits = test::fr3Limits();
  std::mt19937 rng(123);
  double worst[4] = {0, 0, 0, 0};
  for (int trial = 0; trial < 1000; ++trial) {
    JointVector<N> q, qd;
    for (int i = 0; i < N; ++i) {
      q[i] = std::uniform_real_distribution<double>(limits.q_lower[i], limits.q_upper[i])(rng);
      qd[i] = std::uniform_real_distribution<double>(-1.0, 1.0)(rng) * limits.qdot_max[i];
    }
    const test::Fr3Terms t = test::fr3Terms(q, qd);
    JointMatrix<N> m;
    JointVector<N> c, g;
    TaskJacobian<N> j;
    simbody.compute(q, qd, test::fr3Gravity(), m, c, g, j);
    worst[0] = std::max(worst[0], relativeError(t.link_inertia, m));  // Simbody models the links only
    worst[1] = std::max(worst[1], relativeError(t.coriolis_qdot, c));
    worst[2] = std::max(worst[2], relativeError(t.gravity, g));
    worst[3] = std::max(worst[3], relativeError(t.jacobian, j));
  }
  std::printf("\nlargest relative error vs Simbody: M %.2e, C qdot %.2e, g %.2e, J %.2e\n", worst[0],
              worst[1], worst[2], worst[3]);
  for (double w : worst) CHECK(w <= 1e-9);
}
