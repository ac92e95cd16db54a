#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "tandem/reference_integrator.hpp"
#include "tandem/so3.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;

TEST_GROUP(ReferenceIntegrator) {
  ReferenceParams p;
  ReferenceState s;
  Pose measured;
  // The deadbeat law; the ramp after a restart (anchorReference) has tests of its own below.
  void setup() override {
    anchorReference(Pose{}, s);
    s.ramping = false;
  }
};

// After a restart from rest the acceleration ramps at the jerk limit j (by hand: j dt =
// 0.1 m/s^2 more each tick from 0), no more than a stop at j can end at the desired twist, and the
// twist reaches the desired 0.1 m/s without overshoot; then the ramp ends and the deadbeat
// law takes over where the two agree (no step).
TEST(ReferenceIntegrator, ARestartRampsAtTheJerkLimit) {
  anchorReference(Pose{}, s);
  CHECK(s.ramping);
  Twist t;
  t.linear = Vec3(0.1, 0, 0);
  double previous = 0.0, largest_step = 0.0, fastest = 0.0;
  int ticks = 0;
  for (; ticks < 200 && s.ramping; ++ticks) {
    updateAcceleration(p, 0.001, t, s);
    const double a = s.acceleration[0];
    if (ticks < 3) DOUBLES_EQUAL(0.1 * (ticks + 1), a, 1e-12);
    const double j = p.linear_jerk_limit, e = 0.1 - s.twist.linear.x();
    CHECK(a <= j * (std::sqrt(1e-6 + 2.0 * e / j) - 0.001) + 1e-12);  // a stop from here ends at 0.1
    largest_step = std::max(largest_step, std::abs(a - previous));
    previous = a;
    advanceReference(0.001, s);
    fastest = std::max(fastest, s.twist.linear.x());
  }
  CHECK(!s.ramping);
  CHECK(ticks > 20);  // sqrt(4 * 0.1 / 100) = 63 ms at the jerk limit, up and down
  CHECK(largest_step <= p.linear_jerk_limit * 0.001 + 1e-12);
  CHECK(fastest <= 0.1 + 1e-12);
  updateAcceleration(p, 0.001, t, s);  // the deadbeat law now
  DOUBLES_EQUAL((0.1 - s.twist.linear.x()) / 0.001, s.acceleration[0], 1e-9);
  CHECK(std::abs(s.acceleration[0] - previous) <= p.linear_jerk_limit * 0.001 + 1e-12);
  Twist moving;
  moving.linear = Vec3(0.0, 0.2, 0.0);
  restartReference(moving, s);  // from the arm's own twist
  CHECK(s.ramping);
  DOUBLES_EQUAL(0.0, s.acceleration.norm(), 0.0);
  DOUBLES_EQUAL(0.2, s.twist.linear.y(), 0.0);
}

TEST(ReferenceIntegrator, FollowsTheGeneratorWithoutHumanAuthority) {
  measured.position = Vec3(0.01, 0, 0);  // |e| under the soft limit
  const Twist t = referenceTwist(p, s, measured, 0.0, Vec3(0.1, 0, 0), Vec3(0, 0, 0.2));
  DOUBLES_EQUAL(0.1, t.linear.x(), 0.0);
  DOUBLES_EQUAL(0.2, t.angular.z(), 0.0);
  // xi_dot_ref follows the desired twist with a lag of tau + dt = 11 ms.
  p.acceleration_time_constant = 0.01;
  for (int i = 0; i < 300; ++i) {
    updateAcceleration(p, 0.001, t, s);
    advanceReference(0.001, s);
  }
  DOUBLES_EQUAL(0.1, s.twist.linear.x(), 1e-12);
  DOUBLES_EQUAL(0.2, s.twist.angular.z(), 1e-12);
  // Travelled 0.3 s at 0.1 m/s less the lag's delay, tau + dt/2 for the sampled lag
  // integrated exactly over each tick.
  DOUBLES_EQUAL(0.1 * (0.3 - 0.0105), s.pose.position.x(), 1e-9);
  DOUBLES_EQUAL(0.2 * (0.3 - 0.0105), logMap(s.pose.orientation).z(), 1e-9);
}

TEST(ReferenceIntegrator, IntegratesExactlyWithTheHeldAcceleration) {
  p.acceleration_time_constant = 0.0;
  Twist desired;
  desired.linear = Vec3(0.005, 0, 0);
  updateAcceleration(p, 0.001, desired, s);
  DOUBLES_EQUAL(5.0, s.acceleration[0], 1e-12);  // reaches the desired twist in one tick
  advanceReference(0.001, s);
  DOUBLES_EQUAL(0.5 * 0.001 * 0.001 * 5.0, s.pose.position.x(), 1e-18);  // x = a dt^2 / 2
  DOUBLES_EQUAL(0.005, s.twist.linear.x(), 1e-15);
}

