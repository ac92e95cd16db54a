// tandem-sim: runs a scenario of sim/scenarios on the Simbody Franka Research 3, with the
// core in-process or the firmware image under QEMU closing the loop, and writes
// trajectory.csv, demonstration.csv, summary.json and the figures (gnuplot) to --out.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "tandem/sim/scenario_run.hpp"

using namespace tandem;
using namespace tandem::sim;

int main(int argc, char** argv) {
  RunRequest q;
  std::string out;
  CLI::App app{"Run a simulation scenario on the Simbody Franka Research 3"};
  app.add_option("--scenario", q.scenario_file, "scenario file (sim/scenarios/*.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--task", q.task_file,
                 "the task file instead of the scenario's, as it is (a scenario's teaching is not run)")
      ->check(CLI::ExistingFile);
  app.add_option(
         "--demonstration", q.demonstration,
         "what the scenario's teaching recorded (its recorded_demonstration.csv), instead of teaching again")
      ->check(CLI::ExistingFile)
      ->excludes("--task");
  app.add_option("--controller", q.controller, "core (in-process), firmware (the image under QEMU) or both")
      ->check(CLI::IsMember({"core", "firmware", "both"}));
  app.add_option("--image", q.image, "the firmware image (--controller firmware/both)");
  app.add_option(
      "--link-faults", q.link_faults,
      "faults on the firmware's link: drop=,corrupt=,duplicate=,reorder=,delay= (rates), delay_s=, "
      "burst_every=, burst_length=, burst_s=, seed=; attacks: forge=, seq_jump=, forge_command=, "
      "second_host=, "
      "parser_bomb= (rates), replay_after_trip=1, flood=, ping_flood= (per second)");
  app.add_option("--watchdog-ms", q.watchdog_ms, "the image's watchdog (its clock is the host's real time)")
      ->check(CLI::Range(2u, 1000u));
  app.add_flag("--real-time", q.real_time,
               "the host sends its measurements one period apart in wall time, as a real 1 kHz host "
               "(--controller firmware; otherwise as fast as the image answers)");
  app.add_option("--out", out, "output folder (created)")->required();
  app.add_option("--seconds", q.seconds, "simulated time instead of the scenario's (s)")
      ->check(CLI::Range(0.01, 3600.0));
  app.add_flag("--no-figures", q.no_figures, "write CSV and JSON only");
  CLI11_PARSE(app, argc, argv);

  try {
    std::cout << simulate(q, out).summary.dump(2) << "\n";
  } catch (const std::exception& e) {
    std::cerr << "tandem-sim: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
