// A Simbody model of a serial robot built from a RobotDescription (the plants' Simbody chain:
// pin mobilizers, rigid bodies with the described inertia), with M, C qdot, g and J from
// Simbody's own algorithms: the second, independent reference for the generated dynamics.
#pragma once

#include <Simbody.h>

#include <memory>

#include "tandem/codegen/robot_description.hpp"
#include "tandem/plants/simbody_chain.hpp"
#include "tandem/robot_model.hpp"

namespace tandem::test {

class SimbodyRobot {
 public:
  explicit SimbodyRobot(const codegen::RobotDescription& robot)
      : matter_(system_), flange_(plants::toSimTK(robot.flange_position)) {
    for (const SimTK::MobilizedBody& link : plants::addSerialChain(matter_, robot)) {
      bodies_.push_back(link.getMobilizedBodyIndex());
    }
    for (const codegen::RobotJoint& j : robot.joints) {
      masses_.push_back(j.body.mass);
      coms_.push_back(plants::toSimTK(j.body.com));
    }
    state_ = system_.realizeTopology();
  }

  // M, C qdot, g (the torques that hold the robot against gravity g0 along -z) and the
  // flange Jacobian [v; omega].
  template <int N>
  void compute(const JointVector<N>& q, const JointVector<N>& qd, double g0, JointMatrix<N>& m,
               JointVector<N>& c, JointVector<N>& g, TaskJacobian<N>& jacobian) {
    for (int i = 0; i < N; ++i) {
      state_.updQ()[i] = q[i];
      state_.updU()[i] = 0.0;
    }
    system_.realize(state_, SimTK::Stage::Velocity);
    SimTK::Matrix mass;
    matter_.calcM(state_, mass);
    SimTK::Vector_<SimTK::SpatialVec> forces(matter_.getNumBodies(),
                                             SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
    for (size_t b = 0; b < bodies_.size(); ++b) {  // gravity on each body, at its origin
      const SimTK::MobilizedBody& mb = matter_.getMobilizedBody(bodies_[b]);
      const SimTK::Vec3 weight(0, 0, -masses_[b] * g0);
      const SimTK::Vec3 arm = mb.getBodyRotation(state_) * coms_[b];
      forces[bodies_[b]] = SimTK::SpatialVec(arm % weight, weight);
    }
    SimTK::Vector residual;
    const SimTK::Vector zero(N, 0.0);
    matter_.calcResidualForceIgnoringConstraints(state_, zero, forces, zero, residual);
    SimTK::Matrix frame_jacobian;
    matter_.calcFrameJacobian(state_, bodies_.back(), flange_, frame_jacobian);
    for (int i = 0; i < N; ++i) {
      g[i] = residual[i];
      for (int k = 0; k < N; ++k) m(i, k) = mass(i, k);
      for (int r = 0; r < 3; ++r) {
        jacobian(r, i) = frame_jacobian(3 + r, i);  // Simbody: (angular, linear)
        jacobian(3 + r, i) = frame_jacobian(r, i);
      }
    }
    for (int i = 0; i < N; ++i) state_.updU()[i] = qd[i];
    system_.realize(state_, SimTK::Stage::Velocity);
    SimTK::Vector_<SimTK::SpatialVec> none(matter_.getNumBodies(),
                                           SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
    matter_.calcResidualForceIgnoringConstraints(state_, zero, none, zero, residual);
    for (int i = 0; i < N; ++i) c[i] = residual[i];
  }

 private:
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::Vec3 flange_;
  std::vector<double> masses_;
  std::vector<SimTK::Vec3> coms_;
  std::vector<SimTK::MobilizedBodyIndex> bodies_;
  SimTK::State state_;
};

}  // namespace tandem::test
