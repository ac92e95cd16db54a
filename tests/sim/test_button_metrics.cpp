// The button scenario's force-error metrics on a hand-made run whose
// answers are worked out by hand: when each error happens and which window holds it.
#include <algorithm>
#include <cmath>

#include "tandem/sim/metrics.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;
using namespace tandem::sim;

namespace {

// 20 s at 10 ms. The tool touches the button at 1 s (travel 5 mm), passes the snap point
// (d_peak, 12 mm) at 2.00 s, lifts to 5 mm at 9.00 s and passes it again at 9.50 s; a human
// acts from 10 s to 11 s. The reference is 15 N down; the measured force is off by 0.1 N
// except: 4.0 N at 1.50 s (contact, before the press), 3.0 N at 2.05 s (the snap, in the
// first press's window), 0.2 N from 4.4 s to 5.1 s (the first press's steady state), 2.0 N at
// 9.60 s (the second press's window) and 10 N at 10.50 s (a human acting: no tick counts).
RunResult handMadeRun() {
  RunResult run;
  for (int k = 0; k < 2000; ++k) {
    TickRecord r;
    r.t = 0.01 * k;
    const auto at = [&r](double when) { return std::abs(r.t - when) < 0.004; };
    r.button_travel = r.t < 0.995   ? 0.0
                      : r.t < 1.995 ? 0.005
                      : r.t < 8.995 ? 0.013
                      : r.t < 9.495 ? 0.005
                                    : 0.013;
    r.f_ref = Vec3(0.0, 0.0, 15.0);
    double e = 0.1;
    if (at(1.5)) e = 4.0;
    if (at(2.05)) e = 3.0;
    if (r.t > 4.395 && r.t < 5.105) e = 0.2;
    if (at(9.6)) e = 2.0;
    r.human_active = r.t > 9.995 && r.t < 11.005;
    if (at(10.5)) e = 10.0;
    r.f_s = Vec3(0.0, 0.0, 15.0 - e);
    run.ticks.push_back(r);
  }
  return run;
}

Scenario buttonScenario() {
  Scenario sc;
  sc.button = Button{};
  HumanAction hand;
  hand.start = 10.0;
  hand.end = 11.0;
  sc.human.push_back(hand);
  return sc;
}

}  // namespace

TEST_GROUP(ButtonMetrics){};

TEST(ButtonMetrics, ThePapersWindowTheSteadyStateAndTheWholeContact) {
  const nlohmann::json j = buttonMetrics(buttonScenario(), handMadeRun());
  CHECK(j["pressed"].get<bool>());
  LONGS_EQUAL(2, j["presses_s"].size());
  DOUBLES_EQUAL(2.0, j["presses_s"][0].get<double>(), 1e-9);
  DOUBLES_EQUAL(9.5, j["presses_s"][1].get<double>(), 1e-9);
  // The whole contact: 4.0 N before the press; the human's 10 N does not count.
  DOUBLES_EQUAL(4.0, j["largest_force_error_N"].get<double>(), 1e-9);
  DOUBLES_EQUAL(1.5, j["largest_force_error_at_s"].get<double>(), 1e-9);
  // The paper's window: 3.0 N at the snap of the first press.
  DOUBLES_EQUAL(3.0, j["force_production_error_N"].get<double>(), 1e-9);
  DOUBLES_EQUAL(2.05, j["force_production_error_at_s"].get<double>(), 1e-9);
  DOUBLES_EQUAL(1.313, j["force_production_error_paper_N"].get<double>(), 0.0);
  // The steady state: the first press (no human within 3 s), 2.5-3.0 s after it.
  DOUBLES_EQUAL(2.0, j["steady_state_press_s"].get<double>(), 1e-9);
  DOUBLES_EQUAL(0.2, j["steady_state_force_error_N"].get<double>(), 1e-9);
  // Per press: the second is interrupted (the human at 10 s), its window's largest is 2.0 N.
  const nlohmann::json& second = j["presses"][1];
  CHECK(second["interrupted"].get<bool>());
  CHECK(second["steady_state_force_error_N"].is_null());
  DOUBLES_EQUAL(2.0, second["force_production_error_N"].get<double>(), 1e-9);
  DOUBLES_EQUAL(9.6, second["force_production_error_at_s"].get<double>(), 1e-9);
  CHECK_FALSE(j["presses"][0]["interrupted"].get<bool>());
  // Holding, after each window until the next press: 0.2 N from 4.5 s (the first press's),
  // 0.1 N after the second (the human's 10 N at 10.5 s is before its hold begins at 12 s).
  DOUBLES_EQUAL(0.2, j["presses"][0]["holding_force_error_N"].get<double>(), 1e-9);
  DOUBLES_EQUAL(4.5, j["presses"][0]["holding_force_error_at_s"].get<double>(), 0.011);
  DOUBLES_EQUAL(0.1, second["holding_force_error_N"].get<double>(), 1e-9);
  CHECK(second["holding_force_error_at_s"].get<double>() >= 12.0 - 1e-9);
  DOUBLES_EQUAL(0.2, j["holding_force_error_N"].get<double>(), 1e-9);
}

