#include "tank_account.hpp"

#include <cmath>
#include <sstream>

namespace tandem::sim {
namespace {

constexpr const char* kTerms[] = {"dbar", "phi", "damper", "w_ref", "k_w", "k_i", "spring", "limiter", "cap"};
constexpr int kTermCount = 9;

// The run's energies from its start, tick by tick.
struct Cumulative {
  double energy[kTermCount] = {};         // into the tank, by term (J)
  double friction = 0.0, contacts = 0.0;  // the arm's losses (J)
  void add(const TickRecord& r, double dt) {
    const TankFlows& f = r.tank_flows;
    const double p[kTermCount] = {f.dbar, f.phi, f.damper, f.w_ref, f.k_w, f.k_i, f.spring, f.limiter, f.cap};
    for (int i = 0; i < kTermCount; ++i) energy[i] += dt * p[i];
    friction += dt * r.joint_friction_power;
    contacts += dt * r.tool_contact_power;
  }
  double psiIfLossesPaid(const TickRecord& r) const { return r.psi - (friction + contacts); }
};

bool hasFlows(const RunResult& run) { return !run.ticks.empty() && run.ticks.front().has_tank_flows; }

double tickLength(const RunResult& run) {
  return run.ticks.size() > 1 ? run.ticks[1].t - run.ticks[0].t : 1e-3;
}

}  // namespace

nlohmann::json tankAccount(double psi_low, const RunResult& run) {
  if (!hasFlows(run)) return nlohmann::json::object();
  const double dt = tickLength(run);
  Cumulative c;
  double reached_if_paid = -1.0;
  for (const TickRecord& r : run.ticks) {
    c.add(r, dt);
    if (reached_if_paid < 0.0 && c.psiIfLossesPaid(r) <= psi_low) reached_if_paid = r.t;
  }
  nlohmann::json j, into;
  double sum = 0.0;
  for (int i = 0; i < kTermCount; ++i) {
    into[kTerms[i]] = c.energy[i];
    sum += c.energy[i];
  }
  into["sum"] = sum;
  j["into_tank_J"] = into;
  // The cap closes each tick's account (tank_flows.hpp), so it is nonzero only where psi
  // met psi_high, or where the other terms do not explain the tank's change.
  j["cap_abs_J"] = std::abs(c.energy[kTermCount - 1]);
  j["psi_change_J"] =
      run.ticks.back().psi - (run.ticks.front().psi - dt * run.ticks.front().tank_flows.sum());
  j["lost_to_joint_friction_J"] = c.friction;
  j["lost_to_tool_contacts_J"] = c.contacts;
  j["what_if_tank_paid_those_losses_psi_low_at_s"] =
      reached_if_paid >= 0.0 ? nlohmann::json(reached_if_paid) : nlohmann::json(nullptr);
  return j;
}

std::string tankAccountCsv(const RunResult& run) {
  std::ostringstream o;
  if (!hasFlows(run)) return o.str();
  o.precision(9);
  o << "t,psi";
  for (const char* name : kTerms) o << "," << name;
  o << ",joint_friction,tool_contacts,psi_if_losses_paid\n";
  const double dt = tickLength(run);
  Cumulative c;
  for (std::size_t k = 0; k < run.ticks.size(); ++k) {
    const TickRecord& r = run.ticks[k];
    c.add(r, dt);
    if (k % 10 != 0) continue;
    o << r.t << "," << r.psi;
    for (double e : c.energy) o << "," << e;
    o << "," << c.friction << "," << c.contacts << "," << c.psiIfLossesPaid(r) << "\n";
  }
  return o.str();
}

}  // namespace tandem::sim
