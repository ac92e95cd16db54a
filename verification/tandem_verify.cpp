// tandem-verify: the passivity campaign. Each run is drawn from a seed, simulated with the
// core's discrete controller on a plant, and checked (storage_check.hpp).
//
//   tandem-verify --plant cvode --runs 500 --seed 1 [--shard 0/4] --out runs.jsonl
//   tandem-verify --plant cvode --seed 1 --run 17 --trace run17.csv      (reproduce one run)
//   tandem-verify ... --tank disabled|sampled-continuous --expect violations   (negative controls)
//
// Results are JSON lines, one per run (shards' files concatenate). Exit status: 0 iff the
// outcome is the expected one (no violation, or with --expect violations at least one).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "tandem/verification/campaign.hpp"
#include "tandem/verification/cvode_run.hpp"
#include "tandem/verification/draw_coverage.hpp"
#include "tandem/verification/fp_traps.hpp"
#include "tandem/verification/simbody_run.hpp"

using namespace tandem;
using namespace tandem::verification;

namespace {

// --draws: the parameter tables' keys over the draws; 1 if one is neither drawn nor said fixed.
int checkDraws(long draws, const std::vector<std::string>& lasa_shapes) {
  int problems = 0;
  const std::vector<KeyCoverage> keys = drawCoverage(draws, lasa_shapes);
  std::printf("%-44s %12s %12s  %s\n", "key", "min", "max", "drawn");
  for (const KeyCoverage& k : keys) {
    std::printf("%-44s %12.4g %12.4g  %s%s\n", k.key.c_str(), k.min, k.max,
                k.fixed_reason ? "fixed: " : (k.varies ? "yes" : "NO: neither drawn nor said fixed"),
                k.fixed_reason ? k.fixed_reason : "");
    if (!k.ok()) {
      std::printf("  ^ %s\n", k.varies ? "said fixed (draw_coverage.cpp) but varies" : "not drawn");
      ++problems;
    }
  }
  for (const FixedKey& f : fixedKeys()) {
    if (std::none_of(keys.begin(), keys.end(), [&f](const KeyCoverage& k) { return k.key == f.key; })) {
      std::printf("fixed key %s is not in the parameter tables\n", f.key);
      ++problems;
    }
  }
  std::printf("%zu keys, %ld draws of each sweep: %d problems\n", keys.size(), draws, problems);
  return problems == 0 ? 0 : 1;
}

// The command line.
// The campaign (CampaignSpec) and what this process does of it.
struct Campaign {
  CampaignSpec spec;
  std::string shard = "0/1", out, trace, expect = "pass", counted = "all";
  long only = -1, first = 0, draws = 0;
  std::string source = TANDEM_SOURCE_DIR;
  double min_violating = 0.0, min_depleted = 0.0;
  bool describe = false;
  long shard_index = 0, shard_count = 1;  // from `shard`
};

// Parses and checks the command line; returns -1 to go on, else the exit status.
int parseCommandLine(int argc, char** argv, Campaign& c) {
  CLI::App app{"Passivity campaign of the discrete controller on CVODE and Simbody plants"};
  app.add_option("--port", c.spec.port, "the controller's tank port: physical (default) or error")
      ->check(CLI::IsMember({"physical", "error"}));
  app.add_option("--check-port", c.spec.check_port, "the port the storage is checked on (default: --port)")
      ->check(CLI::IsMember({"physical", "error"}));
  app.add_option("--min-violating", c.min_violating,
                 "with --expect violations: the fraction of runs that must violate (a negative control's "
                 "detection rate)");
  app.add_option("--plant", c.spec.plant, "cvode (task-space plant) or simbody (the Franka Research 3)")
      ->check(CLI::IsMember({"cvode", "simbody"}));
  app.add_option("--integrator", c.spec.integrator,
                 "the CVODE plant's: adams (Adams-Moulton, fixed-point iteration; the default) or bdf (dense "
                 "Newton)")
      ->check(CLI::IsMember({"adams", "bdf"}));
  app.add_option("--runs", c.spec.runs, "runs in the campaign")->check(CLI::PositiveNumber);
  app.add_option("--seed", c.spec.seed, "the campaign's seed");
  app.add_option("--shard", c.shard, "i/k: this process runs the indices equal to i modulo k");
  app.add_option("--run", c.only, "run only this index (reproduces a run of the campaign)");
  app.add_option(
      "--first", c.first,
      "skip the indices below this one (resumes a stopped campaign; its records so far stay theirs)");
  app.add_option("--out", c.out, "JSON lines, one per run");
  app.add_option("--trace", c.trace, "per-tick CSV of the storage account (with --run)");
  app.add_option("--tank", c.spec.tank, "the tank rule")
      ->check(CLI::IsMember({"discrete", "sampled-continuous", "disabled"}));
  app.add_option("--booking", c.spec.booking,
                 "the physical port's books: held-work (the core's) or sampled-power (the negative control)")
      ->check(CLI::IsMember({"held-work", "sampled-power"}));
  app.add_option("--expect", c.expect, "pass: no violation; violations: at least one (negative controls)")
      ->check(CLI::IsMember({"pass", "violations"}));
  app.add_option("--check", c.counted, "what the exit status counts: tank (bounds), storage (eq 23), all")
      ->check(CLI::IsMember({"tank", "storage", "all"}));
  app.add_option("--relative-tolerance", c.spec.relative,
                 "of each interval's energy throughput (default: 0 on the physical port, where the plants' "
                 "integration error is measured; 0.02 on the error port)");
  app.add_option(
         "--sweep", c.spec.sweep,
         "standard, depleting (tanks that start nearly empty) or polishing (a moving reference in contact)")
      ->check(CLI::IsMember({"standard", "depleting", "polishing"}));
  app.add_option("--min-depleted", c.min_depleted,
                 "fail unless at least this fraction of runs reaches zeta = 0 (the sweep exercises the tank)")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--leaf-budget", c.spec.leaf_budget,
                 "kd search leaves per tick (0: exact, the default; 4: the flashed configuration)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--fp-traps", c.spec.fp_traps,
               "the tick under floating-point traps (invalid, overflow, division by zero): a NaN or an "
               "infinity born in it stops the campaign with the run and the instruction named (exit 3)");
  app.add_flag("--no-torque-limits", c.spec.no_limits,
               "Simbody FR3: without its torque and torque-rate limits");
  app.add_option(
         "--draws", c.draws,
         "check the draws instead of running: every key of the parameter tables varies over this many "
         "draws of each sweep, or is a key the campaign keeps fixed (printed with the reason)")
      ->check(CLI::PositiveNumber);
  app.add_option("--source", c.source, "the repository (model/tasks and ../shared/data/lasa)");
  app.add_flag("--describe", c.describe,
               "print what every record of this campaign carries and how its verdict is taken (JSON), "
               "and exit (verification/cluster/submit.py)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    checkSpec(c.spec);  // what the options' own checks do not see (an integrator for Simbody)
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "tandem-verify: %s\n", e.what());
    return 2;
  }
  if (!c.trace.empty() && c.only < 0) {
    std::fprintf(stderr, "tandem-verify: --trace needs --run\n");
    return 2;
  }
  if (c.first < 0 || c.first >= c.spec.runs) {
    std::fprintf(stderr, "tandem-verify: --first %ld: expected 0 <= first < runs\n", c.first);
    return 2;
  }
  if (std::sscanf(c.shard.c_str(), "%ld/%ld", &c.shard_index, &c.shard_count) != 2 || c.shard_count < 1 ||
      c.shard_index < 0 || c.shard_index >= c.shard_count) {
    std::fprintf(stderr, "tandem-verify: --shard %s: expected i/k with 0 <= i < k\n", c.shard.c_str());
    return 2;
  }
  return -1;
}

