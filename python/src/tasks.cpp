// Tasks from Python: a task file read, its parameters by their table keys (validated by the
// core's validate() as the task reader validates them), its placement, and its generated C++.
#include <pybind11/stl.h>

#include <cmath>
#include <sstream>

#include "bindings.hpp"
#include "demonstrations.hpp"
#include "tandem/codegen/emit_task.hpp"
#include "task.hpp"

namespace tandem::python {

namespace {

// Calls f(key, field) for every parameter key of a task: dt, then "section.key" in the
// order of the core's tables (visitTaskKeys).
template <class Params, class F>
void visitParameters(Params& p, F&& f) {
  f(std::string("dt"), p.dt);
  visitTaskKeys(p, [&f](const char* section, const char* key, auto& field) {
    f(std::string(section) + "." + key, field);
  });
}

// What readParameters checks: dt, then each section.
Validation validateParameters(const codegen::TaskParams& p) {
  Validation c = validateCommon(p.dt, 0.0);
  visitTaskSections(p, [&c](const char*, const auto& s) {
    if (c.ok()) c = validate(s);
  });
  return c;
}

std::string shown(const py::handle& v) { return "'" + py::str(v).cast<std::string>() + "'"; }

py::object valueOf(double v) { return py::float_(v); }
py::object valueOf(bool v) { return py::bool_(v); }
py::object valueOf(int v) { return py::int_(v); }
py::object valueOf(const Vec3& v) { return arrayOf(v); }
py::object valueOf(const Vec6& v) { return arrayOf(v); }
py::object valueOf(TankPort p) { return py::str(p == TankPort::kPhysical ? "physical" : "error"); }

// Sets a field from a Python value of its type; throws ParameterError naming the key.
struct Assign {
  const std::string& where;  // "<task file>: <key>"
  const py::handle& value;

