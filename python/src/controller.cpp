// The controller in-process: initialize() on a robot (the FR3's generated dynamics, or the
// gantry) and a task, then tick() on measurements given as numpy arrays, one at a time or a
// whole array at once (the loop in C++, without the GIL).
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <memory>

#include "bindings.hpp"
#include "tandem/controller.hpp"
#include "tandem/host/recording.hpp"
#include "tandem/plants/gantry.hpp"
#include "tandem/robots/Fr3_dynamics.hpp"
#include "tandem/sim/controllers.hpp"
#include "task.hpp"

namespace tandem::python {

namespace {

constexpr int kJoints = 7;
using JointMeasurement = Measurement<kJoints>;
using JointCommand = Command<kJoints>;

// The status flags by name (types.hpp).
const std::pair<std::uint32_t, const char*> kStatusNames[] = {
    {kStatusSafeState, "safe_state"},
    {kStatusInputNonFinite, "input_non_finite"},
    {kStatusInputOutOfRange, "input_out_of_range"},
    {kStatusInputStale, "input_stale"},
    {kStatusPlacementInvalid, "placement_invalid"},
    {kStatusNumericalFault, "numerical_fault"},
    {kStatusTankDepleted, "tank_depleted"},
    {kStatusTorqueLimited, "torque_limited"},
    {kStatusRateLimited, "rate_limited"},
    {kStatusRecovering, "recovering"},
    {kStatusNotInitialized, "not_initialized"},
    {kStatusLimiterUnpaid, "limiter_unpaid"},
    {kStatusSafeRampUnpaid, "safe_ramp_unpaid"},
    {kStatusNearestInexact, "nearest_inexact"},
    {kStatusWorkUnpaid, "work_unpaid"},
    {kStatusWorkUnknown, "work_unknown"},
};

std::vector<std::string> flagsOf(std::uint32_t status) {
  std::vector<std::string> out;
  for (const auto& [bit, name] : kStatusNames) {
    if (status & bit) out.emplace_back(name);
  }
  return out;
}

// A robot's controller: its model and state, on tables the object owns.
class Controller {
 public:
  virtual ~Controller() = default;
  virtual void tick(const JointMeasurement& m, JointCommand& cmd) = 0;
  virtual void reset() = 0;  // initialize() again: the state as after construction
  virtual const ControllerState<kJoints>& state() const = 0;
  virtual const ControllerParams<kJoints>& params() const = 0;
  std::uint32_t next_counter = 1;  // the counter tick() sends when none is given
  std::atomic<bool> busy{false};   // a tick under way (a batch runs without the GIL)
};

// One thread at a time per controller: a second one raises instead of racing (checked with
// the GIL held, so it never waits for the first).
class Exclusive {
 public:
  explicit Exclusive(Controller& c) : c_(c) {
    if (c_.busy.exchange(true)) {
      throw std::runtime_error("Controller: in use by another thread (one thread ticks a controller)");
    }
  }
  ~Exclusive() { c_.busy = false; }
  Exclusive(const Exclusive&) = delete;
  Exclusive& operator=(const Exclusive&) = delete;

 private:
  Controller& c_;
};

// A robot's controller on a task set up for it (sim::TaskSetup: its tables, parameters and
// placement).
template <class Robot>
class RobotController : public Controller {
 public:
  RobotController(sim::TaskSetup setup, const Robot& robot) : setup_(std::move(setup)), robot_(robot) {
    reset();
  }
  void tick(const JointMeasurement& m, JointCommand& cmd) override { tandem::tick(model_, state_, m, cmd); }
  void reset() override {
    const Validation c =
        initialize(robot_, setup_.params, setup_.tables->demonstration(), setup_.placement, model_, state_);
    if (!c.ok()) throw ParameterError(setup_.model.path + ": " + c.field + ": " + c.reason);
    next_counter = 1;
  }
  const ControllerState<kJoints>& state() const override { return state_; }
  const ControllerParams<kJoints>& params() const override { return setup_.params; }

