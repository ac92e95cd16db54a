// The main job's demonstration of the core: loads a demonstration, places it with a new
// start and goal, and runs the closed loop against the gantry plant, with an obstacle on
// the way, a human push, and a stiff surface to press on (a button, or a table). Writes CSV (path, field,
// placed demonstration) and a JSON summary; sim/plot_closed_loop_demo.gp draws PNGs.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "tandem/codegen/output.hpp"
#include "tandem/codegen/task_tables.hpp"
#include "tandem/controller.hpp"
#include "tandem/plants/closed_loop.hpp"
#include "tandem/plants/gantry.hpp"

using namespace tandem;

namespace {

constexpr int N = 7;

struct Options {
  std::string demo = "model/tasks/sample_reach/demonstration.csv";
  std::string out = "build/demo";
  double duration = 10.0;
  bool closed = false;
};

// An output file, written whole on commit() (codegen::writeAtomically): no half-written files.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path) : path_(std::move(path)) {}
  std::ostringstream& stream() { return out_; }
  void commit() { codegen::writeAtomically(path_, out_.str()); }

 private:
  std::string path_;
  std::ostringstream out_;
};

JointVector<N> inverseKinematics(const Vec3& x, double yaw) {
  JointVector<N> q = JointVector<N>::Zero();
  q.head<3>() = x;
  q[3] = yaw;
  return q;
}

// Generalisation: a new start and goal (eqs 2-3), or an explicit placement (closed).
Placement placeDemonstration(const codegen::DemonstrationRecording& rec, bool closed) {
  const Vec3 first(rec.position.front().data());
  const Vec3 last(rec.position.back().data());
  Placement placement;
  const Vec3 x_start = first + Vec3(-0.05, -0.05, 0.0);
  const Vec3 x_goal = last + Vec3(0.05, 0.0, -0.02);
  const PlacementError pe = closed
                                ? explicitPlacement(first, 1.2, Mat3(Eigen::AngleAxisd(0.3, Vec3::UnitZ())),
                                                    first + Vec3(0.0, 0.05, 0.0), placement)
                                : placementFromStartGoal(first, last, x_start, x_goal, placement);
  if (pe != PlacementError::kNone) throw std::runtime_error(std::string("placement: ") + toString(pe));
  return placement;
}

ControllerParams<N> demoParams() {
  ControllerParams<N> params;
  params.motion.v_dir = Vec3(0.0, 0.0, 0.05);
  params.motion.k_obs = 0.002;
  params.motion.rho = 0.06;
  params.null_space.posture.setZero();
  params.null_space.stiffness = JointVector<N>::Constant(2.0);
  return params;
}

// The plant side: the gantry, a surface under the goal (or the loop), a hand that pushes
// the arm 8 cm sideways from push_begin to push_end, the obstacle on the path.
struct GantrySide {
  const plants::Gantry<N>& robot;
  plants::GantryPlant<N> plant;
  double dt, surface_top, surface_stiffness, push_begin, push_end, hand_stiffness, hand_damping;
  Obstacle obstacle;
  Vec3 hand_target = Vec3::Zero();
  RobotTerms<N> terms{};
  Vec3 x = Vec3::Zero();
  bool pushing = false;
  Vec6 w_env = Vec6::Zero();  // the environment's wrench on the robot

