#include "tandem/verification/simbody_run.hpp"

#include <chrono>
#include <random>
#include <stdexcept>

#include "tandem/app/fr3_setup.hpp"
#include "tandem/codegen/robot_description.hpp"
#include "tandem/codegen/task_tables.hpp"
#include "tandem/controller.hpp"
#include "tandem/negative_controls.hpp"
#include "tandem/plants/closed_loop.hpp"
#include "tandem/plants/simbody_arm.hpp"
#include "tandem/robots/Fr3_dynamics.hpp"
#include "tandem/spatial_spring.hpp"
#include "tandem/verification/fp_traps.hpp"
#include "tandem/verification/storage_observer.hpp"
#include "tandem/verification/trace_file.hpp"
#include "tandem/verification/wrench_sensors.hpp"

namespace tandem::verification {
namespace {

// The run's 6-D parameters on the FR3 as the board sets it up (fr3_setup.hpp).
// The FR3 runs at 1 kHz and its joints limit torque rates to 1000 Nm/s: the drawn gains are
// scaled into what it can deliver (K_max at most 1000 N/m and 40 Nm/rad, Kbar at most 200
// N/m and 5 Nm/rad, as the project's tasks use), so that the limiter rarely clips; how
// often it still does is recorded (limited_ticks).
ControllerParams<7> fr3Params(const ControllerParams<6>& p) {
  ControllerParams<7> q;
  q.dt = 0.001;
  q.motion = p.motion;
  q.arbitrator = p.arbitrator;
  q.impedance = p.impedance;
  const Vec6 k_max_cap = (Vec6() << 1000, 1000, 1000, 40, 40, 40).finished();
  const Vec6 k_bar_cap = (Vec6() << 200, 200, 200, 5, 5, 5).finished();
  for (int i = 0; i < 6; ++i) {
    const double k_scale = std::min(1.0, k_max_cap[i] / q.impedance.k_max[i]);
    q.impedance.k_max[i] *= k_scale;
    const double bar_scale = std::min(1.0, k_bar_cap[i] / q.impedance.k_bar[i]);
    q.impedance.k_bar[i] *= bar_scale;
    q.impedance.d_bar[i] *= std::sqrt(bar_scale);  // the same damping ratio
  }
  q.tank = p.tank;
  q.reference = p.reference;
  q.input = p.input;
  q.input.velocity_factor = 1.5;
  firmware::configureForFr3(q);  // its leaf budget: the run's option (runOnSimbody)
  return q;
}

constexpr int kSupplySubsteps = 32;  // Runge-Kutta steps per control period (4 and 16 left integration error)

// The generated FR3 with or without its torque and torque-rate limits.
struct Fr3Model {
  static constexpr int kJoints = 7;
  robots::Fr3 fr3;
  RobotLimits<7> limits_;
  explicit Fr3Model(bool torque_limits) : limits_(fr3.limits()) {
    if (!torque_limits) {
      limits_.tau_max.setConstant(1e300);
      limits_.dtau_max.setConstant(1e300);
    }
  }
  const RobotLimits<7>& limits() const { return limits_; }
  void computeTerms(const JointVector<7>& q, const JointVector<7>& qdot, RobotTerms<7>& t) const {
    fr3.computeTerms(q, qdot, t);
  }
};

// The arm, from its description; joint friction on the physical port (it only dissipates:
// reported), off on the error port (whose storage does not see it).
plants::ArmOptions armOptions(bool physical) {
  plants::ArmOptions arm_options;
  arm_options.substeps = 1;  // per sub-step of kSupplySubsteps
  if (physical) {
    const auto f = plants::fr3Friction();
    arm_options.friction.assign(f.begin(), f.end());
  }
  return arm_options;
}

// The demonstration placed to start at the arm's flange (closed: as it is, there).
Placement placeAtFlange(const codegen::DemonstrationRecording& rec, bool closed, const Vec3& flange0,
                        const Vec3& goal_offset) {
  const Vec3 first(rec.position[0].data());
  const Vec3 last(rec.position[rec.position.size() - 1].data());
  Placement placement;
  const Vec3 x_goal = flange0 + (last - first) + goal_offset;
  const PlacementError e = closed ? explicitPlacement(first, 1.0, Mat3::Identity(), flange0, placement)
                                  : placementFromStartGoal(first, last, flange0, x_goal, placement);
  if (e != PlacementError::kNone) throw std::runtime_error(std::string("placement: ") + toString(e));
  return placement;
}

// The plant side: Simbody's FR3 with the environment on the flange point, the sensors
// (bias, white noise), and the energies integrated over the sub-steps of each held period.
struct SimbodySide {
  const Fr3Model& robot;
  plants::SimbodyArm& arm;
  const Environment& environment;
  const ControllerState<7>& state;
  bool physical;
  WrenchSensors sensors;
  double now = 0.0;
  RobotTerms<7> terms{};
  Vec6 twist = Vec6::Zero(), w_env = Vec6::Zero();
  double supplied = 0.0, throughput = 0.0;
  double physical_supplied = 0.0, physical_throughput = 0.0, friction = 0.0;
  // The trapezoidal rule's error on a sub-step is at most h/2 |P_j+1 - P_j| for a power that
  // is monotone between the sub-steps, a step (a hand's push that starts) included.
  double supply_error_bound = 0.0;
  double residual = 0.0;  // RunResult::integration_error