 private:
  sim::TaskSetup setup_;
  Robot robot_;
  ControllerModel<Robot> model_;
  ControllerState<kJoints> state_;
};

std::unique_ptr<Controller> makeController(const Task& task, const std::string& robot) {
  if (robot == "fr3") {  // as tandem-sim and the board set it up (firmware::configureForFr3)
    return std::make_unique<RobotController<robots::Fr3>>(sim::taskSetup(task.description), robots::Fr3{});
  }
  if (robot == "gantry") {  // the task's parameters as they are
    return std::make_unique<RobotController<plants::Gantry<kJoints>>>(sim::taskSetup(task.description, false),
                                                                      plants::Gantry<kJoints>{});
  }
  throw std::invalid_argument("robot: found '" + robot +
                              "', allowed: 'fr3' (the generated dynamics, as the "
                              "board sets it up) or 'gantry'");
}

// A measurement from optional arrays (None: zero; counter None: the next one).
JointMeasurement measurementOf(Controller& c, const py::object& q, const py::object& qdot,
                               const py::object& w_est, const py::object& w_s, const py::object& counter,
                               const py::object& obstacles, const py::object& start, const py::object& goal) {
  JointMeasurement m;
  // Non-finite values pass: the tick screens its input (kStatusInputNonFinite).
  m.q = fixedVector<kJoints>(q, "q", false);
  m.qdot = fixedVector<kJoints>(qdot, "qdot", false);
  if (!w_est.is_none()) m.w_est = fixedVector<6>(w_est, "w_est", false);
  if (!w_s.is_none()) m.w_s = fixedVector<6>(w_s, "w_s", false);
  m.counter = counter.is_none() ? c.next_counter : py::cast<std::uint32_t>(counter);
  c.next_counter = m.counter + 1;
  if (!obstacles.is_none()) {
    const Array a = py::cast<Array>(obstacles);
    checkShape(a, "obstacles (rows of x, y, z, radius)", -1, 4);
    if (a.shape(0) > kMaxObstacles) {
      throw std::invalid_argument("obstacles: found " + std::to_string(a.shape(0)) + ", allowed: at most " +
                                  std::to_string(kMaxObstacles));
    }
    m.obstacle_count = static_cast<int>(a.shape(0));
    for (int i = 0; i < m.obstacle_count; ++i) {
      m.obstacles[i] = Obstacle{Vec3(a.at(i, 0), a.at(i, 1), a.at(i, 2)), a.at(i, 3), true};
    }
  }
  if (start.is_none() != goal.is_none()) throw std::invalid_argument("start, goal: come together");
  if (!start.is_none()) {
    m.has_start_goal = true;
    m.x_start = fixedVector<3>(start, "start");
    m.x_goal = fixedVector<3>(goal, "goal");
  }
  return m;
}

// The commands of a batch, as arrays.
struct Outputs {
  py::array_t<double> tau, alpha_h, tank_energy, x_ref, w_ref;
  py::array_t<std::uint32_t> status;
  py::array_t<std::int32_t> i_min;
  explicit Outputs(py::ssize_t n)
      : tau({n, static_cast<py::ssize_t>(kJoints)}),
        alpha_h(n),
        tank_energy(n),
        x_ref({n, static_cast<py::ssize_t>(3)}),
        w_ref({n, static_cast<py::ssize_t>(6)}),
        status(n),
        i_min(n) {}
  // Raw pointers, written without the GIL.
  struct Rows {
    double *tau, *alpha_h, *tank_energy, *x_ref, *w_ref;
    std::uint32_t* status;
    std::int32_t* i_min;
    void write(py::ssize_t k, const JointCommand& c) const {
      for (int j = 0; j < kJoints; ++j) tau[k * kJoints + j] = c.tau[j];
      alpha_h[k] = c.alpha_h;
      tank_energy[k] = c.tank_energy;
      for (int j = 0; j < 3; ++j) x_ref[k * 3 + j] = c.x_ref[j];
      for (int j = 0; j < 6; ++j) w_ref[k * 6 + j] = c.w_ref[j];
      status[k] = c.status;
      i_min[k] = c.i_min;
    }
  };
  Rows rows() {
    return {tau.mutable_data(),   alpha_h.mutable_data(), tank_energy.mutable_data(), x_ref.mutable_data(),
            w_ref.mutable_data(), status.mutable_data(),  i_min.mutable_data()};
  }
  py::dict dict() const {
    py::dict d;
    d["tau"] = tau;
    d["alpha_h"] = alpha_h;
    d["tank_energy"] = tank_energy;
    d["status"] = status;
    d["i_min"] = i_min;
    d["x_ref"] = x_ref;
    d["w_ref"] = w_ref;
    return d;
  }
};

// tick() over arrays of measurements: one row per tick.
py::dict tickBatch(Controller& c, const Array& q, const Array& qdot, const py::object& w_est_in,
                   const py::object& w_s_in, const py::object& counter_in) {
  checkShape(q, "q", -1, kJoints);
  const py::ssize_t n = q.shape(0);
  checkShape(qdot, "qdot", n, kJoints);
  const Array w_est = w_est_in.is_none() ? Array() : py::cast<Array>(w_est_in);
  const Array w_s = w_s_in.is_none() ? Array() : py::cast<Array>(w_s_in);
  if (!w_est_in.is_none()) checkShape(w_est, "w_est", n, 6);
  if (!w_s_in.is_none()) checkShape(w_s, "w_s", n, 6);
  py::array_t<std::int64_t, py::array::c_style | py::array::forcecast> counter;
  if (!counter_in.is_none()) {
    counter = py::cast<decltype(counter)>(counter_in);
    if (counter.ndim() != 1 || counter.shape(0) != n) {
      throw std::invalid_argument("counter: expected " + std::to_string(n) + " entries");
    }
  }
  Outputs out(n);
  const Outputs::Rows rows = out.rows();
  const double *pq = q.data(), *pqd = qdot.data();
  const double* pe = w_est_in.is_none() ? nullptr : w_est.data();
  const double* ps = w_s_in.is_none() ? nullptr : w_s.data();
  const std::int64_t* pc = counter_in.is_none() ? nullptr : counter.data();
  const Exclusive exclusive(c);
  {
    py::gil_scoped_release release;
    JointMeasurement m;
    JointCommand cmd;
    for (py::ssize_t k = 0; k < n; ++k) {
      m.q = Eigen::Map<const JointVector<kJoints>>(pq + k * kJoints);
      m.qdot = Eigen::Map<const JointVector<kJoints>>(pqd + k * kJoints);
      if (pe) m.w_est = Eigen::Map<const Vec6>(pe + k * 6);
      if (ps) m.w_s = Eigen::Map<const Vec6>(ps + k * 6);
      m.counter = pc ? static_cast<std::uint32_t>(pc[k]) : c.next_counter;
      c.next_counter = m.counter + 1;
      c.tick(m, cmd);
      rows.write(k, cmd);
    }
  }
  return out.dict();
}

// A recorded run (tandem-record's frames), as the replay reads it.
struct Recording {
  std::vector<JointMeasurement> measurements;
};

template <int C, class Get>
py::array_t<double> column(const Recording& r, Get&& get) {
  py::array_t<double> out({static_cast<py::ssize_t>(r.measurements.size()), static_cast<py::ssize_t>(C)});
  auto w = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < r.measurements.size(); ++i) {
    const auto v = get(r.measurements[i]);
    for (int k = 0; k < C; ++k) w(static_cast<py::ssize_t>(i), k) = v[k];
  }
  return out;
}

py::dict tickRecording(Controller& c, const Recording& r) {
  const auto n = static_cast<py::ssize_t>(r.measurements.size());
  Outputs out(n);
  const Outputs::Rows rows = out.rows();
  const Exclusive exclusive(c);
  {
    py::gil_scoped_release release;
    JointCommand cmd;
    for (py::ssize_t k = 0; k < n; ++k) {
      c.tick(r.measurements[static_cast<std::size_t>(k)], cmd);
      rows.write(k, cmd);
    }
  }
  return out.dict();
}

// The C++ loop the batch call is measured against: the recording's measurements ticked from
// memory into a vector of commands, no arrays on either side. Ticks per second.
double cppLoopTicksPerSecond(Controller& c, const Recording& r, int repeats) {
  const Exclusive exclusive(c);
  py::gil_scoped_release release;
  std::vector<JointCommand> commands(r.measurements.size());
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < repeats; ++k) {
    c.reset();
    for (std::size_t i = 0; i < r.measurements.size(); ++i) c.tick(r.measurements[i], commands[i]);
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return static_cast<double>(r.measurements.size()) * repeats / s;
}

py::dict stateDict(const Controller& c) {
  const ControllerState<kJoints>& s = c.state();
  py::dict d;
  d["initialized"] = s.initialized;
  d["safe"] = s.safe;
  d["low_impedance"] = s.low_impedance;
  d["mode"] = s.safe ? "safe" : s.low_impedance ? "low-impedance" : "normal";
  d["psi"] = s.psi;
  d["alpha_h"] = s.alpha_h;
  d["reference_position"] = arrayOf(s.reference.pose.position);
  const Quat& o = s.reference.pose.orientation;
  d["reference_orientation"] = arrayOf(Eigen::Vector4d(o.w(), o.x(), o.y(), o.z()));
  d["reference_twist"] = arrayOf(asVector(s.reference.twist));
  d["nearest_sample"] = s.motion.i_min;
  d["xdot_ref"] = arrayOf(s.motion.xdot_ref);
  d["tool_difference"] = s.tool_difference;
  d["unpaid_work"] = s.unpaid_work;
  return d;
}

}  // namespace

