#include "support/checks.hpp"
#include "support/fixtures.hpp"
#include "tandem/motion_generator.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;

namespace {

using test::checkVec;

Pose at(double x, double y, double z, double yaw = 0.0) {
  Pose p;
  p.position = Vec3(x, y, z);
  p.orientation = Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ()));
  return p;
}

}  // namespace

TEST_GROUP(MotionGenerator) {
  std::unique_ptr<codegen::TaskTables> line = test::lineDemonstration();
  MotionParams params;
  MotionOutput out;
};

TEST(MotionGenerator, FeedbackAndFeedForwardByHand) {
  const Demonstration& demo = line->demonstration();
  evaluateMotion(params, demo, test::identityPlacement(demo), at(0.52, 0.1, 0.0), 0.0, nullptr, 0, out);
  LONGS_EQUAL(5, out.i_min);  // eq (4): nearest sample x = 0.5
  checkVec(Vec3(0.5, 0, 0), out.x_nearest);
  checkVec(Vec3(-0.04, -0.2, 0), out.v_fb);     // eq (5): 2 * (0.5 - 0.52, -0.1, 0)
  checkVec(Vec3(0.1, 0, 0), out.v_ff);          // eq (6)
  checkVec(Vec3(0.06, -0.2, 0), out.xdot_ref);  // eq (13), alpha_h = 0, under v_th
  checkVec(Vec3::Zero(), out.v_obs);
  // Authority scaling (1 - alpha_h)^2 = 0.25 at alpha_h = 0.5, eq (13).
  evaluateMotion(params, demo, test::identityPlacement(demo), at(0.52, 0.1, 0.0), 0.5, nullptr, 0, out);
  checkVec(Vec3(0.015, -0.05, 0), out.xdot_ref);
  evaluateMotion(params, demo, test::identityPlacement(demo), at(0.52, 0.1, 0.0), 1.0, nullptr, 0, out);
  checkVec(Vec3::Zero(), out.xdot_ref);
}

TEST(MotionGenerator, NormLimit) {
  const Demonstration& demo = line->demonstration();
  evaluateMotion(params, demo, test::identityPlacement(demo), at(0.5, 1.0, 0.0), 0.0, nullptr, 0, out);
  // v_fb + v_ff = (0.1, -2, 0): limited to v_th = 0.25 along the same direction, eq (14).
  DOUBLES_EQUAL(params.v_th, out.xdot_ref.norm(), 1e-12);
  checkVec(Vec3(0.1, -2.0, 0).normalized() * params.v_th, out.xdot_ref);
  checkVec(Vec3(0.3, 0.4, 0), limitNorm(Vec3(0.3, 0.4, 0), 0.5));
  checkVec(Vec3(0.03, 0.04, 0), limitNorm(Vec3(0.3, 0.4, 0), 0.05));
}

TEST(MotionGenerator, ScaledAndRotatedFeedForward) {
  const Demonstration& demo = line->demonstration();
  Placement p;
  CHECK(placementFromStartGoal(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(1, 3, 0), p) ==
        PlacementError::kNone);
  evaluateMotion(params, demo, p, at(1.0, 2.0, 0.0), 0.0, nullptr, 0, out);
  LONGS_EQUAL(5, out.i_min);
  checkVec(Vec3(1, 2, 0), out.x_nearest);
  checkVec(Vec3(0, 0.2, 0), out.v_ff);  // s R (0.1, 0, 0) with s = 2, R = Rz(90)
}

TEST(MotionGenerator, ZeroFeedForwardNearTheGoalAttractsToIt) {
  const Demonstration& demo = line->demonstration();
  evaluateMotion(params, demo, test::identityPlacement(demo), at(1.1, 0.0, 0.05), 0.0, nullptr, 0, out);
  LONGS_EQUAL(10, out.i_min);
  checkVec(Vec3::Zero(), out.v_ff);
  checkVec(Vec3(-0.2, 0, -0.1), out.xdot_ref);
  // An obstacle there: the guidance uses only v_dir (no direction of a zero v_ff), eq (11).
  params.v_dir = Vec3(0, 0, 1);
  const Obstacle o{Vec3(1.5, 0, 0.05), 0.2, true};
  evaluateMotion(params, demo, test::identityPlacement(demo), at(1.1, 0.0, 0.05), 0.0, &o, 1, out);
  // d = 0.4, r = 0.2: lambda = 5, n = -x, k_g = 1 (<v_ff, n> = 0): v_obs = 5 (-1, 0, 1).
  checkVec(Vec3(-5, 0, 5), out.v_obs);
}