  [[noreturn]] void fail(const std::string& allowed) const {
    throw ParameterError(where + ": found " + shown(value) + ", allowed: " + allowed);
  }
  void operator()(double& field) const {
    if (py::isinstance<py::bool_>(value) || py::isinstance<py::str>(value)) fail("a number");
    double v = 0.0;
    try {
      v = py::cast<double>(value);
    } catch (const py::cast_error&) {
      fail("a number");
    }
    if (!std::isfinite(v)) fail("a finite number");
    field = v;
  }
  void operator()(bool& field) const {
    if (!py::isinstance<py::bool_>(value) &&
        !py::isinstance(value, py::module_::import("numpy").attr("bool_"))) {
      fail("True or False");
    }
    field = py::cast<bool>(value);
  }
  void operator()(int& field) const {
    if (py::isinstance<py::bool_>(value) || !py::hasattr(value, "__index__")) fail("a whole number >= 0");
    const long long v = py::cast<long long>(value);
    if (v < 0 || v > 2147483647LL) fail("a whole number >= 0");
    field = static_cast<int>(v);
  }
  void operator()(Vec3& field) const { field = vector<3>(); }
  void operator()(Vec6& field) const { field = vector<6>(); }
  void operator()(TankPort& field) const {
    if (!py::isinstance<py::str>(value)) fail("'physical' or 'error'");
    const std::string s = py::cast<std::string>(value);
    if (s != "physical" && s != "error") fail("'physical' or 'error'");
    field = s == "physical" ? TankPort::kPhysical : TankPort::kError;
  }
  template <int N>
  Eigen::Matrix<double, N, 1> vector() const {
    try {
      return fixedVector<N>(value, where);
    } catch (const std::invalid_argument&) {
      fail("a list of " + std::to_string(N) + " finite numbers");
    }
  }
};

std::vector<std::string> keysOf(Task& t) {
  std::vector<std::string> keys;
  visitParameters(t.description.params, [&keys](const std::string& key, auto&) { keys.push_back(key); });
  return keys;
}

py::object get(Task& t, const std::string& key) {
  py::object out;
  visitParameters(t.description.params, [&](const std::string& k, const auto& field) {
    if (k == key) out = valueOf(field);
  });
  if (!out)
    throw py::key_error(t.description.path + ": " + key + ": no such parameter (Task.keys() lists them)");
  return out;
}

void set(Task& t, const std::string& key, const py::handle& value) {
  codegen::TaskParams p = t.description.params;
  bool found = false;
  const std::string where = t.description.path + ": " + key;
  visitParameters(p, [&](const std::string& k, auto& field) {
    if (k != key) return;
    found = true;
    Assign{where, value}(field);
  });
  if (!found)
    throw py::key_error(t.description.path + ": " + key + ": no such parameter (Task.keys() lists them)");
  const Validation c = validateParameters(p);
  if (!c.ok()) {
    throw ParameterError(t.description.path + ": " + c.field + ": found " + shown(value) +
                         (std::string(c.field) == key ? "" : " for " + key) + ", allowed: " + c.reason);
  }
  t.description.params = p;
  t.changed.push_back(key);
}

// The placement keys of a task file (readPlacement's rules), from Python.
void place(Task& t, const py::object& start, const py::object& goal, const py::object& scale,
           const py::object& rpy, const py::object& translation) {
  codegen::TaskPlacement pl = t.description.placement;
  const std::string where = t.description.path + ": placement.";
  if (t.description.closed) {
    if (!start.is_none() || !goal.is_none()) {
      throw ParameterError(where + (start.is_none() ? "goal" : "start") +
                           ": a closed task has no start and goal; allowed: scale, rpy, translation");
    }
    if (!scale.is_none()) {
      const double s = py::cast<double>(scale);
      if (!(s > 0.0) || !std::isfinite(s))
        throw ParameterError(where + "scale: found " + shown(scale) + ", allowed: > 0");
      pl.scale = s;
    }
    if (!rpy.is_none()) pl.rpy = fixedVector<3>(rpy, where + "rpy");
    if (!translation.is_none()) {
      pl.translation = fixedVector<3>(translation, where + "translation");
      pl.has_translation = true;
    }
  } else {
    if (!scale.is_none() || !rpy.is_none() || !translation.is_none()) {
      throw ParameterError(where +
                           (!scale.is_none() ? "scale"
                            : !rpy.is_none() ? "rpy"
                                             : "translation") +
                           ": an open task is placed by start and goal; allowed: start, goal");
    }
    if (start.is_none() != goal.is_none()) {
      throw ParameterError(where + (start.is_none() ? "goal" : "start") + ": start and goal come together");
    }
    if (!start.is_none()) {
      pl.start = fixedVector<3>(start, where + "start");
      pl.goal = fixedVector<3>(goal, where + "goal");
      pl.has_start_goal = true;
    }
  }
  codegen::TaskDescription placed = t.description;
  placed.placement = pl;
  codegen::taskPlacement(placed);  // throws TaskFileError naming the placement's problem
  t.description.placement = pl;
  t.changed.push_back("placement");
}

py::dict placementDict(const Task& t) {
  const Placement p = codegen::taskPlacement(t.description);
  py::dict d;
  d["scale"] = p.scale;
  py::array_t<double> r({3, 3});
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) r.mutable_at(i, k) = p.rotation(i, k);
  }
  d["rotation"] = r;
  d["demo_origin"] = arrayOf(p.demo_origin);
  d["world_origin"] = arrayOf(p.world_origin);
  return d;
}

// The generated files; a task changed from Python says so under the banner (the banner's
// SHA-256 is of the files it was read from).
codegen::EmittedTask generate(const Task& t, const std::string& name) {
  codegen::EmittedTask e = codegen::emitTask(t.description, name);
  if (!t.changed.empty()) {
    std::string keys;
    for (const std::string& k : t.changed) keys += (keys.empty() ? "" : ", ") + k;
    const std::string note = "// Changed in Python (tandem.Task) after reading: " + keys + ".\n";
    for (std::string* text : {&e.header, &e.source}) {
      const std::size_t end_of_banner = text->find("Do not edit.\n");
      if (end_of_banner != std::string::npos) text->insert(end_of_banner + 13, note);
    }
  }
  return e;
}