void bindController(py::module_& m) {
  using namespace pybind11::literals;
  py::class_<JointCommand>(m, "Command", "One tick's command and its reports.")
      .def_property_readonly("tau", [](const JointCommand& c) { return arrayOf(c.tau); })
      .def_readonly("alpha_h", &JointCommand::alpha_h)
      .def_readonly("tank_energy", &JointCommand::tank_energy)
      .def_readonly("status", &JointCommand::status)
      .def_property_readonly(
          "flags", [](const JointCommand& c) { return flagsOf(c.status); }, "The status flags set, by name.")
      .def_readonly("i_min", &JointCommand::i_min)
      .def_property_readonly("x_ref", [](const JointCommand& c) { return arrayOf(c.x_ref); })
      .def_property_readonly("w_ref", [](const JointCommand& c) { return arrayOf(c.w_ref); })
      .def("__repr__", [](const JointCommand& c) {
        return "<tandem.Command alpha_h=" + std::to_string(c.alpha_h) +
               " psi=" + std::to_string(c.tank_energy) + " status=" + std::to_string(c.status) + ">";
      });

  py::class_<Recording>(m, "Recording", "A recorded run's measurements (tandem-record's frames).")
      .def("__len__", [](const Recording& r) { return r.measurements.size(); })
      .def_property_readonly("counter",
                             [](const Recording& r) {
                               py::array_t<std::int64_t> out(static_cast<py::ssize_t>(r.measurements.size()));
                               for (std::size_t i = 0; i < r.measurements.size(); ++i)
                                 out.mutable_at(static_cast<py::ssize_t>(i)) = r.measurements[i].counter;
                               return out;
                             })
      .def_property_readonly(
          "q", [](const Recording& r) { return column<kJoints>(r, [](const auto& x) { return x.q; }); })
      .def_property_readonly(
          "qdot", [](const Recording& r) { return column<kJoints>(r, [](const auto& x) { return x.qdot; }); })
      .def_property_readonly(
          "w_est", [](const Recording& r) { return column<6>(r, [](const auto& x) { return x.w_est; }); })
      .def_property_readonly(
          "w_s", [](const Recording& r) { return column<6>(r, [](const auto& x) { return x.w_s; }); });
  m.def(
      "read_recording", [](const std::string& path) { return Recording{host::readRecording(path)}; },
      "path"_a,
      "A recorded run (tandem-record --out). Raises RuntimeError naming the file and frame on a corrupted or "
      "truncated file.");

  py::class_<Controller>(m, "Controller",
                         "The core's controller in-process on a task: initialize() on construction, then "
                         "tick() per measurement.")
      .def(py::init(&makeController), "task"_a, "robot"_a = "fr3",
           "robot: 'fr3' (the generated FR3 dynamics, set up as the board sets itself up) or 'gantry' (the "
           "7-joint gantry of the unit tests). Raises ParameterError naming the field initialize() refuses.")
      .def(
          "tick",
          [](Controller& c, const py::object& q, const py::object& qdot, const py::object& w_est,
             const py::object& w_s, const py::object& counter, const py::object& obstacles,
             const py::object& start, const py::object& goal) {
            const Exclusive exclusive(c);
            const JointMeasurement meas =
                measurementOf(c, q, qdot, w_est, w_s, counter, obstacles, start, goal);
            JointCommand cmd;
            c.tick(meas, cmd);
            return cmd;
          },
          "q"_a, "qdot"_a, "w_est"_a = py::none(), "w_s"_a = py::none(), "counter"_a = py::none(),
          "obstacles"_a = py::none(), "start"_a = py::none(), "goal"_a = py::none(),
          "One tick: q, qdot (7,), the wrenches w_est and w_s (6,, exerted by the robot; default zero), the "
          "counter (default: one more than the last), detected obstacles (k, 4: centre, radius) and a new "
          "start and goal. Returns the Command.")
      .def("tick_batch", &tickBatch, "q"_a, "qdot"_a, "w_est"_a = py::none(), "w_s"_a = py::none(),
           "counter"_a = py::none(),
           "tick() over arrays, one row per tick (q, qdot: (T, 7); w_est, w_s: (T, 6)); the loop runs in C++ "
           "without the GIL. Returns a dict of arrays: tau (T, 7), alpha_h, tank_energy, status, i_min, "
           "x_ref (T, 3), w_ref (T, 6).")
      .def("tick_recording", &tickRecording, "recording"_a,
           "tick() over a recorded run's measurements (counters, obstacles and placements as recorded).")
      .def(
          "reset",
          [](Controller& c) {
            const Exclusive exclusive(c);
            c.reset();
          },
          "initialize() again.")
      .def_property_readonly(
          "state", &stateDict,
          "psi, alpha_h, the reference, the mode (normal, low-impedance, safe), the nearest "
          "sample and the last tick's diagnostics.")
      .def_property_readonly("dt", [](const Controller& c) { return c.params().dt; })
      .def("_cpp_loop_ticks_per_second", &cppLoopTicksPerSecond, "recording"_a, "repeats"_a = 1,
           "The benchmark's baseline: the recording ticked in a C++ loop (reset first), ticks per second.");
  m.def("status_flags", &flagsOf, "status"_a, "The flags set in a status word, by name.");
}

}  // namespace tandem::python