TEST(MotionGenerator, OrientationAttractionAndAngularReference) {
  auto turning = test::lineDemonstration(11, 1.0, 1.0);  // yaw grows to 1 rad
  const Demonstration& demo = turning->demonstration();
  evaluateMotion(params, demo, test::identityPlacement(demo), at(0.5, 0.0, 0.0), 0.0, nullptr, 0, out);
  LONGS_EQUAL(5, out.i_min);
  checkVec(Vec3(0, 0, 1.0), out.omega_fb);   // Lambda_A log(R_d R^T) = 2 * 0.5 rad about z
  checkVec(Vec3(0, 0, 0.1), out.omega_ff);   // recorded omega_d
  checkVec(Vec3(0, 0, 0.5), out.omega_ref);  // 1.1 limited to omega_th = 0.5
  evaluateMotion(params, demo, test::identityPlacement(demo), at(0.5, 0.0, 0.0, 0.5), 0.0, nullptr, 0, out);
  checkVec(Vec3::Zero(), out.omega_fb);
  checkVec(Vec3(0, 0, 0.1), out.omega_ref);
}

TEST(MotionGenerator, WrenchGate) {
  const Demonstration& demo = line->demonstration();
  params.w_th_margin = 0.0;  // eq (16) as written; its hysteresis: Contact.TheWrenchGateHasHysteresis
  // At the goal sample (wrench fz = -5) within w_th: beta = (1 - alpha_h)^2, eqs (15)-(16).
  evaluateMotion(params, demo, test::identityPlacement(demo), at(1.0, 0.01, 0.0), 0.5, nullptr, 0, out);
  DOUBLES_EQUAL(0.25, out.beta, 1e-15);
  DOUBLES_EQUAL(-1.25, out.w_ref[2], 1e-15);
  // Position error 0.01 plus orientation error 0.015 rad > w_th = 0.02: no wrench.
  evaluateMotion(params, demo, test::identityPlacement(demo), at(1.0, 0.01, 0.0, 0.015), 0.0, nullptr, 0,
                 out);
  DOUBLES_EQUAL(0.0, out.beta, 0.0);
  DOUBLES_EQUAL(0.0, out.w_ref.norm(), 0.0);
  evaluateMotion(params, demo, test::identityPlacement(demo), at(1.0, 0.005, 0.0, 0.01), 0.0, nullptr, 0,
                 out);
  DOUBLES_EQUAL(1.0, out.beta, 0.0);
  DOUBLES_EQUAL(-5.0, out.w_ref[2], 0.0);
}

// motion.rotate_wrench (the task key; placement.rotate_wrench is refused). The line along
// +x placed from (0, 0, 0) to (0, 0, -1): R = Ry(90 deg) takes x to -z, so the demonstrated press (fz = -5)
// and a torque (tx = 0.1) become R f = (-5, 0, 0) and R tau = (0, 0, -0.1) (by hand); without the option the
// wrench is as demonstrated.
TEST(MotionGenerator, RotateWrenchTurnsTheReferenceWrenchWithThePlacement) {
  codegen::DemonstrationRecording r;
  for (int i = 0; i < 11; ++i) {
    r.time.push_back(i);
    r.position.push_back({0.1 * i, 0.0, 0.0});
    r.orientation.push_back({1, 0, 0, 0});
    r.wrench.push_back({0, 0, -5.0, 0.1, 0, 0});
  }
  const codegen::TaskTables tables(r, false);
  const Demonstration& demo = tables.demonstration();
  Placement p;
  CHECK(placementFromStartGoal(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 0), Vec3(0, 0, -1), p) ==
        PlacementError::kNone);
  evaluateMotion(params, demo, p, at(0.0, 0.0, -1.0), 0.0, nullptr, 0, out);
  LONGS_EQUAL(10, out.i_min);
  DOUBLES_EQUAL(1.0, out.beta, 0.0);
  checkVec(Vec3(0, 0, -5), out.w_ref.head<3>());
  checkVec(Vec3(0.1, 0, 0), out.w_ref.tail<3>());
  params.rotate_wrench = true;
  evaluateMotion(params, demo, p, at(0.0, 0.0, -1.0), 0.0, nullptr, 0, out);
  checkVec(Vec3(-5, 0, 0), out.w_ref.head<3>());
  checkVec(Vec3(0, 0, -0.1), out.w_ref.tail<3>());
  evaluateMotion(params, demo, p, at(0.0, 0.0, -1.0), 0.5, nullptr, 0, out);  // beta = 0.25 scales it
  checkVec(Vec3(-1.25, 0, 0), out.w_ref.head<3>());
}

