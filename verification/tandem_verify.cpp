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

#include "cvode_run.hpp"
#include "draw_coverage.hpp"
#include "fp_traps.hpp"
#include "simbody_run.hpp"

using namespace tandem;
using namespace tandem::verification;

namespace {

const char* ruleName(TankRule r) {
  switch (r) {
    case TankRule::kDiscrete:
      return "discrete";
    case TankRule::kSampledContinuous:
      return "sampled-continuous";
    case TankRule::kDisabled:
      return "disabled";
  }
  return "?";
}

const char* bookingName(TankBooking b) { return b == TankBooking::kHeldWork ? "held-work" : "sampled-power"; }

const char* portName(TankPort p) { return p == TankPort::kPhysical ? "physical" : "error"; }

// What every run of a campaign records alike (the merge of its shards checks them:
// verification/report.py --campaign; --describe prints them).
nlohmann::json campaignFields(const std::string& plant, std::uint64_t campaign, long campaign_runs,
                              const RunOptions& options, const std::string& sweep) {
  return {{"plant", plant},
          {"campaign_seed", campaign},
          {"campaign_runs", campaign_runs},
          {"tank_rule", ruleName(options.rule)},
          {"tank_booking", bookingName(options.booking)},
          {"port", portName(options.port)},
          {"check_port", portName(options.check_port)},
          {"relative_tolerance", options.tolerance.relative},
          {"search_leaf_budget", options.search_leaf_budget},
          {"sweep", sweep}};
}

nlohmann::json record(const std::string& plant, std::uint64_t campaign, long campaign_runs, long index,
                      const RunConfig& c, const RunOptions& options, const RunResult& r,
                      const std::string& sweep) {
  const TankRule rule = options.rule;
  const CheckSummary& s = r.check;
  nlohmann::json j = campaignFields(plant, campaign, campaign_runs, options, sweep);
  j["run"] = index;
  j["seed"] = c.seed;
  j["description"] = describe(c);
  j["dt"] = c.dt;
  j["duration"] = c.duration;
  j["ticks"] = r.ticks;
  j["safe_ticks"] = r.safe_ticks;
  j["first_safe_status"] = r.first_safe_status;
  j["depleted_ticks"] = r.depleted_ticks;
  j["limited_ticks"] = r.limited_ticks;
  j["inexact_ticks"] = r.inexact_ticks;
  j["intervals"] = s.intervals;
  j["interval_violations"] = s.interval_violations;
  j["cumulative_violations"] = s.cumulative_violations;
  j["tank_violations"] = s.tank_violations;
  j["violations"] = s.total_violations();
  j["worst_interval_margin"] = s.worst_interval_margin;
  j["worst_cumulative_margin"] = s.worst_cumulative_margin;
  j["worst_interval_excess"] = s.worst_interval_excess;
  j["psi_min"] = s.psi_min;
  j["psi_max"] = s.psi_max;
  j["psi_low"] = c.params.tank.psi_low;
  j["psi_high"] = c.params.tank.psi_high;
  j["storage_rise"] = s.storage_rise;
  j["supplied"] = s.supplied;
  j["unpaid_intervals"] = s.unpaid_intervals;
  j["unpaid"] = s.unpaid;
  j["friction_dissipated"] = r.friction_dissipated;
  j["sampling_error"] = r.sampling_error;
  j["integration_error"] = r.integration_error;

  j["alpha_max"] = r.alpha_max;
  j["wall_seconds"] = r.wall_seconds;
  j["plant_evaluations"] = r.plant_evaluations;
  const bool simbody = plant.rfind("simbody", 0) == 0;
  j["reproduce"] =
      "tandem-verify --plant " + std::string(simbody ? "simbody" : "cvode") +
      (plant == "simbody-no-torque-limits" ? " --no-torque-limits" : "") + " --seed " +
      std::to_string(campaign) + " --runs " + std::to_string(campaign_runs) + " --run " +
      std::to_string(index) + " --tank " + ruleName(rule) + " --booking " + bookingName(options.booking) +
      " --port " + portName(options.port) + " --check-port " + portName(options.check_port) +
      (sweep == "standard" ? std::string() : " --sweep " + sweep) +
      (options.search_leaf_budget > 0 ? " --leaf-budget " + std::to_string(options.search_leaf_budget)
                                      : std::string()) +
      (options.fp_traps ? " --fp-traps" : "") + " --trace run" + std::to_string(index) + ".csv";
  return j;
}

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
struct Campaign {
  std::string plant = "cvode", shard = "0/1", out, trace, tank = "discrete", expect = "pass", counted = "all";
  long runs = 100, only = -1, first = 0, draws = 0;
  std::uint64_t seed = 1;
  double relative = -1.0;  // by the checked port (runOptions)
  std::string source = TANDEM_SOURCE_DIR;
  std::string port = "physical", check_port, booking = "held-work", sweep = "standard";
  double min_violating = 0.0, min_depleted = 0.0;
  int leaf_budget = 0;
  bool no_limits = false, fp_traps = false, describe = false;
  long shard_index = 0, shard_count = 1;  // from `shard`
};

// Parses and checks the command line; returns -1 to go on, else the exit status.
int parseCommandLine(int argc, char** argv, Campaign& c) {
  CLI::App app{"Passivity campaign of the discrete controller on CVODE and Simbody plants"};
  app.add_option("--port", c.port, "the controller's tank port: physical (default) or error")
      ->check(CLI::IsMember({"physical", "error"}));
  app.add_option("--check-port", c.check_port, "the port the storage is checked on (default: --port)")
      ->check(CLI::IsMember({"physical", "error"}));
  app.add_option("--min-violating", c.min_violating,
                 "with --expect violations: the fraction of runs that must violate (a negative control's "
                 "detection rate)");
  app.add_option("--plant", c.plant, "cvode (task-space plant) or simbody (the Franka Research 3)")
      ->check(CLI::IsMember({"cvode", "simbody"}));
  app.add_option("--runs", c.runs, "runs in the campaign")->check(CLI::PositiveNumber);
  app.add_option("--seed", c.seed, "the campaign's seed");
  app.add_option("--shard", c.shard, "i/k: this process runs the indices equal to i modulo k");
  app.add_option("--run", c.only, "run only this index (reproduces a run of the campaign)");
  app.add_option(
      "--first", c.first,
      "skip the indices below this one (resumes a stopped campaign; its records so far stay theirs)");
  app.add_option("--out", c.out, "JSON lines, one per run");
  app.add_option("--trace", c.trace, "per-tick CSV of the storage account (with --run)");
  app.add_option("--tank", c.tank, "the tank rule")
      ->check(CLI::IsMember({"discrete", "sampled-continuous", "disabled"}));
  app.add_option("--booking", c.booking,
                 "the physical port's books: held-work (the core's) or sampled-power (the negative control)")
      ->check(CLI::IsMember({"held-work", "sampled-power"}));
  app.add_option("--expect", c.expect, "pass: no violation; violations: at least one (negative controls)")
      ->check(CLI::IsMember({"pass", "violations"}));
  app.add_option("--check", c.counted, "what the exit status counts: tank (bounds), storage (eq 23), all")
      ->check(CLI::IsMember({"tank", "storage", "all"}));
  app.add_option("--relative-tolerance", c.relative,
                 "of each interval's energy throughput (default: 0 on the physical port, where the plants' "
                 "integration error is measured; 0.02 on the error port)");
  app.add_option(
         "--sweep", c.sweep,
         "standard, depleting (tanks that start nearly empty) or polishing (a moving reference in contact)")
      ->check(CLI::IsMember({"standard", "depleting", "polishing"}));
  app.add_option("--min-depleted", c.min_depleted,
                 "fail unless at least this fraction of runs reaches zeta = 0 (the sweep exercises the tank)")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--leaf-budget", c.leaf_budget,
                 "kd search leaves per tick (0: exact, the default; 4: the flashed configuration)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--fp-traps", c.fp_traps,
               "the tick under floating-point traps (invalid, overflow, division by zero): a NaN or an "
               "infinity born in it stops the campaign with the run and the instruction named (exit 3)");
  app.add_flag("--no-torque-limits", c.no_limits, "Simbody FR3: without its torque and torque-rate limits");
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
  if (!c.trace.empty() && c.only < 0) {
    std::fprintf(stderr, "tandem-verify: --trace needs --run\n");
    return 2;
  }
  if (c.first < 0 || c.first >= c.runs) {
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

RunOptions runOptions(const Campaign& c) {
  RunOptions options;
  options.rule = c.tank == "discrete"   ? TankRule::kDiscrete
                 : c.tank == "disabled" ? TankRule::kDisabled
                                        : TankRule::kSampledContinuous;
  options.booking = c.booking == "sampled-power" ? TankBooking::kSampledPower : TankBooking::kHeldWork;
  options.port = c.port == "error" ? TankPort::kError : TankPort::kPhysical;
  options.check_port =
      (c.check_port.empty() ? c.port : c.check_port) == "error" ? TankPort::kError : TankPort::kPhysical;
  // The physical port's check computes the sampling error exactly (storage_account.hpp); what
  // remains is the plants' integration error, which both plants measure (the residual of the
  // arm's energy balance each interval): no relative term. The error port's bound is to first
  // order, with 2 % of the throughput.
  options.tolerance.relative = c.relative >= 0.0                           ? c.relative
                               : options.check_port == TankPort::kPhysical ? 0.0
                                                                           : 0.02;
  // And no tuned floor: the physical port's is derived (rounding_bounds.hpp).
  if (options.check_port == TankPort::kPhysical) options.tolerance.absolute = 0.0;
  options.torque_limits = !c.no_limits;
  options.fp_traps = c.fp_traps;
  options.search_leaf_budget = c.leaf_budget;
  return options;
}

Sweep sweepOf(const std::string& name) {
  return name == "depleting" ? Sweep::kDepleting : name == "polishing" ? Sweep::kPolishing : Sweep::kStandard;
}

// The campaign's indices in this process: its shard from --first on, or the one --run names.
std::vector<long> runIndices(const Campaign& c) {
  std::vector<long> indices;
  if (c.only >= 0) {
    indices.push_back(c.only);
  } else {
    for (long i = c.shard_index; i < c.runs; i += c.shard_count) {
      if (i >= c.first) indices.push_back(i);
    }
  }
  return indices;
}

// The campaign's sums over its runs so far.
struct Tally {
  long done = 0, violating = 0, violations = 0, tank_violations = 0, storage_violations = 0,
       depleted_runs = 0;
  double worst_margin = 1e300, psi_min = 1e300, unpaid = 0.0, friction = 0.0;
  long unpaid_intervals = 0, ticks = 0, inexact_ticks = 0;

  // Adds a run; returns its violations of what the exit status counts (--check).
  long add(const RunResult& r, const std::string& counted) {
    ++done;
    const long storage = r.check.interval_violations + r.check.cumulative_violations;
    const long counted_here = counted == "tank"      ? r.check.tank_violations
                              : counted == "storage" ? storage
                                                     : storage + r.check.tank_violations;
    violations += counted_here;
    violating += counted_here > 0 ? 1 : 0;
    tank_violations += r.check.tank_violations;
    storage_violations += storage;
    worst_margin = std::min({worst_margin, r.check.worst_interval_margin, r.check.worst_cumulative_margin});
    psi_min = std::min(psi_min, r.check.psi_min);
    unpaid += r.check.unpaid;
    friction += r.friction_dissipated;
    unpaid_intervals += r.check.unpaid_intervals;
    ticks += r.ticks;
    inexact_ticks += r.inexact_ticks;
    if (r.depleted_ticks > 0) ++depleted_runs;
    return counted_here;
  }
};

void printSummary(const Campaign& c, const RunOptions& options, const Tally& t, double elapsed) {
  std::printf(
      "%s plant, tank %s, port %s checked on %s: %ld runs, %ld with counted (%s) violations (%.1f %%); "
      "tank-bound violations %ld, storage violations %ld; worst normalized margin %.4g, smallest psi %.6g J, "
      "%.2f runs/s\n",
      c.plant.c_str(), c.tank.c_str(), portName(options.port), portName(options.check_port), t.done,
      t.violating, c.counted.c_str(), 100.0 * t.violating / t.done, t.tank_violations, t.storage_violations,
      t.worst_margin, t.psi_min, t.done / elapsed);
  if (t.friction > 0.0) std::printf("joint friction dissipated %.4g J over the campaign\n", t.friction);
  if (c.leaf_budget > 0) {
    std::printf("kd search with a budget of %d leaves: inexact in %ld of %ld ticks (%.3g %%)\n",
                c.leaf_budget, t.inexact_ticks, t.ticks,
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
  RunOptions options = runOptions(c);
  if (c.fp_traps) installTrapReport();
  const Sweep sweep = sweepOf(c.sweep);
  const std::string plant_name = c.plant == "simbody" && c.no_limits ? "simbody-no-torque-limits" : c.plant;
  if (c.describe) {
    const nlohmann::json campaign = {
        {"records", campaignFields(plant_name, c.seed, c.runs, options, c.sweep)},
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
        drawRun(runSeed(c.seed, static_cast<std::uint64_t>(i)), library.lasaShapes(), sweep);
    if (c.only >= 0) options.trace_file = c.trace;
    setTrapRun(i);
    RunResult r;
    try {
      r = c.plant == "cvode" ? runOnCvode(config, options, library) : runOnSimbody(config, options, library);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "tandem-verify: run %ld (seed %llu): %s\n", i,
                   static_cast<unsigned long long>(config.seed), e.what());
      return 2;
    }
    const nlohmann::json j = record(plant_name, c.seed, c.runs, i, config, options, r, c.sweep);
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
