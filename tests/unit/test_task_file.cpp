#include <unistd.h>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "support/fixtures.hpp"
#include "tandem/codegen/emit_task.hpp"
#include "tandem/codegen/task_file.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;

namespace {

// A straight open demonstration of n samples (0.5 m along x), or a closed circle.
std::string demonstrationCsv(int n, bool closed, double gap = 0.0) {
  std::string csv = "t,x,y,z,qw,qx,qy,qz,fx,fy,fz,tx,ty,tz\n";
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / (n - 1);
    double x = 0.5 * s, y = 0.0;
    if (closed) {
      x = 0.1 * std::cos(2 * M_PI * s) + (i == n - 1 ? gap : 0.0);
      y = 0.1 * std::sin(2 * M_PI * s);
    }
    csv +=
        std::to_string(s) + "," + std::to_string(x) + "," + std::to_string(y) + ",0.2,1,0,0,0,0,0,-1,0,0,0\n";
  }
  return csv;
}

struct Files {
  std::string task = "task_file_test.yaml";
  std::string demo = "task_file_test.csv";
  ~Files() {
    std::remove(task.c_str());
    std::remove(demo.c_str());
  }
};

// The error message of reading `yaml` (with the demonstration `csv`), "" if it loads.
std::string errorOf(const std::string& yaml, const std::string& csv = demonstrationCsv(20, false)) {
  Files f;
  std::ofstream(f.task) << yaml;
  std::ofstream(f.demo) << csv;
  try {
    codegen::readTaskFile(f.task);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return true;
  std::printf("\nmessage: %s\nexpected to contain: %s\n", text.c_str(), part.c_str());
  return false;
}

const std::string kOpen = "demonstration: task_file_test.csv\n";
const std::string kClosed = "demonstration: task_file_test.csv\nclosed: true\n";

}  // namespace

// yaml-cpp 0.7 keeps some node memory beyond the call (reference cycles between nodes that
// lookups create); CppUTest's per-test leak check would report it as the test's.
TEST_GROUP(TaskFile){};

TEST(TaskFile, ReadsAValidTask) {
  Files f;
  std::ofstream(f.task)
      << kOpen
      << "placement: {start: [1, 0, 0], goal: [1, 1, 0]}\nmotion: {v_th: 0.3, lambda_linear: [1, 2, 3]}\n"
         "obstacles:\n  - {center: [0.2, 0, 0.2], radius: 0.05}\n";
  std::ofstream(f.demo) << demonstrationCsv(20, false);
  const codegen::TaskDescription t = codegen::readTaskFile(f.task);
  DOUBLES_EQUAL(0.3, t.params.motion.v_th, 0.0);
  DOUBLES_EQUAL(2.0, t.params.motion.lambda_linear.y(), 0.0);
  CHECK(t.params.tank.port == TankPort::kPhysical);  // the default
  LONGS_EQUAL(1, t.obstacles.size());
  CHECK(t.obstacles[0].active);
  LONGS_EQUAL(20, t.recording.time.size());
  const Placement p = codegen::taskPlacement(t);
  DOUBLES_EQUAL(2.0, p.scale, 1e-12);  // 1 m over a 0.5 m demonstration
  CHECK((p.toWorld(Vec3(0.5, 0, 0.2)) - Vec3(1, 1, 0)).norm() < 1e-9);
}

TEST(TaskFile, ReadsTheTanksPortAndResumeLevel) {
  Files f;
  std::ofstream(f.task) << kOpen
                        << "tank: {psi_low: 5, psi_high: 30, psi_initial: 20, psi_resume: 12, port: error}\n";
  std::ofstream(f.demo) << demonstrationCsv(20, false);
  const codegen::TaskDescription t = codegen::readTaskFile(f.task);
  CHECK(t.params.tank.port == TankPort::kError);
  DOUBLES_EQUAL(12.0, t.params.tank.psi_resume, 0.0);
}

