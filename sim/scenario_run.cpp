#include "tandem/sim/scenario_run.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "tandem/codegen/output.hpp"
#include "tandem/sim/gnuplot.hpp"
#include "tandem/sim/metrics.hpp"
#include "tandem/sim/replay_page.hpp"
#include "tandem/sim/tank_account.hpp"

namespace tandem::sim {

namespace {

// Every kTrajectoryStride-th tick.
std::string trajectoryCsv(const RunResult& run) {
  std::ostringstream o;
  o.precision(9);
  const char* separator = "";
  trajectoryColumns(TickRecord{}, [&](const char* name, const auto&) {
    o << separator << name;
    separator = ",";
  });
  o << "\n";
  for (std::size_t i = 0; i < run.ticks.size(); i += kTrajectoryStride) {
    separator = "";
    trajectoryColumns(run.ticks[i], [&](const char*, const auto& value) {
      o << separator << value;
      separator = ",";
    });
    o << "\n";
  }
  return o.str();
}

std::string demonstrationCsv(const TaskSetup& task) {
  std::ostringstream o;
  o.precision(9);
  o << "x,y,z\n";
  for (const Vec3& p : placedDemonstration(task)) o << p.x() << "," << p.y() << "," << p.z() << "\n";
  return o.str();
}

// The run as a demonstration in the model/ format (tandem-codegen reads it), sampled every
// `period` while a human acts: flange pose, and the wrist sensor's wrench as exerted by the
// robot (the demonstration's force convention). The recording stops when the last hand
// begins to let go (its fade-out), as a demonstrator stops it before releasing the arm:
// the release is not part of the task.
std::string recordedDemonstration(const Scenario& sc, const RunResult& run) {
  double first = 1e300, last = -1e300;
  for (const HumanAction& a : sc.human) {
    first = std::min(first, a.start);
    last = std::max(last, a.end - a.ramp);
  }
  std::ostringstream o;
  o.precision(9);
  o << "# recorded by tandem-sim, scenario " << sc.name << " (kinesthetic teaching in simulation)\n"
    << "t,x,y,z,qw,qx,qy,qz,fx,fy,fz,tx,ty,tz\n";
  double next = first;
  Quat previous = Quat::Identity();
  bool any = false;
  for (const TickRecord& r : run.ticks) {
    if (r.t + 1e-9 < next || r.t > last) continue;
    next += sc.record_period;
    Quat q = r.orientation;
    if (any && q.coeffs().dot(previous.coeffs()) < 0.0) q.coeffs() = -q.coeffs();  // one hemisphere
    previous = q;
    any = true;
    o << r.t - first << "," << r.x.x() << "," << r.x.y() << "," << r.x.z() << "," << q.w() << "," << q.x()
      << "," << q.y() << "," << q.z();
    for (int k = 0; k < 6; ++k) o << "," << r.w_s[k];
    o << "\n";
  }
  return o.str();
}

nlohmann::json metricsOf(const Scenario& sc, const TaskSetup& task, const RunResult& run,
                         const RunResult* free_run) {
  switch (sc.metrics) {
    case MetricsKind::kButton:
      return buttonMetrics(sc, run);
    case MetricsKind::kObstacle:
      return obstacleMetrics(task, run, free_run);
    case MetricsKind::kPolish:
      return polishMetrics(task, run);
    case MetricsKind::kTeaching:
      return teachingMetrics(sc, run);
    case MetricsKind::kNone:
      break;
  }
  return nlohmann::json::object();
}

nlohmann::json linkReportJson(const LinkReport& r) {
  nlohmann::json board;
  std::size_t i = 0;
  for (const std::uint32_t* v : protocol::linkCounterFields(r.board))
    board[protocol::kLinkCounterNames[i++]] = *v;
  const net::EndpointCounters& e = r.board_net.endpoint;
  const net::NicCounters& n = r.board_net.nic;
  nlohmann::json host_session;
  std::size_t k = 0;
  for (const std::uint32_t* v : protocol::sessionCounterFields(r.host_session))
    host_session[protocol::kSessionCounterNames[k++]] = *v;
  nlohmann::json injected;
  host::FaultCounts::visit(r.faults, [&](const char* name, std::uint64_t v) { injected[name] = v; });
  nlohmann::json j = {
      {"answered_fraction", r.exchanges > 0 ? static_cast<double>(r.answers) / r.exchanges : 0.0},
      {"host", host_session},
      {"injected", injected},
      {"board", board},
      {"board_network",
       {{"received", e.received},
        {"delivered", e.delivered},
        {"dropped", e.frame_size + e.mac_address + e.ethertype + e.arp + e.ip_header + e.ip_checksum +
                        e.ip_fragment + e.ip_address + e.ip_protocol + e.udp_header + e.udp_checksum +
                        e.udp_port + e.icmp + e.icmp_limited + e.source},
        {"echo_replies", e.echo_replies},
        {"icmp_limited", e.icmp_limited},
        {"rx_frames", n.rx_frames},
        {"rx_dropped", n.rx_dropped},
        {"rx_errors", n.rx_errors},
        {"tx_frames", n.tx_frames},
        {"tx_dropped", n.tx_dropped},
        {"link_up", n.link_up}}}};
  LinkReport::visit(r, [&](const char* name, auto v) { j[name] = v; });
  return j;
}

}  // namespace

ScenarioOutcome simulate(const RunRequest& q, const std::string& out) {
  Scenario sc = readScenario(q.scenario_file);
  if (!q.task_file.empty()) sc.task = q.task_file;
  std::filesystem::create_directories(out);
  std::string taught;
  nlohmann::json teaching;
  if (!q.demonstration.empty()) {
    if (sc.teaching.empty())
      throw std::runtime_error(q.scenario_file + ": --demonstration: the scenario has no teaching");
    taught = q.demonstration;  // what the teaching recorded, e.g. the build's for the image
  } else if (!sc.teaching.empty() && q.task_file.empty() && !q.task) {
    const Scenario teacher = readScenario(sc.teaching);
    if (!teacher.guiding || teacher.record_file.empty() || !teacher.teaching.empty()) {
      throw std::runtime_error(
          q.scenario_file + ": teaching: " + sc.teaching +
          " is not a teaching scenario (allowed: guiding, record, no teaching of its own)");
    }
    RunRequest t;
    t.scenario_file = sc.teaching;
    t.no_figures = q.no_figures;
    t.quiet = q.quiet;
    t.progress = q.progress;
    teaching = simulate(t, out + "/teaching").summary;
    taught = teaching["recorded_demonstration"].get<std::string>();
  }
  if (q.task) sc.task = q.task->path;
  const TaskSetup task = q.task ? taskSetup(*q.task) : loadTask(sc.task, taught);
  nlohmann::json summary;
  summary["scenario"] = sc.name;
  summary["scenario_file"] = q.scenario_file;
  summary["task"] = sc.task;
  // What the task's contact needs of the demonstration and it lacks (codegen::taskWarnings).
  summary["task_warnings"] = codegen::taskWarnings(task.model);
  for (const std::string& w : codegen::taskWarnings(task.model)) {
    if (!q.quiet) std::fprintf(stderr, "tandem-sim: warning: %s\n", w.c_str());
  }
  if (!taught.empty()) {
    summary["taught_demonstration"] = taught;
    summary["teaching"] = {{"scenario_file", sc.teaching}, {"metrics", teaching["metrics"]}};
  }
  RunOptions options;
  options.duration = q.seconds;
  options.progress = !q.quiet;
  options.on_progress = q.progress;
  RunResult core_run, firmware_run;
  if (sc.guiding) {
    if (q.controller != "core") {
      throw std::runtime_error(q.scenario_file +
                               ": a guiding scenario runs without a controller; leave --controller");
    }
    GuidingController g(sc.guiding_damping, sc.guiding_rotation_stiffness, sc.guiding_rotation_damping);
    options.label = "tandem-sim guiding";
    core_run = runScenario(sc, task, g, options);
    summary["core"] = {{"real_time_factor", core_run.realTimeFactor()}, {"wall_s", core_run.wall_seconds}};
  } else if (q.controller == "core" || q.controller == "both") {
    CoreController c(task);
    options.label = "tandem-sim core";
    core_run = runScenario(sc, task, c, options);
    summary["core"] = {{"real_time_factor", core_run.realTimeFactor()}, {"wall_s", core_run.wall_seconds}};
  }
  if (q.controller == "firmware" || q.controller == "both") {
    FirmwareController f(q.image, q.link_faults, q.watchdog_ms, q.real_time ? task.params.dt : 0.0);
    options.label = "tandem-sim firmware";
    firmware_run = runScenario(sc, task, f, options);
    summary["firmware"] = {{"real_time_factor", firmware_run.realTimeFactor()},
                           {"wall_s", firmware_run.wall_seconds},
                           {"image", q.image},
                           {"watchdog_ms", q.watchdog_ms},
                           {"real_time", q.real_time},
                           {"link", linkReportJson(f.finish())}};
  }
  const RunResult& run = q.controller == "firmware" ? firmware_run : core_run;
  RunResult free_run;
  if (sc.compare_unobstructed) {
    CoreController c(task);
    RunOptions free_options = options;
    free_options.without_obstacles = true;
    free_options.label = "tandem-sim unobstructed";
    free_run = runScenario(sc, task, c, free_options);
  }
  summary["controller"] = q.controller;
  summary["simulated_s"] = run.ticks.empty() ? 0.0 : run.ticks.back().t + task.params.dt;
  summary["ticks"] = run.ticks.size();
  summary["torque_rate_limited_ticks"] = run.rate_limited;
  summary["torque_effort_limited_ticks"] = run.effort_limited;
  summary["metrics"] = metricsOf(sc, task, run, sc.compare_unobstructed ? &free_run : nullptr);
  if (q.controller == "both") summary["agreement"] = agreement(core_run, firmware_run);
  const nlohmann::json tank = tankAccount(run);
  if (!tank.empty()) summary["tank"] = tank;

  codegen::writeAtomically(out + "/trajectory.csv", trajectoryCsv(run));
  codegen::writeAtomically(out + "/demonstration.csv", demonstrationCsv(task));
  if (!tank.empty()) codegen::writeAtomically(out + "/tank.csv", tankAccountCsv(run));
  if (sc.compare_unobstructed) codegen::writeAtomically(out + "/unobstructed.csv", trajectoryCsv(free_run));
  if (!sc.record_file.empty()) {
    codegen::writeAtomically(out + "/" + sc.record_file, recordedDemonstration(sc, run));
    summary["recorded_demonstration"] = out + "/" + sc.record_file;
  }
  codegen::writeAtomically(out + "/summary.json", summary.dump(2) + "\n");
  const std::string mode = sc.guiding ? "guiding" : q.controller == "firmware" ? "firmware" : "core";
  codegen::writeAtomically(
      out + "/replay.html",
      replayPage(TANDEM_REPLAY_TEMPLATE,
                 replayData(sc, task, run, mode, robotDescriptionFile(), kTrajectoryStride)));
  if (!q.quiet) std::cout << "tandem-sim: replay " << out << "/replay.html\n";
  if (!q.no_figures) {
    GnuplotCall(TANDEM_SOURCE_DIR + std::string("/sim/plot_scenario.gp"))
        .text("dir", out)
        .text("title", sc.name)
        .run();
    if (!q.quiet) std::cout << "tandem-sim: figures " << out << "/path.png " << out << "/timeseries.png\n";
    if (!tank.empty()) {
      GnuplotCall(TANDEM_SOURCE_DIR + std::string("/sim/plot_tank.gp"))
          .text("dir", out)
          .text("title", sc.name)
          .number("psi_low", task.params.tank.psi_low)
          .run();
      if (!q.quiet) std::cout << "tandem-sim: figure " << out << "/tank.png\n";
    }
  }
  return {summary, run};
}

}  // namespace tandem::sim
