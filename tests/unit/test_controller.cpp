#include <limits>
#include <utility>

#include "support/fixtures.hpp"
#include "tandem/negative_controls.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;

namespace {

using test::N;
using Robot = plants::Gantry<N>;

// A robot model whose terms turn non-finite on request (to reach the numerical guard).
struct FaultyRobot {
  static constexpr int kJoints = N;
  Robot robot;
  bool fault = false;
  const RobotLimits<N>& limits() const { return robot.limits(); }
  void computeTerms(const JointVector<N>& q, const JointVector<N>& qd, RobotTerms<N>& t) const {
    robot.computeTerms(q, qd, t);
    if (fault) t.inertia(0, 0) = NAN;
  }
};

}  // namespace

// The gantry with its torque and torque-rate limits off (the twin of a limited tick; the same
// type, so that the test adds no instantiation of the tick).
Robot unlimitedRobot() {
  Robot r;
  r.limits().tau_max.setConstant(1e300);
  r.limits().dtau_max.setConstant(1e300);
  return r;
}

TEST_GROUP(Controller) {
  std::unique_ptr<codegen::TaskTables> line = test::lineDemonstration();
  Robot robot;
  Robot unlimited = unlimitedRobot();
  ControllerParams<N> params;
  ControllerModel<Robot> model;
  ControllerState<N> state;
  Measurement<N> m;
  Command<N> cmd;
  std::uint32_t counter = 0;

  void setup() override {
    const Demonstration& demo = line->demonstration();
    CHECK(initialize(robot, params, demo, test::identityPlacement(demo), model, state).ok());
    m.q[0] = 0.3;
    m.q[1] = 0.05;
  }
  void step() {
    m.counter = ++counter;
    tick(model, state, m, cmd);
  }
  // A stiff reference pull the torque-rate limit clips: start it with a tank at psi_initial.
  void startClippedPull(double psi_initial) {
    params.impedance.k_bar = Vec6::Constant(1e5);
    params.reference.position_error_limit = 10.0;
    params.tank.psi_initial = psi_initial;
    CHECK(initialize(robot, params, line->demonstration(), test::identityPlacement(line->demonstration()),
                     model, state)
              .ok());
    step();
  }
  // Tick i of it: the reference 0.87 m away for ten ticks, then back on the arm, which moves
  // at `qdot` (so that the clipped difference does work).
  void clippedPullTick(int i, const Vec3& qdot) {
    state.reference.pose.position = m.q.head<3>() + (i < 10 ? 1.0 : 0.0) * Vec3(0.5, -0.5, 0.5);
    m.qdot.head<3>() = qdot;
    step();
  }
};

TEST(Controller, ANominalTickGivesAFiniteCommand) {
  step();
  LONGS_EQUAL(0, cmd.status & ~kStatusRateLimited);
  CHECK(cmd.tau.allFinite());
  LONGS_EQUAL(3, cmd.i_min);
  DOUBLES_EQUAL(params.tank.psi_initial, cmd.tank_energy, 1e-2);
  // Gravity compensation is in the command from the first tick on.
  DOUBLES_EQUAL(robot.inertias().carriage_mass[2] * Robot::kGravity, cmd.tau[2], 2.0);
}

TEST(Controller, InitializeRejectsBadParametersAndTables) {
  ControllerParams<N> bad = params;
  bad.dt = 0.0;
  STRCMP_EQUAL("dt", initialize(robot, bad, line->demonstration(), Placement{}, model, state).field);
  bad = params;
  bad.motion.v_th = -1;
  STRCMP_EQUAL("motion.v_th", initialize(robot, bad, line->demonstration(), Placement{}, model, state).field);
  bad = params;
  bad.null_space.damping[2] = -1;
  STRCMP_EQUAL("null_space.damping",
               initialize(robot, bad, line->demonstration(), Placement{}, model, state).field);
  bad = params;
  bad.null_space.stiffness[2] = NAN;
  STRCMP_EQUAL("null_space.stiffness",
               initialize(robot, bad, line->demonstration(), Placement{}, model, state).field);
  bad = params;
  bad.null_space.posture[0] = INFINITY;
  STRCMP_EQUAL("null_space.posture",
               initialize(robot, bad, line->demonstration(), Placement{}, model, state).field);
  bad = params;
  bad.input.recovery_ticks = 0;
  STRCMP_EQUAL("input.recovery_ticks",
               initialize(robot, bad, line->demonstration(), Placement{}, model, state).field);
  Placement placement;
  placement.scale = 0.0;
  STRCMP_EQUAL("placement", initialize(robot, params, line->demonstration(), placement, model, state).field);
  Demonstration broken = line->demonstration();
  broken.count = 0;
  STRCMP_EQUAL("demonstration", initialize(robot, params, broken, Placement{}, model, state).field);
  CHECK_FALSE(state.initialized);
  // An uninitialized controller only answers with the safe flag.
  step();
  CHECK(cmd.status & kStatusNotInitialized);
  CHECK(cmd.status & kStatusSafeState);
}

