#include "tandem/sim/tank_account.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tandem::sim {
namespace {

// The core's terms (tank_flows.hpp), in its order; the cap last.
constexpr const char* kTerms[] = {"dissipation", "phi",       "feed_forward", "reference", "spring",
                                  "damper",      "w_ref",     "k_w",          "k_i",       "null_space",
                                  "limiter",     "safe_ramp", "sampling",     "unpaid",    "cap"};
constexpr double TankFlows::*kMembers[] = {
    &TankFlows::dissipation, &TankFlows::phi,        &TankFlows::feed_forward, &TankFlows::reference,
    &TankFlows::spring,      &TankFlows::damper,     &TankFlows::w_ref,        &TankFlows::k_w,
    &TankFlows::k_i,         &TankFlows::null_space, &TankFlows::limiter,      &TankFlows::safe_ramp,
    &TankFlows::sampling,    &TankFlows::unpaid,     &TankFlows::cap};
constexpr int kTermCount = 15;

// The run's energies from its start, tick by tick.
struct Cumulative {
  double energy[kTermCount] = {};         // into the tank, by term (J)
  double friction = 0.0, contacts = 0.0;  // the arm's losses (J)
  void add(const TickRecord& r, double dt) {
    for (int i = 0; i < kTermCount; ++i) energy[i] += dt * (r.tank_flows.*kMembers[i]);
    friction += dt * r.joint_friction_power;
    contacts += dt * r.tool_contact_power;
  }
};

bool hasFlows(const RunResult& run) { return !run.ticks.empty() && run.ticks.front().has_tank_flows; }

double tickLength(const RunResult& run) {
  return run.ticks.size() > 1 ? run.ticks[1].t - run.ticks[0].t : 1e-3;
}

}  // namespace

nlohmann::json tankAccount(const RunResult& run) {
  if (!hasFlows(run)) return nlohmann::json::object();
  const double dt = tickLength(run);
  Cumulative c;
  double reached = -1.0, psi_min = run.ticks.front().psi;
  int mode_changes = 0;  // into or out of low impedance
  for (std::size_t k = 0; k < run.ticks.size(); ++k) {
    const TickRecord& r = run.ticks[k];
    c.add(r, dt);
    if (reached < 0.0 && (r.status & kStatusTankDepleted) != 0) reached = r.t;  // it could not pay
    psi_min = std::min(psi_min, r.psi);
    if (k > 0) mode_changes += ((r.status ^ run.ticks[k - 1].status) & kStatusTankDepleted) != 0;
  }
  nlohmann::json j, into;
  double sum = 0.0;
  for (int i = 0; i < kTermCount; ++i) {
    into[kTerms[i]] = c.energy[i];
    sum += c.energy[i];
  }
  into["sum"] = sum;
  j["into_tank_J"] = into;
  // The cap is what gamma and psi_high let go (the core books it); the residual is psi's
  // change less the sum of the terms: rounding only, if the terms are the core's account.
  j["cap_abs_J"] = std::abs(c.energy[kTermCount - 1]);
  j["psi_change_J"] =
      run.ticks.back().psi - (run.ticks.front().psi - dt * run.ticks.front().tank_flows.sum());
  j["account_residual_J"] = j["psi_change_J"].get<double>() - sum;
  j["account_residual_abs_J"] = std::abs(j["account_residual_J"].get<double>());
  // An oracle from outside the core: with no hand on the arm, the physical port's tank pays
  // what the Simbody arm loses to friction and contacts (to the change of its kinetic and
  // spring energy, which is small between rests).
  j["spent_minus_losses_abs_J"] =
      std::abs(run.ticks.front().psi - run.ticks.back().psi - (c.friction + c.contacts));
  j["lost_to_joint_friction_J"] = c.friction;
  j["lost_to_tool_contacts_J"] = c.contacts;
  j["psi_min_J"] = psi_min;
  j["spent_J"] = run.ticks.front().psi - run.ticks.back().psi;
  j["mode_changes"] = mode_changes;
  j["low_impedance_from_s"] = reached >= 0.0 ? nlohmann::json(reached) : nlohmann::json(nullptr);
  return j;
}

std::string tankAccountCsv(const RunResult& run) {
  std::ostringstream o;
  if (!hasFlows(run)) return o.str();
  o.precision(9);
  o << "t,psi";
  for (const char* name : kTerms) o << "," << name;
  o << ",joint_friction,tool_contacts\n";
  const double dt = tickLength(run);
  Cumulative c;
  for (std::size_t k = 0; k < run.ticks.size(); ++k) {
    const TickRecord& r = run.ticks[k];
    c.add(r, dt);
    if (k % 10 != 0) continue;
    o << r.t << "," << r.psi;
    for (double e : c.energy) o << "," << e;
    o << "," << c.friction << "," << c.contacts << "\n";
  }
  return o.str();
}

}  // namespace tandem::sim