// The campaign's indices in this process: its shard from --first on, or the one --run names.
std::vector<long> runIndices(const Campaign& c) {
  std::vector<long> indices;
  if (c.only >= 0) {
    indices.push_back(c.only);
  } else {
    for (long i = c.shard_index; i < c.spec.runs; i += c.shard_count) {
      if (i >= c.first) indices.push_back(i);
    }
  }
  return indices;
}

void printSummary(const Campaign& c, const RunOptions& options, const Tally& t, double elapsed) {
  std::printf(
      "%s plant, tank %s, port %s checked on %s: %ld runs, %ld with counted (%s) violations (%.1f %%); "
      "tank-bound violations %ld, storage violations %ld; worst normalized margin %.4g, smallest psi %.6g J, "
      "%.2f runs/s\n",
      c.spec.plant.c_str(), c.spec.tank.c_str(), portName(options.port), portName(options.check_port), t.done,
      t.violating, c.counted.c_str(), 100.0 * t.violating / t.done, t.tank_violations, t.storage_violations,
      t.worst_margin, t.psi_min, t.done / elapsed);
  if (t.friction > 0.0) std::printf("joint friction dissipated %.4g J over the campaign\n", t.friction);
  if (c.spec.leaf_budget > 0) {
    std::printf("kd search with a budget of %d leaves: inexact in %ld of %ld ticks (%.3g %%)\n",
                c.spec.leaf_budget, t.inexact_ticks, t.ticks,
                100.0 * static_cast<double>(t.inexact_ticks) / static_cast<double>(t.ticks));
  }
  std::printf("runs reaching zeta = 0: %ld of %ld (%.1f %%)\n", t.depleted_runs, t.done,
              100.0 * t.depleted_runs / t.done);
  std::printf("torque limits' work the tank could not pay (allowed as reported): %ld intervals, %.4g J\n",
              t.unpaid_intervals, t.unpaid);
}

