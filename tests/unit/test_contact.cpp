// Contact without cycles: the progress-aware nearest sample against a brute-force scan of
// its definition, eq (16)'s hysteresis, the approach-speed bound and the integral's fade by
// hand, the tool side's low-pass against its closed form, restarts on the FR3 without torque
// steps the rate limiter would have to clip, and faults that must not be masked.
#include <cmath>
#include <limits>
#include <random>

#include "support/fixtures.hpp"
#include "tandem/controller.hpp"
#include "tandem/motion_generator.hpp"
#include "tandem/robots/Fr3_dynamics.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A press along -z: 20 free samples down to the surface, then `hold` samples in contact whose
// depth grows by 0.1 mm a sample while the hand drifts sideways by as much and the
// force grows from 5 N by 0.5 N a sample (exerted on the environment: -z).
std::unique_ptr<codegen::TaskTables> pressDemonstration(int hold = 30) {
  codegen::DemonstrationRecording r;
  const int n = 20 + hold;
  for (int i = 0; i < n; ++i) {
    const bool contact = i >= 20;
    const double depth = contact ? 1e-4 * (i - 20) : 0.0;
    const double z = contact ? -depth : 0.02 * (20 - i) / 20.0;
    const double drift = contact ? 1e-4 * (i - 20) : 0.0;
    r.time.push_back(0.005 * i);
    r.position.push_back({drift, 0.0, z});
    r.orientation.push_back({1, 0, 0, 0});
    r.wrench.push_back({0, 0, contact ? -(5.0 + 0.5 * (i - 20)) : 0.0, 0, 0, 0});
    r.velocity.push_back({0, 0, contact ? -0.02 : -0.2});
    r.angular_velocity.push_back({0, 0, 0});
  }
  r.has_velocities = true;
  return std::make_unique<codegen::TaskTables>(std::move(r), false);
}

Vec3 force(const Demonstration& d, int i) { return Vec3(d.wrench[i][0], d.wrench[i][1], d.wrench[i][2]); }

// The window's definition, written out on its own: the samples last .. last + window (wrapped
// on a closed loop, clipped at an open one's end), the metric of sample `last`, ties to the
// first; -1 where the best is farther than window_distance or at an unclipped far end.
int bruteWindow(const MotionParams& p, const Demonstration& d, int last, const Vec3& x) {
  const Vec3 f = force(d, last);
  const bool contact = f.norm() > p.contact_force;
  const Vec3 n = contact ? Vec3(f.normalized()) : Vec3::Zero();
  const double w = contact ? p.lateral_weight : 1.0;
  const int reach = contact ? p.contact_step : p.window;
  int best = -1, best_k = 0;
  double best_m = kInf;
  for (int k = 0; k <= reach; ++k) {
    if (!d.closed && last + k > d.count - 1) break;
    if (d.closed && k > d.count - 1) break;
    const int j = (last + k) % d.count;
    const Vec3 delta = samplePosition(d, j) - x;
    const double along = delta.dot(n);
    const double m = along * along + w * (delta - along * n).squaredNorm();
    if (m < best_m) best_m = m, best = j, best_k = k;
  }
  const bool clipped = d.closed ? reach > d.count - 1 : last + reach > d.count - 1;
  if (!contact && !clipped && best_k == reach) return -1;
  if ((samplePosition(d, best) - x).norm() > p.window_distance) return -1;
  return best;
}

int bruteGlobal(const Demonstration& d, const Vec3& x) {
  int best = 0;
  for (int j = 1; j < d.count; ++j) {
    if ((samplePosition(d, j) - x).squaredNorm() < (samplePosition(d, best) - x).squaredNorm()) best = j;
  }
  return best;
}

Pose at(const Vec3& x) {
  Pose p;
  p.position = x;
  return p;
}

}  // namespace

TEST_GROUP(Contact){};