TEST(Controller, OnlyAValidatedModelTicks) {
  // A model initialize() did not make, or made from rejected parameters, gives the safe
  // state; the model keeps its own copy, so the caller's parameters changed afterwards do
  // not reach the tick.
  ControllerModel<Robot> unmade;
  m.counter = ++counter;
  tick(unmade, state, m, cmd);
  LONGS_EQUAL(kStatusNotInitialized | kStatusSafeState, cmd.status);
  CHECK(cmd.tau == JointVector<N>::Zero());
  ControllerParams<N> bad = params;
  bad.dt = NAN;
  ControllerState<N> other;
  STRCMP_EQUAL("dt", initialize(robot, bad, line->demonstration(), Placement{}, unmade, other).field);
  CHECK(!unmade.valid());
  m.counter = ++counter;
  tick(unmade, other, m, cmd);
  LONGS_EQUAL(kStatusNotInitialized | kStatusSafeState, cmd.status);
  CHECK(model.valid());
  params.dt = NAN;  // after initialize(): the model's copy is still the validated one
  step();
  CHECK(model.params().dt == 0.001);
  LONGS_EQUAL(0, cmd.status & ~kStatusRateLimited);
  CHECK(cmd.tau.allFinite());
}

TEST(Controller, ParameterValidationCoversEveryGroup) {
  ControllerParams<N> bad = params;
  bad.motion.lambda_linear[0] = 0;
  STRCMP_EQUAL("motion.lambda_linear", validate(bad).field);
  bad = params;
  bad.motion.lambda_angular[1] = NAN;
  STRCMP_EQUAL("motion.lambda_angular", validate(bad).field);
  bad = params;
  bad.motion.omega_th = 0;
  STRCMP_EQUAL("motion.omega_th", validate(bad).field);
  bad = params;
  bad.motion.w_th = -1;
  STRCMP_EQUAL("motion.w_th", validate(bad).field);
  bad = params;
  bad.motion.k_obs = -1;
  STRCMP_EQUAL("motion.k_obs", validate(bad).field);
  bad = params;
  bad.motion.rho = 0;
  STRCMP_EQUAL("motion.rho", validate(bad).field);
  bad = params;
  bad.motion.clearance_min = 0;
  STRCMP_EQUAL("motion.clearance_min", validate(bad).field);
  bad = params;
  bad.motion.v_dir[0] = NAN;
  STRCMP_EQUAL("motion.v_dir", validate(bad).field);
  bad = params;
  bad.motion.v_ff_min = 0;
  STRCMP_EQUAL("motion.v_ff_min", validate(bad).field);
  bad = params;
  bad.arbitrator.a = 0;
  STRCMP_EQUAL("arbitrator.a", validate(bad).field);
  bad = params;
  bad.impedance.k_bar[0] = 0;
  STRCMP_EQUAL("impedance.k_bar", validate(bad).field);
  bad = params;
  bad.tank.psi_low = 0;
  STRCMP_EQUAL("tank.psi_low", validate(bad).field);
  bad = params;
  bad.reference.pull_gain = -1;
  STRCMP_EQUAL("reference.pull_gain", validate(bad).field);
  bad = params;
  bad.input.joint_margin = -1;
  STRCMP_EQUAL("input.joint_margin", validate(bad).field);
  bad = params;
  bad.input.velocity_factor = 0;
  STRCMP_EQUAL("input.velocity_factor", validate(bad).field);
  bad = params;
  bad.input.wrench_max = 0;
  STRCMP_EQUAL("input.wrench_max", validate(bad).field);
  bad = params;
  bad.input.position_max = NAN;
  STRCMP_EQUAL("input.position_max", validate(bad).field);
  bad = params;
  bad.task_regularization = -1;
  STRCMP_EQUAL("task_regularization", validate(bad).field);
}

