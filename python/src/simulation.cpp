// Scenarios from Python: tandem-sim's run (sim/tandem/sim/scenario_run.hpp), its summary and every tick
// of its trajectory in trajectory.csv's columns.
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <type_traits>

#include "bindings.hpp"
#include "tandem/sim/scenario_run.hpp"
#include "task.hpp"

namespace tandem::python {

namespace {

// trajectory.csv's columns over every tick (the CSV keeps every tenth): floats, and the
// status and nearest sample as integers.
py::dict trajectoryArrays(const sim::RunResult& run) {
  std::vector<std::string> names;
  std::vector<bool> integral;
  sim::trajectoryColumns(sim::TickRecord{}, [&](const char* name, const auto& value) {
    names.emplace_back(name);
    integral.push_back(std::is_integral_v<std::decay_t<decltype(value)>>);
  });
  std::vector<std::vector<double>> columns(names.size());
  for (auto& c : columns) c.reserve(run.ticks.size());
  for (const sim::TickRecord& r : run.ticks) {
    std::size_t i = 0;
    sim::trajectoryColumns(
        r, [&](const char*, const auto& value) { columns[i++].push_back(static_cast<double>(value)); });
  }
  py::dict d;
  for (std::size_t i = 0; i < names.size(); ++i) {
    py::array_t<double> a = vectorOf(columns[i]);
    d[py::str(names[i])] = integral[i] ? py::object(a.attr("astype")("int64")) : py::object(a);
  }
  return d;
}

}  // namespace

void bindSimulation(py::module_& m) {
  using namespace pybind11::literals;
  py::register_exception<sim::ScenarioError>(m, "ScenarioError", PyExc_ValueError);
  m.def(
      "_run_scenario",
      [](const std::string& scenario, const std::string& out, double seconds, const std::string& controller,
         const std::string& image, const py::object& task, const std::string& demonstration, bool figures,
         const std::function<void(const std::string&, double, double)>& progress) {
        sim::RunRequest q;
        q.scenario_file = scenario;
        q.seconds = seconds;
        q.controller = controller;
        if (!image.empty()) q.image = image;
        if (py::isinstance<Task>(task)) {
          q.task = std::make_shared<codegen::TaskDescription>(task.cast<const Task&>().description);
        } else if (!task.is_none()) {
          q.task_file = task.cast<std::string>();
        }
        q.demonstration = demonstration;
        q.no_figures = !figures;
        q.quiet = true;
        if (progress) {
          q.progress = [&progress](const std::string& label, double t, double duration) {
            py::gil_scoped_acquire gil;
            progress(label, t, duration);
          };
        }
        sim::ScenarioOutcome outcome;
        {
          py::gil_scoped_release release;
          outcome = sim::simulate(q, out);
        }
        return py::make_tuple(outcome.summary.dump(), trajectoryArrays(outcome.run));
      },
      "scenario"_a, "out"_a, "seconds"_a = -1.0, "controller"_a = "core", "image"_a = "",
      "task"_a = py::none(), "demonstration"_a = "", "figures"_a = false, "progress"_a = nullptr,
      "tandem-sim's run (tandem.sim.run wraps it): returns (summary JSON, trajectory arrays).");
  m.attr("trajectory_stride") = sim::kTrajectoryStride;
}

}  // namespace tandem::python