// windowedNearest equals the brute-force scan of its definition (the contact metric, the
// contact step, the far end, the distance), on an open press and a closed circle.
TEST(Contact, TheWindowIsABruteForceScanOfItsDefinition) {
  std::mt19937 rng(3);
  auto u = [&rng](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  auto press = pressDemonstration();
  auto circle = test::circleDemonstration(101, 0.1);
  long windowed = 0, fallbacks = 0;
  for (const Demonstration* d : {&press->demonstration(), &circle->demonstration()}) {
    for (int trial = 0; trial < 3000; ++trial) {
      MotionParams p;
      p.window = static_cast<int>(u(1, 30));
      p.contact_step = static_cast<int>(u(1, 4));
      p.lateral_weight = u(0, 1);
      p.window_distance = u(0.001, 0.03);
      const int last = static_cast<int>(u(0, d->count - 1e-9));
      const Vec3 x = samplePosition(*d, last) + Vec3(u(-0.01, 0.01), u(-0.01, 0.01), u(-0.01, 0.01));
      const double q[3] = {x.x(), x.y(), x.z()};
      const int expected = bruteWindow(p, *d, last, x);
      LONGS_EQUAL(expected, windowedNearest(p, *d, last, q, 1.0));
      (expected >= 0 ? windowed : fallbacks)++;
    }
  }
  CHECK(windowed > 1000);  // both outcomes are exercised
  CHECK(fallbacks > 500);
  MotionParams off;
  off.window = 0;
  const double q[3] = {0, 0, 0};
  LONGS_EQUAL(-1, windowedNearest(off, press->demonstration(), 5, q, 1.0));
  LONGS_EQUAL(-1, windowedNearest(MotionParams{}, press->demonstration(), -1, q, 1.0));
}

// In contact the depth along the demonstrated force decides, not the demonstrator's drift:
// by hand, the robot 0.5 mm deep on the line without drift has the metric
// 1e-8 ((k - 5)^2 + 0.05 k^2) to sample 20 + k, least at k = 5 (depth 0.5 mm, 0.5 mm aside);
// the index moves there one contact step a tick. Eq (4), 1e-8 ((k - 5)^2 + k^2), would
// pick sample 22 or 23.
TEST(Contact, DepthNotDriftDecidesInContact) {
  auto press = pressDemonstration();
  const Demonstration& d = press->demonstration();
  const Placement placement = test::identityPlacement(d);
  MotionParams p;
  MotionOutput out;
  out.i_min = 20;
  const Vec3 x(0.0, 0.0, -5e-4);
  int path[8];
  for (int k = 0; k < 8; ++k) {
    CHECK_EQUAL(0u, evaluateMotion(p, d, placement, at(x), 0.0, nullptr, 0, out));
    CHECK(out.windowed);
    path[k] = out.i_min;
  }
  const int expected[8] = {21, 22, 23, 24, 25, 25, 25, 25};
  for (int k = 0; k < 8; ++k) LONGS_EQUAL(expected[k], path[k]);
  CHECK(bruteGlobal(d, x) == 22 || bruteGlobal(d, x) == 23);
  // Under the human's authority eq (4) decides again.
  evaluateMotion(p, d, placement, at(x), 0.9, nullptr, 0, out);
  CHECK(!out.windowed);
  LONGS_EQUAL(bruteGlobal(d, x), out.i_min);
}

// Off the path (beyond window_distance) the nearest sample is eq (4)'s, a brute-force scan.
TEST(Contact, OffThePathEq4Rules) {
  auto circle = test::circleDemonstration(201, 0.1);
  const Demonstration& d = circle->demonstration();
  MotionParams p;
  p.contact_force = 5.0;  // the circle's 2 N: free motion (no contact step)
  MotionOutput out;
  out.i_min = 10;
  const Vec3 x(-0.1, 0.005, 0.02);  // across the circle from sample 10, 2 cm above it
  evaluateMotion(p, d, test::identityPlacement(d), at(x), 0.0, nullptr, 0, out);
  CHECK(!out.windowed);
  LONGS_EQUAL(bruteGlobal(d, x), out.i_min);
  // On a closed loop the window wraps: from the last sample on to the first ones.
  out.i_min = 198;
  out.x_nearest = samplePosition(d, 198);
  const Vec3 past_seam = samplePosition(d, 2) + Vec3(0, 0, 0.001);
  evaluateMotion(p, d, test::identityPlacement(d), at(past_seam), 0.0, nullptr, 0, out);
  CHECK(out.windowed);
  LONGS_EQUAL(2, out.i_min);
}

// Joining the path from afar (the last nearest sample was eq (4)'s and lies more than twice
// window_distance from the robot) the window is not scanned, even where it would hold the
// robot; within that distance it is.
TEST(Contact, TheWindowWaitsUntilTheRobotIsNearTheLastNearestSample) {
  auto circle = test::circleDemonstration(201, 0.1);
  const Demonstration& d = circle->demonstration();
  MotionParams p;
  p.contact_force = 5.0;  // free motion
  const Vec3 x = samplePosition(d, 12) + Vec3(0, 0, 0.001);
  MotionOutput out;
  out.i_min = 10;
  out.x_nearest = x + Vec3(0, 0, 2.0 * p.window_distance + 1e-4);
  evaluateMotion(p, d, test::identityPlacement(d), at(x), 0.0, nullptr, 0, out);
  CHECK(!out.windowed);
  LONGS_EQUAL(12, out.i_min);  // eq (4): the brute-force nearest
  LONGS_EQUAL(bruteGlobal(d, x), out.i_min);
  out.i_min = 10;
  out.windowed = false;
  out.x_nearest = x + Vec3(0, 0, 2.0 * p.window_distance - 1e-4);
  evaluateMotion(p, d, test::identityPlacement(d), at(x), 0.0, nullptr, 0, out);
  CHECK(out.windowed);
  LONGS_EQUAL(12, out.i_min);
}

// The approach-speed bound by hand: in contact at sample 20 (5 N), |f_d| first exceeds
// 5 + 3 N at sample 27 (8.5 N), 0.7 mm deeper and 0.7 mm aside: d = sqrt(0.7^2 + 0.7^2) mm
// from a robot on sample 20, so |xdot_ref| <= 0.008 + 12 d.
TEST(Contact, TheApproachSpeedIsBoundedBeforeADemonstratedImpact) {
  auto press = pressDemonstration();
  const Demonstration& d = press->demonstration();
  MotionParams p;
  const double dist = std::sqrt(0.7e-3 * 0.7e-3 + 0.7e-3 * 0.7e-3);
  DOUBLES_EQUAL(0.008 + 12.0 * dist,
                approachSpeedLimit(p, d, test::identityPlacement(d), 20, samplePosition(d, 20)), 1e-12);
  DOUBLES_EQUAL(p.v_th, approachSpeedLimit(p, d, test::identityPlacement(d), 5, samplePosition(d, 5)),
                0.0);  // free
  DOUBLES_EQUAL(p.v_th, approachSpeedLimit(p, d, test::identityPlacement(d), 45, samplePosition(d, 45)),
                0.0);  // no rise
  MotionOutput out;
  out.i_min = 20;
  evaluateMotion(p, d, test::identityPlacement(d), at(samplePosition(d, 20) + Vec3(0, 0, 0.01)), 0.0, nullptr,
                 0, out);
  CHECK(out.windowed);
  CHECK(out.xdot_ref.norm() <= out.speed_limit * (1 + 1e-12));
  // By hand: the index stays at sample 20 (1 cm above it; sample 21 is 0.1 mm deeper), so the
  // bound is 0.008 + 12 |x_27 - x|, x_27 = (0.7, 0, -0.7) mm, x = (0, 0, 10) mm.
  LONGS_EQUAL(20, out.i_min);
  DOUBLES_EQUAL(0.008 + 12.0 * std::sqrt(0.7e-3 * 0.7e-3 + 10.7e-3 * 10.7e-3), out.speed_limit, 1e-12);
  CHECK(out.speed_limit < p.v_th);
}

// Eq (16) with hysteresis: between w_th and w_th + margin an open gate stays open and a
// closed one closed.
TEST(Contact, TheWrenchGateHasHysteresis) {
  auto line = test::lineDemonstration();
  const Demonstration& d = line->demonstration();
  MotionParams p;
  p.window = 0;
  MotionOutput out;
  const Vec3 on(0.5, 0.0, 0.0);
  const Vec3 between(0.5, 0.0, p.w_th + 0.5 * p.w_th_margin);
  const Vec3 beyond(0.5, 0.0, p.w_th + 2.0 * p.w_th_margin);
  evaluateMotion(p, d, test::identityPlacement(d), at(on), 0.0, nullptr, 0, out);
  DOUBLES_EQUAL(1.0, out.beta, 0.0);
  evaluateMotion(p, d, test::identityPlacement(d), at(between), 0.0, nullptr, 0, out);
  DOUBLES_EQUAL(1.0, out.beta, 0.0);  // stays open
  evaluateMotion(p, d, test::identityPlacement(d), at(beyond), 0.0, nullptr, 0, out);
  DOUBLES_EQUAL(0.0, out.beta, 0.0);
  evaluateMotion(p, d, test::identityPlacement(d), at(between), 0.0, nullptr, 0, out);
  DOUBLES_EQUAL(0.0, out.beta, 0.0);  // stays closed
}

// The tool side's low-pass against its closed form: a unit step gives 1 - (T / (T + dt))^k
// after k ticks; T = 0 is eq (17) as written.
TEST(Contact, TheToolSideLowPassHasItsClosedForm) {
  ArbitratorParams p;
  p.tool_time_constant = 0.03;
  const double dt = 0.001;
  double y = 0.0;
  for (int k = 1; k <= 200; ++k) {
    y = filterToolSide(p, dt, y, 1.0);
    DOUBLES_EQUAL(1.0 - std::pow(0.03 / 0.031, k), y, 1e-12);
  }
  p.tool_time_constant = 0.0;
  DOUBLES_EQUAL(7.0, filterToolSide(p, dt, 0.3, 7.0), 0.0);
  ArbitratorParams q;
  DOUBLES_EQUAL(q.c1 * 3.0,
                humanSideDifference(q, Vec6::Constant(1.0), Vec6::Constant(1.0) + 3.0 * Vec6::Unit(2)),
                1e-12);
}

// The integral's output fades with (1 - alpha_h)^2: by hand at alpha_h = 0.5 the bracket's
// integral part is K_i int / 4.
TEST(Contact, TheForceIntegralFadesWithTheAuthority) {
  ImpedanceParams p;
  ImpedanceInput in;
  in.difference = poseDifference(Pose{}, Pose{});
  in.xi_dot = Vec6::Unit(2);
  in.xi_dot_ref = Vec6::Zero();
  in.w_ref = Vec6::Zero();
  in.w_s = Vec6::Zero();
  in.alpha_h = 0.5;
  const Vec6 integral = Vec6::Constant(4.0);
  ImpedanceTerms t;
  TankFlows flows;
  computeImpedanceTerms(p, TankPort::kPhysical, in, integral, t, flows);
  DOUBLES_EQUAL(-(0.25 * p.k_i[2] * 4.0), flows.k_i, 1e-12);  // -v^T (K_i int / 4), v = e_z
}

// Restarts from rest on the FR3 (the first tick, leaving the safe state, leaving low
// impedance), the arm held at the ready posture on the middle of a line demonstrated at
// 0.1 m/s: no joint's computed torque steps by more than the FR3's rate limit allows in a
// tick (1,000 Nm/s: the limiter never clips). The same without the jerk limit is clipped.
TEST(Contact, RestartsRampTheFeedForward) {
  const robots::Fr3 fr3;
  auto line = test::lineDemonstration(101, 1.0);
  const Demonstration& d = line->demonstration();
  for (const double jerk : {100.0, 1e12}) {
    ControllerParams<7> p;
    p.gravity_in_command = false;
    p.null_space.posture << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785;
    p.reference.linear_jerk_limit = jerk;
    p.reference.angular_jerk_limit = jerk;
    p.input.recovery_ticks = 30;  // the safe command's own ramp to zero ends before the restart
    RobotTerms<7> terms;
    fr3.computeTerms(p.null_space.posture, JointVector<7>::Zero(), terms);
    Placement placement = test::identityPlacement(d);
    placement.world_origin = terms.flange.position - Vec3(0.5, 0, 0);  // the flange on sample 50
    ControllerModel<robots::Fr3> model;
    ControllerState<7> s;
    CHECK(initialize(fr3, p, d, placement, model, s).ok());
    Measurement<7> m;
    m.q = p.null_space.posture;
    Command<7> cmd;
    int clipped[3] = {0, 0, 0};
    auto run = [&](int ticks, int kind) {
      for (int k = 0; k < ticks; ++k) {
        ++m.counter;
        tick(model, s, m, cmd);
        CHECK(cmd.tau.allFinite());
        const bool normal = (cmd.status & (kStatusSafeState | kStatusTankDepleted)) == 0;
        if (normal && (cmd.status & kStatusRateLimited) != 0) ++clipped[kind];
      }
    };
    run(40, 0);  // the first tick
    m.q[0] = kNaN;
    ++m.counter;
    tick(model, s, m, cmd);
    CHECK(cmd.status & kStatusSafeState);
    m.q[0] = p.null_space.posture[0];
    run(70, 1);              // recovery, then leaving the safe state
    s.low_impedance = true;  // low impedance until psi is back at psi_resume
    s.psi = p.tank.psi_resume - 1.0;
    for (int k = 0; k < 20; ++k) {
      ++m.counter;
      tick(model, s, m, cmd);
      CHECK(cmd.status & kStatusTankDepleted);
    }
    s.psi = p.tank.psi_resume;
    run(40, 2);  // leaving low impedance
    CHECK(!(cmd.status & kStatusTankDepleted));
    for (int kind = 0; kind < 3; ++kind) {
      if (jerk == 100.0) {
        LONGS_EQUAL(0, clipped[kind]);
      } else {
        CHECK(clipped[kind] > 0);  // the oracle can fail: without the ramp the limiter clips
      }
    }
  }
}

// Faults never masked: each of these read as a quiet, valid result before.
TEST(Contact, NonFiniteTankFlowsFault) {
  TankParams t;
  TankStep a = stepTank(t, t.psi_initial, 0.001, kInf, 0.0);  // would fill the tank
  CHECK(std::isnan(a.psi_next));
  DOUBLES_EQUAL(0.0, a.zeta, 0.0);
  a = stepTank(t, t.psi_initial, 0.001, 0.0, -kInf);
  CHECK(std::isnan(a.psi_next));
  a = stepTank(t, t.psi_initial, 0.001, 0.0, kNaN);
  CHECK(std::isnan(a.psi_next));
}

TEST(Contact, InfiniteAuthorityTargetsGiveTheHuman) {
  ArbitratorParams p;
  DOUBLES_EQUAL(1.0, updateAuthority(p, 0.0, -kInf), 0.0);  // would be 0 in one step
  DOUBLES_EQUAL(1.0, updateAuthority(p, 0.0, kInf), 0.0);
  DOUBLES_EQUAL(1.0, updateAuthority(p, kInf, 0.0), 0.0);
}

TEST(Contact, AnOverflowingExtentIsRejected) {
  Placement out;
  out.scale = 2.0;
  CHECK(placementFromStartGoal(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 0), Vec3(1e200, 0, 0), out) ==
        PlacementError::kExtentOverflow);
  CHECK(placementFromStartGoal(Vec3(0, 0, 0), Vec3(1e-300 * 1e-10, 0, 0) + Vec3(2e-6, 0, 0), Vec3(0, 0, 0),
                               Vec3(1e300, 0, 0), out) == PlacementError::kExtentOverflow);
  DOUBLES_EQUAL(2.0, out.scale, 0.0);  // untouched
  STRCMP_CONTAINS("overflows", toString(PlacementError::kExtentOverflow));
}