TEST(Controller, NonFiniteInputGivesTheSafeStateAndRecovers) {
  for (int i = 0; i < 50; ++i) step();
  const JointVector<N> q_before = m.q;
  m.qdot[3] = NAN;
  step();
  CHECK(cmd.status & kStatusSafeState);
  CHECK(cmd.status & kStatusInputNonFinite);
  CHECK(cmd.tau.allFinite());
  LONGS_EQUAL(-1, cmd.i_min);
  // The safe command holds gravity at the last valid configuration (rate-limited).
  for (int i = 0; i < 20; ++i) step();
  RobotTerms<N> t;
  robot.computeTerms(q_before, JointVector<N>::Zero(), t);
  CHECK((cmd.tau - t.gravity).norm() < 1e-9);
  m.qdot[3] = 0.0;
  for (int i = 1; i < params.input.recovery_ticks; ++i) {
    step();
    CHECK(cmd.status & kStatusRecovering);
    CHECK(cmd.status & kStatusSafeState);
  }
  step();
  LONGS_EQUAL(0, cmd.status & (kStatusSafeState | kStatusRecovering));
  // Re-anchored on the measured pose: no jump of the reference.
  CHECK((state.reference.pose.position - m.q.head<3>()).norm() < 1e-3);
}

TEST(Controller, EveryInputFieldIsChecked) {
  auto expect = [&](std::uint32_t flag) {
    step();
    CHECK(cmd.status & flag);
    CHECK(cmd.status & kStatusSafeState);
    CHECK(cmd.tau.allFinite());
    m = Measurement<N>{};
    m.q[0] = 0.3;
  };
  m.w_s[0] = INFINITY;
  expect(kStatusInputNonFinite);
  m.w_est[5] = 1e4;
  expect(kStatusInputOutOfRange);
  m.q[4] = 2.0;  // beyond the wrist limit 1.3 + margin
  expect(kStatusInputOutOfRange);
  m.qdot[0] = 10.0;
  expect(kStatusInputOutOfRange);
  m.obstacle_count = kMaxObstacles + 1;
  expect(kStatusInputOutOfRange);
  m.obstacle_count = 1;
  m.obstacles[0].radius = -1.0;
  expect(kStatusInputOutOfRange);
  m.obstacle_count = 1;
  m.obstacles[0].center[1] = NAN;
  expect(kStatusInputNonFinite);
  m.obstacle_count = 1;
  m.obstacles[0].center[1] = 1e3;
  expect(kStatusInputOutOfRange);
  m.has_start_goal = true;
  m.x_goal[0] = NAN;
  expect(kStatusInputNonFinite);
  m.has_start_goal = true;
  m.x_goal[0] = 1e3;
  expect(kStatusInputOutOfRange);
  // Stale: the counter does not advance.
  step();
  tick(model, state, m, cmd);
  CHECK(cmd.status & kStatusInputStale);
}

TEST(Controller, StartAndGoalUpdates) {
  m.has_start_goal = true;
  m.x_start = Vec3(0, 0, 0);
  m.x_goal = Vec3(0, 2, 0);
  step();
  LONGS_EQUAL(0, cmd.status & kStatusPlacementInvalid);
  DOUBLES_EQUAL(2.0, state.placement.scale, 1e-12);
  m.x_goal = m.x_start;  // start == goal: rejected, the last placement stays
  step();
  CHECK(cmd.status & kStatusPlacementInvalid);
  LONGS_EQUAL(0, cmd.status & kStatusSafeState);
  DOUBLES_EQUAL(2.0, state.placement.scale, 1e-12);
}

TEST(Controller, ClosedTasksIgnoreStartAndGoal) {
  auto circle = test::circleDemonstration();
  const Demonstration& demo = circle->demonstration();
  CHECK(initialize(robot, params, demo, test::identityPlacement(demo), model, state).ok());
  m.has_start_goal = true;
  m.x_goal = Vec3(1, 0, 0);
  m.counter = ++counter;
  tick(model, state, m, cmd);
  CHECK(cmd.status & kStatusPlacementInvalid);
}

TEST(Controller, TorqueAndRateLimits) {
  params.impedance.k_bar = Vec6::Constant(1e5);  // outside the tank: always acts
  params.reference.position_error_limit = 10.0;
  CHECK(initialize(robot, params, line->demonstration(), test::identityPlacement(line->demonstration()),
                   model, state)
            .ok());
  step();
  state.reference.pose.position += Vec3(0.5, 0.5, 0.5);  // a large error on purpose
  step();
  CHECK(cmd.status & kStatusRateLimited);
  for (int i = 0; i < 100; ++i) {
    const JointVector<N> before = cmd.tau;
    state.reference.pose.position = m.q.head<3>() + Vec3(0.5, 0.5, 0.5);
    step();
    CHECK(
        ((cmd.tau - before).cwiseAbs().array() <= params.dt * robot.limits().dtau_max.array() + 1e-9).all());
    CHECK((cmd.tau.cwiseAbs().array() <= robot.limits().tau_max.array()).all());
  }
  CHECK(cmd.status & kStatusTorqueLimited);
}