  void sense(long k, Measurement<N>& m) {
    const double t = static_cast<double>(k) * dt;
    robot.computeTerms(plant.q, plant.qdot, terms);
    x = terms.flange.position;
    Vec6 w_contact = Vec6::Zero();
    if (x.z() < surface_top) {
      w_contact[2] = surface_stiffness * (surface_top - x.z()) - 20.0 * (terms.jacobian * plant.qdot)[2];
      w_contact[2] = std::max(0.0, w_contact[2]);
    }
    pushing = t >= push_begin && t < push_end;
    if (k == static_cast<int>(push_begin / dt)) hand_target = x + Vec3(0.0, 0.08, 0.0);
    w_env = w_contact;
    if (pushing) {
      const Vec3 v = (terms.jacobian * plant.qdot).head<3>();
      w_env.head<3>() += hand_stiffness * (hand_target - x) - hand_damping * v;
    }
    m.q = plant.q;
    m.qdot = plant.qdot;
    m.w_s = -w_contact;  // the sensor sees the tool-side contact only
    m.w_est = -w_env;    // joint torques see every contact
    m.obstacle_count = 1;
    m.obstacles[0] = obstacle;
  }
  void hold(const Command<N>& cmd, double h) { plant.step(robot, h, cmd.tau, w_env); }
};
// The path (every 10th period), the figures of the run, the progress.
struct PathWriter : plants::AfterControlOnly {
  const GantrySide& side;
  const ControllerState<N>& state;
  std::ostringstream& path;
  long ticks;
  double max_push_deviation = 0.0, min_clearance = 1e9, max_fz = 0.0;
  void afterControl(long k, const Measurement<N>& m, const Command<N>& cmd) {
    const double t = static_cast<double>(k) * side.dt;
    const Vec3& x = side.x;
    if (cmd.status & kStatusSafeState)
      throw std::runtime_error("controller entered the safe state at t = " + std::to_string(t) +
                               " s, status " + std::to_string(cmd.status));
    min_clearance = std::min(min_clearance, (x - side.obstacle.center).norm() - side.obstacle.radius);
    if (side.pushing) max_push_deviation = std::max(max_push_deviation, (x - state.motion.x_nearest).norm());
    max_fz = std::max(max_fz, -m.w_s[2]);
    if (k % 10 == 0) {
      const Vec3& r = state.reference.pose.position;
      const Vec3& n = state.motion.x_nearest;
      path << t << ',' << x.x() << ',' << x.y() << ',' << x.z() << ',' << r.x() << ',' << r.y() << ','
           << r.z() << ',' << n.x() << ',' << n.y() << ',' << n.z() << ',' << cmd.alpha_h << ','
           << cmd.tank_energy << ',' << state.motion.w_ref[2] << ',' << m.w_s[2] << ',' << state.motion.beta
           << ',' << state.impedance.zeta << ',' << cmd.i_min << ',' << cmd.status << '\n';
    }
    if (k % (ticks / 10) == 0) std::fprintf(stderr, "\rsimulating %3ld%%", 100 * k / ticks);
  }
};

// The placed demonstration.
void writePlacedDemonstration(const std::string& path, const Demonstration& demo,
                              const codegen::DemonstrationRecording& rec, const Placement& placement) {
  AtomicFile demo_csv(path);
  demo_csv.stream() << "x,y,z\n";
  for (int i = 0; i < demo.count; ++i) {
    const Vec3 p = placement.toWorld(Vec3(rec.position[i].data()));
    demo_csv.stream() << p.x() << ',' << p.y() << ',' << p.z() << '\n';
  }
  demo_csv.commit();
}

