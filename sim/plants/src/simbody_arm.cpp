#include "tandem/plants/simbody_arm.hpp"

#include "tandem/plants/simbody_chain.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tandem::plants {

double JointFriction::torque(double qdot) const {
  return phi1 / (1.0 + std::exp(-phi2 * (qdot + phi3))) - phi1 / (1.0 + std::exp(-phi2 * phi3));
}

std::array<JointFriction, 7> fr3Friction() {
  return {{{0.54615, 5.1181, 0.039533},
           {0.87224, 9.0657, 0.025882},
           {0.64068, 10.136, -0.04607},
           {1.2794, 5.5903, 0.036194},
           {0.83904, 8.3469, 0.026226},
           {0.30301, 17.133, -0.021047},
           {0.56489, 10.336, 0.0035526}}};
}

struct SimbodyArm::Impl {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  std::vector<SimTK::MobilizedBody> links;
  std::vector<JointFriction> friction;
  std::vector<PointLoad> loads;
  SimTK::Vec3 flange_position;
  SimTK::Rotation flange_rotation;
  ArmOptions options;
  SimTK::State state;  // q, qdot and time of the arm, realized to Velocity
  Eigen::VectorXd q, qdot;
  double t = 0.0;
  // Scratch for one evaluation of the dynamics.
  SimTK::Vector_<SimTK::SpatialVec> body_forces;
  SimTK::Vector mobility_forces, residual, zero;
  SimTK::Matrix mass;
  Eigen::MatrixXd total_mass;  // M + diag(armature)
  Eigen::VectorXd rhs;
  Eigen::LLT<Eigen::MatrixXd> llt;

  int n() const { return static_cast<int>(links.size()); }

  void realize(double time, const Eigen::VectorXd& qv, const Eigen::VectorXd& uv) {
    state.setTime(time);
    for (int i = 0; i < n(); ++i) {
      state.updQ()[i] = qv[i];
      state.updU()[i] = uv[i];
    }
    system.realize(state, SimTK::Stage::Velocity);
  }

  // Gravity on every link at its centre of mass, added to `forces`.
  void addWeights(SimTK::Vector_<SimTK::SpatialVec>& forces) const {
    for (const SimTK::MobilizedBody& b : links) {
      const SimTK::MassProperties& mp = b.getBodyMassProperties(state);
      b.applyForceToBodyPoint(state, mp.getMassCenter(), SimTK::Vec3(0, 0, -mp.getMass() * options.gravity),
                              forces);
    }
  }

  // qddot at (time, qv, uv) with the torques `tau` held.
  Eigen::VectorXd acceleration(double time, const Eigen::VectorXd& qv, const Eigen::VectorXd& uv,
                               const Eigen::VectorXd& tau) {
    realize(time, qv, uv);
    body_forces = SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0));
    addWeights(body_forces);
    for (const PointLoad& load : loads) {
      const SimTK::MobilizedBody& b = links[static_cast<std::size_t>(load.link)];
      const SimTK::Vec3 station = toSimTK(load.station);
      const Vec3 p = fromSimTK(b.findStationLocationInGround(state, station));
      const Vec3 v = fromSimTK(b.findStationVelocityInGround(state, station));
      b.applyForceToBodyPoint(state, station, toSimTK(load.force(time, p, v)), body_forces);
    }
    for (int i = 0; i < n(); ++i) {
      const double f = friction.empty() ? 0.0 : friction[static_cast<std::size_t>(i)].torque(uv[i]);
      mobility_forces[i] = tau[i] - f;
    }
    // residual = M 0 + C qdot - (applied): the forces that are left to accelerate the arm.
    matter.calcResidualForceIgnoringConstraints(state, mobility_forces, body_forces, zero, residual);
    matter.calcM(state, mass);
    for (int i = 0; i < n(); ++i) {
      rhs[i] = -residual[i];
      for (int k = 0; k < n(); ++k) total_mass(i, k) = mass(i, k);
      total_mass(i, i) += options.armature;
    }
    llt.compute(total_mass);
    return llt.solve(rhs);
  }
};

SimbodyArm::SimbodyArm(const codegen::RobotDescription& robot, const ArmOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  const int n = static_cast<int>(robot.joints.size());
  if (!options.friction.empty() && static_cast<int>(options.friction.size()) != n) {
    throw std::invalid_argument("SimbodyArm: " + std::to_string(options.friction.size()) +
                                " friction entries for " + std::to_string(n) + " joints");
  }
  if (!(options.armature >= 0.0) || options.substeps < 1 || !std::isfinite(options.gravity)) {
    throw std::invalid_argument("SimbodyArm: armature must be >= 0, substeps >= 1, gravity finite");
  }
  m.options = options;
  m.friction = options.friction;
  m.links = addSerialChain(m.matter, robot);
  m.flange_position = toSimTK(robot.flange_position);
  m.flange_rotation = SimTK::Rotation(toSimTK(robot.flange_rotation), true);
  m.state = m.system.realizeTopology();
  m.system.realizeModel(m.state);
  m.body_forces.resize(m.matter.getNumBodies());
  m.mobility_forces.resize(n);
  m.zero = SimTK::Vector(n, 0.0);
  m.total_mass = Eigen::MatrixXd::Zero(n, n);
  m.rhs = Eigen::VectorXd::Zero(n);
  m.llt = Eigen::LLT<Eigen::MatrixXd>(n);
  m.q = Eigen::VectorXd::Zero(n);
  m.qdot = Eigen::VectorXd::Zero(n);
  m.realize(0.0, m.q, m.qdot);
}

