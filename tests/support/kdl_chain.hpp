// An orocos-KDL chain built from a RobotDescription, as the independent reference for the
// generated dynamics (KDL's own solvers: recursive FK, Jacobian, CRBA/RNE dynamics).
#pragma once

#include <kdl/chain.hpp>

#include "tandem/codegen/robot_description.hpp"

namespace tandem::test {

inline KDL::Chain kdlChain(const codegen::RobotDescription& robot) {
  auto frame = [](const Mat3& r, const Vec3& p) {
    return KDL::Frame(
        KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)),
        KDL::Vector(p.x(), p.y(), p.z()));
  };
  KDL::Chain chain;
  for (const auto& j : robot.joints) {
    // The joint in its parent's frame (origin, then rotation about the axis), the segment's
    // tip at the child link frame; the inertia about the centre of mass, in that frame.
    const KDL::Frame origin = frame(j.origin_rotation, j.origin_position);
    const KDL::Vector axis = origin.M * KDL::Vector(j.axis.x(), j.axis.y(), j.axis.z());
    const Mat3& i = j.body.inertia;
    const KDL::RigidBodyInertia inertia(
        j.body.mass, KDL::Vector(j.body.com.x(), j.body.com.y(), j.body.com.z()),
        KDL::RotationalInertia(i(0, 0), i(1, 1), i(2, 2), i(0, 1), i(0, 2), i(1, 2)));
    chain.addSegment(
        KDL::Segment(j.name, KDL::Joint(j.name, origin.p, axis, KDL::Joint::RotAxis), origin, inertia));
  }
  chain.addSegment(KDL::Segment("flange", KDL::Joint(KDL::Joint::Fixed),
                                frame(robot.flange_rotation, robot.flange_position)));
  return chain;
}

}  // namespace tandem::test