TEST(Controller, TankDepletionLatchesLowImpedance) {
  // Nearly empty: enough for the first tick's reserve at rest, not for a spring at work.
  params.tank.psi_initial = params.tank.psi_low + 0.02;
  params.reference.linear_acceleration_limit = 1e-12;  // no feed-forward to speak of
  params.reference.angular_acceleration_limit = 1e-12;
  CHECK(initialize(robot, params, line->demonstration(), test::identityPlacement(line->demonstration()),
                   model, state)
            .ok());
  step();
  LONGS_EQUAL(0, cmd.status & kStatusTankDepleted);
  // Moving towards a displaced reference: the variable spring would put in 800 N/m * 0.04 m
  // * 0.1 m/s = 3.2 W, more than the dampers take in, and the empty tank cannot pay for it
  // (nor the worst work its 32 N can do in a period at the gantry's 3 m/s, ~0.1 J).
  m.qdot[0] = -0.1;
  state.reference.pose.position.x() -= 0.04;
  const Vec3 x_ref = state.reference.pose.position;
  step();
  CHECK(cmd.status & kStatusTankDepleted);
  DOUBLES_EQUAL(0.0, state.impedance.zeta, 0.0);
  CHECK(state.low_impedance);
  CHECK(cmd.tank_energy >= params.tank.psi_low);
  // Low impedance: the reference stands still (no pull at alpha_h = 0 within the error
  // limit) and w = -Kbar e - Dbar xi_dot (+ phi w_ref, zero along x here).
  DOUBLES_EQUAL(0.0, (state.reference.pose.position - x_ref).norm(), 1e-9);
  DOUBLES_EQUAL(-50.0 * 0.04 + 14.0 * 0.1, state.task_wrench[0], 1e-9);
  DOUBLES_EQUAL(0.0, state.tank_flows.spring + state.tank_flows.feed_forward, 0.0);
  // Latched: at rest nothing would be drawn, yet the mode holds while psi < psi_resume ...
  m.qdot.setZero();
  for (int i = 0; i < 50; ++i) {
    step();
    CHECK(cmd.status & kStatusTankDepleted);
    CHECK(cmd.tank_energy < params.tank.psi_resume);
  }
  // ... and ends once the tank holds psi_resume.
  state.psi = params.tank.psi_resume;
  step();
  LONGS_EQUAL(0, cmd.status & kStatusTankDepleted);
  DOUBLES_EQUAL(1.0, state.impedance.zeta, 0.0);
  CHECK(!state.low_impedance);
}

TEST(Controller, TheLatchHoldsBelowPsiResume) {
  TankParams tank;
  CHECK(lowImpedanceAtStart(tank, true, tank.psi_resume - 1e-9));
  CHECK(lowImpedanceAtStart(tank, true, NAN));
  CHECK(!lowImpedanceAtStart(tank, true, tank.psi_resume));
  CHECK(!lowImpedanceAtStart(tank, false, tank.psi_low));
}

TEST(Controller, NumericalFaultGivesTheSafeState) {
  FaultyRobot faulty;
  const Demonstration& demo = line->demonstration();
  ControllerModel<FaultyRobot> faulty_model;  // the same parameters and tables on the faulty robot
  ControllerState<N> scratch;
  CHECK(initialize(faulty, params, demo, test::identityPlacement(demo), faulty_model, scratch).ok());
  m.counter = ++counter;
  tick(faulty_model, state, m, cmd);
  LONGS_EQUAL(0, cmd.status & kStatusSafeState);
  faulty.fault = true;
  m.counter = ++counter;
  tick(faulty_model, state, m, cmd);
  CHECK(cmd.status & kStatusNumericalFault);
  CHECK(cmd.status & kStatusSafeState);
  CHECK(cmd.tau.allFinite());
}

