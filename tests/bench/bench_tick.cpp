// One full tick: 1000 demonstration samples, 2 obstacles, the gantry model (7 joints).
// Baseline in the same run: the robot-model and task-space terms alone.
#include <benchmark/benchmark.h>

#include "support/fixtures.hpp"

namespace {

using namespace tandem;
constexpr int N = 7;

void BM_Tick(benchmark::State& state) {
  const plants::Gantry<N> robot;
  auto tables = test::lineDemonstration(1000, 0.5, 0.3);
  const Demonstration& demo = tables->demonstration();
  ControllerParams<N> params;
  ControllerState<N> s;
  ControllerModel<plants::Gantry<N>> model;
  if (!initialize(robot, params, demo, test::identityPlacement(demo), model, s).ok())
    state.SkipWithError("init");
  Measurement<N> m;
  Command<N> cmd;
  m.obstacle_count = 2;
  m.obstacles[0] = Obstacle{Vec3(0.2, 0.05, 0.0), 0.03, true};
  m.obstacles[1] = Obstacle{Vec3(0.4, -0.05, 0.0), 0.03, true};
  std::uint32_t k = 0;
  for (auto _ : state) {
    m.counter = ++k;
    m.q[0] = 0.5 * (k % 1000) / 1000.0;
    m.q[1] = 0.01;
    m.qdot[0] = 0.1;
    tick(model, s, m, cmd);
    benchmark::DoNotOptimize(cmd.tau);
  }
}

void BM_ModelTermsOnly(benchmark::State& state) {
  const plants::Gantry<N> robot;
  JointVector<N> q = JointVector<N>::Constant(0.1), qdot = JointVector<N>::Constant(0.1);
  for (auto _ : state) {
    RobotTerms<N> t;
    robot.computeTerms(q, qdot, t);
    TaskSpace<N> ts;
    computeTaskSpace(t, 1e-9, ts);
    benchmark::DoNotOptimize(ts.k);
    q[0] += 1e-9;
  }
}

}  // namespace

BENCHMARK(BM_Tick);
BENCHMARK(BM_ModelTermsOnly);
BENCHMARK_MAIN();
