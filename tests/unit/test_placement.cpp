#include <random>

#include "support/checks.hpp"
#include "tandem/placement.hpp"
#include "tandem/so3.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;

TEST_GROUP(Placement){};

using test::checkVec;

static void checkRotation(const Mat3& r) {
  CHECK((r.transpose() * r - Mat3::Identity()).cwiseAbs().maxCoeff() < 1e-12);
  DOUBLES_EQUAL(1.0, r.determinant(), 1e-12);
}

TEST(Placement, ScaleAndRotationByHand) {
  // Demonstration along +x (length 1), new start/goal along +y (length 2): eqs (2)-(3).
  Placement p;
  CHECK(placementFromStartGoal(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 1), Vec3(1, 3, 1), p) ==
        PlacementError::kNone);
  DOUBLES_EQUAL(2.0, p.scale, 1e-15);
  checkRotation(p.rotation);
  checkVec(Vec3(1, 2, 1), p.toWorld(Vec3(0.5, 0, 0)));        // 2 * Rz(90) (0.5,0,0) + start
  checkVec(Vec3(1, 1, 1.4), p.toWorld(Vec3(0, 0, 0.2)));      // z is the rotation axis
  checkVec(Vec3(0, 2, 0), p.velocityToWorld(Vec3(1, 0, 0)));  // velocities: s R v
  checkVec(Vec3(0.25, -0.5, 0.1), p.toDemo(p.toWorld(Vec3(0.25, -0.5, 0.1))));
  checkVec(Vec3(1, 3, 1), p.toWorld(Vec3(1, 0, 0)));  // the goal
}

TEST(Placement, AntiParallelIsPiAboutAnOrthogonalAxis) {
  const Mat3 r = alignRotation(Vec3(1, 0, 0), Vec3(-1, 0, 0));
  checkRotation(r);
  checkVec(Vec3(-1, 0, 0), r * Vec3(1, 0, 0));
  // The deterministic choice: u = from x e_y = +z, R = 2 u u^T - I = diag(-1, -1, 1).
  checkVec(Vec3(0, -1, 0), r * Vec3(0, 1, 0));
  checkVec(Vec3(0, 0, 1), r * Vec3(0, 0, 1));
  Placement p;
  CHECK(placementFromStartGoal(Vec3(0, 0, 0), Vec3(0, 0, 2), Vec3(0, 0, 0), Vec3(0, 0, -1), p) ==
        PlacementError::kNone);
  DOUBLES_EQUAL(0.5, p.scale, 1e-15);
  checkVec(Vec3(0, 0, -1), p.toWorld(Vec3(0, 0, 2)));
}

TEST(Placement, AlignRotationOnRandomAndNearlyAntiParallelPairs) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 a = Vec3(g(rng), g(rng), g(rng)).normalized();
    Vec3 b = Vec3(g(rng), g(rng), g(rng)).normalized();
    if (i % 4 == 0) b = (-a + 1e-7 * b).normalized();  // nearly anti-parallel
    if (i % 4 == 1) b = (a + 1e-9 * b).normalized();   // nearly parallel
    const Mat3 r = alignRotation(a, b);
    CHECK((r.transpose() * r - Mat3::Identity()).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((r * a - b).norm() < 1e-12);
  }
}

