#include "tandem/codegen/task_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <type_traits>

#include "tandem/authority_arbitrator.hpp"
#include "tandem/codegen/files.hpp"
#include "tandem/codegen/lasa.hpp"
#include "tandem/codegen/yaml_section.hpp"

namespace tandem::codegen {
namespace {

using Section = YamlSection<TaskFileError>;

// Reads one key of a parameter section into its field (the fields' types of the tables).
struct ReadKey {
  Section& section;
  void operator()(const char* key, double& field) { field = section.number(key, field); }
  void operator()(const char* key, bool& field) { field = section.flag(key, field); }
  void operator()(const char* key, int& field) { field = section.count(key, field); }
  void operator()(const char* key, Vec3& field) { field = section.vector<3>(key, field); }
  void operator()(const char* key, Vec6& field) { field = section.vector<6>(key, field); }
  void operator()(const char* key, TankPort& field) {
    const int fallback = field == TankPort::kPhysical ? 0 : 1;
    field =
        section.choice(key, {"physical", "error"}, fallback) == 0 ? TankPort::kPhysical : TankPort::kError;
  }
};

}  // namespace

Mat3 rotationFromRpy(const Vec3& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
      .toRotationMatrix();
}

namespace {

// Uniform resampling in time to n samples (linear; orientations by slerp).
DemonstrationRecording resample(const DemonstrationRecording& in, size_t n) {
  DemonstrationRecording out;
  out.has_velocities = in.has_velocities;
  const double t0 = in.time.front(), t1 = in.time.back();
  size_t seg = 0;
  for (size_t j = 0; j < n; ++j) {
    const double t = j + 1 == n ? t1 : t0 + (t1 - t0) * static_cast<double>(j) / static_cast<double>(n - 1);
    while (seg + 2 < in.time.size() && in.time[seg + 1] < t) ++seg;
    const double u = (t - in.time[seg]) / (in.time[seg + 1] - in.time[seg]);
    auto lerp = [u](const auto& a, const auto& b) {
      auto r = a;
      for (size_t k = 0; k < r.size(); ++k) r[k] = a[k] + u * (b[k] - a[k]);
      return r;
    };
    out.time.push_back(t);
    out.position.push_back(lerp(in.position[seg], in.position[seg + 1]));
    out.wrench.push_back(lerp(in.wrench[seg], in.wrench[seg + 1]));
    if (in.has_velocities) {
      out.velocity.push_back(lerp(in.velocity[seg], in.velocity[seg + 1]));
      out.angular_velocity.push_back(lerp(in.angular_velocity[seg], in.angular_velocity[seg + 1]));
    }
    const auto& qa = in.orientation[seg];
    const auto& qb = in.orientation[seg + 1];
    const Quat q = Quat(qa[0], qa[1], qa[2], qa[3]).slerp(u, Quat(qb[0], qb[1], qb[2], qb[3]));
    out.orientation.push_back({q.w(), q.x(), q.y(), q.z()});
  }
  return out;
}

}  // namespace

TaskDescription readTaskFile(const std::string& path, const TaskOverrides& overrides) {
  std::string text;
  if (!readFile(path, text)) throw TaskFileError(path + ": cannot open the task file");
  return parseTaskFile(text, path, overrides);
}

namespace {

// A demonstration drawn from the LASA dataset (the task's `lasa` section).
struct LasaSelection {
  std::vector<int> demonstrations;
  double scale = 0.001;
  Vec3 origin = Vec3::Zero(), rpy = Vec3::Zero();
  Vec6 wrench = Vec6::Zero();
};

// Where the demonstration comes from: a CSV file named beside the task file, a LASA shape,
// or (taught) the recording that overrides both.
LasaSelection readDemonstrationSource(Section& top, const std::string& path, bool taught, bool from_lasa,
                                      const TaskOverrides& overrides, TaskDescription& task) {
  LasaSelection l;
  Section lasa = top.child("lasa");
  if (from_lasa) {
    if (top.has("demonstration"))
      top.failKey("demonstration", "a task has a demonstration file or lasa, not both");
    const std::string shape = lasa.text("shape");
    const std::string fallback =
        pathBeside(path, lasa.has("folder") ? lasa.text("folder") : std::string("."));
    task.demonstration_path = lasaFolder(fallback) + "/" + shape + ".mat";
    const YAML::Node which = lasa.raw("demonstrations");
    if (!present(which) || !which.IsSequence() || which.size() == 0) {
      lasa.failKey("demonstrations",
                   "found " + show(which) + ", allowed: a list of demonstration numbers (1-7)");
    }
    for (const auto& w : which) {
      int v = 0;
      if (!w.IsScalar() || !YAML::convert<int>::decode(w, v) || v < 1 || v > 7) {
        lasa.failKey("demonstrations", "found " + show(w) + ", allowed: numbers 1 to 7");
      }
      l.demonstrations.push_back(v);
    }
    l.scale = lasa.number("scale", l.scale);
    if (!(l.scale > 0.0)) lasa.failKey("scale", "allowed: > 0 (m per dataset unit)");
    l.origin = lasa.vector<3>("origin", l.origin);
    l.rpy = lasa.vector<3>("rpy", l.rpy);
    l.wrench = lasa.vector<6>("wrench", l.wrench);
    lasa.finish();
  } else if (taught) {
    top.raw("demonstration");
    top.raw("lasa");
    task.demonstration_path = overrides.demonstration;
  } else {
    task.demonstration_path = pathBeside(path, top.text("demonstration"));
  }
  return l;
}

// Closed or open, the tables' capacity, resampling, the closure tolerance.
void readShape(Section& top, TaskDescription& task) {
  task.closed = top.flag("closed", false);
  const double capacity = top.number("capacity", task.capacity);
  if (capacity != std::floor(capacity) || capacity < 2 || capacity > 65536) {
    top.failKey("capacity", "found " + std::to_string(capacity) + ", allowed: a whole number in [2, 65536]");
  }
  task.capacity = static_cast<int>(capacity);
  task.resample = top.flag("resample", false);
  task.closure_tolerance = top.number("closure_tolerance", task.closure_tolerance);
  if (!(task.closure_tolerance > 0.0)) top.failKey("closure_tolerance", "allowed: > 0 (m)");
}

// The `limits` a demonstration must keep, and the `contact` it is expected to make.
void readExpectations(Section& top, TaskDescription& task) {
  Section limits = top.child("limits");
  DemonstrationLimits& l = task.limits;
  l.position_m = limits.number("position_m", l.position_m);
  l.speed_m_s = limits.number("speed_m_s", l.speed_m_s);
  l.angular_speed_rad_s = limits.number("angular_speed_rad_s", l.angular_speed_rad_s);
  l.force_N = limits.number("force_N", l.force_N);
  l.torque_Nm = limits.number("torque_Nm", l.torque_Nm);
  limits.finish();
  if (const std::string key = invalidLimit(l); !key.empty()) limits.failKey(key.c_str(), "allowed: > 0");

  Section contact = top.child("contact");
  ContactExpectation& c = task.contact;
  c.snap_force = contact.number("snap_force", c.snap_force);
  c.holding_force = contact.number("holding_force", c.holding_force);
  c.hold_s = contact.number("hold_s", c.hold_s);
  contact.finish();
  if (const std::string key = invalidExpectation(c); !key.empty()) {
    contact.failKey(key.c_str(), key == "hold_s" ? "allowed: > 0 (s)"
                                 : c.holding_force >= 0.0 && c.snap_force > 0.0 && key == "holding_force"
                                     ? "allowed: >= 0 and below snap_force (N)"
                                     : "allowed: >= 0 (N; 0: none)");
  }
}

// dt and the parameter sections, each by its struct's table (the core's visit functions).
void readParameters(Section& top, TaskParams& p) {
  p.dt = top.number("dt", p.dt);
  top.requireValid(validateCommon(p.dt, 0.0), "");
  visitTaskSections(p, [&top](const char* name, auto& section) {
    Section keys = top.child(name);
    std::decay_t<decltype(section)>::visit(section, ReadKey{keys});
    keys.finish();
    keys.requireValid(validate(section), name);
  });
}

std::vector<Obstacle> readObstacles(Section& top, const std::string& path) {
  std::vector<Obstacle> out;
  const YAML::Node obstacles = top.raw("obstacles");
  if (!present(obstacles)) return out;
  if (!obstacles.IsSequence()) top.failKey("obstacles", "found " + show(obstacles) + ", allowed: a list");
  if (obstacles.size() > static_cast<size_t>(kMaxObstacles)) {
    top.failKey("obstacles", "found " + std::to_string(obstacles.size()) + " obstacles, allowed: at most " +
                                 std::to_string(kMaxObstacles));
  }
  for (size_t i = 0; i < obstacles.size(); ++i) {
    Section o(path, obstacles[i], "obstacles[" + std::to_string(i) + "].");
    Obstacle obstacle;
    if (!o.has("center")) o.failKey("center", "missing (required)");
    obstacle.center = o.vector<3>("center", Vec3::Zero());
    obstacle.radius = o.number("radius", 0.0);
    if (!(obstacle.radius >= 0.0))
      o.failKey("radius", "found " + std::to_string(obstacle.radius) + ", allowed: >= 0 (m)");
    obstacle.active = o.flag("active", true);
    o.finish();
    out.push_back(obstacle);
  }
  return out;
}

// A closed task is placed by scale, rpy and translation; an open one by start and goal.
void readPlacement(Section& place, bool closed, TaskPlacement& pl) {
  if (closed) {
    if (place.has("start") || place.has("goal")) {
      place.failKey(place.has("start") ? "start" : "goal",
                    "a closed task has no start and goal; allowed: scale, rpy, translation");
    }
    pl.scale = place.number("scale", 1.0);
    if (!(pl.scale > 0.0)) place.failKey("scale", "found " + std::to_string(pl.scale) + ", allowed: > 0");
    pl.rpy = place.vector<3>("rpy", Vec3::Zero());
    pl.has_translation = place.has("translation");
    pl.translation = place.vector<3>("translation", Vec3::Zero());
  } else {
    for (const char* key : {"scale", "rpy", "translation"}) {
      if (place.has(key))
        place.failKey(key, "an open task is placed by start and goal; allowed: start, goal");
    }
    if (place.has("start") != place.has("goal")) {
      place.failKey(place.has("start") ? "start" : "goal", "start and goal come together");
    }
    pl.has_start_goal = place.has("start");
    pl.start = place.vector<3>("start", Vec3::Zero());
    pl.goal = place.vector<3>("goal", Vec3::Zero());
  }
  place.finish();
}

// The demonstration read, sized to the capacity and closed (or checked open).
DemonstrationRecording loadDemonstration(Section& top, Section& place, bool from_lasa,
                                         const LasaSelection& lasa, const TaskDescription& task) {
  DemonstrationRecording rec;
  if (from_lasa) {
    const Mat3 r = rotationFromRpy(lasa.rpy);
    const Vec6& w = lasa.wrench;
    rec = lasaDemonstration(readLasa(task.demonstration_path), lasa.demonstrations, lasa.scale, lasa.origin,
                            r, {w[0], w[1], w[2], w[3], w[4], w[5]});
  } else {
    rec = readDemonstrationCsv(task.demonstration_path, task.limits);
  }
  if (rec.time.size() > static_cast<size_t>(task.capacity)) {
    if (!task.resample) {
      top.failKey("capacity", "the demonstration has " + std::to_string(rec.time.size()) +
                                  " samples, more than the capacity " + std::to_string(task.capacity) +
                                  " (set resample: true to resample it)");
    }
    rec = resample(rec, static_cast<size_t>(task.capacity));
  }
  const Vec3 first(rec.position.front().data()), last(rec.position.back().data());
  if (task.closed) {
    const double gap = (last - first).norm();
    if (gap > task.closure_tolerance) {
      top.failKey("closed", "the demonstration does not close: its last point is " + std::to_string(gap) +
                                " m from its first, allowed: at most closure_tolerance = " +
                                std::to_string(task.closure_tolerance) + " m");
    }
    rec.position.back() = rec.position.front();  // close exactly
    rec.orientation.back() = rec.orientation.front();
  } else {
    if ((last - first).norm() < kMinPlacementExtent) {
      top.failKey("closed", "the demonstration ends where it starts: make it a closed task");
    }
    const TaskPlacement& pl = task.placement;
    if (pl.has_start_goal && (pl.goal - pl.start).norm() < kMinPlacementExtent) {
      place.failKey("goal", "start equals goal, allowed: a goal at least 1e-6 m from the start");
    }
  }
  return rec;
}

}  // namespace

TaskDescription parseTaskFile(const std::string& text, const std::string& path,
                              const TaskOverrides& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw TaskFileError(path + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw TaskFileError(path + ":1: expected a mapping of task keys");
  Section top(path, root, "");
  TaskDescription task;
  task.path = path;
  const bool taught = !overrides.demonstration.empty();
  const bool from_lasa = top.has("lasa") && !taught;
  const LasaSelection lasa = readDemonstrationSource(top, path, taught, from_lasa, overrides, task);
  readShape(top, task);
  readExpectations(top, task);
  readParameters(top, task.params);
  task.obstacles = readObstacles(top, path);
  Section place = top.child("placement");
  readPlacement(place, task.closed, task.placement);
  top.finish();
  if (taught) task.placement = TaskPlacement{};  // where it was taught
  task.recording = loadDemonstration(top, place, from_lasa, lasa, task);
  return task;
}

std::vector<std::string> taskWarnings(const TaskDescription& task) {
  std::vector<std::string> out = contactWarnings(task.recording, task.contact);
  for (auto& w : out) w = task.path + ": " + w;
  return out;
}

Placement taskPlacement(const TaskDescription& task) {
  const auto& rec = task.recording;
  const Vec3 first(rec.position.front().data()), last(rec.position.back().data());
  const TaskPlacement& pl = task.placement;
  Placement out;
  PlacementError e = PlacementError::kNone;
  if (task.closed) {
    const Mat3 r = rotationFromRpy(pl.rpy);
    e = explicitPlacement(first, pl.scale, r, pl.has_translation ? pl.translation : first, out);
  } else {
    e = placementFromStartGoal(first, last, pl.has_start_goal ? pl.start : first,
                               pl.has_start_goal ? pl.goal : last, out);
  }
  if (e != PlacementError::kNone) throw TaskFileError(task.path + ": placement: " + toString(e));
  return out;
}

}  // namespace tandem::codegen
