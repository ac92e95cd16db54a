#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "support/fixtures.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;

namespace {

const char* const kHeader = "t,x,y,z,qw,qx,qy,qz,fx,fy,fz,tx,ty,tz\n";

std::string writeTemp(const std::string& text) {
  static int n = 0;
  const std::string path = "demonstration_csv_test_" + std::to_string(n++) + ".csv";
  std::ofstream(path) << text;
  return path;
}

// Returns the error message of reading `text`, or "" if it loads.
std::string errorOf(const std::string& text) {
  const std::string path = writeTemp(text);
  std::string message;
  try {
    codegen::readDemonstrationCsv(path);
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  std::remove(path.c_str());
  return message;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST_GROUP(DemonstrationCsv){};

TEST(DemonstrationCsv, ReadsAndDifferentiates) {
  // x = t^2 at t = 0..4: the +-2-sample chord is exact in the middle (slope 4 at t = 2).
  const std::string path = writeTemp(std::string("# comment\n") + kHeader +
                                     "0,0,0,0,1,0,0,0,0,0,0,0,0,0\n\n"
                                     "1,1,0,0,1,0,0,0,0,0,-1,0,0,0\n"
                                     "2,4,0,0,1,0,0,0,0,0,-2,0,0,0\n"
                                     "3,9,0,0,1,0,0,0,0,0,-2,0,0,0\n"
                                     "4,16,0,0,1,0,0,0,0,0,-2,0,0,0\n");
  codegen::DemonstrationLimits wide;  // x reaches 16 m
  wide.position_m = 20.0;
  codegen::DemonstrationRecording r = codegen::readDemonstrationCsv(path, wide);
  std::remove(path.c_str());
  LONGS_EQUAL(5, r.time.size());
  CHECK_FALSE(r.has_velocities);
  codegen::differentiate(r, false);
  const double expected[5] = {4.0 / 2, 9.0 / 3, 16.0 / 4, 15.0 / 3, 12.0 / 2};  // one-sided near the ends
  for (int i = 0; i < 5; ++i) DOUBLES_EQUAL(expected[i], r.velocity[i][0], 1e-15);
  codegen::differentiate(r, false, 1);  // plain central differences
  DOUBLES_EQUAL(4.0, r.velocity[2][0], 1e-15);
  DOUBLES_EQUAL(1.0, r.velocity[0][0], 1e-15);
  DOUBLES_EQUAL(-2.0, r.wrench[2][2], 0.0);
}

TEST(DemonstrationCsv, AcceptsEulerAngles) {
  const std::string path = writeTemp(
      "t,x,y,z,roll,pitch,yaw,fx,fy,fz,tx,ty,tz\n"
      "0,0,0,0,0,0,0,0,0,0,0,0,0\n"
      "1,1,0,0,0,0,0.5,0,0,0,0,0,0\n");
  const codegen::DemonstrationRecording r = codegen::readDemonstrationCsv(path);
  std::remove(path.c_str());
  DOUBLES_EQUAL(std::cos(0.25), r.orientation[1][0], 1e-15);
  DOUBLES_EQUAL(std::sin(0.25), r.orientation[1][3], 1e-15);
  CHECK(contains(errorOf("t,x,y,z,qw,qx,qy,qz,roll,pitch,yaw,fx,fy,fz,tx,ty,tz\n"),
                 "give qw qx qy qz or roll pitch yaw, not both"));
  CHECK(contains(errorOf("t,x,y,z,roll,pitch,fx,fy,fz,tx,ty,tz\n"), "missing column 'yaw'"));
}

TEST(DemonstrationCsv, ReadsVelocityColumnsInAnyOrder) {
  const std::string path = writeTemp(
      "vx,vy,vz,wx,wy,wz,t,x,y,z,qw,qx,qy,qz,fx,fy,fz,tx,ty,tz\n"
      "0.5,0,0,0,0,0.1,0,0,0,0,1,0,0,0,0,0,0,0,0,0\n"
      "0.5,0,0,0,0,0.1,1,0.5,0,0,0.9999995,0,0,0.001,0,0,0,0,0,0\n");
  const codegen::DemonstrationRecording r = codegen::readDemonstrationCsv(path);
  std::remove(path.c_str());
  CHECK(r.has_velocities);
  DOUBLES_EQUAL(0.5, r.velocity[1][0], 0.0);
  DOUBLES_EQUAL(0.1, r.angular_velocity[0][2], 0.0);
  const auto& q = r.orientation[1];
  DOUBLES_EQUAL(1.0, q[0] * q[0] + q[3] * q[3], 1e-15);  // normalized on load
}

TEST(DemonstrationCsv, ErrorsNameTheFileLineAndField) {
  const std::string row = "0,0,0,0,1,0,0,0,0,0,0,0,0,0\n";
  CHECK(contains(errorOf("t,x,y,z\n"), ":1: missing column 'fx'"));
  CHECK(contains(errorOf("t,x,y,z,fx,fy,fz,tx,ty,tz\n"), ":1: missing column 'qw'"));
  CHECK(contains(errorOf(std::string("t,x,y,z,qw,qx,qy,qz,fx,fy,fz,tx,ty,tz,extra\n")),
                 "unknown column 'extra'"));
  CHECK(contains(errorOf(std::string("t,t,x,y,z,qw,qx,qy,qz,fx,fy,fz,tx,ty,tz\n")), "duplicate column 't'"));
  CHECK(contains(errorOf(std::string("t,x,y,z,qw,qx,qy,qz,fx,fy,fz,tx,ty,tz,vx\n")), "must all be present"));
  CHECK(contains(errorOf(kHeader + row + "1,0,0\n"), ":3: expected 14 cells, found 3"));
  CHECK(contains(errorOf(kHeader + row + "1,abc,0,0,1,0,0,0,0,0,0,0,0,0\n"),
                 ":3: column 'x': not a number: 'abc'"));
  CHECK(contains(errorOf(kHeader + row + "1,,0,0,1,0,0,0,0,0,0,0,0,0\n"), "column 'x': not a number"));
  CHECK(contains(errorOf(kHeader + row + "1,nan,0,0,1,0,0,0,0,0,0,0,0,0\n"), "column 'x': not finite"));
  CHECK(contains(errorOf(kHeader + row + "0,0,0,0,1,0,0,0,0,0,0,0,0,0\n"),
                 ":3: column 't': time must increase"));
  CHECK(contains(errorOf(kHeader + row + "1,0,0,0,0.5,0,0,0,0,0,0,0,0,0\n"),
                 ":3: orientation qw qx qy qz is not a unit"));
  CHECK(contains(errorOf(kHeader + row), "at least 2 samples"));
  CHECK(contains(errorOf("# only a comment\n"), "no header line"));
  CHECK(contains(errorOf(kHeader + row + "1,0,0,0,1,0,0,0,0,0,0,0,0,\n"), "column 'tz': not a number"));
  try {
    codegen::readDemonstrationCsv("does/not/exist.csv");
    FAIL("expected an error");
  } catch (const std::runtime_error& e) {
    CHECK(contains(e.what(), "does/not/exist.csv: cannot open"));
  }
}

// Finite but absurd samples (a cell at 1e308 m, speeds and wrenches the
// arm cannot have) are errors naming the line and the columns, against the limits given.
TEST(DemonstrationCsv, RejectsSamplesBeyondTheLimits) {
  const std::string row = "0,0,0,0,1,0,0,0,0,0,0,0,0,0\n";
  CHECK(contains(errorOf(kHeader + row + "1,1e308,0,0,1,0,0,0,0,0,0,0,0,0\n"),
                 ":3: column 'x': outside the workspace: |coordinate| 1e+308 m, allowed: at most 2 m "
                 "(limits.position_m)"));
  CHECK(contains(errorOf(kHeader + row + "1,0,0,-2.5,1,0,0,0,0,0,0,0,0,0\n"), ":3: column 'z': outside"));
  CHECK(errorOf(kHeader + row + "1,2,-2,2,1,0,0,0,0,0,0,0,0,0\n").empty());     // on the bound: accepted
  CHECK(errorOf(kHeader + row + "1,0,0,0,1,0,0,0,120,0,-90,0,0,0\n").empty());  // |f| = 150: on the bound
  CHECK(contains(errorOf(kHeader + row + "1,0,0,0,1,0,0,0,120,0,-91,0,0,0\n"),
                 ":3: columns 'fx fy fz': force 150.602 N, allowed: at most 150 N (limits.force_N)"));
  CHECK(contains(errorOf(kHeader + row + "1,0,0,0,1,0,0,0,0,0,0,30,0,41\n"),
                 ":3: columns 'tx ty tz': torque 50.8035 Nm, allowed: at most 40 Nm (limits.torque_Nm)"));
  const std::string header = "t,x,y,z,qw,qx,qy,qz,fx,fy,fz,tx,ty,tz,vx,vy,vz,wx,wy,wz\n";
  const std::string still = "0,0,0,0,1,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n";
  CHECK(contains(errorOf(header + still + "1,0,0,0,1,0,0,0,0,0,0,0,0,0,0,3,4,0,0,0\n"),
                 ":3: columns 'vx vy vz': speed 5 m/s, allowed: at most 3 m/s (limits.speed_m_s)"));
  CHECK(contains(errorOf(header + still + "1,0,0,0,1,0,0,0,0,0,0,0,0,0,0,0,0,0,0,-2.6\n"),
                 ":3: columns 'wx wy wz': angular speed 2.6 rad/s, allowed: at most 2.5 rad/s"));
  // A task's own limits.
  codegen::DemonstrationLimits tight;
  tight.position_m = 0.1;
  std::istringstream near(kHeader + row + "1,0.2,0,0,1,0,0,0,0,0,0,0,0,0\n");
  try {
    codegen::readDemonstrationCsv(near, "near.csv", tight);
    FAIL("expected an error");
  } catch (const std::runtime_error& e) {
    CHECK(contains(
        e.what(),
        "near.csv:3: column 'x': outside the workspace: |coordinate| 0.2 m, allowed: at most 0.1 m"));
  }
  tight.position_m = NAN;
  std::istringstream any(kHeader + row + row);
  try {
    codegen::readDemonstrationCsv(any, "any.csv", tight);
    FAIL("expected an error");
  } catch (const std::runtime_error& e) {
    CHECK(contains(e.what(), "any.csv: limits.position_m: allowed: finite and > 0"));
  }
}

// The tables built at run time keep the same limits, on differentiated velocities too: two
// samples 1 m apart 0.1 s apart move at 10 m/s (the chord's slope).
TEST(DemonstrationCsv, TablesRejectSamplesBeyondTheLimits) {
  codegen::DemonstrationRecording r;
  r.time = {0, 0.1};
  r.position = {{0, 0, 0}, {1, 0, 0}};
  r.orientation = {{1, 0, 0, 0}, {1, 0, 0, 0}};
  r.wrench = {{0, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 0}};
  auto errorOfTables = [](const codegen::DemonstrationRecording& rec, const codegen::DemonstrationLimits& l) {
    try {
      const codegen::TaskTables tables(rec, false, l);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(contains(errorOfTables(r, {}),
                 "sample 0 (t = 0 s): velocity: speed 10 m/s, allowed: at most 3 m/s (limits.speed_m_s)"));
  codegen::DemonstrationLimits fast;
  fast.speed_m_s = 10.0;
  CHECK(errorOfTables(r, fast).empty());
  r.has_velocities = true;  // given, not differentiated
  r.velocity = {{0, 0, 0}, {0, 0, 0}};
  r.angular_velocity = {{0, 0, 0}, {0, 0, 2.6}};
  CHECK(contains(errorOfTables(r, fast), "sample 1 (t = 0.1 s): angular velocity: angular speed 2.6 rad/s"));
  r.angular_velocity[1] = {0, 0, 0};
  r.position[1] = {0.1, 0, 1e308};
  CHECK(contains(errorOfTables(r, fast), "sample 1 (t = 0.1 s): position z: outside the workspace"));
  r.position[1] = {0.1, 0, 0};
  r.wrench[0] = {0, 0, 0, 0, NAN, 0};
  CHECK(contains(errorOfTables(r, fast), "sample 0 (t = 0 s): wrench: torque nan Nm"));
  r.wrench[0] = {0, 0, 0, 0, 0, 0};
  CHECK(errorOfTables(r, fast).empty());
  r.wrench.pop_back();
  CHECK(contains(errorOfTables(r, fast), "the recording's columns differ in length from its 2 times"));
}

TEST(DemonstrationCsv, ClosedDemonstrationsMustClose) {
  codegen::DemonstrationRecording r;
  r.time = {0, 1, 2};
  r.position = {{0, 0, 0}, {1, 0, 0}, {0.5, 0, 0}};
  r.orientation = {{1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}};
  r.wrench = {{0, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 0}};
  try {
    codegen::TaskTables tables(r, true);
    FAIL("expected an error");
  } catch (const std::invalid_argument& e) {
    CHECK(contains(e.what(), "does not close"));
  }
  const codegen::TaskTables open(r, false);
  CHECK(isValid(open.demonstration()));
}

TEST(DemonstrationCsv, TablesAreValidatedByTheCore) {
  auto line = test::lineDemonstration();
  Demonstration d = line->demonstration();
  CHECK(isValid(d));
  CHECK(demonstrationError(d) == nullptr);
  Demonstration missing = d;
  missing.wrench = nullptr;
  STRCMP_EQUAL("a table is missing", demonstrationError(missing));
  CHECK_FALSE(isValid(missing));
  std::vector<std::array<double, 4>> q(d.count, {2.0, 0, 0, 0});  // not unit
  Demonstration not_unit = d;
  not_unit.orientation = reinterpret_cast<const double(*)[4]>(q.data());
  STRCMP_EQUAL("an orientation is not a unit quaternion", demonstrationError(not_unit));
  std::vector<std::array<double, 3>> p(d.count, {NAN, 0, 0});
  Demonstration nan = d;
  nan.velocity = reinterpret_cast<const double(*)[3]>(p.data());
  STRCMP_EQUAL("a table entry is not finite", demonstrationError(nan));
  Demonstration empty = d;
  empty.count = 0;
  STRCMP_EQUAL("no samples", demonstrationError(empty));
  Demonstration miscounted = d;
  miscounted.tree.count = d.count - 1;
  STRCMP_EQUAL("the kd-tree's point count is not the sample count", demonstrationError(miscounted));
  std::vector<std::int32_t> index(d.count, d.count);  // out of range
  Demonstration bad_tree = d;
  bad_tree.tree.index = index.data();
  STRCMP_EQUAL("kd-tree: an index is out of range", demonstrationError(bad_tree));
  std::vector<std::int32_t> shifted(d.tree.index,
                                    d.tree.index + d.count);  // a permutation, but not the tree's
  std::rotate(shifted.begin(), shifted.begin() + 1, shifted.end());
  bad_tree.tree.index = shifted.data();
  STRCMP_EQUAL("kd-tree: a point is not its sample's position", demonstrationError(bad_tree));
}
