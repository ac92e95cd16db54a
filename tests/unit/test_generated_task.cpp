#include <fstream>
#include <iterator>
#include <string>

#include "button_press_task.hpp"
#include "lasa_leaf_2_task.hpp"
#include "leaf_polish_task.hpp"
#include "support/fixtures.hpp"
#include "tandem_codegen/emit_task.hpp"
#include "tandem_codegen/task_file.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;

namespace {

std::string readFile(const std::string& path) {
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

void checkTask(const std::string& name, const Demonstration& generated, const Placement& placement) {
  const codegen::TaskModel task =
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
  const std::string dir = std::string(TANDEM_GENERATED_DIR) + "/" + name + "/" + name + "_task";
  CHECK(again.header == readFile(dir + ".hpp"));
  CHECK(again.source == readFile(dir + ".cpp"));
  CHECK(again.header.find(again.input_sha256) != std::string::npos);
}

}  // namespace

// yaml-cpp 0.7 keeps some node memory beyond the call (reference cycles between nodes that
// lookups create); CppUTest's per-test leak check would report it as the test's.
TEST_GROUP(GeneratedTask){};

TEST(GeneratedTask, ButtonPressTablesEqualTheInMemoryOnes) {
  checkTask("button_press", tasks::button_press::demonstration, tasks::button_press::placement());
  LONGS_EQUAL(0, tasks::button_press::kObstacles);
}

TEST(GeneratedTask, LeafPolishTablesEqualTheInMemoryOnes) {
  checkTask("leaf_polish", tasks::leaf_polish::demonstration, tasks::leaf_polish::placement());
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
  const codegen::TaskModel task =
      codegen::readTaskFile(test::sourcePath("model/tasks/leaf_polish/task.yaml"));
  ControllerParams<7> q;
  codegen::applyTaskParams(task.params, q);
  CHECK(q.impedance.k_max == p.impedance.k_max);
  CHECK(q.reference.limit_gain == p.reference.limit_gain);
  CHECK(q.arbitrator.g_minus == p.arbitrator.g_minus);
  // The generated task drives the controller.
  const sim::GantryRobot<7> robot;
  ControllerState<7> s;
  CHECK(initialize(p, tasks::leaf_polish::demonstration, tasks::leaf_polish::placement(), s).ok());
}