TEST(TaskFile, AnAbsoluteDemonstrationPathIsTakenAsIs) {
  Files f;
  f.task = "task_file_test_folder_free.yaml";
  char cwd[4096];
  CHECK(getcwd(cwd, sizeof cwd) != nullptr);
  std::ofstream(f.task) << "demonstration: " << cwd << "/" << f.demo << "\n";
  std::ofstream(f.demo) << demonstrationCsv(20, false);
  LONGS_EQUAL(20, codegen::readTaskFile(f.task).recording.time.size());
  CHECK(contains(errorOf("demonstration: /nonexistent/demo.csv\n"), "/nonexistent/demo.csv"));
}

// A taught demonstration replaces the file's (which need not exist), at its own
// start and goal: the file's placement is not applied, its parameters are.
TEST(TaskFile, ATaughtDemonstrationReplacesTheFilesAtItsOwnStartAndGoal) {
  Files f;
  f.demo = "task_file_test_taught.csv";
  std::ofstream(f.task) << "demonstration: not_there.csv\n"
                        << "placement: {start: [1, 1, 1], goal: [2, 2, 2]}\nmotion: {v_th: 0.3}\n";
  std::ofstream(f.demo) << demonstrationCsv(20, false);
  const codegen::TaskDescription t = codegen::readTaskFile(f.task, {f.demo});
  STRCMP_EQUAL(f.demo.c_str(), t.demonstration_path.c_str());
  LONGS_EQUAL(20, t.recording.time.size());
  DOUBLES_EQUAL(0.5, t.recording.position.back()[0], 1e-6);  // the CSV's last x, as written
  DOUBLES_EQUAL(0.3, t.params.motion.v_th, 0.0);
  CHECK_FALSE(t.placement.has_start_goal);
  // The identity: the demonstration's start and goal stay where they are.
  const Placement p = codegen::taskPlacement(t);
  CHECK((p.toWorld(Vec3(0.0, 0.0, 0.2)) - Vec3(0.0, 0.0, 0.2)).norm() < 1e-12);
  CHECK((p.toWorld(Vec3(0.5, 0.0, 0.2)) - Vec3(0.5, 0.0, 0.2)).norm() < 1e-12);
  // Without it, the file's own demonstration is missing: an error naming it.
  try {
    codegen::readTaskFile(f.task);
    FAIL("expected an error");
  } catch (const std::runtime_error& e) {
    STRCMP_CONTAINS("not_there.csv", e.what());
  }
}

// A task's `limits:` bound its demonstration's samples; the generator
// checks the velocities it differentiates (the straight line moves 0.5 m in 1 s).
TEST(TaskFile, LimitsBoundTheDemonstration) {
  CHECK(contains(errorOf(kOpen + "limits: {position_m: 0}\n"), ":2: limits.position_m: allowed: > 0"));
  CHECK(contains(errorOf(kOpen + "limits: {reach: 1}\n"), ":2: limits.reach: unknown key"));
  // x = 0.5 i / 19 first exceeds 0.4 m at i = 16 (0.421053 m as written), line 18.
  CHECK(
      contains(errorOf(kOpen + "limits: {position_m: 0.4}\n"),
               "task_file_test.csv:18: column 'x': outside the workspace: |coordinate| 0.421053 m, allowed: "
               "at most 0.4 m"));
  CHECK(contains(errorOf(kOpen + "limits: {force_N: 0.5}\n"),
                 "task_file_test.csv:2: columns 'fx fy fz': force 1 N, allowed: at most 0.5 N"));
  Files f;
  std::ofstream(f.task) << kOpen + "limits: {speed_m_s: 0.4}\n";
  std::ofstream(f.demo) << demonstrationCsv(20, false);
  const codegen::TaskDescription task = codegen::readTaskFile(f.task);
  DOUBLES_EQUAL(0.4, task.limits.speed_m_s, 0.0);
  try {
    codegen::emitTask(task, "limited");
    FAIL("expected an error");
  } catch (const std::runtime_error& e) {
    // (x2 - x0) / (t2 - t0) with the cells as written: 0.052632 / 0.105263
    CHECK(contains(e.what(),
                   "task_file_test.csv: sample 0 (t = 0 s): velocity: speed 0.500005 m/s, allowed: at "
                   "most 0.4 m/s (limits.speed_m_s)"));
  }
}