// The reference field (eqs 13-14) on a horizontal slice through the placed demonstration.
void writeField(const std::string& path, const ControllerParams<N>& params, const Demonstration& demo,
                const codegen::DemonstrationRecording& rec, const Placement& placement,
                const Obstacle& obstacle) {
  AtomicFile field_csv(path);
  field_csv.stream() << "x,y,z,vx,vy,vz\n";
  Eigen::AlignedBox3d box;
  for (int i = 0; i < demo.count; ++i) box.extend(placement.toWorld(Vec3(rec.position[i].data())));
  const double z_slice = box.center().z();
  for (int i = 0; i <= 24; ++i) {
    for (int j = 0; j <= 24; ++j) {
      Pose p;
      p.position = Vec3(box.min().x() - 0.05 + (box.sizes().x() + 0.1) * i / 24.0,
                        box.min().y() - 0.05 + (box.sizes().y() + 0.1) * j / 24.0, z_slice);
      MotionOutput out;
      evaluateMotion(params.motion, demo, placement, p, 0.0, &obstacle, 0, out);
      field_csv.stream() << p.position.x() << ',' << p.position.y() << ',' << z_slice << ','
                         << out.xdot_ref.x() << ',' << out.xdot_ref.y() << ',' << out.xdot_ref.z() << '\n';
    }
  }
  field_csv.commit();
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  CLI::App app{"Closed loop of the Tandem core against a gantry plant"};
  app.add_option("--demo", opt.demo, "demonstration CSV")->check(CLI::ExistingFile);
  app.add_option("--out", opt.out, "output folder (created)");
  app.add_option("--duration", opt.duration, "simulated time (s)")->check(CLI::Range(0.1, 600.0));
  app.add_flag("--closed", opt.closed, "the demonstration is a closed loop");
  CLI11_PARSE(app, argc, argv);

  try {
    std::filesystem::create_directories(opt.out);
    const codegen::TaskTables tables(codegen::readDemonstrationCsv(opt.demo), opt.closed);
    const Demonstration& demo = tables.demonstration();
    const auto& rec = tables.recording();
    const Vec3 first(rec.position.front().data());
    const Vec3 last(rec.position.back().data());
    const Placement placement = placeDemonstration(rec, opt.closed);

    plants::Gantry<N> robot;
    const ControllerParams<N> params = demoParams();
    ControllerState<N> state;
    ControllerModel<plants::Gantry<N>> model;
    const Validation c = initialize(robot, params, demo, placement, model, state);
    if (!c.ok()) throw std::runtime_error(std::string(c.field) + ": " + c.reason);

    // The world: an obstacle half-way, a human push, and a stiff button under the goal.
    const Vec3 mid = placement.toWorld(Vec3(rec.position[demo.count / 2].data()));
    Obstacle obstacle{mid + Vec3(0.0, 0.0, -0.01), 0.03, true};
    // The hand: an impedance that drags the flange 8 cm along +y from where it grabbed it.
    const double push_begin = 3.0, push_end = 4.0, hand_stiffness = 300.0, hand_damping = 30.0;
    // A stiff surface under the pressing point: a button 5 mm above the goal (15 N there)
    // for an open task, a table for a closed one, its top as far above the path as the
    // demonstrated force presses into it.
    const Vec3 goal_world = placement.toWorld(last);
    const double surface_stiffness = 3000.0;
    const double surface_top = opt.closed
                                   ? placement.toWorld(first).z() - rec.wrench.front()[2] / surface_stiffness
                                   : goal_world.z() + 0.005;
    GantrySide side{robot,      {},       params.dt,      surface_top,  surface_stiffness,
                    push_begin, push_end, hand_stiffness, hand_damping, obstacle};
    side.plant.q = inverseKinematics(placement.toWorld(first) + Vec3(0.03, 0.04, 0.05), 0.0);

    AtomicFile path_csv(opt.out + "/path.csv");
    auto& path = path_csv.stream();
    path << "t,x,y,z,x_ref,y_ref,z_ref,x_near,y_near,z_near,alpha_h,psi,fz_ref,fz_s,beta,zeta,i_min,status\n";
    const int ticks = static_cast<int>(opt.duration / params.dt);
    plants::InProcessController<ControllerModel<plants::Gantry<N>>, ControllerState<N>> controller{model,
                                                                                                   state};
    PathWriter writer{{}, side, state, path, ticks};
    plants::runClosedLoop<N>(ticks, params.dt, side, controller, writer);
    const double max_push_deviation = writer.max_push_deviation, min_clearance = writer.min_clearance,
                 max_fz = writer.max_fz;
    std::fprintf(stderr, "\rsimulating 100%%\n");
    path_csv.commit();

    writePlacedDemonstration(opt.out + "/demonstration_placed.csv", demo, rec, placement);
    writeField(opt.out + "/field.csv", params, demo, rec, placement, obstacle);

    RobotTerms<N> terms;
    robot.computeTerms(side.plant.q, side.plant.qdot, terms);
    const double goal_error =
        opt.closed ? 0.0 : (terms.flange.position.head<2>() - goal_world.head<2>()).norm();
    AtomicFile summary(opt.out + "/summary.json");
    summary.stream() << "{\n  \"demonstration\": \"" << opt.demo
                     << "\",\n  \"closed\": " << (opt.closed ? "true" : "false")
                     << ",\n  \"final_xy_distance_to_goal_m\": " << goal_error
                     << ",\n  \"max_deviation_during_push_m\": " << max_push_deviation
                     << ",\n  \"min_obstacle_clearance_m\": " << min_clearance
                     << ",\n  \"max_pressing_force_N\": " << max_fz
                     << ",\n  \"final_tank_energy_J\": " << state.psi << "\n}\n";
    summary.commit();
    std::printf(
        "final xy distance to goal %.4f m, push deviation %.4f m, obstacle clearance %.4f m, max force %.2f "
        "N, tank %.2f J\n",
        goal_error, max_push_deviation, min_clearance, max_fz, state.psi);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tandem-demo: %s\n", e.what());
    return 1;
  }
  return 0;
}