TEST(MotionGenerator, RepulsionGainByHand) {
  DOUBLES_EQUAL(1.0 / 0.3, repulsionGain(params, 0.5, 0.2), 1e-12);  // eq (9), rho = inf
  params.rho = 0.5;
  DOUBLES_EQUAL(1.0 / 0.3 - 2.0, repulsionGain(params, 0.5, 0.2), 1e-12);
  DOUBLES_EQUAL(0.0, repulsionGain(params, 0.8, 0.2), 0.0);    // beyond the influence distance
  DOUBLES_EQUAL(0.0, repulsionGain(params, 0.7, 0.2), 1e-12);  // continuous at d - r = rho
  params.k_obs = 2.0;
  // Inside the sphere the clearance is clamped to clearance_min.
  DOUBLES_EQUAL(2.0 * (1.0 / params.clearance_min - 2.0), repulsionGain(params, 0.1, 0.2), 1e-9);
}

TEST(MotionGenerator, RepulsionAndGuidanceByHand) {
  params.v_dir = Vec3(0, 0, 1);
  const Obstacle o{Vec3(1, 0, 0), 0.5, true};
  // d = 1, lambda = 2, n = (-1, 0, 0).
  // v_ff towards the obstacle: k_g = 1; v_ff's projection is zero, v_dir's is (0, 0, 1).
  checkVec(Vec3(-2, 0, 2), obstacleVelocity(params, o, Vec3::Zero(), Vec3(1, 0, 0)));
  // v_ff tangential: <v_ff, n> = 0 still activates guidance.
  checkVec(Vec3(-2, 2, 2), obstacleVelocity(params, o, Vec3::Zero(), Vec3(0, 0.3, 0)));
  // v_ff away from the obstacle: repulsion only, eq (12).
  checkVec(Vec3(-2, 0, 0), obstacleVelocity(params, o, Vec3::Zero(), Vec3(-1, 0, 0)));
  // At the centre the normal is +z by convention; the clearance is clamped.
  const Vec3 v = obstacleVelocity(params, o, Vec3(1, 0, 0), Vec3(0, 0, 0));
  DOUBLES_EQUAL(0.0, v.x(), 0.0);
  CHECK(v.z() > 0.0);
  CHECK(v.allFinite());
  // Outside the influence distance: nothing.
  params.rho = 0.1;
  checkVec(Vec3::Zero(), obstacleVelocity(params, o, Vec3(-1, 0, 0), Vec3(1, 0, 0)));
}

TEST(MotionGenerator, SeveralMovingObstaclesSum) {
  const Demonstration& demo = line->demonstration();
  params.v_dir = Vec3::Zero();
  Obstacle obstacles[3] = {
      {Vec3(0.5, 0.5, 0), 0.1, true}, {Vec3(0.5, -0.5, 0), 0.1, true}, {Vec3(0.5, 0, 0.3), 0.1, false}};
  evaluateMotion(params, demo, test::identityPlacement(demo), at(0.5, 0, 0), 0.0, obstacles, 3, out);
  // The pushes (lambda = 2.5 each, along -y and +y) cancel and the inactive one is ignored;
  // v_ff = (0.1, 0, 0) is tangential to both, so each adds guidance lambda * (1, 0, 0).
  checkVec(Vec3(5, 0, 0), out.v_obs, 1e-12);
  obstacles[1].center = Vec3(0.5, -0.3, 0);  // it moved closer
  evaluateMotion(params, demo, test::identityPlacement(demo), at(0.5, 0, 0), 0.0, obstacles, 3, out);
  checkVec(Vec3(7.5, 1.0 / 0.2 - 1.0 / 0.4, 0), out.v_obs, 1e-12);
}

