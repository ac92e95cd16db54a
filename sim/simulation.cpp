#include "tandem/sim/simulation.hpp"

#include <chrono>
#include <cstdio>

#include "tandem/codegen/robot_description.hpp"
#include "tandem/plants/closed_loop.hpp"
#include "tandem/sim/robot_interface.hpp"
#include "tandem/sim/sensors/momentum_observer.hpp"
#include "tandem/sim/sensors/sensor_noise.hpp"

namespace tandem::sim {

double RunResult::realTimeFactor() const {
  return ticks.empty() || wall_seconds <= 0.0 ? 0.0 : ticks.back().t / wall_seconds;
}

RunResult runScenario(const Scenario& sc, const TaskSetup& task, Controller& controller,
                      const RunOptions& o) {
  constexpr int N = 7;
  const double dt = task.params.dt;
  const double duration = o.duration > 0.0 ? o.duration : sc.duration;
  const codegen::RobotDescription robot_description =
      codegen::readRobotDescription(robotDescriptionFile(), "fr3_flange");
  plants::SimbodyArm arm(robot_description, sc.plant);
  const robots::Fr3 model;
  const Vec3 flange = robot_description.flange_position;  // in the last link's frame
  const int last = N - 1;

  // World loads on the arm (evaluated on every integration stage).
  std::vector<int> tool_loads;  // beyond the wrist sensor, at the flange point
  int button_load = -1;
  if (sc.button) {
    const Button button = *sc.button;
    button_load = arm.addLoad(
        {last, flange, [button](double, const Vec3& p, const Vec3& v) { return button.force(p, v); }});
    tool_loads.push_back(button_load);
  }
  if (sc.table) {
    const Table table = *sc.table;
    tool_loads.push_back(arm.addLoad(
        {last, flange, [table](double, const Vec3& p, const Vec3& v) { return table.force(p, v); }}));
  }
  std::vector<HumanAction> human = sc.human;  // grasp state changes during the run
  std::vector<int> human_loads;
  for (const HumanAction& a : human) {
    const HumanAction* action = &a;
    human_loads.push_back(arm.addLoad({a.link, a.station, [action](double t, const Vec3& p, const Vec3& v) {
                                         return action->load(t, p, v);
                                       }}));
  }

  JointVector<N> q0 = task.params.null_space.posture;
  if (sc.initial_q.size() == N) q0 = sc.initial_q;
  arm.setState(q0, Eigen::VectorXd::Zero(N));

  RobotInterface interface;
  interface.effort = model.limits().tau_max;
  interface.torque_rate = model.limits().dtau_max;
  SensorNoise<6> wrist(sc.seed);
  wrist.bias = sc.wrist.bias;
  wrist.stddev = sc.wrist.stddev;
  wrist.cutoff_hz = sc.wrist.cutoff_hz;
  SensorNoise<N> joint_noise(sc.seed + 1);
  joint_noise.stddev = JointVector<N>::Constant(sc.joint_torque.stddev);
  SensorNoise<6> estimate_filter(sc.seed + 2);
  estimate_filter.cutoff_hz = sc.joint_torque.cutoff_hz;
  MomentumObserver<robots::Fr3> observer;
  observer.gain = sc.joint_torque.observer_gain;

  // The plant side: the arm, its interface, the sensors, the world; each period's record
  // begun from what was sensed.
  struct ScenarioSide {
    const Scenario& sc;
    const RunOptions& o;
    double dt;
    plants::SimbodyArm& arm;
    const robots::Fr3& model;
    const Vec3& flange;
    std::vector<HumanAction>& human;
    const std::vector<int>& tool_loads;
    const std::vector<int>& human_loads;
    int button_load;
    RobotInterface& interface;
    SensorNoise<6>& wrist;
    SensorNoise<N>& joint_noise;
    SensorNoise<6>& estimate_filter;
    MomentumObserver<robots::Fr3>& observer;
    Eigen::VectorXd tau_motor;
    TickRecord r{};

    void sense(long, Measurement<N>& m) {
      constexpr int last = N - 1;
      const double t = arm.time();
      const JointVector<N> q = arm.q(), qdot = arm.qdot();
      r = TickRecord{};
      r.t = t;
      r.q = q;
      r.x = arm.pointPosition(last, flange);
      r.xdot = arm.pointVelocity(last, flange);
      r.orientation = Quat(arm.flangeRotation());

      // Sensors. Wrist: the loads beyond it (tool side), as exerted by the robot.
      Vec6 tool = Vec6::Zero();
      for (int i : tool_loads) {
        const Vec3 f = arm.loadForce(i);
        tool.head<3>() += f;
        if (i == button_load) r.button_force = f.z();
      }
      r.tool_contact_power = -tool.head<3>().dot(r.xdot);
      for (std::size_t i = 0; i < human.size(); ++i) {
        const Vec3 f = arm.loadForce(human_loads[i]);
        r.f_human += f;
        r.human_active = r.human_active || human[i].active(t);
        if (human[i].on_tool) {
          tool.head<3>() += f;
          tool.tail<3>() += (arm.pointPosition(human[i].link, human[i].station) - r.x).cross(f);
        }
      }
      m.q = q;
      m.qdot = qdot;
      m.w_s = wrist.measure(-tool, dt);
      // Joint torque sensors: the motor torque minus friction (what reaches the links).
      const JointVector<N> tau_j = joint_noise.measure(tau_motor - arm.frictionTorque(), dt);
      m.w_est = estimate_filter.measure(-observer.update(model, q, qdot, tau_j, dt), dt);
      if (!o.without_obstacles) {
        m.obstacle_count = static_cast<int>(sc.obstacles.size());
        for (std::size_t i = 0; i < sc.obstacles.size(); ++i) {
          m.obstacles[i] = sc.obstacles[i].sensed(t);
          if (!m.obstacles[i].active) continue;  // clearance counts once the controller knows of it
          r.obstacle_clearance = std::min(
              r.obstacle_clearance, (r.x - sc.obstacles[i].centerAt(t)).norm() - sc.obstacles[i].radius);
        }
      }
      if (sc.button) r.button_travel = sc.button->travel(r.x);
      r.joint_friction_power = arm.frictionTorque().dot(qdot);
    }
    // The robot's interface (gravity, rate and effort limits), the hands, the arm.
    void hold(const Command<N>& cmd, double dt) {
      tau_motor = interface.motorTorque(cmd.tau, arm.gravityTorque(), dt);
      for (HumanAction& a : human) {  // a hand grasps its point when its action starts
        if (a.kind == HumanAction::Kind::kDrag && !a.grasped && r.t >= a.start) {
          a.grasp = arm.pointPosition(a.link, a.station);
          a.grasped = true;
        }
      }
      arm.step(dt, tau_motor);
    }
  };
  // The record of each period, the controller's tank flows, the progress.
  struct Recorder : plants::AfterControlOnly {
    ScenarioSide& side;
    const Controller& controller;
    const RunOptions& o;
    double dt, duration;
    long ticks;
    RunResult& result;
    std::chrono::steady_clock::time_point wall_start;
    void afterControl(long k, const Measurement<N>& m, const Command<N>& cmd) {
      TickRecord& r = side.r;
      if (const TankFlows* flows = controller.tankFlows()) {
        r.has_tank_flows = true;
        r.tank_flows = *flows;
      }
      r.x_ref = cmd.x_ref;
      r.f_ref = cmd.w_ref.head<3>();
      r.w_s = m.w_s;
      r.f_s = m.w_s.head<3>();
      r.f_est = m.w_est.head<3>();
      r.alpha_h = cmd.alpha_h;
      r.psi = cmd.tank_energy;
      r.status = cmd.status;
      r.i_min = cmd.i_min;
      r.command = cmd;
      result.ticks.push_back(r);
      if (o.on_progress && ((k + 1) % 1000 == 0 || k + 1 == ticks))
        o.on_progress(o.label, r.t + dt, duration);
      if (o.progress && ((k + 1) % 1000 == 0 || k + 1 == ticks)) {
        const double t = r.t;
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
        std::fprintf(stderr, "\r%s: %6.1f/%.1f s simulated, %5.1fx real time, alpha_h %.2f, psi %5.1f J",
                     o.label.c_str(), t + dt, duration, (t + dt) / wall, cmd.alpha_h, cmd.tank_energy);
      }
    }
  };

  RunResult result;
  const int ticks = static_cast<int>(duration / dt + 0.5);
  result.ticks.reserve(static_cast<std::size_t>(ticks));
  const auto wall_start = std::chrono::steady_clock::now();
  ScenarioSide side{sc,          o,
                    dt,          arm,
                    model,       flange,
                    human,       tool_loads,
                    human_loads, button_load,
                    interface,   wrist,
                    joint_noise, estimate_filter,
                    observer,    arm.gravityTorque()};
  Recorder recorder{{}, side, controller, o, dt, duration, ticks, result, wall_start};
  plants::runClosedLoop<N>(ticks, dt, side, controller, recorder);
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (o.progress) std::fprintf(stderr, "\n");
  result.rate_limited = interface.rate_limited;
  result.effort_limited = interface.effort_limited;
  return result;
}

}  // namespace tandem::sim
