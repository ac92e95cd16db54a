#include "tandem/plants/simbody_chain.hpp"

#include <stdexcept>

namespace tandem::plants {

std::vector<SimTK::MobilizedBody> addSerialChain(SimTK::SimbodyMatterSubsystem& matter,
                                                 const codegen::RobotDescription& robot) {
  std::vector<SimTK::MobilizedBody> links;
  SimTK::MobilizedBody parent = matter.Ground();
  for (const codegen::RobotJoint& j : robot.joints) {
    if ((j.axis - Vec3::UnitZ()).norm() > 1e-12) {
      throw std::invalid_argument("Simbody chain: joint " + j.name + " does not turn about its z axis");
    }
    const SimTK::Vec3 com = toSimTK(j.body.com);
    const SimTK::Inertia about_com(toSimTK(j.body.inertia));
    const SimTK::Body::Rigid body(
        SimTK::MassProperties(j.body.mass, com, about_com.shiftFromMassCenter(com, j.body.mass)));
    const SimTK::Transform frame(SimTK::Rotation(toSimTK(j.origin_rotation), true),
                                 toSimTK(j.origin_position));
    SimTK::MobilizedBody::Pin pin(parent, frame, body, SimTK::Transform());
    links.push_back(pin);
    parent = pin;
  }
  return links;
}

}  // namespace tandem::plants