TEST(ReferenceIntegrator, PulledToTheRobotUnderHumanAuthority) {
  measured.position = Vec3(0.01, 0, 0);
  measured.orientation = expMap(Vec3(0, 0.1, 0));
  const Twist t = referenceTwist(p, s, measured, 1.0, Vec3::Zero(), Vec3::Zero());
  DOUBLES_EQUAL(20.0 * 0.01, t.linear.x(), 1e-15);
  DOUBLES_EQUAL(20.0 * 0.1, t.angular.y(), 1e-12);
  // Integrated over time, xi_ref converges on the robot (no snap back on release).
  for (int i = 0; i < 2000; ++i) {
    updateAcceleration(p, 0.001, referenceTwist(p, s, measured, 1.0, Vec3::Zero(), Vec3::Zero()), s);
    advanceReference(0.001, s);
  }
  CHECK((s.pose.position - measured.position).norm() < 1e-9);
  CHECK(logMap(s.pose.orientation.conjugate() * measured.orientation).norm() < 1e-9);
}

TEST(ReferenceIntegrator, SoftLimitOfTheError) {
  measured.position = Vec3(0.1, 0, 0);  // twice the limit of 0.05
  const Twist t = referenceTwist(p, s, measured, 0.0, Vec3::Zero(), Vec3::Zero());
  DOUBLES_EQUAL(50.0 * 0.05 / 0.1 * 0.1, t.linear.x(), 1e-12);
  measured.position.setZero();
  measured.orientation = expMap(Vec3(0.6, 0, 0));  // limit 0.3 rad
  const Twist r = referenceTwist(p, s, measured, 0.0, Vec3::Zero(), Vec3::Zero());
  DOUBLES_EQUAL(50.0 * 0.3, r.angular.x(), 1e-9);
}

TEST(ReferenceIntegrator, AnchorGainDrawsTheReferenceAtAnyAuthority) {
  measured.position = Vec3(0.02, 0, 0);
  const Twist none = referenceTwist(p, s, measured, 0.0, Vec3::Zero(), Vec3::Zero());
  DOUBLES_EQUAL(0.0, none.linear.x(), 0.0);
  p.anchor_gain = 1.5;
  const Twist t = referenceTwist(p, s, measured, 0.0, Vec3::Zero(), Vec3::Zero());
  DOUBLES_EQUAL(1.5 * 0.02, t.linear.x(), 1e-15);
  const Twist h = referenceTwist(p, s, measured, 1.0, Vec3::Zero(), Vec3::Zero());
  DOUBLES_EQUAL((1.5 + p.pull_gain) * 0.02, h.linear.x(), 1e-15);
}

TEST(ReferenceIntegrator, AccelerationIsTheLagOfTheTwist) {
  p.acceleration_time_constant = 0.01;
  Twist t;
  t.linear = Vec3(0.001, 0, 0);
  updateAcceleration(p, 0.001, t, s);
  DOUBLES_EQUAL(0.001 / 0.011, s.acceleration[0], 1e-12);
  advanceReference(0.001, s);
  updateAcceleration(p, 0.001, t, s);  // the twist came closer: the acceleration decays
  DOUBLES_EQUAL(0.001 / 0.011 * (1.0 - 0.001 / 0.011), s.acceleration[0], 1e-12);
  p.acceleration_time_constant = 0.0;
  t.angular = Vec3(0, 0.002, 0);
  updateAcceleration(p, 0.001, t, s);
  DOUBLES_EQUAL(2.0, s.acceleration[4], 1e-12);
}

TEST(ReferenceIntegrator, AccelerationIsNormLimited) {
  Twist t;
  t.linear = Vec3(0.3, 0.4, 0);  // 500 m/s^2 in one tick
  t.angular = Vec3(0, 0, 1.0);   // 1000 rad/s^2
  updateAcceleration(p, 0.001, t, s);
  DOUBLES_EQUAL(p.linear_acceleration_limit, s.acceleration.head<3>().norm(), 1e-12);
  DOUBLES_EQUAL(0.6 * p.linear_acceleration_limit, s.acceleration[0], 1e-12);  // direction kept
  DOUBLES_EQUAL(p.angular_acceleration_limit, s.acceleration[5], 1e-12);
}