TEST(Placement, AlignRotationIsContinuousThroughTheAntiParallelCone) {
  // A goal direction swept towards anti-parallel along a great circle, pi - phi from 1 down
  // to 1e-8 (1 + cos from 0.46 to 5e-17): the minimal rotation moves at most as fast as the direction (|dR|_F
  // <= 2 |dphi| for a rotation about a fixed axis by an angle that changes by dphi), plus the axis's
  // conditioning. The branch at 1 + cos = 1e-6 that the formula 1 / (1 + cos) needed jumped
  // by up to 2.8 there.
  const Vec3 a = Vec3(0.3, -0.5, 0.8).normalized();
  const Vec3 n = a.cross(Vec3(0.2, 0.9, 0.1)).normalized();  // the great circle's normal
  Mat3 previous = Mat3::Zero();
  double previous_phi = 0.0, worst = 0.0;
  for (int k = 0; k <= 4000; ++k) {
    const double phi = M_PI - std::pow(10.0, -8.0 * k / 4000.0);  // the angle from a to b
    const Vec3 b = Eigen::AngleAxisd(phi, n) * a;
    const Mat3 r = alignRotation(a, b);
    CHECK((r.transpose() * r - Mat3::Identity()).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((r * a - b).norm() < 1e-12);
    // The independent oracle: that rotation is about n by phi, to the conditioning of the
    // axis (b carries rounding, which moves a x b / |a x b| by up to eps / sin phi).
    const double axis_conditioning = 1e-15 / std::sin(phi);
    CHECK((r - Eigen::AngleAxisd(phi, n).toRotationMatrix()).cwiseAbs().maxCoeff() <
          1e-12 + axis_conditioning);
    // No jump beyond the direction's change and the axis's conditioning (~1e-7 at the end).
    if (k > 0)
      worst = std::max(worst, (r - previous).norm() / (2.0 * (phi - previous_phi) + 2.0 * axis_conditioning));
    previous = r;
    previous_phi = phi;
  }
  CHECK(worst <= 1.0);
}

TEST(Placement, DegenerateCasesAreRejectedAndLeaveThePlacement) {
  Placement p;
  p.scale = 3.0;
  CHECK(placementFromStartGoal(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 1), Vec3(1, 1, 1), p) ==
        PlacementError::kStartEqualsGoal);
  CHECK(placementFromStartGoal(Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(2, 1, 1), p) ==
        PlacementError::kDegenerateDemonstration);
  CHECK(placementFromStartGoal(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(NAN, 1, 1), Vec3(2, 1, 1), p) ==
        PlacementError::kNonFinite);
  DOUBLES_EQUAL(3.0, p.scale, 0.0);
  STRCMP_EQUAL("start equals goal", toString(PlacementError::kStartEqualsGoal));
  STRCMP_EQUAL("the demonstration's first and last points coincide (closed loop: use an explicit placement)",
               toString(PlacementError::kDegenerateDemonstration));
  STRCMP_EQUAL("ok", toString(PlacementError::kNone));
  STRCMP_EQUAL("non-finite start, goal or placement", toString(PlacementError::kNonFinite));
  STRCMP_EQUAL("scale must be > 0 and rotation orthonormal with det +1",
               toString(PlacementError::kBadExplicitPlacement));
  STRCMP_EQUAL("unknown", toString(static_cast<PlacementError>(99)));
}

TEST(Placement, ExplicitPlacementForClosedLoops) {
  Placement p;
  const Mat3 rz = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()).toRotationMatrix();
  CHECK(explicitPlacement(Vec3(1, 0, 0), 0.5, rz, Vec3(0, 0, 1), p) == PlacementError::kNone);
  checkVec(Vec3(0, 0.5, 1), p.toWorld(Vec3(2, 0, 0)));
  checkVec(Vec3(0, 0, 1), p.toWorld(Vec3(1, 0, 0)));  // the first sample lands on the translation
  CHECK(explicitPlacement(Vec3(1, 0, 0), 0.0, rz, Vec3(0, 0, 1), p) == PlacementError::kBadExplicitPlacement);
  CHECK(explicitPlacement(Vec3(1, 0, 0), 1.0, 2.0 * rz, Vec3(0, 0, 1), p) ==
        PlacementError::kBadExplicitPlacement);
  CHECK(explicitPlacement(Vec3(1, 0, 0), 1.0, -Mat3::Identity(), Vec3(0, 0, 1), p) ==
        PlacementError::kBadExplicitPlacement);
  CHECK(explicitPlacement(Vec3(1, 0, 0), NAN, rz, Vec3(0, 0, 1), p) == PlacementError::kNonFinite);
}

TEST(Placement, ExpAndLogMapsAreInverse) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 1000; ++i) {
    Vec3 phi(u(rng), u(rng), u(rng));
    phi *= (i % 3 == 0 ? 1e-10 : 3.0) / std::max(phi.norm(), 1e-300) * std::fabs(u(rng));
    const Vec3 back = logMap(expMap(phi));
    CHECK((back - phi).norm() < 1e-12);
  }
  // The other cover of the same rotation gives the same rotation vector.
  const Quat q = expMap(Vec3(0.3, -0.2, 0.1));
  Quat neg(-q.w(), -q.x(), -q.y(), -q.z());
  CHECK((logMap(neg) - Vec3(0.3, -0.2, 0.1)).norm() < 1e-12);
  checkVec(Vec3(0, 0, 0.5), logMap(Quat(Eigen::AngleAxisd(0.5, Vec3::UnitZ()))));
}
