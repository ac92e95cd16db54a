#include "tandem/verification/campaign.hpp"

#include <algorithm>
#include <stdexcept>

namespace tandem::verification {

namespace {

void checkChoice(const char* field, const std::string& value, std::initializer_list<const char*> allowed) {
  std::string list;
  for (const char* a : allowed) {
    if (value == a) return;
    list += (list.empty() ? "" : ", ") + std::string(a);
  }
  throw std::invalid_argument(std::string(field) + ": found '" + value + "', allowed: " + list);
}

}  // namespace

void checkSpec(const CampaignSpec& s) {
  checkChoice("plant", s.plant, {"cvode", "simbody"});
  checkChoice("integrator", s.integrator, {"adams", "bdf"});
  if (s.plant == "simbody" && s.integrator != "adams") {
    throw std::invalid_argument("integrator: found '" + s.integrator +
                                "' for the Simbody FR3, which steps by classical Runge-Kutta; the integrator "
                                "is the CVODE plant's");
  }
  checkChoice("tank", s.tank, {"discrete", "sampled-continuous", "disabled"});
  checkChoice("booking", s.booking, {"held-work", "sampled-power"});
  checkChoice("port", s.port, {"physical", "error"});
  if (!s.check_port.empty()) checkChoice("check_port", s.check_port, {"physical", "error"});
  checkChoice("sweep", s.sweep, {"standard", "depleting", "polishing"});
  if (s.runs < 1) throw std::invalid_argument("runs: found " + std::to_string(s.runs) + ", allowed: >= 1");
  if (s.leaf_budget < 0) {
    throw std::invalid_argument("leaf_budget: found " + std::to_string(s.leaf_budget) + ", allowed: >= 0");
  }
}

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

RunOptions runOptions(const CampaignSpec& c) {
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
  options.cvode_method = c.integrator == "bdf" ? CvodeMethod::kBdf : CvodeMethod::kAdams;
  return options;
}

Sweep sweepOf(const std::string& name) {
  return name == "depleting" ? Sweep::kDepleting : name == "polishing" ? Sweep::kPolishing : Sweep::kStandard;
}

std::string plantName(const CampaignSpec& spec) {
  if (spec.plant == "simbody" && spec.no_limits) return "simbody-no-torque-limits";
  if (spec.plant == "cvode" && spec.integrator == "bdf") return "cvode-bdf";
  return spec.plant;
}

nlohmann::json campaignFields(const CampaignSpec& spec, const RunOptions& options) {
  return {{"plant", plantName(spec)},
          {"campaign_seed", spec.seed},
          {"campaign_runs", spec.runs},
          {"tank_rule", ruleName(options.rule)},
          {"tank_booking", bookingName(options.booking)},
          {"port", portName(options.port)},
          {"check_port", portName(options.check_port)},
          {"relative_tolerance", options.tolerance.relative},
          {"search_leaf_budget", options.search_leaf_budget},
          {"sweep", spec.sweep}};
}

nlohmann::json runRecord(const CampaignSpec& spec, long index, const RunConfig& c, const RunOptions& options,
                         const RunResult& r) {
  const TankRule rule = options.rule;
  const CheckSummary& s = r.check;
  nlohmann::json j = campaignFields(spec, options);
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
  const std::string plant = plantName(spec);
  const bool simbody = plant.rfind("simbody", 0) == 0;
  j["reproduce"] =
      "tandem-verify --plant " + std::string(simbody ? "simbody" : "cvode") +
      (plant == "simbody-no-torque-limits" ? " --no-torque-limits" : "") +
      (plant == "cvode-bdf" ? " --integrator bdf" : "") + " --seed " + std::to_string(spec.seed) +
      " --runs " + std::to_string(spec.runs) + " --run " + std::to_string(index) + " --tank " +
      ruleName(rule) + " --booking " + bookingName(options.booking) + " --port " + portName(options.port) +
      " --check-port " + portName(options.check_port) +
      (spec.sweep == "standard" ? std::string() : " --sweep " + spec.sweep) +
      (options.search_leaf_budget > 0 ? " --leaf-budget " + std::to_string(options.search_leaf_budget)
                                      : std::string()) +
      (options.fp_traps ? " --fp-traps" : "") + " --trace run" + std::to_string(index) + ".csv";
  return j;
}

long Tally::add(const RunResult& r, const std::string& counted) {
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

}  // namespace tandem::verification