TEST(ReferenceIntegrator, ValidationNamesTheField) {
  CHECK(validate(p).ok());
  // Each field set to a value validation must reject, with the name it must give.
  const struct {
    double ReferenceParams::*field;
    double value;
    const char* name;
  } cases[] = {
      {&ReferenceParams::pull_gain, -1.0, "reference.pull_gain"},
      {&ReferenceParams::anchor_gain, NAN, "reference.anchor_gain"},
      {&ReferenceParams::position_error_limit, 0.0, "reference.position_error_limit"},
      {&ReferenceParams::orientation_error_limit, NAN, "reference.orientation_error_limit"},
      {&ReferenceParams::limit_gain, INFINITY, "reference.limit_gain"},
      {&ReferenceParams::acceleration_time_constant, -0.1, "reference.acceleration_time_constant"},
      {&ReferenceParams::linear_acceleration_limit, 0.0, "reference.linear_acceleration_limit"},
      {&ReferenceParams::angular_acceleration_limit, NAN, "reference.angular_acceleration_limit"},
  };
  for (const auto& c : cases) {
    ReferenceParams bad = p;
    bad.*c.field = c.value;
    STRCMP_EQUAL(c.name, validate(bad).field);
  }
}

// The rotation update R <- exp(dt w + dt^2/2 alpha) R over one tick
// against an independent integration of R' = [w(t)]x R, w(t) = w + t alpha (RK4 on the
// rotation matrix, 10^4 substeps, re-orthonormalized): exact to rounding when w and alpha are
// parallel, otherwise off by the Magnus series' commutator term dt^3/12 |alpha x w|.
TEST(ReferenceIntegrator, RotationUpdateIsExactOnlyForParallelAcceleration) {
  auto fine = [](const Vec3& w, const Vec3& alpha, double dt) {
    Mat3 r = Mat3::Identity();
    const int steps = 10000;
    const double h = dt / steps;
    auto f = [&](double t, const Mat3& m) { return Mat3(skew(w + t * alpha) * m); };
    for (int k = 0; k < steps; ++k) {
      const double t = k * h;
      const Mat3 k1 = f(t, r), k2 = f(t + h / 2, r + h / 2 * k1), k3 = f(t + h / 2, r + h / 2 * k2),
                 k4 = f(t + h, r + h * k3);
      r += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    return Mat3(Eigen::JacobiSVD<Mat3>(r, Eigen::ComputeFullU | Eigen::ComputeFullV).matrixU() *
                Eigen::JacobiSVD<Mat3>(r, Eigen::ComputeFullU | Eigen::ComputeFullV).matrixV().transpose());
  };
  auto stepped = [](const Vec3& w, const Vec3& alpha, double dt) {
    ReferenceState st;
    anchorReference(Pose{}, st);
    st.twist.angular = w;
    st.acceleration.tail<3>() = alpha;
    advanceReference(dt, st);
    return Mat3(st.pose.orientation.toRotationMatrix());
  };
  const double dt = 0.01;  // a long tick, so that the commutator term stands out of rounding
  const Vec3 w(0.0, 0.0, 2.0);
  const Vec3 parallel(0.0, 0.0, 50.0), across(50.0, 0.0, 0.0);
  CHECK((stepped(w, parallel, dt) - fine(w, parallel, dt)).norm() < 1e-13);
  const double error = logMap(Quat(stepped(w, across, dt).transpose() * fine(w, across, dt))).norm();
  const double magnus = dt * dt * dt / 12.0 * across.cross(w).norm();  // 8.3e-6 rad
  DOUBLES_EQUAL(magnus, error, 0.05 * magnus);
}

// Eq (14) bounds the generator's output, not the reference twist: the pulls add kappa e on
// top (by hand: v_th = 0.25 along e, |e_t| = 0.1, pull 20 at alpha_h = 1 and the soft limit
// 50 (0.1 - 0.05) give 0.25 + 2 + 2.5 = 4.75 m/s desired). Why: under human authority xi_ref
// must keep up with a hand that moves the arm faster than v_th, or it would lag and snap back;
// the soft limit bounds e itself, the acceleration limits bound how fast the twist changes.
TEST(ReferenceIntegrator, TheReferenceTwistExceedsEq14ByThePulls) {
  measured.position = Vec3(0.1, 0, 0);
  const Twist t = referenceTwist(p, s, measured, 1.0, Vec3(0.25, 0, 0), Vec3::Zero());
  DOUBLES_EQUAL(0.25 + 20.0 * 0.1 + 50.0 * (0.1 - 0.05), t.linear.norm(), 1e-12);
  // and it reaches the reference only as fast as the acceleration limit lets it.
  updateAcceleration(p, 0.001, t, s);
  DOUBLES_EQUAL(p.linear_acceleration_limit, s.acceleration.head<3>().norm(), 1e-9);
}
