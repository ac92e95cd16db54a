#include "simbody_run.hpp"

#include <chrono>
#include <random>
#include <stdexcept>

#include "Fr3_dynamics.hpp"
#include "fr3_setup.hpp"
#include "plants/simbody_arm.hpp"
#include "tandem/controller.hpp"
#include "tandem/spatial_spring.hpp"
#include "tandem_codegen/robot_description.hpp"
#include "tandem_codegen/task_tables.hpp"

namespace tandem::verification {
namespace {

// The run's 6-D parameters on the FR3 as the board sets it up (fr3_setup.hpp).
ControllerParams<7> fr3Params(const ControllerParams<6>& p) {
  ControllerParams<7> q;
  q.dt = p.dt;
  q.motion = p.motion;
  q.arbitrator = p.arbitrator;
  q.impedance = p.impedance;
  q.tank = p.tank;
  q.reference = p.reference;
  q.input = p.input;
  q.input.velocity_factor = 1.5;
  firmware::configureForFr3(q);
  q.motion.search_leaf_budget = 0;
  return q;
}

Vec6 asVector(const Twist& t) {
  Vec6 v;
  v << t.linear, t.angular;
  return v;
}

}  // namespace

// The FR3 of the simulation (sim/plants/simbody_arm.hpp) without joint friction (the check
// is of the controller; friction would only dissipate), the interface's gravity
// compensation, the human's force and the surface's contact on the flange point. The
// demonstration is placed to start at the arm's ready pose. The supplied energy is
// integrated by the trapezoidal rule over the samples (the plant's loads are not exposed
// between them), and M_x is the generated model's.
RunResult runOnSimbody(const RunConfig& c, const RunOptions& options, DemonstrationLibrary& library) {
  const auto wall_start = std::chrono::steady_clock::now();
  static const codegen::RobotDescription description =
      codegen::readRobotDescription(std::string(TANDEM_SOURCE_DIR) + "/model/robots/fr3.urdf", "fr3_flange");
  sim::ArmOptions arm_options;
  arm_options.substeps = 2;
  sim::SimbodyArm arm(description, arm_options);
  const robots::Fr3 robot;
  ControllerParams<7> params = fr3Params(c.params);
  Eigen::VectorXd q0 = params.null_space.posture;
  arm.setState(q0, Eigen::VectorXd::Zero(7));
  const Vec3 flange0 = arm.flangePosition();

  const codegen::DemonstrationRecording rec = library.recording(c.demonstration);
  codegen::TaskTables tables(rec, c.demonstration.closed);
  const Vec3 first(rec.position[0][0], rec.position[0][1], rec.position[0][2]);
  const std::size_t n = rec.position.size() - 1;
  const Vec3 last(rec.position[n][0], rec.position[n][1], rec.position[n][2]);
  Placement placement;
  Vec3 x_goal = flange0 + (last - first) + c.goal_offset;
  PlacementError e = c.demonstration.closed
                         ? explicitPlacement(first, 1.0, Mat3::Identity(), flange0, placement)
                         : placementFromStartGoal(first, last, flange0, x_goal, placement);
  if (e != PlacementError::kNone) throw std::runtime_error(std::string("placement: ") + toString(e));

  ControllerState<7> state;
  const Check init = initialize(params, tables.demonstration(), placement, state);
  if (!init.ok()) throw std::runtime_error(std::string("run parameters: ") + init.field + ": " + init.reason);
  params.tank.rule = options.rule;

  const Environment environment = [&] {
    Environment env = c.environment;
    env.surface.height += flange0.z();
    return env;
  }();
  double now = 0.0;
  Vec6 flange_twist = Vec6::Zero();
  arm.addLoad({6, description.flange_position, [&](double t, const Vec3& p, const Vec3& v) {
                 Vec6 tw = flange_twist;
                 tw.head<3>() = v;
                 const EnvironmentWrench w = environment.evaluate(t, p, tw);
                 return Vec3((w.human + w.contact).head<3>());
               }});

  StorageCheck check(options.tolerance);
  RunResult result;
  std::mt19937_64 noise_rng(c.seed ^ 0x5EED5EEDULL);
  std::normal_distribution<double> noise(0.0, 1.0);
  const long ticks = static_cast<long>(std::lround(c.duration / c.dt));
  Vec6 e_dot_previous = Vec6::Zero();
  WrenchParts parts_previous;
  bool have_previous = false;
  Measurement<7> m;
  Command<7> cmd;
  double supplied = 0.0, throughput = 0.0, power_previous = 0.0, throughput_previous = 0.0;
  for (long k = 0; k < ticks; ++k) {
    now = arm.time();
    m.counter = static_cast<std::uint32_t>(k + 1);
    m.q = arm.q();
    m.qdot = arm.qdot();
    RobotTerms<7> terms;
    robot.computeTerms(m.q, m.qdot, terms);
    const Vec6 twist = terms.jacobian * m.qdot;
    flange_twist = twist;
    EnvironmentWrench w = environment.evaluate(now, arm.flangePosition(), twist);
    w.human.tail<3>().setZero();  // the plant takes forces on points
    w.contact.tail<3>().setZero();
    const Vec6 w_env = w.human + w.contact;
    for (int i = 0; i < 6; ++i) {
      m.w_s[i] = -w.contact[i] + c.sensor_bias[i] + c.sensor_noise * noise(noise_rng);
      m.w_est[i] = -w_env[i] + c.sensor_noise * noise(noise_rng);
    }
    // The energy supplied over the last interval (trapezoid; xi_dot_ref is continuous).
    const Vec6 e_dot_now = twist - asVector(state.reference.twist);
    const double power = e_dot_now.dot(w_env);
    if (k > 0) {
      supplied += 0.5 * c.dt * (power_previous + power);
      throughput += 0.5 * c.dt * (std::abs(power_previous) + std::abs(power)) + throughput_previous;
    }
    const bool primed = state.reference.primed && !state.safe;
    const Pose reference_before = state.reference.pose;
    const double psi = state.psi;
    tick(robot, params, tables.demonstration(), state, m, cmd);
    ++result.ticks;
    if ((cmd.status & kStatusSafeState) != 0) {
      if (result.safe_ticks++ == 0) result.first_safe_status = cmd.status;
      check.restart();
      have_previous = false;
    } else {
      TaskSpace<7> ts;
      computeTaskSpace(terms, 0.0, ts);
      const Vec6& e_dot = state.impedance.e_dot;
      StorageSample s;
      s.kinetic = 0.5 * e_dot.dot(applyLambda(ts, e_dot));
      s.potential =
          springEnergy(params.impedance.k_bar, terms.flange, primed ? reference_before : terms.flange);
      s.psi = std::max(psi, 0.0);  // 1/2 s^2 of eq (23) is never negative (a negative control's psi is)
      const WrenchParts parts =
          wrenchParts(state.task_wrench, state.impedance.wrench, params.impedance.k_bar,
                      params.impedance.d_bar, terms.flange, primed ? reference_before : terms.flange, e_dot);
      s.hold = have_previous ? holdBound(c.dt, e_dot_previous, e_dot, parts_previous, parts) : 0.0;
      parts_previous = parts;
      e_dot_previous = e_dot;
      have_previous = true;
      s.supplied = supplied;
      s.throughput = throughput;
      check.add(s);
      check.tank(params.tank, state.psi);
      if (state.impedance.zeta == 0.0) ++result.depleted_ticks;
    }
    result.alpha_max = std::max(result.alpha_max, state.alpha_h);
    // The interval ahead starts from this tick's e_dot.
    const Vec6 e_dot_start = twist - asVector(state.reference_twist);
    throughput_previous = c.dt * std::abs(e_dot_start.dot(state.task_wrench));
    power_previous = e_dot_start.dot(w_env);
    arm.step(c.dt, cmd.tau + arm.gravityTorque());  // the interface adds gravity compensation
  }
  result.check = check.summary();
  result.plant_evaluations = ticks * 4 * arm_options.substeps;
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace tandem::verification