py::dict emittedDict(const codegen::EmittedTask& e) {
  py::dict d;
  d["header"] = e.header;
  d["source"] = e.source;
  d["input_sha256"] = e.input_sha256;
  d["table_bytes"] = e.table_bytes;
  return d;
}

py::list obstacleList(const Task& t) {
  py::list out;
  for (const Obstacle& o : t.description.obstacles) {
    py::dict d;
    d["center"] = arrayOf(o.center);
    d["radius"] = o.radius;
    d["active"] = o.active;
    out.append(d);
  }
  return out;
}

}  // namespace

void bindTasks(py::module_& m) {
  using namespace pybind11::literals;
  py::class_<Task>(m, "Task",
                   "A task file (model/README.md) read and validated, its parameters reachable by their "
                   "table keys (task['tank.psi_low']), its placement and its generated C++.")
      .def(py::init([](const std::string& path, const std::string& demonstration) {
             return Task{codegen::readTaskFile(path, {demonstration}), {}};
           }),
           "path"_a, "demonstration"_a = "",
           "Reads the task file; `demonstration`: a taught CSV instead of the file's, at its own start and "
           "goal. Raises TaskFileError naming the file, line and key.")
      .def_property_readonly("path", [](const Task& t) { return t.description.path; })
      .def_property_readonly("demonstration_path",
                             [](const Task& t) { return t.description.demonstration_path; })
      .def_property_readonly("closed", [](const Task& t) { return t.description.closed; })
      .def_property_readonly("capacity", [](const Task& t) { return t.description.capacity; })
      .def_property_readonly(
          "changed", [](const Task& t) { return t.changed; }, "Keys set from Python, in order.")
      .def_property_readonly(
          "recording", [](const Task& t) { return recordingDict(t.description.recording); },
          "The demonstration as the tables take it (resampled, closed exactly).")
      .def_property_readonly("obstacles", &obstacleList)
      .def_property_readonly("placement", &placementDict,
                             "The placement (eqs 2-3 or the explicit one): scale, rotation, demo_origin, "
                             "world_origin.")
      .def("keys", &keysOf, "Every parameter key: dt, then section.key in the tables' order.")
      .def("__getitem__", &get, "key"_a)
      .def("__setitem__", &set, "key"_a, "value"_a,
           "Sets a parameter; raises KeyError for an unknown key and ParameterError (naming the key, what "
           "was found and what is allowed) for a value the core's validate() refuses.")
      .def("__contains__",
           [](Task& t, const std::string& key) {
             const std::vector<std::string> k = keysOf(t);
             return std::find(k.begin(), k.end(), key) != k.end();
           })
      .def(
          "parameters",
          [](Task& t) {
            py::dict d;
            visitParameters(t.description.params, [&d](const std::string& k, const auto& field) {
              d[py::str(k)] = valueOf(field);
            });
            return d;
          },
          "Every parameter by key.")
      .def("place", &place, "start"_a = py::none(), "goal"_a = py::none(), "scale"_a = py::none(),
           "rpy"_a = py::none(), "translation"_a = py::none(),
           "Places the task as a task file's placement section does: an open task by start and goal (both), "
           "a closed one by scale, rpy and translation.")
      .def(
          "warnings", [](const Task& t) { return codegen::taskWarnings(t.description); },
          "What the task's contact needs of the demonstration and it lacks.")
      .def(
          "generate", [](const Task& t, const std::string& name) { return emittedDict(generate(t, name)); },
          "name"_a,
          "The task as C++ (tandem-codegen's files), in memory: header, source, input_sha256, table_bytes.")
      .def(
          "write_generated",
          [](const Task& t, const std::string& name, const std::string& folder) {
            codegen::writeTask(generate(t, name), name, folder);
            return std::vector<std::string>{folder + "/" + name + "_task.hpp",
                                            folder + "/" + name + "_task.cpp"};
          },
          "name"_a, "folder"_a, "Writes <folder>/<name>_task.hpp and .cpp (whole or not at all).");
}

}  // namespace tandem::python
