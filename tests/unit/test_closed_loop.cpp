// The closed loop against a 6-DoF joint-space double integrator (the gantry plant):
// the controller follows an open demonstration to its goal and presses there, and goes
// round a closed one, with the tracking error stated in each test.
#include <cstdio>

#include "support/fixtures.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;

namespace {

constexpr int kGantryJoints = 6;  // the square case: no null space

struct Metrics {
  double max_path_error = 0.0;  // distance to the nearest demonstrated point, after settling
  double mean_path_error = 0.0;
  double final_goal_error = 0.0;  // distance to the goal at the end (open)
  double final_force = 0.0;       // pressing force on the surface at the end (N)
  double loops = 0.0;             // completed loops (closed)
  int safe_ticks = 0;
};

// Runs `seconds` of simulated time against a stiff surface (3000 N/m) with its top at
// `surface_z`, so that the reference wrench has something to push on.
Metrics runLoop(const Demonstration& demo, const Placement& placement, double seconds, double surface_z,
                const Vec3& start_offset, double settle) {
  const plants::Gantry<kGantryJoints> robot;
  ControllerParams<kGantryJoints> params;
  ControllerState<kGantryJoints> state;
  ControllerModel<plants::Gantry<kGantryJoints>> model;
  CHECK(initialize(robot, params, demo, placement, model, state).ok());
  plants::GantryPlant<kGantryJoints> plant;
  plant.q.head<3>() = placement.toWorld(samplePosition(demo, 0)) + start_offset;
  Measurement<kGantryJoints> m;
  Command<kGantryJoints> cmd;
  Metrics out;
  std::int32_t last_index = -1;
  double progress = 0.0;
  int samples = 0;
  const int ticks = static_cast<int>(seconds / params.dt);
  for (int k = 0; k < ticks; ++k) {
    RobotTerms<kGantryJoints> t;
    robot.computeTerms(plant.q, plant.qdot, t);
    const Vec3 x = t.flange.position;
    Vec6 w_env = Vec6::Zero();
    if (x.z() < surface_z)
      w_env[2] = std::max(0.0, 3000.0 * (surface_z - x.z()) - 20.0 * (t.jacobian * plant.qdot)[2]);
    m.counter = static_cast<std::uint32_t>(k + 1);
    m.q = plant.q;
    m.qdot = plant.qdot;
    m.w_s = -w_env;
    m.w_est = -w_env;
    tick(model, state, m, cmd);
    out.safe_ticks += (cmd.status & kStatusSafeState) != 0;
    if (k * params.dt > settle) {
      const double e = (x - state.motion.x_nearest).norm();
      out.max_path_error = std::max(out.max_path_error, e);
      out.mean_path_error += e;
      ++samples;
    }
    if (last_index >= 0) {  // forward progress along the demonstration, wrapping on loops
      std::int32_t step = cmd.i_min - last_index;
      if (demo.closed && step < -demo.count / 2) step += demo.count - 1;
      if (demo.closed && step > demo.count / 2) step -= demo.count - 1;
      progress += step;
    }
    last_index = cmd.i_min;
    out.final_force = w_env[2];
    plant.step(robot, params.dt, cmd.tau, w_env);
  }
  out.mean_path_error /= std::max(samples, 1);
  out.loops = progress / (demo.count - 1);
  const std::int32_t last = demo.count - 1;
  RobotTerms<kGantryJoints> t;
  robot.computeTerms(plant.q, plant.qdot, t);
  out.final_goal_error = (t.flange.position - placement.toWorld(samplePosition(demo, last))).norm();
  return out;
}

}  // namespace

TEST_GROUP(ClosedLoop){};

TEST(ClosedLoop, FollowsAnOpenDemonstrationToItsGoalAndPresses) {
  const codegen::TaskTables tables(
      codegen::readDemonstrationCsv(test::sourcePath("model/tasks/sample_reach/demonstration.csv")), false);
  const Demonstration& demo = tables.demonstration();
  Placement placement;
  const Vec3 first(demo.position[0]), last(demo.position[demo.count - 1]);
  CHECK(placementFromStartGoal(first, last, first + Vec3(-0.05, -0.05, 0), last + Vec3(0.05, 0, -0.02),
                               placement) == PlacementError::kNone);
  const double goal_z = placement.toWorld(last).z();
  const Metrics r = runLoop(demo, placement, 8.0, goal_z + 0.005, Vec3(0.02, 0.02, 0.02), 1.0);
  std::printf("\nopen: max path error %.4f m, mean %.5f m, goal error %.4f m, force %.2f N\n",
              r.max_path_error, r.mean_path_error, r.final_goal_error, r.final_force);
  LONGS_EQUAL(0, r.safe_ticks);
  CHECK(r.max_path_error < 0.015);          // allowed: 15 mm after 1 s of settling
  CHECK(r.mean_path_error < 0.004);         // allowed: 4 mm on average
  CHECK(r.final_goal_error < 0.006);        // at the goal, resting on the surface 5 mm above it
  DOUBLES_EQUAL(15.0, r.final_force, 0.5);  // the demonstrated 15 N
}

TEST(ClosedLoop, GoesRoundAClosedDemonstration) {
  const codegen::TaskTables tables(
      codegen::readDemonstrationCsv(test::sourcePath("model/tasks/sample_loop/demonstration.csv")), true);
  const Demonstration& demo = tables.demonstration();
  Placement placement;
  const Vec3 first(demo.position[0]);
  CHECK(explicitPlacement(first, 1.0, Mat3::Identity(), first, placement) == PlacementError::kNone);
  // The demonstration was recorded pressing 5 N into the 3000 N/m surface: its top lies
  // 5/3000 m above the recorded path.
  const Metrics r = runLoop(demo, placement, 20.0, first.z() + 5.0 / 3000.0, Vec3(0.03, 0.0, 0.01), 2.0);
  std::printf("\nclosed: loops %.2f, max path error %.4f m, mean %.5f m, force %.2f N\n", r.loops,
              r.max_path_error, r.mean_path_error, r.final_force);
  LONGS_EQUAL(0, r.safe_ticks);
  CHECK(r.loops > 2.0);
  CHECK(r.max_path_error < 0.01);    // allowed: 10 mm after 2 s of settling
  CHECK(r.mean_path_error < 0.004);  // allowed: 4 mm on average
  DOUBLES_EQUAL(5.0, r.final_force, 1.0);
}