TEST(Controller, AFaultedTickCommitsNothing) {
  // A tick that faults leaves the placement, alpha_h, psi and the impedance wrench as the
  // last good tick left them and clears the generator's output (the safe state's: at rest);
  // the placement and the output were committed before the check. On the physical port psi
  // is the last good tick's less the period that ended at the faulted tick's measurement,
  // which a tick that does not fault books the same (the twin below).
  FaultyRobot faulty;
  const Demonstration& demo = line->demonstration();
  ControllerModel<FaultyRobot> faulty_model;  // the same parameters and tables on the faulty robot
  ControllerState<N> scratch;
  CHECK(initialize(faulty, params, demo, test::identityPlacement(demo), faulty_model, scratch).ok());
  m.counter = ++counter;
  tick(faulty_model, state, m, cmd);
  LONGS_EQUAL(0, cmd.status & kStatusSafeState);
  const ControllerState<N> before = state;
  m.q[0] += 0.2;      // elsewhere: a committed evaluation would differ
  m.w_est[0] = 30.0;  // a hand: a committed authority would rise
  m.has_start_goal = true;
  m.x_start = Vec3(0.1, 0.0, 0.0);
  m.x_goal = Vec3(0.1, 0.8, 0.0);  // a new placement, rotated
  ControllerState<N> twin = state;
  Command<N> twin_cmd;
  m.counter = ++counter;
  tick(faulty_model, twin, m, twin_cmd);
  LONGS_EQUAL(0, twin_cmd.status & kStatusSafeState);
  faulty.fault = true;
  tick(faulty_model, state, m, cmd);
  CHECK(cmd.status & kStatusNumericalFault);
  CHECK(before.motion.i_min >= 0 && before.motion.xdot_ref.norm() > 0.0);
  LONGS_EQUAL(-1, state.motion.i_min);
  DOUBLES_EQUAL(0.0, state.motion.xdot_ref.norm() + state.motion.w_ref.norm(), 0.0);
  for (int k = 0; k < 3; ++k)
    DOUBLES_EQUAL(before.placement.world_origin[k], state.placement.world_origin[k], 0.0);
  CHECK((before.placement.rotation - state.placement.rotation).norm() == 0.0);
  DOUBLES_EQUAL(before.alpha_h, state.alpha_h, 0.0);
  DOUBLES_EQUAL(twin.psi, state.psi, 0.0);
  CHECK(twin.psi != before.psi);  // the booking is not vacuous
  DOUBLES_EQUAL(before.impedance.wrench.norm(), state.impedance.wrench.norm(), 0.0);
  // The restore is not vacuous: that start and goal give another placement (computed apart).
  Placement moved;
  const Vec3 first = samplePosition(demo, 0);
  const Vec3 last(demo.position[demo.count - 1][0], demo.position[demo.count - 1][1],
                  demo.position[demo.count - 1][2]);
  CHECK(placementFromStartGoal(first, last, m.x_start, m.x_goal, moved) == PlacementError::kNone);
  CHECK((moved.rotation - before.placement.rotation).norm() > 0.1);
}

TEST(Controller, TheBoundedSearchIsInTheStatus) {
  // With a leaf budget of 1 the search is exact near the last nearest sample and may not be
  // after a jump; the command says which (kStatusNearestInexact), so that a host sees it.
  params.motion.search_leaf_budget = 1;
  const std::unique_ptr<codegen::TaskTables> circle = test::circleDemonstration(2001, 0.1);
  const Demonstration& demo = circle->demonstration();
  CHECK(initialize(robot, params, demo, test::identityPlacement(demo), model, state).ok());
  int inexact = 0, exact = 0;
  for (int k = 0; k < 40; ++k) {
    // Jumps between points on the loop (exact: one leaf holds the nearest) and points near
    // its centre (nearly equidistant from every sample: one leaf cannot prove it).
    const double angle = 0.9 * k;
    const double radius = k % 2 == 0 ? 0.1 : 0.002;
    m.q[0] = radius * std::cos(angle);
    m.q[1] = radius * std::sin(angle);
    m.counter = ++counter;
    tick(model, state, m, cmd);
    const bool flagged = (cmd.status & kStatusNearestInexact) != 0;
    CHECK(flagged == !state.motion.nearest_exact);
    (flagged ? inexact : exact) += 1;
    LONGS_EQUAL(0, cmd.status & kStatusSafeState);
  }
  CHECK(inexact > 0);
  CHECK(exact > 0);
}

TEST(Controller, WithoutGravityInTheCommand) {
  params.gravity_in_command = false;
  CHECK(initialize(robot, params, line->demonstration(), test::identityPlacement(line->demonstration()),
                   model, state)
            .ok());
  m.qdot[3] = NAN;
  step();
  CHECK(cmd.status & kStatusSafeState);
  DOUBLES_EQUAL(0.0, cmd.tau.norm(), 0.0);  // the robot adds gravity itself
}

