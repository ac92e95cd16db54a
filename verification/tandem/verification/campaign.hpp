// What a passivity campaign is (CampaignSpec): its plant, tank rule, books, ports, sweep,
// seed and size; the run options it implies and the JSON record of each of its runs.
// tandem-verify and the Python module (tandem.verification) run campaigns through it.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "tandem/verification/campaign_run.hpp"
#include "tandem/verification/run_config.hpp"

namespace tandem::verification {

struct CampaignSpec {
  std::string plant = "cvode";        // cvode (task-space plant) or simbody (the FR3)
  std::string integrator = "adams";   // the CVODE plant's: adams or bdf (cvode_plant.hpp)
  std::string tank = "discrete";      // discrete, sampled-continuous or disabled
  std::string booking = "held-work";  // the physical port's books: held-work or sampled-power
  std::string port = "physical";      // the controller's tank port: physical or error
  std::string check_port;             // the port the storage is checked on (empty: port)
  std::string sweep = "standard";     // standard, depleting or polishing
  std::uint64_t seed = 1;             // the campaign's
  long runs = 100;                    // runs in the campaign
  double relative = -1.0;             // relative tolerance (< 0: by the checked port)
  int leaf_budget = 0;                // kd search leaves per tick (0: exact)
  bool no_limits = false;             // Simbody FR3 without its torque and rate limits
  bool fp_traps = false;              // the tick under floating-point traps (fp_traps.hpp)
};

// Throws std::invalid_argument naming the field if a choice is not one of those allowed.
void checkSpec(const CampaignSpec& spec);

const char* ruleName(TankRule r);
const char* bookingName(TankBooking b);
const char* portName(TankPort p);

RunOptions runOptions(const CampaignSpec& spec);
Sweep sweepOf(const std::string& name);
// The plant as records name it ("simbody-no-torque-limits" without the FR3's limits,
// "cvode-bdf" integrated by BDF).
std::string plantName(const CampaignSpec& spec);

// What every run of a campaign records alike (the merge of its shards checks them:
// verification/report.py --campaign; tandem-verify --describe prints them).
nlohmann::json campaignFields(const CampaignSpec& spec, const RunOptions& options);

// The JSON record of run `index` (tandem-verify --out writes one per line).
nlohmann::json runRecord(const CampaignSpec& spec, long index, const RunConfig& c, const RunOptions& options,
                         const RunResult& r);

// The campaign's sums over its runs so far.
struct Tally {
  long done = 0, violating = 0, violations = 0, tank_violations = 0, storage_violations = 0,
       depleted_runs = 0;
  double worst_margin = 1e300, psi_min = 1e300, unpaid = 0.0, friction = 0.0;
  long unpaid_intervals = 0, ticks = 0, inexact_ticks = 0;

  // Adds a run; returns its violations of what the verdict counts (`counted`: tank (the
  // bounds), storage (eq 23) or all).
  long add(const RunResult& r, const std::string& counted);

  // Each sum by name, as the Python module's summary names them: sum(name, value).
  template <class Self, class Visitor>
  static void visit(Self& t, Visitor&& sum) {
    sum("runs", t.done);
    sum("violating_runs", t.violating);
    sum("violations", t.violations);
    sum("tank_violations", t.tank_violations);
    sum("storage_violations", t.storage_violations);
    sum("depleted_runs", t.depleted_runs);
    sum("worst_margin", t.worst_margin);
    sum("psi_min", t.psi_min);
    sum("unpaid", t.unpaid);
    sum("friction_dissipated", t.friction);
    sum("unpaid_intervals", t.unpaid_intervals);
    sum("ticks", t.ticks);
    sum("inexact_ticks", t.inexact_ticks);
  }
};

}  // namespace tandem::verification
