#include "tank_account.hpp"

#include <cmath>
#include <sstream>

namespace tandem::sim {
namespace {

constexpr const char* kTerms[] = {"dbar", "phi", "damper", "w_ref", "k_w", "k_i", "spring", "limiter", "cap"};
constexpr int kTermCount = 9;

void terms(const TankFlows& f, double out[kTermCount]) {
  const double v[kTermCount] = {f.dbar, f.phi, f.damper, f.w_ref, f.k_w, f.k_i, f.spring, f.limiter, f.cap};
  for (int i = 0; i < kTermCount; ++i) out[i] = v[i];
}

bool hasFlows(const RunResult& run) { return !run.ticks.empty() && run.ticks.front().has_tank_flows; }

double tickLength(const RunResult& run) {
  return run.ticks.size() > 1 ? run.ticks[1].t - run.ticks[0].t : 1e-3;
}

}  // namespace

nlohmann::json tankAccount(double psi_low, const RunResult& run) {
  if (!hasFlows(run)) return nlohmann::json::object();
  const double dt = tickLength(run);
  double energy[kTermCount] = {}, friction = 0.0, contacts = 0.0, reached_if_paid = -1.0;
  for (const TickRecord& r : run.ticks) {
    double p[kTermCount];
    terms(r.tank_flows, p);
    for (int i = 0; i < kTermCount; ++i) energy[i] += dt * p[i];
    friction += dt * r.joint_friction_power;
    contacts += dt * r.tool_contact_power;
    if (reached_if_paid < 0.0 && r.psi - (friction + contacts) <= psi_low) reached_if_paid = r.t;
  }
  nlohmann::json j, into;
  double sum = 0.0;
  for (int i = 0; i < kTermCount; ++i) {
    into[kTerms[i]] = energy[i];
    sum += energy[i];
  }
  into["sum"] = sum;
  j["into_tank_J"] = into;
  const double change =
      run.ticks.back().psi - (run.ticks.front().psi - dt * run.ticks.front().tank_flows.sum());
  j["psi_change_J"] = change;
  j["account_residual_J"] = std::abs(sum - change);  // the terms add up to the tank's change (rounding)
  j["lost_to_joint_friction_J"] = friction;
  j["lost_to_tool_contacts_J"] = contacts;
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
  double energy[kTermCount] = {}, friction = 0.0, contacts = 0.0;
  for (std::size_t k = 0; k < run.ticks.size(); ++k) {
    const TickRecord& r = run.ticks[k];
    double p[kTermCount];
    terms(r.tank_flows, p);
    for (int i = 0; i < kTermCount; ++i) energy[i] += dt * p[i];
    friction += dt * r.joint_friction_power;
    contacts += dt * r.tool_contact_power;
    if (k % 10 != 0) continue;
    o << r.t << "," << r.psi;
    for (double e : energy) o << "," << e;
    o << "," << friction << "," << contacts << "," << r.psi - (friction + contacts) << "\n";
  }
  return o.str();
}

}  // namespace tandem::sim
