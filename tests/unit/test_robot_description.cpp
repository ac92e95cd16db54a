#include <cstdio>
#include <fstream>
#include <string>

#include "support/fixtures.hpp"
#include "tandem/codegen/robot_description.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;

namespace {

const char* const kLink =
    "<inertial><origin xyz=\"0 0 0.1\"/><mass value=\"1\"/>"
    "<inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial>";

std::string joint(const std::string& name, const std::string& parent, const std::string& child,
                  const std::string& type = "revolute", const std::string& axis = "0 0 1",
                  bool limit = true) {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
         "\"/><child link=\"" + child + "\"/><origin xyz=\"0 0 0.2\" rpy=\"0 0 0\"/><axis xyz=\"" + axis +
         "\"/>" + (limit ? "<limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"10\"/>" : "") +
         "</joint>";
}

std::string link(const std::string& name, bool inertial = true) {
  return "<link name=\"" + name + "\">" + (inertial ? kLink : "") + "</link>";
}

// The error of reading a robot made of `body`, "" if it reads.
std::string errorOf(const std::string& body, const std::string& flange = "b") {
  const std::string path = "robot_description_test.urdf";
  std::ofstream(path) << "<?xml version=\"1.0\"?><robot name=\"r\">" << body << "</robot>";
  std::string message;
  try {
    codegen::readRobotDescription(path, flange);
  } catch (const codegen::RobotDescriptionError& e) {
    message = e.what();
  }
  std::remove(path.c_str());
  return message;
}

bool contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return true;
  std::printf("\nmessage: %s\nexpected: %s\n", text.c_str(), part.c_str());
  return false;
}

}  // namespace

TEST_GROUP(RobotDescription){};

TEST(RobotDescription, MergesFixedChildrenAndTheTool) {
  const std::string path = "robot_description_test.urdf";
  std::ofstream(path) << "<?xml version=\"1.0\"?><robot name=\"r\">" << link("base") << link("a")
                      << link("tool") << "<link name=\"flange\"/>" << joint("j1", "base", "a")
                      << "<joint name=\"f\" type=\"fixed\"><parent link=\"a\"/><child link=\"flange\"/>"
                         "<origin xyz=\"0 0 0.5\"/></joint>"
                      << "<joint name=\"t\" type=\"fixed\"><parent link=\"flange\"/><child link=\"tool\"/>"
                         "<origin xyz=\"0 0 0\"/></joint></robot>";
  codegen::ToolParameters tool;
  tool.mass = 3.0;
  const codegen::RobotDescription r = codegen::readRobotDescription(path, "flange", tool);
  std::remove(path.c_str());
  LONGS_EQUAL(1, r.joints.size());
  DOUBLES_EQUAL(0.5, r.flange_position.z(), 1e-15);
  DOUBLES_EQUAL(4.0, r.joints[0].body.mass, 1e-15);  // link a (1 kg) + the tool (3 kg)
  // Centre of mass: (1 * 0.1 + 3 * (0.5 + 0.1)) / 4 along z.
  DOUBLES_EQUAL((0.1 + 3.0 * 0.6) / 4.0, r.joints[0].body.com.z(), 1e-15);
  // Parallel axes: Ixx = 0.01 + 0.01 + 1 * d1^2 + 3 * d2^2 about the new centre.
  const double c = (0.1 + 1.8) / 4.0;
  DOUBLES_EQUAL(0.02 + (0.1 - c) * (0.1 - c) + 3.0 * (0.6 - c) * (0.6 - c), r.joints[0].body.inertia(0, 0),
                1e-15);
  DOUBLES_EQUAL(0.02, r.joints[0].body.inertia(2, 2), 1e-15);
}

TEST(RobotDescription, ErrorsNameTheJointOrLink) {
  const std::string chain = link("base") + link("a") + link("b");
  CHECK(contains(errorOf(chain + joint("j1", "base", "a") + joint("j2", "a", "b", "prismatic")),
                 "joint 'j2': type not supported (allowed: revolute, fixed)"));
  CHECK(contains(errorOf(chain + joint("j1", "base", "a") + joint("j2", "a", "b", "revolute", "0 0 2")),
                 "joint 'j2': axis is not a unit vector"));
  CHECK(
      contains(errorOf(chain + joint("j1", "base", "a") + joint("j2", "a", "b", "revolute", "0 0 1", false)),
               "not a valid URDF"));  // urdfdom itself rejects a revolute joint without limits
  CHECK(contains(
      errorOf(link("base") + link("a", false) + link("b") + joint("j1", "base", "a") + joint("j2", "a", "b")),
      "link 'a': no mass"));
  CHECK(contains(
      errorOf(chain + link("c") + joint("j1", "base", "a") + joint("j2", "a", "b") + joint("j3", "a", "c")),
      "link 'a': branches"));
  CHECK(contains(errorOf(chain + joint("j1", "base", "a", "fixed") + joint("j2", "a", "b")),
                 "joint 'j1': fixed joints inside the chain are not supported"));
  CHECK(contains(errorOf(chain + joint("j1", "base", "a") + joint("j2", "a", "b"), "nowhere"),
                 "no link 'nowhere'"));
  CHECK(contains(errorOf(chain + joint("j1", "base", "a", "fixed") + joint("j2", "a", "b", "fixed")),
                 "no revolute joint between the root and 'b'"));
  CHECK(contains(errorOf("<link name=\"x\"><unclosed>"), "not a valid URDF"));
  try {
    codegen::readRobotDescription("no/such.urdf", "b");
    FAIL("expected an error");
  } catch (const codegen::RobotDescriptionError& e) {
    CHECK(contains(e.what(), "no/such.urdf: cannot open"));
  }
}