TEST(Controller, TheTankPaysTheLimitersWork) {
  TankParams tank;
  tank.psi_low = 1.0;
  tank.psi_high = 5.0;
  double flow = 0.0, cap = 0.0;
  auto pay = [&](double psi, double power) {
    flow = cap = 0.0;
    const double unpaid = detail::payWork(tank, 0.001, power, psi, flow, cap);
    return std::make_pair(psi, unpaid);
  };
  // Work the limiter adds is drawn from the tank ...
  DOUBLES_EQUAL(3.0 - 0.001 * 200.0, pay(3.0, 200.0).first, 1e-15);
  DOUBLES_EQUAL(-200.0, flow, 0.0);
  DOUBLES_EQUAL(0.0, pay(3.0, 200.0).second, 0.0);
  // ... as far as it holds it above psi_low: 0.2 J asked of a tank that holds 0.1 J pays
  // 0.1 J (psi ends at psi_low, 100 W booked) and returns the other 0.1 J, to be flagged.
  DOUBLES_EQUAL(1.0, pay(1.1, 200.0).first, 0.0);
  DOUBLES_EQUAL(0.1, pay(1.1, 200.0).second, 1e-15);
  DOUBLES_EQUAL(-100.0, flow, 1e-12);
  DOUBLES_EQUAL(0.2, pay(1.0, 200.0).second, 1e-15);  // an empty tank pays nothing
  DOUBLES_EQUAL(0.0, flow, 0.0);
  // Work it takes away flows in, up to psi_high (the cap books the rest); none leaves psi.
  DOUBLES_EQUAL(3.2, pay(3.0, -200.0).first, 1e-15);
  DOUBLES_EQUAL(5.0, pay(4.95, -200.0).first, 0.0);
  DOUBLES_EQUAL(200.0, flow, 0.0);
  DOUBLES_EQUAL(-150.0, cap, 1e-9);  // 0.2 J offered, 0.05 J taken
  DOUBLES_EQUAL(3.0, pay(3.0, 0.0).first, 0.0);
  // Work that is not a number or infinite is neither drawn nor credited: psi stays as it
  // was, in its bounds, and all of it is returned unpaid (flagged). A credit of -inf would
  // have made psi NaN (the proof tank-tick-bounds on the core's tank kernel found it).
  const double inf = std::numeric_limits<double>::infinity();
  for (const double unknown : {std::numeric_limits<double>::quiet_NaN(), inf, -inf}) {
    const auto [psi, unpaid] = pay(3.0, unknown);
    DOUBLES_EQUAL(3.0, psi, 0.0);
    CHECK(unpaid == inf);
    DOUBLES_EQUAL(0.0, flow, 0.0);
    DOUBLES_EQUAL(0.0, cap, 0.0);
  }
}

// The limits' work against a twin: the same tick on a copy of the state with a robot whose
// limits are off gives the torque before the limits, and the tank it would have left; the
// limited tick must then have drawn the difference's power over the period: on the error
// port e_dot^T Jbar^T (tau applied - tau), Jbar = M^-1 J^T Lambda by dense algebra; on the
// physical port qdot^T (tau applied - tau).
TEST(Controller, RateLimitedTicksChargeTheTankForTheDifference) {
  for (TankPort port : {TankPort::kError, TankPort::kPhysical}) {
    params.tank.port = port;
    startClippedPull(params.tank.psi_initial);
    ControllerModel<Robot> twin_model;  // the same parameters and tables on the unlimited gantry
    ControllerState<N> scratch;
    CHECK(initialize(unlimited, params, line->demonstration(), test::identityPlacement(line->demonstration()),
                     twin_model, scratch)
              .ok());
    int limited_ticks = 0;
    for (int i = 0; i < 20; ++i) {
      ControllerState<N> twin = state;
      Measurement<N> twin_m = m;
      Command<N> twin_cmd;
      clippedPullTick(i, Vec3(0.2, -0.1, 0.1));
      twin.reference.pose.position =
          m.q.head<3>() + (i < 10 ? 1.0 : 0.0) * Vec3(0.5, -0.5, 0.5);  // as it set it
      twin_m.qdot = m.qdot;
      twin_m.counter = m.counter;
      tick(twin_model, twin, twin_m, twin_cmd);
      const bool limited = (cmd.status & (kStatusRateLimited | kStatusTorqueLimited)) != 0;
      LONGS_EQUAL(0, twin_cmd.status & (kStatusRateLimited | kStatusTorqueLimited));
      if (!limited) {
        CHECK(twin_cmd.tau == cmd.tau);
        DOUBLES_EQUAL(twin.psi, state.psi, 0.0);
        continue;
      }
      ++limited_ticks;
      const JointVector<N> difference = cmd.tau - twin_cmd.tau;
      CHECK(difference.norm() > 0.0);
      double power = m.qdot.dot(difference);
      if (port == TankPort::kError) {
        RobotTerms<N> t;
        robot.computeTerms(m.q, m.qdot, t);
        const JointMatrix<N> m_inv = t.inertia.inverse();
        const Mat6 lambda =
            (t.jacobian * m_inv * t.jacobian.transpose() + params.task_regularization * Mat6::Identity())
                .inverse();
        const Eigen::Matrix<double, N, 6> jbar = m_inv * t.jacobian.transpose() * lambda;
        power = twin.impedance.e_dot.dot(jbar.transpose() * difference);
      }
      if (port == TankPort::kPhysical) {
        // The held command's books: the tick pays the period that ended (the same for both),
        // and samples the difference's power, whose work the next sample books with the
        // command's (TankPort.ThePhysicalTankBooksTheHeldCommandsWork).
        DOUBLES_EQUAL(twin.psi, state.psi, 0.0);
        DOUBLES_EQUAL(-power, state.planned_flows.limiter, 1e-6 * (1.0 + std::fabs(power)));
        CHECK(state.held.open && state.held.tau == cmd.tau);
        continue;
      }
      DOUBLES_EQUAL(std::min(params.tank.psi_high, twin.psi - params.dt * power), state.psi, 1e-9);
      DOUBLES_EQUAL(-power, state.tank_flows.limiter, 1e-6 * (1.0 + std::fabs(power)));
      CHECK(state.psi != twin.psi);
      DOUBLES_EQUAL(0.0, state.unpaid_work, 0.0);  // this tank can pay
    }
    CHECK(limited_ticks > 0);
  }
}

