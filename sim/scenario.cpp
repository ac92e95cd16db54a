#include "tandem/sim/scenario.hpp"

#include "tandem/codegen/files.hpp"
#include "tandem/codegen/yaml_section.hpp"
#include "tandem/controller.hpp"

namespace tandem::sim {
namespace {

using Section = codegen::YamlSection<ScenarioError>;

double positive(Section& s, const char* key, double fallback) {
  const double v = s.number(key, fallback);
  if (!(v > 0.0)) s.failKey(key, "found " + std::to_string(v) + ", allowed: > 0");
  return v;
}

double nonNegative(Section& s, const char* key, double fallback) {
  const double v = s.number(key, fallback);
  if (!(v >= 0.0)) s.failKey(key, "found " + std::to_string(v) + ", allowed: >= 0");
  return v;
}

// A point [x, y, z] of a list (m).
Vec3 readPoint(const Section& s, const YAML::Node& n, const std::string& key) {
  Vec3 p;
  if (!n.IsSequence() || n.size() != 3)
    s.fail(n, key + ": found " + codegen::show(n) + ", allowed: [x, y, z]");
  for (int i = 0; i < 3; ++i) {
    if (!n[i].IsScalar() || !YAML::convert<double>::decode(n[i], p[i]) || !std::isfinite(p[i])) {
      s.fail(n, key + ": found " + codegen::show(n[i]) + ", allowed: a finite number");
    }
  }
  return p;
}

HumanAction readHuman(Section h, int joints) {
  HumanAction a;
  const std::string kind = h.text("kind");
  if (kind == "push") {
    a.kind = HumanAction::Kind::kPush;
  } else if (kind == "drag") {
    a.kind = HumanAction::Kind::kDrag;
  } else {
    h.failKey("kind", "found '" + kind + "', allowed: push or drag");
  }
  const double link = h.number("link", joints);
  if (link != static_cast<int>(link) || link < 1 || link > joints) {
    h.failKey("link", "found " + std::to_string(link) + ", allowed: 1 to " + std::to_string(joints));
  }
  a.link = static_cast<int>(link) - 1;
  a.station = h.vector<3>("station", Vec3::Zero());
  a.on_tool = h.flag("on_tool", false);
  a.start = nonNegative(h, "start", 0.0);
  a.end = h.number("end", a.start);
  if (!(a.end > a.start)) h.failKey("end", "must be after start");
  a.ramp = nonNegative(h, "ramp", 0.1);
  a.force = h.vector<3>("force", Vec3::Zero());
  if (h.has("offset")) a.path.push_back(h.vector<3>("offset", Vec3::Zero()));
  h.raw("offset");
  const YAML::Node waypoints = h.raw("waypoints");
  if (codegen::present(waypoints)) {
    if (h.has("offset")) h.failKey("waypoints", "give offset or waypoints, not both");
    if (!waypoints.IsSequence() || waypoints.size() == 0)
      h.failKey("waypoints", "allowed: a list of [x, y, z]");
    for (std::size_t i = 0; i < waypoints.size(); ++i) {
      a.path.push_back(readPoint(h, waypoints[i], h.prefix() + "waypoints[" + std::to_string(i) + "]"));
    }
    a.absolute = true;
  }
  if (a.kind == HumanAction::Kind::kDrag && a.path.empty())
    h.failKey("offset", "a drag needs offset or waypoints");
  a.stiffness = nonNegative(h, "stiffness", 300.0);
  a.damping = nonNegative(h, "damping", 40.0);
  a.travel = positive(h, "travel", 0.7);
  a.smooth = h.flag("smooth", false);
  if (a.travel > 1.0) h.failKey("travel", "allowed: a fraction in (0, 1]");
  h.finish();
  return a;
}

}  // namespace

namespace {

constexpr int kJoints = 7;

// The name, the task (and the teaching scenario) named beside the file, duration, seed,
// the initial joint angles.
void readRun(Section& top, const std::string& path, Scenario& sc) {
  sc.name = top.text("name");
  const std::string task = top.text("task");
  sc.task = codegen::pathBeside(path, task);
  if (top.has("teaching")) {
    const std::string teaching = top.text("teaching");
    sc.teaching = codegen::pathBeside(path, teaching);
  }
  top.raw("teaching");
  sc.duration = positive(top, "duration", 10.0);
  const double seed = top.number("seed", 1.0);
  if (seed < 0 || seed != static_cast<unsigned>(seed)) top.failKey("seed", "allowed: a non-negative integer");
  sc.seed = static_cast<unsigned>(seed);
  if (top.has("initial_q")) sc.initial_q = top.vector<kJoints>("initial_q", JointVector<kJoints>::Zero());
  top.raw("initial_q");
}

// The simulated FR3: rotor inertia, joint friction, gravity, integration sub-steps.
void readPlant(Section& top, Scenario& sc) {
  Section plant = top.child("plant");
  sc.plant.armature = nonNegative(plant, "armature", 0.1);
  const bool friction = plant.flag("friction", true);
  sc.plant.gravity = nonNegative(plant, "gravity", 9.81);
  const double substeps = plant.number("substeps", 1.0);
  if (substeps < 1 || substeps > 100 || substeps != static_cast<int>(substeps)) {
    plant.failKey("substeps", "allowed: an integer from 1 to 100");
  }
  sc.plant.substeps = static_cast<int>(substeps);
  plant.finish();
  if (friction) {
    const auto f = plants::fr3Friction();
    sc.plant.friction.assign(f.begin(), f.end());
  }
}

// The wrist sensor's and the joint-torque observer's noise, bias and filters.
void readSensors(Section& top, Scenario& sc) {
  Section sensors = top.child("sensors");
  Section wrist = sensors.child("wrist");
  sc.wrist.bias = wrist.vector<6>("bias", Vec6::Zero());
  sc.wrist.stddev = wrist.vector<6>("stddev", Vec6::Zero());
  if ((sc.wrist.stddev.array() < 0).any()) wrist.failKey("stddev", "allowed: >= 0");
  sc.wrist.cutoff_hz = nonNegative(wrist, "cutoff_hz", 0.0);
  wrist.finish();
  Section joint = sensors.child("joint_torque");
  sc.joint_torque.stddev = nonNegative(joint, "stddev", 0.0);
  sc.joint_torque.observer_gain = positive(joint, "observer_gain", 50.0);
  sc.joint_torque.cutoff_hz = nonNegative(joint, "cutoff_hz", 0.0);
  joint.finish();
  sensors.finish();
}

// The world's contact objects: a button, a table, moving spheres.
void readWorld(Section& top, const std::string& path, Scenario& sc) {
  if (top.has("button")) {
    Section b = top.child("button");
    Button button;
    button.top = b.vector<3>("top", button.top);
    button.radius = positive(b, "radius", button.radius);
    button.f_peak = positive(b, "f_peak", button.f_peak);
    button.d_peak = positive(b, "d_peak", button.d_peak);
    button.f_snap = nonNegative(b, "f_snap", button.f_snap);
    button.d_snap = positive(b, "d_snap", button.d_snap);
    button.d_stop = positive(b, "d_stop", button.d_stop);
    button.k_stop = positive(b, "k_stop", button.k_stop);
    button.c_stop = nonNegative(b, "c_stop", button.c_stop);
    button.damping = nonNegative(b, "damping", button.damping);
    if (!(button.d_peak < button.d_snap && button.d_snap <= button.d_stop)) {
      b.failKey("d_snap", "allowed: d_peak < d_snap <= d_stop");
    }
    b.finish();
    sc.button = button;
  } else {
    top.raw("button");
  }
  if (top.has("table")) {
    Section t = top.child("table");
    Table table;
    table.height = t.number("height", table.height);
    table.stiffness = positive(t, "stiffness", table.stiffness);
    table.damping = nonNegative(t, "damping", table.damping);
    table.mu = nonNegative(t, "mu", table.mu);
    table.v_eps = positive(t, "v_eps", table.v_eps);
    t.finish();
    sc.table = table;
  } else {
    top.raw("table");
  }
  const YAML::Node obstacles = top.raw("obstacles");
  if (codegen::present(obstacles)) {
    if (!obstacles.IsSequence()) top.failKey("obstacles", "allowed: a list");
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      Section o(path, obstacles[i], "obstacles[" + std::to_string(i) + "].");
      SphereObstacle s;
      s.center = o.vector<3>("center", Vec3::Zero());
      s.velocity = o.vector<3>("velocity", Vec3::Zero());
      s.radius = positive(o, "radius", 0.03);
      s.detected_at = nonNegative(o, "detected_at", 0.0);
      o.finish();
      sc.obstacles.push_back(s);
    }
    if (sc.obstacles.size() > static_cast<std::size_t>(kMaxObstacles)) {
      top.failKey("obstacles", "more than " + std::to_string(kMaxObstacles));
    }
  }
}

// The human's actions, in order.
void readHumanActions(Section& top, const std::string& path, Scenario& sc) {
  const YAML::Node human = top.raw("human");
  if (codegen::present(human)) {
    if (!human.IsSequence()) top.failKey("human", "allowed: a list");
    for (std::size_t i = 0; i < human.size(); ++i) {
      sc.human.push_back(readHuman(Section(path, human[i], "human[" + std::to_string(i) + "]."), kJoints));
    }
  }
}

// Which metrics the run is scored by.
void readMetrics(Section& top, Scenario& sc) {
  const std::string metrics = top.has("metrics") ? top.text("metrics") : std::string("none");
  top.raw("metrics");
  if (metrics == "button") {
    sc.metrics = MetricsKind::kButton;
  } else if (metrics == "obstacle") {
    sc.metrics = MetricsKind::kObstacle;
  } else if (metrics == "polish") {
    sc.metrics = MetricsKind::kPolish;
  } else if (metrics == "teaching") {
    sc.metrics = MetricsKind::kTeaching;
  } else if (metrics != "none") {
    top.failKey("metrics", "found '" + metrics + "', allowed: button, obstacle, polish, teaching or none");
  }
}

// Guiding (a human drags the robot, the teaching of a demonstration) and what is recorded.
void readGuidingAndRecord(Section& top, Scenario& sc) {
  if (top.has("guiding")) {
    Section g = top.child("guiding");
    sc.guiding = true;
    sc.guiding_damping = nonNegative(g, "damping", sc.guiding_damping);
    sc.guiding_rotation_stiffness = nonNegative(g, "rotation_stiffness", 0.0);
    sc.guiding_rotation_damping = nonNegative(g, "rotation_damping", 0.0);
    g.finish();
  } else {
    top.raw("guiding");
  }
  if (top.has("record")) {
    Section r = top.child("record");
    sc.record_file = r.text("file");
    if (sc.record_file.find('/') != std::string::npos) r.failKey("file", "allowed: a file name (in --out)");
    sc.record_period = positive(r, "period", sc.record_period);
    r.finish();
    if (sc.human.empty()) top.failKey("record", "records while a human acts; there is no human action");
  } else {
    top.raw("record");
  }
}

}  // namespace

Scenario parseScenario(const std::string& text, const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path + ":" + std::to_string(e.mark.line + 1) + ": not YAML: " + e.msg);
  }
  Scenario sc;
  Section top(path, root, "");
  readRun(top, path, sc);
  readPlant(top, sc);
  readSensors(top, sc);
  readWorld(top, path, sc);
  readHumanActions(top, path, sc);
  readMetrics(top, sc);
  sc.compare_unobstructed = top.flag("compare_unobstructed", false);
  readGuidingAndRecord(top, sc);
  top.finish();
  return sc;
}

Scenario readScenario(const std::string& path) {
  std::string text;
  if (!codegen::readFile(path, text)) throw ScenarioError(path + ": cannot open the scenario file");
  return parseScenario(text, path);
}

}  // namespace tandem::sim
