#include "tandem/verification/cvode_run.hpp"

#include <chrono>
#include <fstream>
#include <random>
#include <stdexcept>

#include "tandem/codegen/task_tables.hpp"
#include "tandem/controller.hpp"
#include "tandem/negative_controls.hpp"
#include "tandem/plants/closed_loop.hpp"
#include "tandem/spatial_spring.hpp"
#include "tandem/verification/cvode_plant.hpp"
#include "tandem/verification/fp_traps.hpp"
#include "tandem/verification/storage_observer.hpp"
#include "tandem/verification/trace_file.hpp"
#include "tandem/verification/wrench_sensors.hpp"

namespace tandem::verification {
namespace {

Vec3 sample(const codegen::DemonstrationRecording& r, std::size_t i) { return Vec3(r.position[i].data()); }

// Everything one run needs, set up from its configuration.
struct RunSetup {
  std::unique_ptr<codegen::TaskTables> tables;
  Placement placement;
  Vec3 x_start = Vec3::Zero(), x_goal = Vec3::Zero();
  Pose initial;
  std::vector<MovingObstacle> obstacles;
  Environment environment;
};

RunSetup setUp(const RunConfig& c, DemonstrationLibrary& library) {
  RunSetup s;
  const codegen::DemonstrationRecording rec = library.recording(c.demonstration);
  s.tables = std::make_unique<codegen::TaskTables>(rec, c.demonstration.closed);
  const Vec3 first = sample(rec, 0), last = sample(rec, rec.position.size() - 1);
  PlacementError e;
  if (c.demonstration.closed) {
    e = explicitPlacement(first, 1.0, Mat3::Identity(), first + c.closed_translation, s.placement);
  } else {
    s.x_start = first + c.start_offset;
    s.x_goal = last + c.goal_offset;
    e = placementFromStartGoal(first, last, s.x_start, s.x_goal, s.placement);
  }
  if (e != PlacementError::kNone) throw std::runtime_error(std::string("placement: ") + toString(e));
  const auto& o = rec.orientation[0];
  const Quat demo_orientation(o[0], o[1], o[2], o[3]);
  s.initial.position = s.placement.toWorld(first) + c.initial_offset;
  s.initial.orientation =
      (Quat(Eigen::AngleAxisd(c.initial_rotation.norm(), c.initial_rotation.norm() > 0
                                                             ? c.initial_rotation.normalized()
                                                             : Vec3::UnitX())) *
       Quat(s.placement.rotation) * demo_orientation)
          .normalized();
  // Obstacles sit on the path (between a quarter and three quarters of it), off by a radius.
  s.obstacles = c.obstacles;
  for (std::size_t k = 0; k < s.obstacles.size(); ++k) {
    const std::size_t i = rec.position.size() * (1 + 2 * (c.seed % 1000 + 97 * k) % 1000 / 1000.0) / 4;
    const double r = s.obstacles[k].obstacle.radius;
    s.obstacles[k].obstacle.center = s.placement.toWorld(sample(rec, std::min(i, rec.position.size() - 1))) +
                                     Vec3(0.0, 0.0, r * (k % 2 == 0 ? 1.0 : -1.0));
  }
  s.environment = c.environment;
  s.environment.surface.height += s.initial.position.z();
  return s;
}

}  // namespace

RunResult runOnCvode(const RunConfig& c, const RunOptions& options, DemonstrationLibrary& library) {
  const auto wall_start = std::chrono::steady_clock::now();
  RunSetup setup = setUp(c, library);
  const plants::Gantry<6> robot(c.inertias, plants::Gantry<6>::wideLimits());
  const Demonstration& demo = setup.tables->demonstration();

  ControllerParams<6> drawn = c.params;
  drawn.tank.port = options.port;
  drawn.motion.search_leaf_budget = options.search_leaf_budget;
  ControllerState<6> state;
  ControllerModel<plants::Gantry<6>> model;
  const Validation init = initialize(robot, drawn, demo, setup.placement, model, state);
  if (!init.ok()) throw std::runtime_error(std::string("run parameters: ") + init.field + ": " + init.reason);
  NegativeControls::setTankRule(model, options.rule);  // the negative controls' rules (test seam)
  NegativeControls::setTankBooking(model, options.booking);
  const ControllerParams<6>& params = model.params();

  CvodePlant plant(robot, setup.environment, CvodeTolerances{}, options.cvode_method);
  JointVector<6> qdot0;
  {
    RobotTerms<6> t;
    const JointVector<6> q0 = plants::Gantry<6>::jointsFor(setup.initial);
    robot.computeTerms(q0, JointVector<6>::Zero(), t);
    qdot0 = t.jacobian.partialPivLu().solve(c.initial_twist);
    plant.reset(0.0, q0, qdot0);
  }

  // The plant side: the CVODE plant, the sensors (bias, white noise), the moving obstacles and
  // goal; the held input carries the reference's twist for the error port's supply.
  struct CvodeSide {
    const RunConfig& c;
    const RunSetup& setup;
    const plants::Gantry<6>& robot;
    CvodePlant& plant;
    const ControllerState<6>& state;
    TankPort check_port;
    WrenchSensors sensors;
    double now = 0.0;
    RobotTerms<6> terms{};

    void sense(long, Measurement<6>& m) {
      const double t = plant.time();
      now = t;
      m.q = plant.q();
      m.qdot = plant.qdot();
      robot.computeTerms(m.q, m.qdot, terms);
      const Vec6 twist = terms.jacobian * m.qdot;
      const EnvironmentWrench w = setup.environment.evaluate(t, terms.flange.position, twist);
      sensors.measure(-w.contact, -(w.contact + w.human), m);  // exerted by the robot
      m.obstacle_count = 0;
      for (const MovingObstacle& o : setup.obstacles) {
        if (t < o.detected_at) continue;
        m.obstacles[m.obstacle_count] = o.obstacle;
        m.obstacles[m.obstacle_count].center += t * o.velocity;
        ++m.obstacle_count;
      }
      m.has_start_goal = !c.demonstration.closed;
      m.x_start = setup.x_start;
      m.x_goal = setup.x_goal + std::sin(2.0 * M_PI * c.goal_frequency * t) * c.goal_motion;
    }
    PlantSample<6> sample(const Measurement<6>& m) const {
      const PlantEnergy energy = plant.energy();
      PlantSample<6> out;
      if (check_port == TankPort::kPhysical) {
        out.supplied = energy.physical_supplied;
        out.throughput = energy.physical_environment_absolute + energy.physical_controller_absolute;
        out.kinetic = 0.5 * m.qdot.dot(terms.inertia * m.qdot);  // the plant is the model
        out.q = m.q;
        out.qdot = m.qdot;
        out.gravity = terms.gravity;
        out.gravity_potential = energy.gravity_potential;
        out.integration_bound = energy.integration_residual;
      } else {
        out.supplied = energy.supplied;
        out.throughput = energy.environment_absolute + energy.controller_absolute;
      }
      return out;
    }
    void hold(const Command<6>& cmd, double dt) {
      HeldInput in;
      in.tau = cmd.tau;
      in.reference_twist = asVector(state.reference_twist);
      in.reference_acceleration = state.reference.acceleration;
      in.task_wrench = state.task_wrench;
      plant.advance(dt, in);
    }
  };

  StorageAccount<6> account(options.tolerance, options.check_port, options.booking);
  TraceFile trace(options.trace_file);
  RunResult result;
  CvodeSide side{c,
                 setup,
                 robot,
                 plant,
                 state,
                 options.check_port,
                 {c.sensor_bias, c.sensor_noise, std::mt19937_64(c.seed ^ 0x5EED5EEDULL)}};
  plants::InProcessController<ControllerModel<plants::Gantry<6>>, ControllerState<6>> controller{model,
                                                                                                 state};
  StorageObserver<6, CvodeSide> storage{account, trace, params, state, side, result};
  const long ticks = std::lround(c.duration / c.dt);
  if (options.fp_traps) {
    TrappedController<decltype(controller)> trapped{controller};
    plants::runClosedLoop<6>(ticks, c.dt, side, trapped, storage);
  } else {
    plants::runClosedLoop<6>(ticks, c.dt, side, controller, storage);
  }
  trace.finish();
  result.check = account.summary();
  result.sampling_error = account.samplingError();
  result.integration_error = plant.energy().integration_residual;
  result.plant_evaluations = plant.rhsEvaluations();
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace tandem::verification
