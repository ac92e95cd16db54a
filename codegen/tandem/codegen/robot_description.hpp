// A serial robot read from a URDF (urdfdom): the chain of revolute joints from the root to
// the flange, each moving link's inertia (fixed children merged in), the flange frame and
// the limits. The tool on the flange is a parameter (mass and centre of mass).
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "tandem/types.hpp"

namespace tandem::codegen {

class RobotDescriptionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RigidBody {
  double mass = 0.0;            // kg
  Vec3 com = Vec3::Zero();      // centre of mass in the link frame (m)
  Mat3 inertia = Mat3::Zero();  // about the centre of mass, link frame (kg m^2)
};

struct RobotJoint {
  std::string name;
  Mat3 origin_rotation = Mat3::Identity();  // parent link frame -> joint frame
  Vec3 origin_position = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();        // unit, joint frame
  double lower = 0.0, upper = 0.0;  // rad
  double velocity = 0.0;            // rad/s
  double effort = 0.0;              // Nm
  RigidBody body;                   // the link it moves (with its fixed children)
};

struct RobotDescription {
  std::string name;
  std::vector<RobotJoint> joints;           // root to flange
  Mat3 flange_rotation = Mat3::Identity();  // last link frame -> flange frame
  Vec3 flange_position = Vec3::Zero();
  double torque_rate = 1000.0;  // Nm/s, every joint (not a URDF field)
  double armature = 0.0;        // kg m^2, every joint: rotor inertia through the gear (not a URDF field)
};

struct ToolParameters {
  std::optional<double> mass;  // replaces the mass of the link `tool_link` (kg)
  std::optional<Vec3> com;     // and its centre of mass (m, in that link's frame)
  std::string tool_link = "tool";
};

// Reads `urdf` from `flange_link`'s chain; throws RobotDescriptionError naming the file
// and the joint or link for what the generator cannot handle (joint types other than
// revolute and fixed, branches on the chain, missing limits or inertials, bad axes).
RobotDescription readRobotDescription(const std::string& urdf, const std::string& flange_link,
                                      const ToolParameters& tool = {});

// Combines two bodies given in the same frame.
RigidBody combine(const RigidBody& a, const RigidBody& b);

}  // namespace tandem::codegen