// motion.rotate_wrench is read, defaults to false, and reaches the generated parameters;
// placement.rotate_wrench (not a key of the placement section) is refused.
TEST(TaskFile, RotateWrenchIsATaskOption) {
  Files f;
  std::ofstream(f.demo) << demonstrationCsv(20, false);
  std::ofstream(f.task) << kOpen;
  CHECK_FALSE(codegen::readTaskFile(f.task).params.motion.rotate_wrench);
  std::ofstream(f.task)
      << kOpen + "placement: {start: [0, 0, 0], goal: [0, 0.5, 0]}\nmotion: {rotate_wrench: true}\n";
  const codegen::TaskDescription task = codegen::readTaskFile(f.task);
  CHECK(task.params.motion.rotate_wrench);
  CHECK(contains(codegen::emitTask(task, "rotated").header, "p.motion.rotate_wrench = true;"));
  CHECK(contains(errorOf(kOpen + "motion: {rotate_wrench: 2}\n"),
                 ":2: motion.rotate_wrench: found '2', allowed: true or false"));
  CHECK(contains(errorOf(kOpen + "placement: {rotate_wrench: true}\n"),
                 ":2: placement.rotate_wrench: unknown key"));
}

TEST(TaskFile, ResamplesWhenAsked) {
  Files f;
  std::ofstream(f.task) << kOpen << "capacity: 10\nresample: true\n";
  std::ofstream(f.demo) << demonstrationCsv(37, false);
  const codegen::TaskDescription t = codegen::readTaskFile(f.task);
  LONGS_EQUAL(10, t.recording.time.size());
  DOUBLES_EQUAL(0.5, t.recording.position.back()[0], 1e-6);
  DOUBLES_EQUAL(0.5 / 9.0, t.recording.position[1][0], 1e-6);
}

TEST(TaskFile, ClosesAClosedDemonstrationWithinTolerance) {
  Files f;
  std::ofstream(f.task) << kClosed << "placement: {scale: 2, rpy: [0, 0, 1.5707963267948966]}\n";
  std::ofstream(f.demo) << demonstrationCsv(50, true, 1e-4);
  const codegen::TaskDescription t = codegen::readTaskFile(f.task);
  CHECK(t.recording.position.back() == t.recording.position.front());
  const Placement p = codegen::taskPlacement(t);
  CHECK((p.toWorld(Vec3(0.0, 0.1, 0.2)) - Vec3(-0.2, -0.2, 0.2) - Vec3(0.1, 0, 0)).norm() < 1e-9);
}

// A press of 21 samples, 50 ms apart, along -z (1 mm a sample; with `retract` 5 mm back up
// after sample 10): |f| rises by peak / 10 per sample to `peak` at sample 10 (t = 0.5 s), is `dip`
// at samples 11-12 and `hold` from sample 13 on.
std::string pressCsv(double peak, double dip, double hold, bool retract = false) {
  std::string csv = "t,x,y,z,qw,qx,qy,qz,fx,fy,fz,tx,ty,tz\n";
  for (int i = 0; i <= 20; ++i) {
    const double f = i <= 10 ? peak * i / 10.0 : i <= 12 ? dip : hold;
    const int depth = retract && i > 10 ? 10 - (i - 10) / 2 : i;
    csv += std::to_string(0.05 * i) + ",0.5,0," + std::to_string(0.3 - 0.001 * depth) + ",1,0,0,0,0,0," +
           std::to_string(-f) + ",0,0,0\n";
  }
  return csv;
}