// The exit status: 0 iff the outcome is the expected one.
int verdict(const Campaign& c, const Tally& t) {
  if (t.depleted_runs < c.min_depleted * static_cast<double>(t.done)) {
    std::printf("tandem-verify: fewer runs reach zeta = 0 than --min-depleted %.3g asks\n", c.min_depleted);
    return 1;
  }
  const bool pass = t.violations == 0;
  if (c.expect != "pass" && t.violating < c.min_violating * static_cast<double>(t.done)) {
    std::printf(
        "tandem-verify: the negative control is caught in %.1f %% of the runs, fewer than "
        "--min-violating %.3g asks\n",
        100.0 * t.violating / t.done, c.min_violating);
    return 1;
  }
  return (c.expect == "pass") == pass ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Campaign c;
  if (const int status = parseCommandLine(argc, argv, c); status >= 0) return status;
  RunOptions options = runOptions(c.spec);
  if (c.spec.fp_traps) installTrapReport();
  const Sweep sweep = sweepOf(c.spec.sweep);
  if (c.describe) {
    const nlohmann::json campaign = {{"records", campaignFields(c.spec, options)},
                                     {"verdict",
                                      {{"check", c.counted},
                                       {"expect", c.expect},
                                       {"min_violating", c.min_violating},
                                       {"min_depleted", c.min_depleted}}}};
    std::printf("%s\n", campaign.dump(1).c_str());
    return 0;
  }
  DemonstrationLibrary library(c.source + "/model/tasks",
                               codegen::lasaFolder(c.source + "/../shared/data/lasa"));
  if (c.draws > 0) return checkDraws(c.draws, library.lasaShapes());
  std::ofstream file;  // written whole or not at all: the records go to `partial` until the end
  const std::string partial = c.out + ".partial";
  if (!c.out.empty()) {
    const std::filesystem::path parent = std::filesystem::path(c.out).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
    file.open(partial);
    if (!file) {
      std::fprintf(stderr, "tandem-verify: %s: cannot write\n", partial.c_str());
      return 2;
    }
  }

  Tally t;
  const std::vector<long> indices = runIndices(c);
  const long planned = static_cast<long>(indices.size());
  const auto start = std::chrono::steady_clock::now();
  for (const long i : indices) {
    const RunConfig config =
        drawRun(runSeed(c.spec.seed, static_cast<std::uint64_t>(i)), library.lasaShapes(), sweep);
    if (c.only >= 0) options.trace_file = c.trace;
    setTrapRun(i);
    RunResult r;
    try {
      r = c.spec.plant == "cvode" ? runOnCvode(config, options, library)
                                  : runOnSimbody(config, options, library);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "tandem-verify: run %ld (seed %llu): %s\n", i,
                   static_cast<unsigned long long>(config.seed), e.what());
      return 2;
    }
    const nlohmann::json j = runRecord(c.spec, i, config, options, r);
    if (file.is_open()) file << j.dump() << '\n';
    const long counted_here = t.add(r, c.counted);
    if (c.only >= 0) std::printf("%s\n", j.dump().c_str());
    if (counted_here > 0 && c.only < 0) {
      std::fprintf(stderr, "\nrun %ld: %ld violations; reproduce: %s\n", i, counted_here,
                   j["reproduce"].get<std::string>().c_str());
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "\r[%ld/%ld] %.1f runs/s, %ld violating, ETA %.0f s   ", t.done, planned,
                 t.done / elapsed, t.violating, (planned - t.done) * elapsed / t.done);
  }
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr, "\n");
  if (file.is_open()) {
    file.close();
    std::filesystem::rename(partial, c.out);
  }
  printSummary(c, options, t, elapsed);
  return verdict(c, t);
}
