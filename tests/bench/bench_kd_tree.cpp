// Nearest-neighbour query time: the core's KdTree against brute force and nanoflann on
// the same 3-D points, N = 10^3, 10^4, 10^5, in one run. Ratios: tools/bench_report.py.
#include <benchmark/benchmark.h>

#include <array>
#include <limits>
#include <nanoflann.hpp>
#include <random>
#include <vector>

#include "tandem/kd_tree.hpp"

namespace {

struct Cloud {
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<double, 3>> queries;       // anywhere in the workspace box
  std::vector<std::array<double, 3>> near_queries;  // within about 2 cm of the curve (a robot tracking it)
  // nanoflann's dataset adaptor interface.
  size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(size_t i, size_t d) const { return points[i][d]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

// Points along a noisy 3-D curve (like a demonstration), queries around it.
Cloud makeCloud(size_t n) {
  std::mt19937 rng(42);
  std::normal_distribution<double> noise(0.0, 0.01);
  Cloud c;
  for (size_t i = 0; i < n; ++i) {
    const double s = 6.283185307 * i / n;
    c.points.push_back(
        {0.3 * std::cos(s) + noise(rng), 0.2 * std::sin(2 * s) + noise(rng), 0.1 * s + noise(rng)});
  }
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  for (int i = 0; i < 4096; ++i) c.queries.push_back({u(rng), u(rng), 0.3 + u(rng)});
  std::normal_distribution<double> offset(0.0, 0.02);
  for (int i = 0; i < 4096; ++i) {
    const auto& p = c.points[rng() % n];
    c.near_queries.push_back({p[0] + offset(rng), p[1] + offset(rng), p[2] + offset(rng)});
  }
  return c;
}

const Cloud& cloud(size_t n) {
  static std::vector<std::pair<size_t, Cloud>> cache;
  for (auto& entry : cache) {
    if (entry.first == n) return entry.second;
  }
  cache.emplace_back(n, makeCloud(n));
  return cache.back().second;
}

// range(0): N; range(1): 0 = workspace queries, 1 = near-path queries.
const std::vector<std::array<double, 3>>& queries(const Cloud& c, const benchmark::State& state) {
  return state.range(1) ? c.near_queries : c.queries;
}

void BM_KdTree(benchmark::State& state) {
  const Cloud& c = cloud(static_cast<size_t>(state.range(0)));
  const auto& qs = queries(c, state);
  const auto n = static_cast<std::int32_t>(c.points.size());
  std::vector<std::array<double, 3>> point = c.points;
  std::vector<std::int32_t> index(n);
  std::vector<tandem::KdNode> node(tandem::kdNodeCount(n));
  std::vector<double> bounds(6);
  const tandem::KdTreeView tree = tandem::kdBuild(
      {reinterpret_cast<double(*)[3]>(point.data()), index.data(), node.data(), bounds.data()}, n);
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tandem::kdNearest(tree, qs[k++ & 4095].data()));
  }
}

void BM_BruteForce(benchmark::State& state) {
  const Cloud& c = cloud(static_cast<size_t>(state.range(0)));
  const auto& qs = queries(c, state);
  size_t k = 0;
  for (auto _ : state) {
    const auto& q = qs[k++ & 4095];
    double best = std::numeric_limits<double>::infinity();
    size_t best_i = 0;
    for (size_t i = 0; i < c.points.size(); ++i) {
      const double dx = c.points[i][0] - q[0], dy = c.points[i][1] - q[1], dz = c.points[i][2] - q[2];
      const double d2 = dx * dx + dy * dy + dz * dz;
      if (d2 < best) best = d2, best_i = i;
    }
    benchmark::DoNotOptimize(best_i);
  }
}

void BM_Nanoflann(benchmark::State& state) {
  const Cloud& c = cloud(static_cast<size_t>(state.range(0)));
  const auto& qs = queries(c, state);
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 3>;
  Tree tree(3, c, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();
  size_t k = 0;
  for (auto _ : state) {
    uint32_t index = 0;
    double d2 = 0.0;
    tree.knnSearch(qs[k++ & 4095].data(), 1, &index, &d2);
    benchmark::DoNotOptimize(index);
  }
}

}  // namespace

BENCHMARK(BM_KdTree)->ArgsProduct({{1000, 10000, 100000}, {0, 1}});
BENCHMARK(BM_Nanoflann)->ArgsProduct({{1000, 10000, 100000}, {0, 1}});
BENCHMARK(BM_BruteForce)->ArgsProduct({{1000, 10000, 100000}, {0, 1}});
BENCHMARK_MAIN();