std::vector<std::string> warningsOf(const std::string& yaml, const std::string& csv) {
  Files f;
  std::ofstream(f.task) << yaml;
  std::ofstream(f.demo) << csv;
  return codegen::taskWarnings(codegen::readTaskFile(f.task));
}

// The hand-worked figures of pressCsv with a contact that snaps at 15 N and holds with 11 N
// (midpoint 13 N): the largest |f| is the peak at sample 10 (t = 0.5 s); the last 0.25 s
// are samples 15-20, all at the hold.
TEST(TaskFile, AContactTheTeachingCannotPressIsNamedInAWarning) {
  const std::string contact = kOpen + "contact: {snap_force: 15, holding_force: 11}\n";
  const std::vector<std::string> weak = warningsOf(contact, pressCsv(12.0, 9.0, 9.0));
  LONGS_EQUAL(2, weak.size());
  CHECK(contains(weak[0],
                 "task_file_test.yaml: contact.snap_force: the demonstration's largest force is 12 N "
                 "(sample 10, t = 0.5 s), below the contact's snap force 15 N"));
  CHECK(contains(weak[1],
                 "task_file_test.yaml: contact.holding_force: the demonstration holds with 9 N (the "
                 "median |f| of its last 0.25 s), no stronger than the contact's own holding force 11 N"));
  // Gives way (14.5 N, then 11.5 N deeper in: below the data sheet's 15 N, as a filtered
  // wrist signal shows a snap) but holds with 11 N, the contact's own: the hold is named.
  const std::vector<std::string> soft = warningsOf(contact, pressCsv(14.5, 11.5, 11.0));
  LONGS_EQUAL(1, soft.size());
  CHECK(contains(soft[0], "contact.holding_force: the demonstration holds with 11 N"));
  CHECK(warningsOf(contact, pressCsv(14.5, 11.5, 14.0)).empty());
  CHECK(warningsOf(contact, pressCsv(15.0, 15.0, 15.0)).empty());  // reaching the snap force is enough
  // 14.5 N and no give (13.5 N stays above the midpoint), or a fall while lifting off: no snap.
  LONGS_EQUAL(1, warningsOf(contact, pressCsv(14.5, 13.5, 14.0)).size());
  const std::vector<std::string> lift = warningsOf(contact, pressCsv(14.5, 0.0, 12.0, true));
  LONGS_EQUAL(1, lift.size());
  CHECK(contains(lift[0], "contact.snap_force: the demonstration's largest force is 14.5 N"));
  // A longer hold_s reaches back into the dip: the median of samples 10-20 is still the hold.
  CHECK(warningsOf(kOpen + "contact: {holding_force: 11, hold_s: 0.5}\n", pressCsv(16.0, 9.0, 11.5)).empty());
  CHECK(warningsOf(kOpen, pressCsv(12.0, 9.0, 9.0)).empty());  // no contact given: nothing expected
}