// The ideal force source on the default button (f_snap 5 N from d_snap 13 mm, the hard stop
// at 15 mm: 5e4 N/m, 200 N s/m), from rest at 13 mm under 15 N. At the press it reads f_snap:
// an error of exactly 10 N (the snap floor, 15 N - f_snap). Then the net 10 N drives it
// 2 mm to the stop: by the work done its speed there is at most v = sqrt(2 10 N 2 mm / m),
// and the stop's spring and damper push back at most v sqrt(k m) + c v above 15 N.
TEST(ButtonMetrics, AnIdealForceSourceOnTheSameButton) {
  const nlohmann::json j = buttonMetrics(buttonScenario(), handMadeRun());
  const nlohmann::json& first = j["presses"][0];
  DOUBLES_EQUAL(10.0, first["snap_floor_N"].get<double>(), 1e-12);
  const double m = j["ideal_force_source_mass_kg"].get<double>();
  CHECK(m > 0.5 && m < 50.0);  // an arm's apparent mass at the flange
  const Button b;
  const double v = std::sqrt(2.0 * (15.0 - b.f_snap) * (b.d_stop - b.d_snap) / m);
  const double bound = std::max(10.0, v * std::sqrt(b.k_stop * m) + b.c_stop * v);
  const double e = first["ideal_force_source_error_N"].get<double>();
  CHECK(e >= 10.0 - 1e-9);
  CHECK(e <= bound);
  CHECK(first["ideal_force_source_error_at_s"].get<double>() >= 2.0);
  CHECK(j["ideal_force_source_error_N"].get<double>() >= e);
}

// Holding ends with the contact: off the button from 6.0 s to 6.5 s, a 5 N error at 7.0 s on
// the way back does not count for the first press.
TEST(ButtonMetrics, HoldingEndsWithTheContact) {
  RunResult run = handMadeRun();
  for (TickRecord& r : run.ticks) {
    if (r.t > 5.995 && r.t < 6.505) r.button_travel = 0.0;
    if (std::abs(r.t - 7.0) < 0.004) r.f_s = Vec3(0.0, 0.0, 10.0);
  }
  const nlohmann::json j = buttonMetrics(buttonScenario(), run);
  DOUBLES_EQUAL(0.2, j["presses"][0]["holding_force_error_N"].get<double>(), 1e-9);
  DOUBLES_EQUAL(5.0, j["largest_force_error_N"].get<double>(), 1e-9);  // the whole contact sees it
}

// Without a press there is no window: the figures are null, not zero.
TEST(ButtonMetrics, NoPressNoWindow) {
  RunResult run = handMadeRun();
  for (TickRecord& r : run.ticks) r.button_travel = std::min(r.button_travel, 0.005);
  const nlohmann::json j = buttonMetrics(buttonScenario(), run);
  CHECK_FALSE(j["pressed"].get<bool>());
  CHECK(j["force_production_error_at_s"].is_null());
  CHECK(j["steady_state_force_error_N"].is_null());
  CHECK(j["holding_force_error_N"].is_null());
  DOUBLES_EQUAL(4.0, j["largest_force_error_N"].get<double>(), 1e-9);
}