TEST(Contact, ANaNQueryWithAWarmStartIsANumericalFault) {
  auto line = test::lineDemonstration();
  const Demonstration& d = line->demonstration();
  MotionOutput out;
  out.i_min = 5;  // the warm start
  for (const int window : {0, 40}) {
    MotionParams p;
    p.window = window;
    out.i_min = 5;
    const std::uint32_t status =
        evaluateMotion(p, d, test::identityPlacement(d), at(Vec3(kNaN, 0, 0)), 0.0, nullptr, 0, out);
    CHECK(status & kStatusNumericalFault);
    LONGS_EQUAL(-1, out.i_min);
  }
}

// A robot whose chain gives a NaN in C(q, qdot) v and Jdot v only: on the physical port the
// tick faults (it read as an empty tank, low impedance with finite torques, before).
struct ChainNaNFr3 {
  static constexpr int kJoints = 7;
  robots::Fr3 fr3;
  const RobotLimits<7>& limits() const { return fr3.limits(); }
  void computeTerms(const JointVector<7>& q, const JointVector<7>& qdot, RobotTerms<7>& terms) const {
    fr3.computeTerms(q, qdot, terms);
    terms.chain.rotational[6](0, 0) = kNaN;
  }
};

TEST(Contact, ANaNInTheChainFaultsOnThePhysicalPort) {
  const ChainNaNFr3 robot;
  auto line = test::lineDemonstration();
  const Demonstration& d = line->demonstration();
  for (const TankPort port : {TankPort::kPhysical, TankPort::kError}) {
    ControllerParams<7> p;
    p.tank.port = port;
    p.null_space.posture << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785;
    ControllerModel<ChainNaNFr3> model;
    ControllerState<7> s;
    CHECK(initialize(robot, p, d, test::identityPlacement(d), model, s).ok());
    Measurement<7> m;
    m.q = p.null_space.posture;
    m.qdot = JointVector<7>::Constant(0.1);
    m.counter = 1;
    Command<7> cmd;
    tick(model, s, m, cmd);
    CHECK(cmd.status & kStatusNumericalFault);
    CHECK(cmd.status & kStatusSafeState);
    CHECK(cmd.tau.allFinite());
  }
}