SimbodyArm::~SimbodyArm() = default;

int SimbodyArm::joints() const { return impl_->n(); }
double SimbodyArm::time() const { return impl_->t; }
Eigen::VectorXd SimbodyArm::q() const { return impl_->q; }
Eigen::VectorXd SimbodyArm::qdot() const { return impl_->qdot; }

void SimbodyArm::setState(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) {
  Impl& m = *impl_;
  if (q.size() != joints() || qdot.size() != joints() || !q.allFinite() || !qdot.allFinite()) {
    throw std::invalid_argument("SimbodyArm::setState: q and qdot must be finite, " +
                                std::to_string(joints()) + " each");
  }
  m.q = q;
  m.qdot = qdot;
  m.realize(m.t, m.q, m.qdot);
}

int SimbodyArm::addLoad(PointLoad load) {
  if (load.link < 0 || load.link >= joints() || !load.force) {
    throw std::invalid_argument("SimbodyArm::addLoad: link " + std::to_string(load.link) + " of " +
                                std::to_string(joints()) + ", or no force function");
  }
  impl_->loads.push_back(std::move(load));
  return static_cast<int>(impl_->loads.size()) - 1;
}

Vec3 SimbodyArm::loadForce(int index) const {
  const PointLoad& load = impl_->loads.at(static_cast<std::size_t>(index));
  return load.force(time(), pointPosition(load.link, load.station), pointVelocity(load.link, load.station));
}

Vec3 SimbodyArm::pointPosition(int link, const Vec3& station) const {
  const Impl& m = *impl_;
  return fromSimTK(
      m.links.at(static_cast<std::size_t>(link)).findStationLocationInGround(m.state, toSimTK(station)));
}

Vec3 SimbodyArm::pointVelocity(int link, const Vec3& station) const {
  const Impl& m = *impl_;
  return fromSimTK(
      m.links.at(static_cast<std::size_t>(link)).findStationVelocityInGround(m.state, toSimTK(station)));
}

Vec3 SimbodyArm::flangePosition() const {
  return pointPosition(joints() - 1, fromSimTK(impl_->flange_position));
}

Mat3 SimbodyArm::flangeRotation() const {
  const Impl& m = *impl_;
  const SimTK::Rotation r = m.links.back().getBodyRotation(m.state) * m.flange_rotation;
  Mat3 out;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) out(i, k) = r[i][k];
  return out;
}

Eigen::VectorXd SimbodyArm::gravityTorque() const {
  const Impl& m = *impl_;
  SimTK::Vector_<SimTK::SpatialVec> weights(m.matter.getNumBodies(),
                                            SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
  m.addWeights(weights);
  SimTK::Vector generalized;
  m.matter.multiplyBySystemJacobianTranspose(m.state, weights, generalized);
  Eigen::VectorXd out(joints());
  for (int i = 0; i < joints(); ++i) out[i] = -generalized[i];
  return out;
}

Eigen::VectorXd SimbodyArm::frictionTorque() const {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(joints());
  for (std::size_t i = 0; i < impl_->friction.size(); ++i) {
    out[static_cast<int>(i)] = impl_->friction[i].torque(impl_->qdot[static_cast<int>(i)]);
  }
  return out;
}

double SimbodyArm::kineticEnergy() const {
  const Impl& m = *impl_;
  return m.matter.calcKineticEnergy(m.state) + 0.5 * m.options.armature * m.qdot.squaredNorm();
}

double SimbodyArm::gravityEnergy() const {
  const Impl& m = *impl_;
  double e = 0.0;
  for (const SimTK::MobilizedBody& b : m.links) {
    const SimTK::MassProperties& mp = b.getBodyMassProperties(m.state);
    e += mp.getMass() * m.options.gravity * b.findStationLocationInGround(m.state, mp.getMassCenter())[2];
  }
  return e;
}

void SimbodyArm::step(double dt, const Eigen::VectorXd& tau) {  // classical Runge-Kutta, tau held
  Impl& m = *impl_;
  if (tau.size() != joints() || !tau.allFinite() || !(dt > 0.0)) {
    throw std::invalid_argument("SimbodyArm::step: tau must be finite, " + std::to_string(joints()) +
                                " entries, and dt > 0");
  }
  const double h = dt / m.options.substeps;
  for (int s = 0; s < m.options.substeps; ++s) {
    const Eigen::VectorXd q0 = m.q, v0 = m.qdot;
    const Eigen::VectorXd a1 = m.acceleration(m.t, q0, v0, tau);
    const Eigen::VectorXd v2 = v0 + 0.5 * h * a1;
    const Eigen::VectorXd a2 = m.acceleration(m.t + 0.5 * h, q0 + 0.5 * h * v0, v2, tau);
    const Eigen::VectorXd v3 = v0 + 0.5 * h * a2;
    const Eigen::VectorXd a3 = m.acceleration(m.t + 0.5 * h, q0 + 0.5 * h * v2, v3, tau);
    const Eigen::VectorXd v4 = v0 + h * a3;
    const Eigen::VectorXd a4 = m.acceleration(m.t + h, q0 + h * v3, v4, tau);
    m.q = q0 + h / 6.0 * (v0 + 2.0 * v2 + 2.0 * v3 + v4);
    m.qdot = v0 + h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    m.t += h;
  }
  if (!m.q.allFinite() || !m.qdot.allFinite()) {
    throw std::runtime_error("SimbodyArm: the state is no longer finite at t = " + std::to_string(m.t));
  }
  m.realize(m.t, m.q, m.qdot);
}

}  // namespace tandem::plants
