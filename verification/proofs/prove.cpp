// tandem-prove: SMT proofs (z3) of the discrete controller's bounds.
//
//   tandem-prove --list
//   tandem-prove --proof NAME        exit 0 iff the result is the expected one
//   tandem-prove --cross-check N     the kernels on z3's terms against the C++ on N random inputs
//   tandem-prove --proof NAME --mutation K   on a kernel's planted defect K: exit 0
//                                    iff a counterexample refutes it
//
// The proofs instantiate the core's own kernels (tank_step.hpp, held_work.hpp,
// authority_step.hpp, the latch of energy_tank.hpp) on z3's binary64 terms (fp_model.hpp);
// the cross-check confirms that those terms evaluate as the C++ does, bit for bit.
// A proof asks z3 for an input that satisfies the hypotheses and violates the goal:
// "unsat" proves the goal for every input; "sat" gives a counterexample. The negative
// control (the continuous switching rule) must give a counterexample.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "authority_model.hpp"
#include "tandem/authority_arbitrator.hpp"
#include "tandem/controller.hpp"
#include "tandem/energy_tank.hpp"
#include "tank_model.hpp"

namespace tandem::proofs {
namespace {

struct Obligation {
  z3::expr hypotheses;
  z3::expr goal;
};

struct Proof {
  const char* name;
  const char* statement;
  bool expect_counterexample;
  std::function<std::vector<Obligation>(z3::context&)> build;
};

TankTerms tankTerms(const FpModel& m) {
  return {m.var("psi_low"), m.var("psi_high"), m.var("psi"),
          m.var("dt"),      m.var("power_in"), m.var("power_u")};
}

std::vector<Obligation> tankBounds(z3::context& c, bool discrete) {
  const FpModel m(c);
  const TankTerms t = tankTerms(m);
  const z3::expr next = discrete ? discreteTankNext(m, t) : continuousRuleTankNext(m, t);
  const z3::expr bounded = next >= t.psi_low && next <= t.psi_high;
  const z3::expr finite_powers = m.finite(t.power_in) && m.finite(t.power_u);
  // The negative control on finite powers only: its counterexample is the rule's undershoot,
  // not the non-finite guard's NaN.
  if (!discrete) return {{admittedTank(m, t) && t.power_in >= m.val(0.0) && finite_powers, bounded}};
  // A NaN never becomes a full tank: a NaN psi or a non-finite power gives a NaN psi_next
  // (the tick's finiteness check makes it a fault).
  TankTerms nan_psi = t;
  nan_psi.psi = m.var("psi_nan");
  return {
      {admittedTank(m, t) && t.power_in >= m.val(0.0) && finite_powers, bounded},
      {admittedTank(m, t) && !finite_powers, m.nan(next)},
      {admittedTank(m, t) && m.nan(t.power_in), m.nan(next)},
      {admittedTank(m, t) && m.nan(nan_psi.psi), m.nan(discreteTankNext(m, nan_psi))},
  };
}

// The tick's tank is one stepTank (the normal mode's, or low impedance's: tank-bounds, with
// inflows >= 0 or NaN: tank-inflow-sign; a NaN makes psi NaN and the tick a fault) and then
// payWork on the result: payWork keeps the bounds for any power (NaN and infinities
// included).
std::vector<Obligation> tickTankBounds(z3::context& c) {
  const FpModel m(c);
  const TankTerms t = tankTerms(m);
  const z3::expr next = payWorkNext(m, t, m.var("power"));
  return {{admittedTank(m, t), next >= t.psi_low && next <= t.psi_high}};
}

// The latch: a tick that follows one in low impedance starts in it while psi < psi_resume
// (or psi is NaN), whatever that tick's tank did; and over the reals, a low-impedance tick
// (all its parts dissipate: inflow >= 0, nothing drawn) never lowers psi, so once latched the
// tank can only rise towards psi_resume.
std::vector<Obligation> latchHolds(z3::context& c) {
  const FpModel m(c);
  const z3::expr psi = m.var("psi"), psi_resume = m.var("psi_resume");
  const z3::expr low = c.bool_const("low");
  const TankTerms t = tankTerms(m);
  const z3::expr after_low_tick = discreteTankNext(m, t);  // a low tick: nothing drawn (power_u <= 0)
  return {
      {low && (psi < psi_resume || m.nan(psi)), lowAtStart(low, psi, psi_resume)},
      {!low, !lowAtStart(low, psi, psi_resume)},
      {admittedTank(m, t) && t.power_in >= m.val(0.0) && t.power_u <= m.val(0.0) && m.finite(t.power_in) &&
           m.finite(t.power_u),
       after_low_tick >= t.psi},
  };
}

// P_in = sum_i e_i (d_i e_i) - phi e^T w_ref: each term, any sum of them and the phi part.
std::vector<Obligation> tankInflowSign(z3::context& c) {
  const FpModel m(c);
  const z3::expr e = m.var("e"), d = m.var("d"), a = m.var("a"), b = m.var("b"), dot = m.var("dot");
  const z3::expr zero = m.val(0.0), one = m.val(1.0);
  const z3::expr phi = FpModel::select(dot < zero, one, zero);  // eq (28)
  return {
      {m.finite(d) && d > zero, nonNegativeOrNan(m, e * (d * e))},
      {m.finite(d) && d >= zero, nonNegativeOrNan(m, e * (d * e))},  // the null-space damping may be 0
      {nonNegativeOrNan(m, a) && nonNegativeOrNan(m, b), nonNegativeOrNan(m, a + b)},
      {nonNegativeOrNan(m, a), nonNegativeOrNan(m, a - phi * dot)},
  };
}

// The held command's books (held_work.hpp): bookWork keeps psi_low <= psi <= psi_high for
// any binary64 work (a non-finite one is not known: psi kept, all of it unpaid); an admitted
// command's period is paid in full if its work is the reserve (admission decides on the
// expression that is booked); a work that stays in the bounds is booked exactly (psi - W,
// nothing discarded or unpaid). A work below the reserve books at least as much, because a
// correctly rounded subtraction is monotone (IEEE 754-2019, 4.3): fl(psi - W) >= fl(psi - R)
// for W <= R. Neither z3 nor cvc5 decides that for every binary64 pair within 500 s, so it
// rests on the standard and on heldWorkBooksReal below.

std::vector<Obligation> heldWorkBooks(z3::context& c) {
  const FpModel m(c);
  const z3::expr psi_low = m.var("psi_low"), psi_high = m.var("psi_high"), psi = m.var("psi");
  const z3::expr work = m.var("work"), reserve = m.var("reserve"), zero = m.val(0.0);
  const z3::expr tank = m.finite(psi_low) && psi_low > zero && m.finite(psi_high) && psi_high > psi_low &&
                        psi >= psi_low && psi <= psi_high;
  const BookingOf<z3::expr> b = bookWork(m, psi_low, psi_high, psi, work);
  const BookingOf<z3::expr> at_reserve = bookWork(m, psi_low, psi_high, psi, reserve);
  const z3::expr booked = psi - work;
  return {
      {tank, b.psi_next >= psi_low && b.psi_next <= psi_high && b.discarded >= zero && b.unpaid >= zero},
      {tank && !m.finite(work), b.psi_next == psi && b.unpaid.mk_is_inf()},
      {tank && m.finite(reserve) && heldAdmits(m, psi_low, psi, reserve), at_reserve.unpaid == zero},
      {tank && m.finite(work) && booked >= psi_low && booked <= psi_high,
       b.psi_next == booked && b.discarded == zero && b.unpaid == zero},
  };
}

// Negative control: the sampled-continuous rule's branch of the tick's admission (psi >=
// psi_low, the reserve ignored) admits a command whose period, at its reserve, the books
// (that rule's: no floor) take below psi_low.
std::vector<Obligation> heldAdmissionSampledRule(z3::context& c) {
  const FpModel m(c);
  const z3::expr psi_low = m.var("psi_low"), psi_high = m.var("psi_high"), psi = m.var("psi");
  const z3::expr reserve = m.var("reserve"), zero = m.val(0.0);
  const z3::expr tank = m.finite(psi_low) && psi_low > zero && m.finite(psi_high) && psi_high > psi_low &&
                        psi >= psi_low && psi <= psi_high;
  const TankRule rule = TankRule::kSampledContinuous;
  const BookingOf<z3::expr> at_reserve = bookWork(m, psi_low, psi_high, psi, reserve, rule);
  return {{tank && m.finite(reserve) && reserve >= zero && heldAdmits(m, psi_low, psi, reserve, rule),
           at_reserve.psi_next >= psi_low}};
}

// Over the reals the admission's rule is sound: W <= R and psi - R >= psi_low give
// psi - W >= psi_low.
std::vector<Obligation> heldWorkAdmissionReal(z3::context& c) {
  const z3::expr psi_low = c.real_const("psi_low"), psi = c.real_const("psi");
  const z3::expr work = c.real_const("work"), reserve = c.real_const("reserve");
  return {{work <= reserve && psi - reserve >= psi_low, psi - work >= psi_low}};
}

AuthorityTerms authorityTerms(const FpModel& m) {
  return {m.var("g_plus"), m.var("g_minus"), m.var("alpha_previous"), m.var("alpha_target")};
}

std::vector<Obligation> authorityBounds(z3::context& c) {
  const FpModel m(c);
  const AuthorityTerms t = authorityTerms(m);
  const z3::expr next = authorityNext(m, t);
  // Any alpha_previous and alpha_target, NaN and infinities included; a NaN gives 1 (the
  // human's authority), never the robot's.
  const z3::expr gains = admittedGains(t, m.val(0.0), m.val(1.0), m.val(0.5));
  return {{gains, next >= m.val(0.0) && next <= m.val(1.0)},
          {gains && (m.nan(t.alpha_previous) || m.nan(t.alpha_target)), next == m.val(1.0)}};
}

// Over the reals the filter is a convex step: the clamp never acts for inputs in [0, 1].
std::vector<Obligation> authorityFilterReal(z3::context& c) {
  const z3::expr zero = c.real_val(0), one = c.real_val(1), half = c.real_val(1, 2);
  const AuthorityTerms t{c.real_const("g_plus"), c.real_const("g_minus"), c.real_const("alpha_previous"),
                         c.real_const("alpha_target")};
  const z3::expr next = unclampedAuthority(c, t);
  const z3::expr in_unit =
      t.alpha_previous >= zero && t.alpha_previous <= one && t.alpha_target >= zero && t.alpha_target <= one;
  return {{admittedGains(t, zero, one, half) && in_unit, next >= zero && next <= one}};
}

const std::vector<Proof>& proofs() {
  static const std::vector<Proof> all = {
      {"tank-bounds",
       "stepTank (the core's kernel on binary64 terms) keeps psi_low <= psi <= psi_high for every input "
       "that validation admits, any finite power_u and finite power_in >= 0; a non-finite power or a NaN "
       "psi gives a NaN psi (a fault), never a full tank",
       false, [](z3::context& c) { return tankBounds(c, true); }},
      {"tank-inflow-sign",
       "edot^T Dbar edot - phi edot^T w_ref is >= 0 or NaN in binary64 (Dbar > 0), term by term, in any "
       "summation order",
       false, tankInflowSign},
      {"tank-tick-bounds",
       "the limits' and the safe ramp's work (payWork: paid, paid in part or credited) after the tick's tank "
       "step keeps psi_low <= psi <= psi_high for any binary64 power; with tank-bounds and "
       "tank-inflow-sign, the whole tick's tank does",
       false, tickTankBounds},
      {"held-work-books",
       "the held command's books (bookWork, admits: the core's kernels on binary64 terms) keep psi_low <= "
       "psi <= psi_high for any work, pay an admitted command's period in full when its work is the "
       "reserve, and book a work that stays in the bounds exactly",
       false, heldWorkBooks},
      {"held-work-admission-real",
       "over the reals, a period whose work is at most the reserve of an admitted command leaves psi >= "
       "psi_low",
       false, heldWorkAdmissionReal},
      {"latch-holds",
       "low impedance cannot end below psi_resume (or at a NaN psi), and a low-impedance tick never "
       "lowers psi",
       false, latchHolds},
      {"authority-bounds",
       "updateAuthority returns alpha_h in [0, 1] for every binary64 input, and 1 for a NaN input", false,
       authorityBounds},
      {"authority-filter-real",
       "over the reals, eqs (18)-(19) map alpha_h, alpha_target in [0, 1] into [0, 1] without the clamp",
       false, authorityFilterReal},
      {"held-admission-sampled-rule",
       "negative control: the tick's admission under the sampled-continuous rule (psi >= psi_low, the "
       "reserve ignored) admits a period whose work, at the reserve, takes psi below psi_low",
       true, heldAdmissionSampledRule},
      {"tank-bounds-continuous-rule",
       "negative control: deciding zeta on psi_k >= psi_low alone (eq 27 sampled) lets psi fall below "
       "psi_low",
       true, [](z3::context& c) { return tankBounds(c, false); }},
  };
  return all;
}

// A counterexample's values as decimals (binary64 as %.17g, reals as fractions).
void printModel(const z3::model& model) {
  for (unsigned i = 0; i < model.size(); ++i) {
    const z3::func_decl v = model[i];
    const z3::expr value = model.get_const_interp(v);
    if (value.is_fpa()) {
      std::uint64_t bits = 0;
      model.eval(value.mk_to_ieee_bv(), true).is_numeral_u64(bits);
      double d = 0.0;
      std::memcpy(&d, &bits, sizeof d);
      std::printf("    %-16s = %.17g\n", v.name().str().c_str(), d);
    } else {
      std::printf("    %-16s = %s\n", v.name().str().c_str(), value.to_string().c_str());
    }
  }
}

// Each obligation of `p` as an SMT-LIB 2 benchmark (hypotheses and the negated goal, then
// check-sat), DIR/<proof>.<k>.smt2, for a second solver (toolchain: cvc5).
int writeSmt2(const Proof& p, const std::string& folder) {
  z3::context c;
  int index = 0;
  for (const Obligation& o : p.build(c)) {
    z3::solver s(c);
    s.add(o.hypotheses && !o.goal);
    const std::string path = folder + "/" + p.name + "." + std::to_string(++index) + ".smt2";
    std::FILE* f = std::fopen(path.c_str(), "w");
    if (f == nullptr) {
      std::fprintf(stderr, "tandem-prove: cannot write %s\n", path.c_str());
      return 2;
    }
    const std::string text = "(set-logic ALL)\n" + s.to_smt2();
    const bool written = std::fputs(text.c_str(), f) >= 0;
    if (std::fclose(f) != 0 || !written) {
      std::fprintf(stderr, "tandem-prove: cannot write %s\n", path.c_str());
      return 2;
    }
    std::printf("%s\n", path.c_str());
  }
  return 0;
}

int prove(const Proof& p) {
  std::printf("%s: %s\n", p.name, p.statement);
  const auto start = std::chrono::steady_clock::now();
  z3::context c;
  bool any_counterexample = false;
  int index = 0;
  for (const Obligation& o : p.build(c)) {
    // z3's strategy for floating point (qffp: to bit vectors, bit-blasted, SAT) as the
    // solver: all proofs in about 0.7 of the general solver's time (the tick's bounds in
    // 0.4); it decides the two real-valued proofs too.
    z3::solver s = z3::tactic(c, "qffp").mk_solver();
    s.add(o.hypotheses && !o.goal);
    const z3::check_result r = s.check();
    ++index;
    if (r == z3::unknown) {
      std::printf("  obligation %d: unknown (%s)\n", index, s.reason_unknown().c_str());
      return 2;
    }
    if (r == z3::sat) {
      any_counterexample = true;
      std::printf("  obligation %d: counterexample\n", index);
      printModel(s.get_model());
    } else {
      std::printf("  obligation %d: proved\n", index);
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // A planted defect must be refuted, whatever the proof expects of the code that runs.
  const bool as_expected = any_counterexample == (p.expect_counterexample || tankMutation() != 0);
  std::printf("%s: %s (%s), %.1f s\n", p.name, any_counterexample ? "COUNTEREXAMPLE" : "PROVED",
              as_expected ? "as expected" : "NOT as expected", seconds);
  return as_expected ? 0 : 1;
}

// The z3 terms evaluated on concrete doubles must equal the C++ bit for bit.
bool sameDouble(z3::context& c, const z3::expr& term, double value) {
  const z3::expr equal = (term == c.fpa_val(value)).simplify();
  return equal.is_true();
}

int crossCheck(int n) {
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto wide = [&] { return (unit(rng) - 0.5) * std::pow(10.0, 8.0 * unit(rng) - 2.0); };
  z3::context c;
  const FpModel m(c);
  int mismatches = 0;
  for (int i = 0; i < n; ++i) {
    TankParams p;
    p.psi_low = 0.1 + 20.0 * unit(rng);
    p.psi_high = p.psi_low + 100.0 * unit(rng) + 1e-9;
    const double psi = p.psi_low + (p.psi_high - p.psi_low) * unit(rng);
    const double dt = 1e-4 + 0.01 * unit(rng);
    const double power_in = i % 7 == 0 ? 0.0 : i % 11 == 0 ? std::nan("") : std::abs(wide());
    const double power_u = i % 5 == 0 ? (psi - p.psi_low) / dt + wide() * 1e-9 : wide();
    const TankTerms t{m.val(p.psi_low), m.val(p.psi_high), m.val(psi),
                      m.val(dt),        m.val(power_in),   m.val(power_u)};
    const double psi_next = stepTank(p, psi, dt, power_in, power_u).psi_next;
    if (!sameDouble(c, discreteTankNext(m, t), psi_next)) ++mismatches;
    // The comparison itself can fail: the next double up must not match.
    if (!std::isnan(psi_next) && sameDouble(c, discreteTankNext(m, t), std::nextafter(psi_next, 1e300)))
      ++mismatches;

    // payWork after the step, on the same tank.
    const double power = i % 4 == 0 ? -std::abs(wide()) : wide();
    double paid = psi, flow = 0.0, cap = 0.0;
    detail::payWork(p, dt, power, paid, flow, cap);
    if (!sameDouble(c, payWorkNext(m, t, m.val(power)), paid)) ++mismatches;
    if (sameDouble(c, payWorkNext(m, t, m.val(power)), std::nextafter(paid, 1e300))) ++mismatches;

    // The held command's books on the same tank.
    const double work = i % 9 == 0 ? std::nan("") : wide();
    const double booked = bookWork(DoubleArithmetic{}, p.psi_low, p.psi_high, psi, work).psi_next;
    const z3::expr booked_term =
        bookWork(m, m.val(p.psi_low), m.val(p.psi_high), m.val(psi), m.val(work)).psi_next;
    if (!sameDouble(c, booked_term, booked)) ++mismatches;
    if (sameDouble(c, booked_term, std::nextafter(booked, 1e300))) ++mismatches;
    // The tick's admission under each rule, the reserve at the edge of what psi can pay.
    const double reserve = i % 3 == 0 ? psi - p.psi_low : std::abs(wide());
    for (const TankRule rule : {TankRule::kDiscrete, TankRule::kDisabled, TankRule::kSampledContinuous}) {
      const bool admitted = admitsUnder(DoubleArithmetic{}, rule, p.psi_low, psi, reserve);
      const z3::expr decided = admitsUnder(m, rule, m.val(p.psi_low), m.val(psi), m.val(reserve)).simplify();
      if (decided.is_true() != admitted || decided.is_false() == admitted) ++mismatches;
    }

    p.psi_resume = p.psi_low + (p.psi_high - p.psi_low) * unit(rng);
    const bool low = i % 2 == 0;
    const z3::expr latch = lowAtStart(c.bool_val(low), m.val(psi), m.val(p.psi_resume)).simplify();
    if (latch.is_true() != lowImpedanceAtStart(p, low, psi)) ++mismatches;

    ArbitratorParams a;
    a.g_plus = std::max(1e-6, unit(rng));
    a.g_minus = std::max(1e-6, 0.5 * unit(rng));
    const double previous = unit(rng), target = i % 3 == 0    ? previous
                                                : i % 13 == 0 ? std::nan("")
                                                              : unit(rng);
    const AuthorityTerms at{m.val(a.g_plus), m.val(a.g_minus), m.val(previous), m.val(target)};
    const double alpha = updateAuthority(a, previous, target);
    if (!sameDouble(c, authorityNext(m, at), alpha)) ++mismatches;
    if (sameDouble(c, authorityNext(m, at), std::nextafter(alpha, -1.0))) ++mismatches;
  }
  std::printf("cross-check: %d random inputs, %d mismatches between the z3 models and the C++\n", n,
              mismatches);
  return mismatches == 0 ? 0 : 1;
}

}  // namespace
}  // namespace tandem::proofs

int main(int argc, char** argv) {
  using namespace tandem::proofs;
  CLI::App app{"SMT proofs of the tank and authority bounds"};
  std::string name;
  int cross = 0;
  bool list = false;
  app.add_option("--proof", name, "the proof to run (all: every proof)");
  app.add_option("--cross-check", cross, "compare the z3 models with the C++ on N random inputs");
  app.add_flag("--list", list, "list the proofs");
  int mutation = 0;
  app.add_option("--mutation", mutation,
                 "prove with a planted defect (1, 2: tank_step.hpp; 3: held_work.hpp); exit 0 iff refuted")
      ->check(CLI::Range(0, 3));
  std::string smt2;
  app.add_option("--smt2", smt2, "write the proof's obligations as SMT-LIB 2 files into this folder instead");
  CLI11_PARSE(app, argc, argv);
  if (list) {
    for (const Proof& p : proofs()) std::printf("%-28s %s\n", p.name, p.statement);
    return 0;
  }
  if (cross > 0) return crossCheck(cross);
  tankMutation() = mutation;
  int status = 0;
  bool found = false;
  for (const Proof& p : proofs()) {
    if (name != "all" && name != p.name) continue;
    found = true;
    status |= smt2.empty() ? prove(p) : writeSmt2(p, smt2);
  }
  if (!found) {
    std::fprintf(stderr, "tandem-prove: no proof named '%s' (see --list)\n", name.c_str());
    return 2;
  }
  return status;
}
