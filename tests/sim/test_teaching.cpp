// Teaching in simulation: the demonstrator's hand that passes its
// waypoints without stopping, guiding mode with the rotations locked, and the scenario
// keys that make a scenario reproduce what a teaching recorded.
#include <cmath>

#include "tandem/sim/controllers.hpp"
#include "tandem/sim/scenario.hpp"
#include "tandem/sim/world/human.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;
using namespace tandem::sim;

namespace {

// A hand from the origin through (1, 0, 0) to (1, 1, 0) over 10 s: the path is 2 m long.
HumanAction cornerHand(bool smooth) {
  HumanAction a;
  a.kind = HumanAction::Kind::kDrag;
  a.start = 0.0;
  a.end = 10.0;
  a.travel = 1.0;
  a.smooth = smooth;
  a.absolute = true;
  a.path = {Vec3(1.0, 0.0, 0.0), Vec3(1.0, 1.0, 0.0)};
  a.grasp = Vec3::Zero();
  a.grasped = true;
  return a;
}

Vec3 targetAt(const HumanAction& a, double t) {
  Vec3 x, x_dot;
  a.target(t, x, x_dot);
  return x;
}

}  // namespace

TEST_GROUP(Teaching){};

// One minimum-jerk timing over the length: s(r) = L (10 r^3 - 15 r^4 + 6 r^5), worked by
// hand; at half time the hand is at the corner, moving at 1.875 L / T, not stopped there as
// the segment-wise timing is.
TEST(Teaching, TheSmoothHandPassesItsWaypointsWithoutStopping) {
  const HumanAction smooth = cornerHand(true);
  Vec3 x, x_dot;
  smooth.target(2.0, x, x_dot);  // r = 0.2: s = 2 * 0.05792 m
  CHECK((x - Vec3(0.11584, 0.0, 0.0)).norm() < 1e-12);
  smooth.target(5.0, x, x_dot);
  CHECK((x - Vec3(1.0, 0.0, 0.0)).norm() < 1e-12);
  DOUBLES_EQUAL(1.875 * 2.0 / 10.0, x_dot.norm(), 1e-12);
  smooth.target(7.5, x, x_dot);  // r = 0.75: s = 2 * 0.896484375 m, on the second segment
  CHECK((x - Vec3(1.0, 0.79296875, 0.0)).norm() < 1e-12);
  smooth.target(10.0, x, x_dot);
  CHECK((x - Vec3(1.0, 1.0, 0.0)).norm() < 1e-12);
  CHECK(x_dot.norm() < 1e-12);
  // Its velocity is the derivative of its position (central differences, off the corner).
  for (double t : {1.0, 3.0, 6.5, 9.0}) {
    const double h = 1e-5;
    smooth.target(t, x, x_dot);
    const Vec3 fd = (targetAt(smooth, t + h) - targetAt(smooth, t - h)) / (2.0 * h);
    CHECK((fd - x_dot).norm() < 1e-7);
  }
  // The segment-wise hand stops at the corner.
  cornerHand(false).target(5.0, x, x_dot);
  CHECK((x - Vec3(1.0, 0.0, 0.0)).norm() < 1e-12);
  CHECK(x_dot.norm() < 1e-12);
}

// Locked rotations: a small turn d of joint 7 from where guiding began is held back by
// tau = J_w^T K_r log(R_0 R^T) = -K_r d a_i . a_7 on joint i (a_i its axis, world frame), worked
// by hand; for joint 7 itself -K_r d. Free rotations: only the joint damping.
TEST(Teaching, GuidingWithLockedRotationsHoldsTheOrientation) {
  Measurement<7> m;
  m.q << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785;
  m.qdot.setZero();
  Command<7> cmd;
  GuidingController locked(1.0, 40.0, 4.0);
  locked.exchange(m, cmd);  // the orientation to hold
  CHECK(cmd.tau.norm() < 1e-12);
  const double d = 1e-4;
  m.q[6] += d;
  locked.exchange(m, cmd);
  DOUBLES_EQUAL(-40.0 * d, cmd.tau[6], 40.0 * d * 1e-3);
  GuidingController free_rotations(1.0);
  m.qdot.setConstant(0.5);
  free_rotations.exchange(m, cmd);
  for (int i = 0; i < 7; ++i) DOUBLES_EQUAL(-0.5, cmd.tau[i], 1e-15);
}

// A scenario reproduced from a teaching names it; the path is resolved against the
// scenario's folder; a hand's `smooth` and guiding's locked rotations are read; a bad value
// names its key.
TEST(Teaching, TheScenarioKeysOfATaughtTask) {
  const Scenario sc = parseScenario(
      "name: taught\ntask: t/task.yaml\nteaching: teach.yaml\n"
      "human:\n  - {kind: drag, link: 7, start: 1, end: 2, offset: [0, 0, 0.1], smooth: true}\n",
      "/scenarios/taught.yaml");
  STRCMP_EQUAL("/scenarios/teach.yaml", sc.teaching.c_str());
  CHECK(sc.human.at(0).smooth);
  const Scenario teacher = parseScenario(
      "name: teach\ntask: t/task.yaml\nguiding: {damping: 2, rotation_stiffness: 40, rotation_damping: 4}\n",
      "/scenarios/teach.yaml");
  CHECK(teacher.guiding);
  CHECK(teacher.teaching.empty());
  DOUBLES_EQUAL(40.0, teacher.guiding_rotation_stiffness, 0.0);
  DOUBLES_EQUAL(4.0, teacher.guiding_rotation_damping, 0.0);
  try {
    parseScenario("name: t\ntask: t.yaml\nguiding: {rotation_stiffness: -1}\n", "/s/t.yaml");
    FAIL("a negative rotation stiffness was accepted");
  } catch (const ScenarioError& e) {
    STRCMP_CONTAINS("guiding.rotation_stiffness", e.what());
  }
}