TEST(Controller, TheLimitersWorkATankAtPsiLowCannotPayIsReported) {
  params.tank.port = TankPort::kError;
  startClippedPull(params.tank.psi_low);  // nothing to pay with
  int unpaid_ticks = 0;
  for (int i = 0; i < 20; ++i) {
    clippedPullTick(i, Vec3(-0.2, 0.1, -0.1));  // away from the reference: the clipped pull does work
    const double work = params.dt * state.impedance.e_dot.dot(state.limiter_wrench);
    if ((cmd.status & kStatusLimiterUnpaid) != 0) {
      ++unpaid_ticks;
      CHECK(work > 0.0);
      // The tank pays what it held after the tick's step (the dampers' inflow), down to
      // psi_low; the rest is reported.
      const double held = state.impedance.psi_next - params.tank.psi_low;
      DOUBLES_EQUAL(work - held, state.unpaid_work, 1e-15);
      DOUBLES_EQUAL(params.tank.psi_low, state.psi, 0.0);
    } else {
      DOUBLES_EQUAL(0.0, state.unpaid_work, 0.0);
    }
    CHECK(state.psi >= params.tank.psi_low);
  }
  CHECK(unpaid_ticks > 0);
}

// The held command's books under the negative controls' seams and at the safe state's edges:
// each rule admits as named and books with no floor; the sampled-power books pay at the
// sample; a heartbeat and a stale measurement leave the period's work unknown.
TEST(Controller, TheHeldBooksUnderEveryRuleAndAtTheSafeStatesEdges) {
  for (int variant = 0; variant < 4; ++variant) {
    ControllerParams<N> p = params;
    p.tank.port = TankPort::kPhysical;
    p.tank.psi_initial = p.tank.psi_low;  // empty: the reserve is never there
    ControllerModel<Robot> m_model;
    ControllerState<N> s;
    CHECK(initialize(robot, p, line->demonstration(), test::identityPlacement(line->demonstration()), m_model,
                     s)
              .ok());
    if (variant == 1) NegativeControls::setTankRule(m_model, TankRule::kDisabled);
    if (variant == 2) NegativeControls::setTankRule(m_model, TankRule::kSampledContinuous);
    if (variant == 3) NegativeControls::setTankBooking(m_model, TankBooking::kSampledPower);
    Measurement<N> mm = m;
    Command<N> c;
    std::uint32_t k = 0;
    for (int i = 0; i < 30; ++i) {
      mm.counter = ++k;
      mm.qdot[0] = i % 2 ? 0.3 : -0.3;
      mm.q[0] += p.dt * mm.qdot[0];
      s.reference.pose.position.x() += 0.01;  // a stretched spring to pay for
      tick(m_model, s, mm, c);
      CHECK(c.tau.allFinite());
    }
    const bool low = (c.status & kStatusTankDepleted) != 0;
    if (variant == 0) CHECK(low && s.psi >= p.tank.psi_low);  // the discrete rule refuses
    if (variant == 1) CHECK(!low);                            // no tank: always admitted
    // A stale measurement: the safe state, and under the held books the work is not known.
    tick(m_model, s, mm, c);
    CHECK(c.status & kStatusSafeState);
    if (variant != 3) CHECK(c.status & kStatusWorkUnknown);
    // A heartbeat after a fresh measurement: the period under way cannot be booked.
    mm.counter = ++k;
    tick(m_model, s, mm, c);
    safeCommand(m_model, s, nullptr, kStatusOk, c);
    CHECK(c.status & kStatusSafeState);
    if (variant != 3) CHECK(c.status & kStatusWorkUnknown);
    if (variant == 3) CHECK(c.status & kStatusSafeRampUnpaid);
    mm.counter = ++k;
    tick(m_model, s, mm, c);
    CHECK(c.tau.allFinite());
  }
}