TEST(TaskFile, EveryErrorNamesTheFileLineKeyAndWhatIsAllowed) {
  CHECK(contains(errorOf("closed: false\n"), "task_file_test.yaml:1: demonstration: missing (required)"));
  CHECK(contains(errorOf(kOpen + "speed: 3\n"), "task_file_test.yaml:2: speed: unknown key"));
  CHECK(contains(errorOf(kOpen + "motion:\n  v_max: 1\n"), ":3: motion.v_max: unknown key"));
  CHECK(contains(errorOf(kOpen + "motion: {v_th: abc}\n"),
                 ":2: motion.v_th: found 'abc', allowed: a finite number"));
  CHECK(contains(errorOf(kOpen + "motion: {v_th: .nan}\n"),
                 "motion.v_th: found '.nan', allowed: a finite number"));
  CHECK(contains(errorOf(kOpen + "motion: {v_th: -1}\n"),
                 ":2: motion.v_th: found '-1', allowed: must be finite and > 0"));
  CHECK(contains(errorOf(kOpen + "motion: {v_dir: [1, 2]}\n"),
                 "motion.v_dir: found a list of 2, allowed: one number or a list of 3"));
  CHECK(contains(errorOf(kOpen + "impedance:\n  k_bar: [1, 1, 1, 1, 1, 0]\n"),
                 ":3: impedance.k_bar: found a list of 6, allowed: must be finite and > 0"));
  CHECK(contains(errorOf(kOpen + "tank: {psi_low: 20, psi_high: 10}\n"),
                 "tank.psi_high: found '10', allowed: must be finite and > psi_low"));
  CHECK(contains(errorOf(kOpen + "tank: {psi_low: 10, psi_high: 60, psi_resume: 10}\n"),
                 "tank.psi_resume: found '10', allowed: must be in (psi_low, psi_high]"));
  CHECK(contains(errorOf(kOpen + "tank: {port: joint}\n"),
                 ":2: tank.port: found 'joint', allowed: physical or error"));
  CHECK(contains(errorOf(kOpen + "arbitrator: {g_minus: 0.7}\n"),
                 "arbitrator.g_minus: found '0.7', allowed: must be in (0, 0.5]"));
  CHECK(contains(errorOf(kOpen + "reference: {pull_gain: -2}\n"), "reference.pull_gain: found '-2'"));
  CHECK(contains(errorOf(kOpen + "dt: 0\n"), ":2: dt: found '0', allowed: must be in (0, 0.1] s"));
  CHECK(contains(errorOf(kOpen + "capacity: 2.5\n"),
                 ":2: capacity: found 2.500000, allowed: a whole number in [2, 65536]"));
  CHECK(contains(errorOf(kOpen + "capacity: 5\n"),
                 "capacity: the demonstration has 20 samples, more than the capacity 5 (set resample: true"));
  CHECK(contains(errorOf(kOpen + "closed: maybe\n"), ":2: closed: found 'maybe', allowed: true or false"));
  CHECK(contains(errorOf(kOpen + "closure_tolerance: 0\n"), "closure_tolerance: allowed: > 0 (m)"));
  CHECK(contains(errorOf(kOpen + "contact: {snap_force: -1}\n"),
                 ":2: contact.snap_force: allowed: >= 0 (N; 0: none)"));
  CHECK(contains(errorOf(kOpen + "contact: {hold_s: 0}\n"), ":2: contact.hold_s: allowed: > 0 (s)"));
  CHECK(contains(errorOf(kOpen + "contact: {snap_force: 10, holding_force: 11}\n"),
                 ":2: contact.holding_force: allowed: >= 0 and below snap_force (N)"));
  CHECK(contains(errorOf(kOpen + "contact:\n  hold: 1\n"), ":3: contact.hold: unknown key"));
  CHECK(contains(errorOf(kClosed, demonstrationCsv(50, true, 0.01)),
                 "closed: the demonstration does not close: its last point is 0.010000 m from its first"));
  CHECK(contains(
      errorOf(kClosed + "placement: {start: [0, 0, 0], goal: [1, 0, 0]}\n", demonstrationCsv(50, true)),
      "placement.start: a closed task has no start and goal"));
  CHECK(contains(errorOf(kClosed + "placement: {scale: 0}\n", demonstrationCsv(50, true)),
                 "placement.scale: found 0.000000, allowed: > 0"));
  CHECK(contains(errorOf(kOpen + "placement: {scale: 2}\n"),
                 "placement.scale: an open task is placed by start and goal"));
  CHECK(contains(errorOf(kOpen + "placement: {start: [0, 0, 0]}\n"),
                 "placement.start: start and goal come together"));
  CHECK(contains(errorOf(kOpen + "placement: {start: [1, 1, 1], goal: [1, 1, 1]}\n"),
                 "placement.goal: start equals goal"));
  CHECK(contains(errorOf(kOpen, demonstrationCsv(50, true)),
                 "closed: the demonstration ends where it starts: make it a closed task"));
  CHECK(contains(errorOf(kOpen + "obstacles: 3\n"), ":2: obstacles: found '3', allowed: a list"));
  CHECK(contains(errorOf(kOpen + "obstacles:\n  - {center: [0, 0, 0], radius: -1}\n"),
                 ":3: obstacles[0].radius: found -1.000000, allowed: >= 0 (m)"));
  CHECK(
      contains(errorOf(kOpen + "obstacles:\n  - {radius: 1}\n"), "obstacles[0].center: missing (required)"));
  CHECK(contains(errorOf(kOpen + "obstacles:\n  - {center: 0, colour: red}\n"),
                 "obstacles[0].colour: unknown key"));
  std::string many = kOpen + "obstacles:\n";
  for (int i = 0; i <= kMaxObstacles; ++i) many += "  - {center: [0, 0, 0], radius: 0.1}\n";
  CHECK(contains(errorOf(many), "obstacles: found 5 obstacles, allowed: at most 4"));
  CHECK(contains(errorOf(kOpen + "motion: [1, 2]\n"), ":2: expected a mapping, found a list of 2"));
  CHECK(contains(errorOf(kOpen + "motion: {v_th: [1\n"), "task_file_test.yaml:3: not valid YAML"));
  CHECK(contains(errorOf("- 1\n- 2\n"), ":1: expected a mapping of task keys"));
  CHECK(contains(errorOf("demonstration: nowhere.csv\n"), "nowhere.csv: cannot open the demonstration file"));
  CHECK(contains(errorOf(kOpen, "t,x\n0,1\n"), "task_file_test.csv:1: missing column 'y'"));
  CHECK(contains(errorOf("lasa: {shape: Line, demonstrations: [9]}\n"),
                 ":1: lasa.demonstrations: found '9', allowed: numbers 1 to 7"));
  CHECK(contains(errorOf("lasa: {shape: Line, demonstrations: 1}\n"),
                 "lasa.demonstrations: found '1', allowed: a list"));
  CHECK(contains(errorOf("lasa: {demonstrations: [1]}\n"), "lasa.shape: missing (required)"));
  CHECK(contains(errorOf(kOpen + "lasa: {shape: Line, demonstrations: [1]}\n"),
                 ":1: demonstration: a task has a demonstration file or lasa, not both"));
  CHECK(contains(errorOf("lasa: {shape: Nothing, demonstrations: [1]}\n"),
                 "Nothing.mat: cannot open as a MATLAB file"));
  try {
    codegen::readTaskFile("no/such/task.yaml");
    FAIL("expected an error");
  } catch (const codegen::TaskFileError& e) {
    CHECK(contains(e.what(), "no/such/task.yaml: cannot open the task file"));
  }
}

