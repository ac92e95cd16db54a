// Replays a recorded run (measurement frames) to the firmware image under QEMU and checks
// every command against the host-built core on the same measurements. With --count, QEMU
// runs with -icount shift=7 and each command's tick_cost becomes the exact number of
// instructions the tick executed on the emulated Cortex-M7 (128 ns of virtual time per
// instruction = 3.2 counts of the board's 25 MHz timer).
// Writes a CSV per tick and a JSON summary; exits 1 if a command differs by more than
// --tolerance.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "tandem/app/fr3_setup.hpp"
#include "tandem/codegen/output.hpp"
#include "tandem/host/command_difference.hpp"
#include "tandem/host/firmware_link.hpp"
#include "tandem/host/qemu_board.hpp"
#include "tandem/host/recording.hpp"
#include "tandem/robots/Fr3_dynamics.hpp"
#include "tandem/tasks/button_press_task.hpp"

using namespace tandem;

int main(int argc, char** argv) {
  std::string image, recording, csv, summary, pcap;
  std::vector<std::string> settings = {"watchdog_ms=1000"};
  bool count = false;
  double tolerance = 0.0;
  int limit = 0;
  CLI::App app{"Replay a recorded run to the firmware under QEMU and compare with the host core"};
  app.add_option("--image", image, "firmware image (.elf)")->required()->check(CLI::ExistingFile);
  app.add_option("--recording", recording, "measurement frames (tandem-record)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--csv", csv, "per-tick output (CSV)");
  app.add_option("--summary", summary, "summary (JSON)");
  app.add_option("--pcap", pcap, "every Ethernet frame on QEMU's wire (pcap, QEMU's filter-dump)");
  app.add_option("--setting", settings,
                 "key=value for the image (default watchdog_ms=1000, the top of its range)");
  app.add_flag("--count", count, "count executed instructions per tick (-icount)");
  app.add_option("--tolerance", tolerance, "largest difference allowed to the host core")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--ticks", limit, "replay only the first N measurements (0: all)")
      ->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);

  try {
    std::vector<Measurement<7>> measurements = host::readRecording(recording);
    if (limit > 0 && static_cast<std::size_t>(limit) < measurements.size()) measurements.resize(limit);

    namespace task = tasks::button_press;
    const robots::Fr3 robot;
    ControllerParams<7> params;
    ControllerState<7> state;
    ControllerModel<robots::Fr3> model;
    const Validation c = firmware::initializeForFr3(&task::applyParams<7>, robot, task::demonstration,
                                                    task::placement(), params, model, state);
    if (!c.ok()) throw std::runtime_error(std::string("controller: ") + c.field + ": " + c.reason);

    host::QemuOptions options;
    options.image = image;
    options.settings = settings;
    options.count_instructions = count;
    options.pcap = pcap;
    host::QemuBoard board(options);
    host::FirmwareLink<7> link(board, board.key());  // UDP over QEMU's emulated Ethernet

    std::ostringstream rows;
    rows.precision(17);  // every double as it is (the Python module's tests read it back)
    rows << "tick,status,board_status,alpha_h,tank_energy,difference,instructions,link_instructions,round_"
            "trip_us";
    for (int j = 0; j < 7; ++j) rows << ",tau" << j;
    rows << "\n";
    std::vector<double> instructions, link_instructions, round_trips;
    double exchanging_s = 0;  // wall time inside the exchanges (the link, not the host's core)
    double worst = 0.0;
    int worst_tick = 0;
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t k = 0; k < measurements.size(); ++k) {
      Measurement<7> m = measurements[k];
      const auto sent = std::chrono::steady_clock::now();
      const protocol::CommandMessage<7> reply = link.exchange(m);
      const double round_trip =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
      exchanging_s += round_trip;
      round_trips.push_back(round_trip * 1e6);
      m.counter = reply.measurement_sequence;  // the board ticked on the link's numbering
      Command<7> reference;
      tick(model, state, m, reference);
      const double d = host::commandDifference(reply.command, reference);
      if (!(d <= worst)) {
        worst = d;
        worst_tick = static_cast<int>(k + 1);
      }
      const double n = count ? std::round(reply.tick_cost * 5.0 / 16.0) : NAN;
      // The link's cost of the previous exchange (the first has none before it).
      const double l = count && k > 0 ? std::round(reply.link_cost * 5.0 / 16.0) : NAN;
      if (count) instructions.push_back(n);
      if (count && k > 0) link_instructions.push_back(l);
      rows << k + 1 << "," << reply.command.status << "," << reply.board_status << ","
           << reply.command.alpha_h << "," << reply.command.tank_energy << "," << d << "," << n << "," << l
           << "," << round_trip * 1e6;
      for (int j = 0; j < 7; ++j) rows << "," << reply.command.tau[j];
      rows << "\n";
      if ((k + 1) % 1000 == 0 || k + 1 == measurements.size()) {
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::fprintf(stderr, "\rtandem-replay: %zu/%zu ticks, %.0f ticks/s, largest difference %.3g", k + 1,
                     measurements.size(), (k + 1) / s, worst);
      }
    }
    std::fprintf(stderr, "\n");
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    std::ostringstream json;
    std::vector<double> sorted_trips = round_trips;
    std::sort(sorted_trips.begin(), sorted_trips.end());
    const double rtt_median = sorted_trips[sorted_trips.size() / 2];
    const double rtt_p99 = sorted_trips[std::min(sorted_trips.size() - 1, sorted_trips.size() * 99 / 100)];
    json << "{\"ticks\": " << measurements.size() << ", \"largest_difference\": " << worst
         << ", \"worst_tick\": " << worst_tick << ", \"tolerance\": " << tolerance
         << ", \"ticks_per_second\": " << measurements.size() / seconds
         << ", \"exchanges_per_second\": " << measurements.size() / exchanging_s
         << ", \"round_trip_median_us\": " << rtt_median << ", \"round_trip_p99_us\": " << rtt_p99
         << ", \"round_trip_max_us\": " << sorted_trips.back();
    std::cout << "tandem-replay: " << measurements.size() / exchanging_s
              << " exchanges per second on the link; round trip median " << rtt_median
              << " us, 99th percentile " << rtt_p99 << " us\n";
    if (count) {
      std::vector<double> sorted = instructions;
      std::sort(sorted.begin(), sorted.end());
      const double median = sorted[sorted.size() / 2];
      json << ", \"instructions_median\": " << median << ", \"instructions_max\": " << sorted.back()
           << ", \"instructions_min\": " << sorted.front();
      std::cout << "tandem-replay: instructions per tick: median " << median << ", max " << sorted.back()
                << ", min " << sorted.front() << " (" << sorted.size() << " ticks)\n";
      if (!link_instructions.empty()) {
        std::sort(link_instructions.begin(), link_instructions.end());
        const double link_median = link_instructions[link_instructions.size() / 2];
        json << ", \"link_instructions_median\": " << link_median
             << ", \"link_instructions_max\": " << link_instructions.back();
        std::cout << "tandem-replay: instructions per exchange outside the tick (interrupt, UDP/IP, frame, "
                     "transmit): median "
                  << link_median << ", max " << link_instructions.back() << "\n";
      }
    }
    json << "}\n";
    if (!csv.empty()) codegen::writeAtomically(csv, rows.str());
    if (!summary.empty()) codegen::writeAtomically(summary, json.str());
    std::cout << "tandem-replay: " << measurements.size() << " commands, largest difference to the host core "
              << worst << (worst <= tolerance ? " (within " : " (ABOVE ") << tolerance << ")\n";
    return worst <= tolerance ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "tandem-replay: " << e.what() << "\n";
    return 2;
  }
}