// The held books at an encoder glitch: a q beyond the joint limits' margin leaves unknown the
// period that ends at it and the one that begins there, psi untouched; a velocity beyond the
// screen's bound (a fast arm, not a glitch) is still booked. The work by hand: the held
// torque times the displacement, less the rise of the model's gravity potential.
TEST(Controller, AnEncoderGlitchLeavesItsTwoPeriodsUnknownAndAFastArmIsBooked) {
  params.tank.port = TankPort::kPhysical;
  CHECK(initialize(robot, params, line->demonstration(), test::identityPlacement(line->demonstration()),
                   model, state)
            .ok());
  for (int i = 0; i < 5; ++i) {
    state.reference.pose.position.x() += 0.1;  // a stretched spring: a torque the safe ramp takes down
    step();
  }
  CHECK(std::fabs(cmd.tau[0]) > 3.0 * params.dt * robot.limits().dtau_max[0]);  // still ramping below
  const double psi_before = state.psi;
  const Measurement<N> good = m;
  m.q[0] = robot.limits().q_upper[0] + 2.0 * params.input.joint_margin;
  step();
  CHECK(cmd.status & kStatusSafeState);
  CHECK(cmd.status & kStatusInputOutOfRange);
  CHECK(cmd.status & kStatusWorkUnknown);
  DOUBLES_EQUAL(psi_before, state.psi, 0.0);
  m = good;
  step();
  CHECK(cmd.status & kStatusWorkUnknown);  // the period began at the glitch
  DOUBLES_EQUAL(psi_before, state.psi, 0.0);

  const auto bookedByHand = [&](const JointVector<N>& tau, const JointVector<N>& q0, double psi0) {
    RobotTerms<N> t0, t1;
    robot.computeTerms(q0, JointVector<N>::Zero(), t0);
    robot.computeTerms(m.q, JointVector<N>::Zero(), t1);
    const double rise = params.gravity_in_command ? t1.gravity_potential - t0.gravity_potential : 0.0;
    const double work = tau.dot(m.q - q0) - rise;
    return std::min(params.tank.psi_high, std::max(params.tank.psi_low, psi0 - work));
  };
  JointVector<N> tau = cmd.tau, q0 = m.q;
  double psi0 = state.psi;
  m.q[0] += 0.002;
  m.q[2] += 0.003;
  step();
  LONGS_EQUAL(0, cmd.status & kStatusWorkUnknown);
  DOUBLES_EQUAL(bookedByHand(tau, q0, psi0), state.psi, 1e-12);
  CHECK(state.psi != psi0);
  // A fast arm: out of range, the safe state, and its work booked.
  tau = cmd.tau;
  q0 = m.q;
  psi0 = state.psi;
  m.qdot[0] = -2.0 * params.input.velocity_factor * robot.limits().qdot_max[0];
  m.q[0] += params.dt * m.qdot[0];
  step();
  CHECK(cmd.status & kStatusInputOutOfRange);
  LONGS_EQUAL(0, cmd.status & kStatusWorkUnknown);
  DOUBLES_EQUAL(bookedByHand(tau, q0, psi0), state.psi, 1e-12);
  CHECK(state.psi != psi0);
}

// Every input check, one bad field at a time: each gives the safe state with its flag.
TEST(Controller, EachBadFieldOfAMeasurementIsFlagged) {
  CHECK(initialize(robot, params, line->demonstration(), test::identityPlacement(line->demonstration()),
                   model, state)
            .ok());
  step();
  const Measurement<N> good = m;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int bad = 0; bad < 12; ++bad) {
    m = good;
    m.obstacle_count = bad < 4 ? 1 : 0;
    m.obstacles[0] = Obstacle{Vec3::Zero(), 0.1, true};
    if (bad == 0) m.obstacles[0].center.x() = nan;
    if (bad == 1) m.obstacles[0].radius = nan;
    if (bad == 2) m.obstacles[0].radius = -1.0;
    if (bad == 3) m.obstacles[0].center.x() = 1e9;
    m.has_start_goal = bad >= 4 && bad < 8;
    if (bad == 4) m.x_start.x() = nan;
    if (bad == 5) m.x_goal.x() = nan;
    if (bad == 6) m.x_start.x() = 1e9;
    if (bad == 7) m.x_goal.x() = 1e9;
    if (bad == 8) m.obstacle_count = -1;
    if (bad == 9) m.q[0] = 1e9;
    if (bad == 10) m.w_s[0] = 1e9;
    if (bad == 11) m.qdot[0] = 1e9;
    step();
    CHECK(cmd.status & kStatusSafeState);
    const bool non_finite = bad == 0 || bad == 1 || bad == 4 || bad == 5;
    CHECK((cmd.status & (non_finite ? kStatusInputNonFinite : kStatusInputOutOfRange)) != 0);
  }
}