// The node budget bounds the kd search's work where the leaf budget alone does not: a query
// far from every point, with a start candidate, stops after that many box tests, flagged, and
// never farther than the start; with a budget large enough the result is a brute-force scan's.
TEST(Contact, TheNodeBudgetBoundsTheSearch) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  static double points[4096][3];
  for (auto& pt : points) pt[0] = u(rng), pt[1] = u(rng), pt[2] = 0.01 * u(rng);
  static KdTree<4096> tree;
  CHECK(tree.build(points, 4096));
  int inexact = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const double q[3] = {3.0 * u(rng), 3.0 * u(rng), 0.5 + u(rng)};
    const KdStart start{trial, points[trial]};
    const KdNearest bounded = kdNearest(tree.view(), q, start, 0, 8);
    CHECK(bounded.squared_distance <= kdSquaredDistance(points[trial], q));
    inexact += !bounded.exact;
    int best = 0;
    for (int j = 1; j < 4096; ++j) {
      if (kdSquaredDistance(points[j], q) < kdSquaredDistance(points[best], q)) best = j;
    }
    const KdNearest exact = kdNearest(tree.view(), q, start, 0, 100000);
    CHECK(exact.exact);
    LONGS_EQUAL(best, exact.index);
    if (bounded.exact) LONGS_EQUAL(best, bounded.index);
  }
  CHECK(inexact > 0);
  MotionParams p;
  p.search_node_budget = 10;
  CHECK(!validate(p).ok());
  STRCMP_EQUAL("motion.search_node_budget", validate(p).field);
}
