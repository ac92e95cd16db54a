#include "tandem/lasa/benchmark.hpp"

#include <chrono>
#include <sstream>

namespace tandem::lasa {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

std::vector<LearnedField> learnFields(const ShapeSplit& split, const BenchmarkOptions& options) {
  std::vector<LearnedField> fields;
  // A baseline trained once per training, its seed advanced by the training's index.
  const auto trained = [&](Method method, auto learn) {
    for (int t = 0; t < options.trainings; ++t) {
      const auto start = Clock::now();
      auto result = learn(static_cast<std::uint64_t>(t));
      fields.push_back({method,
                        "demonstrations 1-4",
                        t,
                        result->ds.components(),
                        secondsSince(start),
                        [result](const Vec2& x) { return result->ds.velocity(x); },
                        result,
                        {}});
    }
  };
  trained(Method::kSeds, [&](std::uint64_t t) {
    SedsOptions o = options.seds;
    o.seed += t;
    return std::make_shared<SedsResult>(learnSeds(split.train_x, split.train_v, split.target, o));
  });
  trained(Method::kLpvDs, [&](std::uint64_t t) {
    LpvDsOptions o = options.lpv_ds;
    o.seed += t;
    return std::make_shared<LpvDsResult>(learnLpvDs(split.train_x, split.train_v, split.target, o));
  });
  trained(Method::kLpvDsPcGmm, [&](std::uint64_t t) {
    LpvDsOptions o = options.lpv_ds;
    o.mixture = LpvDsMixture::PhysicallyConsistent;
    o.seed += t;
    return std::make_shared<LpvDsResult>(learnLpvDs(split.train_x, split.train_v, split.target, o));
  });

  auto start = Clock::now();
  auto mean = std::make_shared<VpfField>(meanTrajectory(split.train), options.vpf);
  fields.push_back({Method::kVpfMean, "mean of demonstrations 1-4", 0,
                    static_cast<int>(mean->demonstration().x.size()), secondsSince(start),
                    [mean](const Vec2& x) { return mean->velocity(x); }, mean, mean->demonstration().x});

  start = Clock::now();
  const int best = bestSingleDemonstration(split, options.vpf);
  auto single = std::make_shared<VpfField>(split.train[static_cast<std::size_t>(best)], options.vpf);
  fields.push_back({Method::kVpfBestSingle, "demonstration " + std::to_string(best + 1), 0,
                    static_cast<int>(single->demonstration().x.size()), secondsSince(start),
                    [single](const Vec2& x) { return single->velocity(x); }, single,
                    single->demonstration().x});

  start = Clock::now();
  const VpfOptions chosen = crossValidatedOptions(split, options.cv_lambdas, options.cv_speed_factors);
  auto validated = std::make_shared<VpfField>(meanTrajectory(split.train), chosen);
  std::ostringstream what;
  what << "mean of demonstrations 1-4; Lambda_L " << chosen.lambda << " 1/s; v_th " << chosen.speed_factor
       << " x top speed";
  fields.push_back({Method::kVpfCrossValidated, what.str(), 0,
                    static_cast<int>(validated->demonstration().x.size()), secondsSince(start),
                    [validated](const Vec2& x) { return validated->velocity(x); }, validated,
                    validated->demonstration().x});
  return fields;
}

MethodScores scoreField(const LearnedField& learned, const ShapeSplit& split, int grid) {
  MethodScores m;
  m.method = learned.method;
  m.demonstration = learned.demonstration;
  m.training = learned.training;
  m.components = learned.components;
  m.train_seconds = learned.train_seconds;
  m.scores = score(learned.field, split, grid);

  // Time per query: whole passes over the test samples until 20 ms have gone by.
  Vec2 sink = Vec2::Zero();
  long queries = 0;
  const auto start = Clock::now();
  do {
    for (const Vec2& x : split.test_x) sink += learned.field(x);
    queries += static_cast<long>(split.test_x.size());
  } while (secondsSince(start) < 0.02);
  m.query_seconds = secondsSince(start) / static_cast<double>(queries);
  if (!sink.allFinite()) m.query_seconds = -1.0;  // keeps the loop observable; never expected
  return m;
}

}  // namespace tandem::lasa