  void sense(long, Measurement<7>& m) {
    now = arm.time();
    m.q = arm.q();
    m.qdot = arm.qdot();
    robot.computeTerms(m.q, m.qdot, terms);
    twist = terms.jacobian * m.qdot;
    EnvironmentWrench w = environment.evaluate(now, arm.flangePosition(), twist);
    w.human.tail<3>().setZero();  // the plant takes forces on points
    w.contact.tail<3>().setZero();
    w_env = w.human + w.contact;
    sensors.measure(-w.contact, -w_env, m);
  }
  PlantSample<7> sample(const Measurement<7>& m) const {
    PlantSample<7> out;
    if (physical) {
      out.supplied = physical_supplied;
      out.throughput = physical_throughput;
      out.kinetic = arm.kineticEnergy();  // Simbody's own, rotor inertia included
      out.q = m.q;
      out.qdot = m.qdot;
      out.gravity = arm.gravityTorque();
      out.gravity_potential = arm.gravityEnergy();
      out.integration_bound = supply_error_bound + residual;
    } else {
      out.supplied = supplied;
      out.throughput = throughput;
    }
    return out;
  }
  // The period in sub-steps with the torque held: the supplied energy by the trapezoidal
  // rule on the sub-steps (xi_dot_ref moves with its held acceleration).
  void hold(const Command<7>& cmd, double dt) {
    const Vec6 reference_twist = asVector(state.reference_twist);
    const Vec6 reference_acceleration = state.reference.acceleration;
    const JointVector<7> qdot = arm.qdot();                     // the sensed one (m.qdot)
    const Eigen::VectorXd tau = cmd.tau + arm.gravityTorque();  // the interface's gravity compensation
    double power = (twist - reference_twist).dot(w_env);
    throughput += dt * std::abs((twist - reference_twist).dot(state.task_wrench));
    // The physical port: the point loads' power on the flange point, the controller's
    // torque on qdot, and the joints' friction.
    double physical_power = twist.head<3>().dot(w_env.head<3>());
    double controller_power = std::abs(qdot.dot(cmd.tau));
    double friction_power = arm.frictionTorque().dot(qdot);
    const double energy0 = arm.kineticEnergy() + arm.gravityEnergy(), supplied0 = physical_supplied,
                 friction0 = friction;
    const Eigen::VectorXd q0 = arm.q();
    const double h = dt / kSupplySubsteps;
    for (int j = 1; j <= kSupplySubsteps; ++j) {
      arm.step(h, tau);
      RobotTerms<7> sub;
      robot.computeTerms(arm.q(), arm.qdot(), sub);
      const Vec6 sub_twist = sub.jacobian * arm.qdot();
      EnvironmentWrench sw = environment.evaluate(arm.time(), arm.flangePosition(), sub_twist);
      const Vec6 sub_w_env = (Vec6() << (sw.human + sw.contact).head<3>(), Vec3::Zero()).finished();
      const double sub_power =
          (sub_twist - (reference_twist + (j * h) * reference_acceleration)).dot(sub_w_env);
      supplied += 0.5 * h * (power + sub_power);
      throughput += 0.5 * h * (std::abs(power) + std::abs(sub_power));
      power = sub_power;
      const double sub_physical = sub_twist.head<3>().dot(sub_w_env.head<3>());
      const double sub_controller = std::abs(arm.qdot().dot(cmd.tau));
      const double sub_friction = arm.frictionTorque().dot(arm.qdot());
      physical_supplied += 0.5 * h * (physical_power + sub_physical);
      supply_error_bound += 0.5 * h * std::abs(sub_physical - physical_power);
      physical_throughput +=
          0.5 * h * (std::abs(physical_power) + std::abs(sub_physical) + controller_power + sub_controller);
      friction += 0.5 * h * (friction_power + sub_friction);
      physical_power = sub_physical;
      controller_power = sub_controller;
      friction_power = sub_friction;
    }
    // The interval's residual of the arm's energy balance, d(T + P)/dt = qdot^T tau + the
    // loads' power - the friction's: Simbody's integration error and the trapezoidal rule's
    // (on the supply and the friction) together; 0 for exact integration.
    residual += std::abs(arm.kineticEnergy() + arm.gravityEnergy() - energy0 - tau.dot(arm.q() - q0) -
                         (physical_supplied - supplied0) + (friction - friction0));
  }
};

}  // namespace

// The FR3 of the simulation (sim/plants/simbody_arm.hpp), with its rotor inertia; joint
// friction on the physical port (it only dissipates; the run reports how much), off on the
// error port (whose storage does not see it), the interface's gravity
// compensation, the human's force and the surface's contact on the flange point. The
// demonstration is placed to start at the arm's ready pose. The supplied energy is
// integrated by the trapezoidal rule over the kSupplySubsteps Runge-Kutta sub-steps of each
// period (the plant's loads are not exposed between them), and M_x is the generated model's.
RunResult runOnSimbody(const RunConfig& c, const RunOptions& options, DemonstrationLibrary& library) {
  const auto wall_start = std::chrono::steady_clock::now();
  static const codegen::RobotDescription description =
      codegen::readRobotDescription(std::string(TANDEM_SOURCE_DIR) + "/model/robots/fr3.urdf", "fr3_flange");
  const bool physical = options.check_port == TankPort::kPhysical;
  plants::SimbodyArm arm(description, armOptions(physical));
  const Fr3Model robot(options.torque_limits);
  ControllerParams<7> params = fr3Params(c.params);
  params.motion.search_leaf_budget = options.search_leaf_budget;
  Eigen::VectorXd q0 = params.null_space.posture;
  arm.setState(q0, Eigen::VectorXd::Zero(7));
  const Vec3 flange0 = arm.flangePosition();

  const codegen::DemonstrationRecording rec = library.recording(c.demonstration);
  codegen::TaskTables tables(rec, c.demonstration.closed);
  const Placement placement = placeAtFlange(rec, c.demonstration.closed, flange0, c.goal_offset);

  params.tank.port = options.port;
  ControllerState<7> state;
  ControllerModel<Fr3Model> model;
  const Validation init = initialize(robot, params, tables.demonstration(), placement, model, state);
  if (!init.ok()) throw std::runtime_error(std::string("run parameters: ") + init.field + ": " + init.reason);
  NegativeControls::setTankRule(model, options.rule);  // the negative controls' rules (test seam)
  NegativeControls::setTankBooking(model, options.booking);
  params = model.params();

  const Environment environment = [&] {
    Environment env = c.environment;
    env.surface.height += flange0.z();
    return env;
  }();
  arm.addLoad({6, description.flange_position, [&](double t, const Vec3& p, const Vec3& v) {
                 Vec6 tw = Vec6::Zero();  // the surface reads the point's linear velocity
                 tw.head<3>() = v;
                 const EnvironmentWrench w = environment.evaluate(t, p, tw);
                 return Vec3((w.human + w.contact).head<3>());
               }});

  StorageAccount<7> account(options.tolerance, options.check_port, options.booking);
  TraceFile trace(options.trace_file);
  RunResult result;
  const double dt = params.dt;
  const long ticks = static_cast<long>(std::lround(c.duration / dt));
  SimbodySide side{robot, arm,      environment,
                   state, physical, {c.sensor_bias, c.sensor_noise, std::mt19937_64(c.seed ^ 0x5EED5EEDULL)}};
  plants::InProcessController<ControllerModel<Fr3Model>, ControllerState<7>> controller{model, state};
  StorageObserver<7, SimbodySide> storage{account, trace, params, state, side, result};
  if (options.fp_traps) {
    TrappedController<decltype(controller)> trapped{controller};
    plants::runClosedLoop<7>(ticks, dt, side, trapped, storage);
  } else {
    plants::runClosedLoop<7>(ticks, dt, side, controller, storage);
  }
  trace.finish();
  result.check = account.summary();
  result.friction_dissipated = side.friction;
  result.integration_error = side.residual;
  result.sampling_error = account.samplingError();
  result.plant_evaluations = ticks * 4 * kSupplySubsteps;
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace tandem::verification
