// A serial robot's links as Simbody bodies, from a RobotDescription (the project's URDF):
// one pin mobilizer per joint, each link with its described mass, centre of mass and
// inertia. The simulation's arm (SimbodyArm) and the tests' reference dynamics are built on
// it, so there is one Simbody FR3.
#pragma once

#include <Simbody.h>

#include <vector>

#include "tandem/codegen/robot_description.hpp"
#include "tandem/types.hpp"

namespace tandem::plants {

inline SimTK::Vec3 toSimTK(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
inline Vec3 fromSimTK(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }
inline SimTK::Mat33 toSimTK(const Mat3& m) {
  return SimTK::Mat33(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2));
}

// Adds the chain to `matter`, from its ground; returns the links in joint order. Throws
// std::invalid_argument if a joint does not turn about its own z axis.
std::vector<SimTK::MobilizedBody> addSerialChain(SimTK::SimbodyMatterSubsystem& matter,
                                                 const codegen::RobotDescription& robot);

}  // namespace tandem::plants
