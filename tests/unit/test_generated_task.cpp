#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "support/fixtures.hpp"
#include "tandem/codegen/emit_task.hpp"
#include "tandem/codegen/task_file.hpp"
#include "tandem/tasks/button_press_task.hpp"
#include "tandem/tasks/lasa_leaf_2_task.hpp"
#include "tandem/tasks/leaf_polish_task.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;

namespace {

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

template <int W>
void equalRows(const double (*a)[W], const double (*b)[W], int n) {
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < W; ++k) CHECK(a[i][k] == b[i][k]);  // bit for bit
  }
}

void equalDemonstrations(const Demonstration& generated, const Demonstration& memory) {
  LONGS_EQUAL(memory.count, generated.count);
  CHECK(memory.closed == generated.closed);
  equalRows<3>(memory.position, generated.position, memory.count);
  equalRows<3>(memory.velocity, generated.velocity, memory.count);
  equalRows<4>(memory.orientation, generated.orientation, memory.count);
  equalRows<3>(memory.angular_velocity, generated.angular_velocity, memory.count);
  equalRows<6>(memory.wrench, generated.wrench, memory.count);
  equalRows<3>(memory.tree.point, generated.tree.point, memory.count);
  LONGS_EQUAL(memory.tree.node_count, generated.tree.node_count);
  for (int i = 0; i < memory.count; ++i) LONGS_EQUAL(memory.tree.index[i], generated.tree.index[i]);
  for (int i = 0; i < memory.tree.node_count; ++i) {
    const KdNode& a = memory.tree.node[i];
    const KdNode& b = generated.tree.node[i];
    LONGS_EQUAL(a.lo, b.lo);
    LONGS_EQUAL(a.hi, b.hi);
    LONGS_EQUAL(a.right, b.right);
    LONGS_EQUAL(a.axis, b.axis);
    CHECK(a.low == b.low && a.high == b.high);
    for (int c = 0; c < 6; ++c) CHECK(a.box[c] == b.box[c]);
  }
  for (int c = 0; c < 6; ++c) CHECK(memory.tree.bounds[c] == generated.tree.bounds[c]);
  CHECK(isValid(generated));
}

// Independent oracles for generated tables. The CSV (fixed columns t,x,y,z,qw,qx,qy,qz,
// fx..tz, no velocities) parsed here by hand: positions, orientations and wrenches as
// written; velocities in the interior the chord over +-2 samples, angular velocities its
// rotation (Eigen's AngleAxis) over the same chord; and the kd-tree against a brute-force
// scan of the generated positions.
void checkAgainstTheCsv(const std::string& csv, const Demonstration& d) {
  std::ifstream in(csv);
  std::string line;
  std::vector<std::array<double, 14>> rows;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      STRCMP_EQUAL("t,x,y,z,qw,qx,qy,qz,fx,fy,fz,tx,ty,tz", line.c_str());
      header = true;
      continue;
    }
    std::array<double, 14> r{};
    std::stringstream cells(line);
    std::string cell;
    for (double& v : r) {
      std::getline(cells, cell, ',');
      v = std::stod(cell);
    }
    rows.push_back(r);
  }
  LONGS_EQUAL(static_cast<long>(rows.size()), d.count);
  double worst_p = 0.0, worst_q = 0.0, worst_w = 0.0, worst_v = 0.0, worst_omega = 0.0;
  auto quat = [&](int i) {
    const auto& r = rows[i];
    return Quat(r[4], r[5], r[6], r[7]).normalized();
  };
  for (int i = 0; i < d.count; ++i) {
    const auto& r = rows[i];
    for (int c = 0; c < 3; ++c) worst_p = std::max(worst_p, std::fabs(d.position[i][c] - r[1 + c]));
    const Quat q = quat(i);
    const double same = std::fabs(q.w() * d.orientation[i][0] + q.x() * d.orientation[i][1] +
                                  q.y() * d.orientation[i][2] + q.z() * d.orientation[i][3]);
    worst_q = std::max(worst_q, 1.0 - same);
    for (int c = 0; c < 6; ++c) worst_w = std::max(worst_w, std::fabs(d.wrench[i][c] - r[8 + c]));
    if (i >= 2 && i + 2 < d.count) {
      const double dt = rows[i + 2][0] - rows[i - 2][0];
      for (int c = 0; c < 3; ++c) {
        worst_v =
            std::max(worst_v, std::fabs(d.velocity[i][c] - (rows[i + 2][1 + c] - rows[i - 2][1 + c]) / dt));
      }
      const Eigen::AngleAxisd turn(quat(i + 2) * quat(i - 2).conjugate());  // angle in [0, pi]
      const Vec3 got(d.angular_velocity[i][0], d.angular_velocity[i][1], d.angular_velocity[i][2]);
      worst_omega = std::max(worst_omega, (got - turn.angle() / dt * turn.axis()).norm());
    }
  }
  CHECK(worst_p == 0.0);  // the digits as written
  CHECK(worst_q < 1e-15);
  CHECK(worst_w == 0.0);
  CHECK(worst_v < 1e-12);
  CHECK(worst_omega < 1e-9);
  CHECK(kdCheck(d.tree) == nullptr);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  for (int k = 0; k < 1000; ++k) {
    const int near = static_cast<int>(rng() % static_cast<unsigned>(d.count));
    const double q[3] = {d.position[near][0] + u(rng), d.position[near][1] + u(rng),
                         d.position[near][2] + u(rng)};
    double best = 1e300;
    int best_index = -1;
    for (int i = 0; i < d.count; ++i) {
      const double dx = d.position[i][0] - q[0], dy = d.position[i][1] - q[1], dz = d.position[i][2] - q[2];
      const double d2 = dx * dx + dy * dy + dz * dz;
      if (d2 < best) {
        best = d2;
        best_index = i;
      }
    }
    LONGS_EQUAL(best_index, kdNearest(d.tree, q).index);
  }
}