// One table per parameter struct (the core's visit functions).
namespace {

// "section.key" of every entry of the parameter tables, in their order.
std::vector<std::string> tableKeys() {
  std::vector<std::string> keys;
  codegen::TaskParams p;
  visitTaskKeys(p, [&keys](const char* section, const char* key, auto&) {
    keys.push_back(std::string(section) + "." + key);
  });
  return keys;
}

// A valid value other than the default, as YAML and as the numbers the emitter must write.
struct Changed {
  std::string yaml;
  std::vector<double> numbers;  // empty: a word ("true", "kError") in `word`
  std::string word;
};
std::string exact(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
double other(double v) { return v > 0.0 ? 0.75 * v : 0.25; }
Changed changed(double v) { return {exact(other(v)), {other(v)}, ""}; }
Changed changed(int v) { return {std::to_string(v + 3), {static_cast<double>(v + 3)}, ""}; }
Changed changed(bool v) { return {v ? "false" : "true", {}, v ? "false" : "true"}; }
Changed changed(TankPort v) {
  return v == TankPort::kPhysical ? Changed{"error", {}, "tandem::TankPort::kError"}
                                  : Changed{"physical", {}, "tandem::TankPort::kPhysical"};
}
template <int K>
Changed changed(const Eigen::Matrix<double, K, 1>& v) {
  Changed c{"[", {}, ""};
  for (int i = 0; i < K; ++i) {
    c.numbers.push_back(other(v[i]));
    c.yaml += (i ? ", " : "") + exact(other(v[i]));
  }
  c.yaml += "]";
  return c;
}

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace

// Each key of the tables, set alone in a task file to a value that is not its default, is
// read and emitted: the generated header differs from the default task's in that one line,
// and the line carries the value written (parsed back, exactly). The banner's input hash aside.
TEST(TaskFile, EveryTableKeyIsReadAndEmitted) {
  Files f;
  std::ofstream(f.demo) << demonstrationCsv(20, false);
  std::ofstream(f.task) << kOpen;
  const std::vector<std::string> base = linesOf(codegen::emitTask(codegen::readTaskFile(f.task), "t").header);
  const codegen::TaskParams defaults;
  int keys = 0;
  visitTaskKeys(defaults, [&](const char* section, const char* key, const auto& value) {
    const Changed c = changed(value);
    std::ofstream(f.task) << kOpen << section << ": {" << key << ": " << c.yaml << "}\n";
    const std::vector<std::string> lines =
        linesOf(codegen::emitTask(codegen::readTaskFile(f.task), "t").header);
    LONGS_EQUAL(base.size(), lines.size());
    int differing = 0;
    for (size_t i = 0; i < lines.size(); ++i) {
      if (lines[i] == base[i] || lines[i].rfind("//", 0) == 0) continue;  // (the banner: input SHA-256)
      ++differing;
      const std::string head = std::string("  p.") + section + "." + key + " ";
      CHECK(contains(lines[i], head));
      const std::string rhs = lines[i].substr(lines[i].find_first_of("=<") + 2);
      if (c.numbers.empty()) {
        STRCMP_EQUAL((c.word + ";").c_str(), rhs.c_str());
      } else {
        const char* at = rhs.c_str();
        for (double expected : c.numbers) {
          char* end = nullptr;
          DOUBLES_EQUAL(expected, std::strtod(at, &end), 0.0);
          CHECK(end != at);
          at = end + (*end == ',' ? 1 : 0);
        }
        STRCMP_EQUAL(";", at);
      }
    }
    LONGS_EQUAL(1, differing);
    ++keys;
  });
  LONGS_EQUAL(static_cast<long>(tableKeys().size()), keys);
  CHECK(keys >= 30);
}

// model/README.md's task-key table documents every key of the parameter tables, and no key
// of a parameter section that the tables do not have.
TEST(TaskFile, TheReadmeDocumentsEveryTableKey) {
  const std::string path = std::string(TANDEM_SOURCE_DIR) + "/model/README.md";
  std::ifstream in(path);
  CHECK_TEXT(in.good(), path.c_str());
  std::set<std::string> documented;
  bool in_table = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("## ", 0) == 0) in_table = line == "## Task files (YAML)";
    if (!in_table || line.rfind("| `", 0) != 0) continue;
    const std::string cell = line.substr(1, line.find('|', 1) - 1);  // the first column
    for (size_t open = cell.find('`'); open != std::string::npos; open = cell.find('`', open)) {
      const size_t close = cell.find('`', open + 1);
      documented.insert(cell.substr(open + 1, close - open - 1));
      open = close + 1;
    }
  }
  const std::vector<std::string> keys = tableKeys();
  const std::set<std::string> table(keys.begin(), keys.end());
  std::set<std::string> sections;
  for (const std::string& key : keys) sections.insert(key.substr(0, key.find('.')));
  for (const std::string& key : keys)
    CHECK_TEXT(documented.count(key) == 1, ("undocumented: " + key).c_str());
  for (const std::string& key : documented) {
    if (sections.count(key.substr(0, key.find('.'))) == 1)
      CHECK_TEXT(table.count(key) == 1, ("documented but not in a table: " + key).c_str());
  }
  CHECK(documented.count("dt") == 1 && documented.count("demonstration") == 1);
}
