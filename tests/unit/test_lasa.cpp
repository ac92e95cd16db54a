// Reads the LASA dataset where it lies (../shared/data/lasa, or $TANDEM_LASA_DIR).
#include <cmath>
#include <stdexcept>
#include <string>

#include "support/fixtures.hpp"
#include "tandem/codegen/lasa.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;

namespace {

std::string lasaFile(const std::string& shape) {
  return codegen::lasaFolder(test::sourcePath("../shared/data/lasa")) + "/" + shape + ".mat";
}

}  // namespace

TEST_GROUP(Lasa){};

TEST(Lasa, ReadsTheOriginalFiles) {
  const auto demos = codegen::readLasa(lasaFile("Leaf_2"));
  LONGS_EQUAL(7, demos.size());
  for (const auto& d : demos) {
    LONGS_EQUAL(1000, d.pos.size());
    DOUBLES_EQUAL(0.0, d.pos.back()[0], 1e-9);  // every demonstration ends at the target
    DOUBLES_EQUAL(0.0, d.pos.back()[1], 1e-9);
    CHECK(d.t.back() > d.t.front());
    CHECK(std::hypot(d.pos.front()[0], d.pos.front()[1]) > 5.0);
  }
}

TEST(Lasa, PlacesTheMeanOfChosenDemonstrations) {
  const auto demos = codegen::readLasa(lasaFile("Line"));
  const Mat3 r = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX()).toRotationMatrix();  // onto the xz plane
  const auto rec =
      codegen::lasaDemonstration(demos, {1, 2}, 0.001, Vec3(0.5, 0, 0.2), r, {0, 0, -1, 0, 0, 0});
  LONGS_EQUAL(1000, rec.time.size());
  const double x = 0.5 * (demos[0].pos[10][0] + demos[1].pos[10][0]);
  const double y = 0.5 * (demos[0].pos[10][1] + demos[1].pos[10][1]);
  DOUBLES_EQUAL(0.5 + 0.001 * x, rec.position[10][0], 1e-12);
  DOUBLES_EQUAL(0.0, rec.position[10][1], 1e-12);
  DOUBLES_EQUAL(0.2 + 0.001 * y, rec.position[10][2], 1e-12);
  DOUBLES_EQUAL(0.5, rec.position.back()[0], 1e-12);  // the target lands on the origin
  DOUBLES_EQUAL(-1.0, rec.wrench[3][2], 0.0);
  DOUBLES_EQUAL(0.0, rec.time.front(), 0.0);
  CHECK(rec.has_velocities);
}

TEST(Lasa, ErrorsNameTheFile) {
  try {
    codegen::readLasa("no/such/shape.mat");
    FAIL("expected an error");
  } catch (const std::runtime_error& e) {
    STRCMP_CONTAINS("no/such/shape.mat: cannot open", e.what());
  }
  const auto demos = codegen::readLasa(lasaFile("Line"));
  try {
    codegen::lasaDemonstration(demos, {8}, 0.001, Vec3::Zero(), Mat3::Identity(), {});
    FAIL("expected an error");
  } catch (const std::invalid_argument& e) {
    STRCMP_CONTAINS("demonstration 8 does not exist (1..7)", e.what());
  }
}