TEST(MotionGenerator, ClosedLoopFeedForwardWraps) {
  auto circle = test::circleDemonstration(201, 0.1);
  const Demonstration& demo = circle->demonstration();
  CHECK(demo.closed);
  LONGS_EQUAL(0, feedForwardIndex(demo, demo.count - 1));  // the last hands over to the first
  LONGS_EQUAL(5, feedForwardIndex(demo, 5));
  LONGS_EQUAL(10, feedForwardIndex(line->demonstration(), 10));  // open: no wrap
  // At the seam the feed-forward is the first sample's (counter-clockwise: +y), not zero.
  Placement p;
  CHECK(explicitPlacement(Vec3(0.1, 0, 0), 1.0, Mat3::Identity(), Vec3(0.1, 0, 0), p) ==
        PlacementError::kNone);
  evaluateMotion(params, demo, p, at(0.1, 0, 0), 0.0, nullptr, 0, out);
  LONGS_EQUAL(0, out.i_min);
  CHECK(out.v_ff.y() > 0.0);
  DOUBLES_EQUAL(0.0, out.v_ff.x(), 1e-9);
  // Differentiated across the seam: |v| = 2 pi r / period, up to the chord of the
  // differentiator's window (relative error about angle^2 / 6).
  DOUBLES_EQUAL(2.0 * M_PI * 0.1 / 4.0, out.v_ff.norm(), 3e-4);
}

TEST(MotionGenerator, BadInputsAreFlaggedAndNeverReadOutOfBounds) {
  const Demonstration& demo = line->demonstration();
  // No nearest sample (a NaN query): the search gives -1, which indexed position[-1].
  Pose nowhere = at(NAN, 0.0, 0.0);
  LONGS_EQUAL(kStatusNumericalFault,
              evaluateMotion(params, demo, test::identityPlacement(demo), nowhere, 0.0, nullptr, 0, out));
  LONGS_EQUAL(-1, out.i_min);
  DOUBLES_EQUAL(0.0, out.xdot_ref.norm() + out.omega_ref.norm() + out.w_ref.norm() + out.beta, 0.0);
  // alpha_h outside [0, 1] is clamped and flagged: at 4 the authority factor (1 - 4)^2 = 9 gave
  // beta = 9 and a reference nine times too fast; a NaN is taken as 1 (no robot authority).
  LONGS_EQUAL(kStatusInputOutOfRange, evaluateMotion(params, demo, test::identityPlacement(demo),
                                                     at(0.52, 0.1, 0.0), 4.0, nullptr, 0, out));
  checkVec(Vec3::Zero(), out.xdot_ref);
  LONGS_EQUAL(kStatusInputOutOfRange, evaluateMotion(params, demo, test::identityPlacement(demo),
                                                     at(0.52, 0.1, 0.0), NAN, nullptr, 0, out));
  checkVec(Vec3::Zero(), out.xdot_ref);
  LONGS_EQUAL(kStatusInputOutOfRange, evaluateMotion(params, demo, test::identityPlacement(demo),
                                                     at(0.52, 0.1, 0.0), -0.5, nullptr, 0, out));
  checkVec(Vec3(0.06, -0.2, 0), out.xdot_ref);  // as at alpha_h = 0 (FeedbackAndFeedForwardByHand)
  // An obstacle with a NaN centre is ignored and flagged (max(0, NaN) hid it).
  Obstacle bad;
  bad.active = true;
  bad.radius = 0.05;
  bad.center = Vec3(NAN, 0.0, 0.0);
  LONGS_EQUAL(kStatusInputOutOfRange, evaluateMotion(params, demo, test::identityPlacement(demo),
                                                     at(0.52, 0.1, 0.0), 0.0, &bad, 1, out));
  checkVec(Vec3::Zero(), out.v_obs);
  checkVec(Vec3(0.06, -0.2, 0), out.xdot_ref);
  LONGS_EQUAL(0, evaluateMotion(params, demo, test::identityPlacement(demo), at(0.52, 0.1, 0.0), 0.0, nullptr,
                                0, out));
}
