#include "tandem/codegen/robot_description.hpp"

#include <urdf_parser/urdf_parser.h>

#include <cmath>

#include "tandem/codegen/files.hpp"

namespace tandem::codegen {
namespace {

Mat3 rotationOf(const urdf::Rotation& r) { return Quat(r.w, r.x, r.y, r.z).normalized().toRotationMatrix(); }
Vec3 vectorOf(const urdf::Vector3& v) { return Vec3(v.x, v.y, v.z); }

// The body of a link's inertial, expressed in the link frame.
RigidBody bodyOf(const urdf::Link& link) {
  RigidBody b;
  if (!link.inertial) return b;
  const urdf::Inertial& in = *link.inertial;
  const Mat3 r = rotationOf(in.origin.rotation);
  Mat3 i;
  i << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  b.mass = in.mass;
  b.com = vectorOf(in.origin.position);
  b.inertia = r * i * r.transpose();
  return b;
}

// A body moved by the rigid transform (R, p) into the parent frame.
RigidBody transformed(const RigidBody& b, const Mat3& r, const Vec3& p) {
  RigidBody out;
  out.mass = b.mass;
  out.com = r * b.com + p;
  out.inertia = r * b.inertia * r.transpose();
  return out;
}

}  // namespace

RigidBody combine(const RigidBody& a, const RigidBody& b) {
  RigidBody c;
  c.mass = a.mass + b.mass;
  if (c.mass <= 0.0) return c;
  c.com = (a.mass * a.com + b.mass * b.com) / c.mass;
  auto shifted = [&](const RigidBody& x) {  // parallel axis theorem to the new centre
    const Vec3 d = x.com - c.com;
    return Mat3(x.inertia + x.mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose()));
  };
  c.inertia = shifted(a) + shifted(b);
  return c;
}

RobotDescription readRobotDescription(const std::string& urdf_path, const std::string& flange_link,
                                      const ToolParameters& tool) {
  std::string xml;
  if (!readFile(urdf_path, xml))
    throw RobotDescriptionError(urdf_path + ": cannot open the robot description");
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model) throw RobotDescriptionError(urdf_path + ": not a valid URDF (urdfdom could not parse it)");
  auto fail = [&](const std::string& what) { throw RobotDescriptionError(urdf_path + ": " + what); };

  urdf::LinkConstSharedPtr flange = model->getLink(flange_link);
  if (!flange) fail("no link '" + flange_link + "' (the flange)");

  // Walk from the flange to the root: the chain and the fixed transform to the flange.
  std::vector<urdf::JointConstSharedPtr> chain;
  RobotDescription robot;
  robot.name = model->getName();
  Mat3 fixed_r = Mat3::Identity();
  Vec3 fixed_p = Vec3::Zero();
  bool below_last_moving = true;
  for (urdf::LinkConstSharedPtr link = flange; link->getParent(); link = link->getParent()) {
    const urdf::JointConstSharedPtr& j = link->parent_joint;
    if (j->type == urdf::Joint::REVOLUTE) {
      chain.insert(chain.begin(), j);
      below_last_moving = false;
    } else if (j->type == urdf::Joint::FIXED) {
      if (below_last_moving) {  // flange offset from the last moving link
        const Mat3 r = rotationOf(j->parent_to_joint_origin_transform.rotation);
        const Vec3 p = vectorOf(j->parent_to_joint_origin_transform.position);
        fixed_p = r * fixed_p + p;
        fixed_r = r * fixed_r;
      } else {
        fail("joint '" + j->name +
             "': fixed joints inside the chain are not supported (only before the flange)");
      }
    } else {
      fail("joint '" + j->name + "': type not supported (allowed: revolute, fixed)");
    }
  }
  if (chain.empty()) fail("no revolute joint between the root and '" + flange_link + "'");
  robot.flange_rotation = fixed_r;
  robot.flange_position = fixed_p;

  for (const auto& j : chain) {
    urdf::LinkConstSharedPtr child = model->getLink(j->child_link_name);
    RobotJoint joint;
    joint.name = j->name;
    joint.origin_rotation = rotationOf(j->parent_to_joint_origin_transform.rotation);
    joint.origin_position = vectorOf(j->parent_to_joint_origin_transform.position);
    joint.axis = vectorOf(j->axis);
    if (std::fabs(joint.axis.norm() - 1.0) > 1e-9) fail("joint '" + j->name + "': axis is not a unit vector");
    if (!j->limits) fail("joint '" + j->name + "': no <limit>");
    joint.lower = j->limits->lower;
    joint.upper = j->limits->upper;
    joint.velocity = j->limits->velocity;
    joint.effort = j->limits->effort;
    if (!(joint.lower < joint.upper) || !(joint.velocity > 0.0) || !(joint.effort > 0.0)) {
      fail("joint '" + j->name + "': limits must have lower < upper, velocity > 0, effort > 0");
    }
    // The link and, recursively, its children attached by fixed joints (not on the chain).
    std::vector<std::pair<urdf::LinkConstSharedPtr, std::pair<Mat3, Vec3>>> todo = {
        {child, {Mat3::Identity(), Vec3::Zero()}}};
    while (!todo.empty()) {
      const auto [link, frame] = todo.back();
      todo.pop_back();
      RigidBody b = bodyOf(*link);
      if (link->name == tool.tool_link) {
        if (tool.mass) b.mass = *tool.mass;
        if (tool.com) b.com = *tool.com;
      }
      joint.body = combine(joint.body, transformed(b, frame.first, frame.second));
      size_t moving_children = 0;
      for (const auto& cj : link->child_joints) {
        if (cj->type == urdf::Joint::FIXED) {
          const Mat3 r = rotationOf(cj->parent_to_joint_origin_transform.rotation);
          const Vec3 p = vectorOf(cj->parent_to_joint_origin_transform.position);
          todo.push_back(
              {model->getLink(cj->child_link_name), {frame.first * r, frame.first * p + frame.second}});
        } else {
          ++moving_children;
        }
      }
      if (moving_children > 1) fail("link '" + link->name + "': branches (more than one moving child)");
    }
    if (!(joint.body.mass > 0.0))
      fail("link '" + j->child_link_name + "': no mass (an <inertial> is needed)");
    robot.joints.push_back(joint);
  }
  return robot;
}

}  // namespace tandem::codegen
