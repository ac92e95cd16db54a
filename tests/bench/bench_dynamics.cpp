// The generated Franka Research 3 terms (pose, J, Jdot, M, C, g) against orocos-KDL's
// solvers for M, the Coriolis vector, g and J, on the same configurations, in one run.
#include <benchmark/benchmark.h>

#include <kdl/chaindynparam.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <random>
#include <vector>

#include "support/fixtures.hpp"
#include "support/kdl_chain.hpp"
#include "tandem/robots/Fr3_dynamics.hpp"

namespace {

using namespace tandem;
constexpr int N = 7;

std::vector<std::pair<JointVector<N>, JointVector<N>>> configurations() {
  const robots::Fr3 fr3;
  std::mt19937 rng(3);
  std::vector<std::pair<JointVector<N>, JointVector<N>>> out(256);
  for (auto& [q, qd] : out) {
    for (int i = 0; i < N; ++i) {
      q[i] = std::uniform_real_distribution<double>(fr3.limits().q_lower[i], fr3.limits().q_upper[i])(rng);
      qd[i] = std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
    }
  }
  return out;
}

void BM_GeneratedTerms(benchmark::State& state) {
  const robots::Fr3 fr3;
  const auto configs = configurations();
  RobotTerms<N> t;
  size_t k = 0;
  for (auto _ : state) {
    const auto& [q, qd] = configs[k++ & 255];
    fr3.computeTerms(q, qd, t);
    benchmark::DoNotOptimize(t);
  }
}

// The same set as KDL's solvers: M, C qdot, g, J (the terms, then C qdot from the chain).
void BM_GeneratedDynamics(benchmark::State& state) {
  const robots::Fr3 fr3;
  const auto configs = configurations();
  RobotTerms<N> t;
  JointVector<N> c;
  Vec6 jd;
  size_t k = 0;
  for (auto _ : state) {
    const auto& [q, qd] = configs[k++ & 255];
    fr3.computeTerms(q, qd, t);
    chainProducts(t.chain, qd, c, jd);
    benchmark::DoNotOptimize(t);
    benchmark::DoNotOptimize(c);
  }
}

void BM_KdlTerms(benchmark::State& state) {
  const KDL::Chain chain =
      test::kdlChain(codegen::readRobotDescription(test::sourcePath("model/robots/fr3.urdf"), "fr3_flange"));
  KDL::ChainDynParam dyn(chain, KDL::Vector(0, 0, -robots::Fr3::kGravity));
  KDL::ChainJntToJacSolver jac(chain);
  std::vector<std::pair<KDL::JntArray, KDL::JntArray>> configs;
  for (const auto& [q, qd] : configurations()) {
    KDL::JntArray a(N), b(N);
    a.data = q;
    b.data = qd;
    configs.emplace_back(a, b);
  }
  KDL::JntSpaceInertiaMatrix m(N);
  KDL::JntArray c(N), g(N);
  KDL::Jacobian j(N);
  size_t k = 0;
  for (auto _ : state) {
    const auto& [q, qd] = configs[k++ & 255];
    dyn.JntToMass(q, m);
    dyn.JntToCoriolis(q, qd, c);
    dyn.JntToGravity(q, g);
    jac.JntToJac(q, j);
    benchmark::DoNotOptimize(m.data);
    benchmark::DoNotOptimize(c.data);
    benchmark::DoNotOptimize(g.data);
    benchmark::DoNotOptimize(j.data);
  }
}

// One full tick on the generated Franka Research 3 (1000 samples, 2 obstacles).
void BM_TickFr3(benchmark::State& state) {
  const robots::Fr3 fr3;
  auto tables = test::lineDemonstration(1000, 0.3, 0.3);
  const Demonstration& demo = tables->demonstration();
  ControllerParams<N> params;
  params.null_space.posture << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
  ControllerState<N> s;
  Measurement<N> m;
  m.q = params.null_space.posture;
  RobotTerms<N> t;
  fr3.computeTerms(m.q, m.qdot, t);
  Placement placement = test::identityPlacement(demo);
  placement.world_origin = t.flange.position;  // the line starts at the robot
  ControllerModel<robots::Fr3> model;
  if (!initialize(fr3, params, demo, placement, model, s).ok()) state.SkipWithError("init");
  m.obstacle_count = 2;
  m.obstacles[0] = Obstacle{t.flange.position + Vec3(0.1, 0.05, 0), 0.03, true};
  m.obstacles[1] = Obstacle{t.flange.position + Vec3(0.2, -0.05, 0), 0.03, true};
  Command<N> cmd;
  std::uint32_t k = 0;
  for (auto _ : state) {
    m.counter = ++k;
    m.q[0] = params.null_space.posture[0] + 0.2 * (k % 1000) / 1000.0;
    tick(model, s, m, cmd);
    benchmark::DoNotOptimize(cmd.tau);
  }
  if (cmd.status & kStatusSafeState) state.SkipWithError("safe state");
}

}  // namespace

BENCHMARK(BM_GeneratedTerms);
BENCHMARK(BM_GeneratedDynamics);
BENCHMARK(BM_KdlTerms);
BENCHMARK(BM_TickFr3);
BENCHMARK_MAIN();