void checkTask(const std::string& name, const Demonstration& generated, const Placement& placement) {
  const codegen::TaskDescription task =
      codegen::readTaskFile(test::sourcePath("model/tasks/" + name + "/task.yaml"));
  const codegen::TaskTables memory(task.recording, task.closed);
  equalDemonstrations(generated, memory.demonstration());
  const Placement expected = codegen::taskPlacement(task);
  CHECK(expected.scale == placement.scale);
  CHECK(expected.rotation == placement.rotation);
  CHECK(expected.world_origin == placement.world_origin);
  CHECK(expected.demo_origin == placement.demo_origin);
  // Rerunning the generator changes no byte of what the build generated.
  const codegen::EmittedTask again = codegen::emitTask(task, name);
  const std::string dir = std::string(TANDEM_GENERATED_DIR) + "/" + name + "/tandem/tasks/" + name + "_task";
  CHECK(again.header == readText(dir + ".hpp"));
  CHECK(again.source == readText(dir + ".cpp"));
  CHECK(again.header.find(again.input_sha256) != std::string::npos);
}

}  // namespace

// yaml-cpp 0.7 keeps some node memory beyond the call (reference cycles between nodes that
// lookups create); CppUTest's per-test leak check would report it as the test's.
TEST_GROUP(GeneratedTask){};

TEST(GeneratedTask, ButtonPressTablesEqualTheInMemoryOnes) {
  checkTask("button_press", tasks::button_press::demonstration, tasks::button_press::placement());
  checkAgainstTheCsv(test::sourcePath("model/tasks/button_press/demonstration.csv"),
                     tasks::button_press::demonstration);
  // The placement puts the first sample on the task's start and the last on its goal (by
  // hand from task.yaml: scale 1, the demonstration's own start and goal).
  const Placement p = tasks::button_press::placement();
  const Demonstration& d = tasks::button_press::demonstration;
  CHECK((p.toWorld(samplePosition(d, 0)) - Vec3(0.40, -0.20, 0.32)).norm() < 1e-12);
  const int last = d.count - 1;
  CHECK((p.toWorld(samplePosition(d, last)) - Vec3(0.60, 0.20, 0.10)).norm() < 1e-12);
  LONGS_EQUAL(0, tasks::button_press::kObstacles);
}

TEST(GeneratedTask, LeafPolishTablesEqualTheInMemoryOnes) {
  checkTask("leaf_polish", tasks::leaf_polish::demonstration, tasks::leaf_polish::placement());
  checkAgainstTheCsv(test::sourcePath("model/tasks/leaf_polish/demonstration.csv"),
                     tasks::leaf_polish::demonstration);
  Obstacle o[tasks::leaf_polish::kObstacles];
  tasks::leaf_polish::obstacles(o);
  DOUBLES_EQUAL(0.03, o[0].radius, 0.0);
  CHECK_FALSE(o[0].active);
}

TEST(GeneratedTask, LasaTablesEqualTheInMemoryOnes) {
  checkTask("lasa_leaf_2", tasks::lasa_leaf_2::demonstration, tasks::lasa_leaf_2::placement());
  LONGS_EQUAL(1000, tasks::lasa_leaf_2::kSamples);
}

TEST(GeneratedTask, ParametersAreTheTaskFilesAndValid) {
  ControllerParams<7> p;
  tasks::leaf_polish::applyParams(p);
  DOUBLES_EQUAL(0.2, p.motion.v_th, 0.0);
  DOUBLES_EQUAL(60.0, p.tank.psi_high, 0.0);
  DOUBLES_EQUAL(0.05, p.motion.v_dir.z(), 0.0);
  DOUBLES_EQUAL(0.05, p.arbitrator.c2, 0.0);
  DOUBLES_EQUAL(0.3, p.reference.anchor_gain, 0.0);
  CHECK(validate(p).ok());
  const codegen::TaskDescription task =
      codegen::readTaskFile(test::sourcePath("model/tasks/leaf_polish/task.yaml"));
  ControllerParams<7> q;
  codegen::applyTaskParams(task.params, q);
  CHECK(q.impedance.k_max == p.impedance.k_max);
  CHECK(q.reference.limit_gain == p.reference.limit_gain);
  CHECK(q.arbitrator.g_minus == p.arbitrator.g_minus);
  // The generated task drives the controller: the gantry held on the placed first sample,
  // 200 ticks; the nearest sample is the first, the feed-forward its placed velocity
  // (eq 6 by hand: s R v_d), the commands finite and free of faults.
  const plants::Gantry<7> robot;
  ControllerState<7> s;
  const Placement placement = tasks::leaf_polish::placement();
  const Demonstration& d = tasks::leaf_polish::demonstration;
  ControllerModel<plants::Gantry<7>> model;
  CHECK(initialize(robot, p, d, placement, model, s).ok());
  Measurement<7> m;
  m.q.head<3>() = placement.toWorld(samplePosition(d, 0));
  Command<7> cmd;
  for (std::uint32_t k = 1; k <= 200; ++k) {
    m.counter = k;
    tick(model, s, m, cmd);
    CHECK(cmd.tau.allFinite());
    LONGS_EQUAL(0, cmd.status & (kStatusNumericalFault | kStatusSafeState | kStatusInputOutOfRange));
  }
  LONGS_EQUAL(0, s.motion.i_min);
  const Vec3 v_d(d.velocity[0][0], d.velocity[0][1], d.velocity[0][2]);
  CHECK((s.motion.v_ff - placement.scale * placement.rotation * v_d).norm() < 1e-12);
  CHECK(v_d.norm() > 1e-3);
}
