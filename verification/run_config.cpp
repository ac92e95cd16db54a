#include "tandem/verification/run_config.hpp"

#include <cmath>
#include <random>
#include <sstream>

namespace tandem::verification {

std::uint64_t runSeed(std::uint64_t campaign_seed, std::uint64_t index) {
  std::uint64_t z = campaign_seed + 0x9E3779B97F4A7C15ULL * (index + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

namespace {

class Draw {
 public:
  explicit Draw(std::uint64_t seed) : rng_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  double logUniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  Vec3 vec3(double half_width) {
    return Vec3(uniform(-half_width, half_width), uniform(-half_width, half_width),
                uniform(-half_width, half_width));
  }
  Vec6 vec6(double linear, double angular) {
    Vec6 v;
    v << vec3(linear), vec3(angular);
    return v;
  }
  // A random symmetric positive-definite inertia with principal values in [lo, hi].
  Mat3 inertia(double lo, double hi) {
    const Quat r = Quat(Eigen::AngleAxisd(uniform(0, M_PI), vec3(1.0).normalized()));
    const Vec3 principal(logUniform(lo, hi), logUniform(lo, hi), logUniform(lo, hi));
    return r.toRotationMatrix() * principal.asDiagonal() * r.toRotationMatrix().transpose();
  }

 private:
  std::mt19937_64 rng_;
};

void drawController(Draw& d, RunConfig& c) {
  ControllerParams<6>& p = c.params;
  const double rates[] = {0.0005, 0.001, 0.001, 0.002};
  c.dt = rates[d.integer(0, 3)];
  p.dt = c.dt;
  ImpedanceParams& i = p.impedance;
  const double kt = d.logUniform(100.0, 3000.0), kr = d.logUniform(2.0, 60.0);
  i.k_max << kt, kt * d.uniform(0.5, 1.5), kt * d.uniform(0.5, 1.5), kr, kr * d.uniform(0.5, 1.5), kr;
  const double kbt = d.logUniform(5.0, 300.0), kbr = d.logUniform(0.2, 5.0);
  i.k_bar << kbt, kbt, kbt * d.uniform(0.5, 1.5), kbr, kbr, kbr;
  for (int k = 0; k < 6; ++k) i.d_bar[k] = d.uniform(0.3, 2.0) * 2.0 * std::sqrt(i.k_bar[k]);
  i.damping_ratio = d.uniform(0.3, 1.5);
  i.k_w = Vec6::Constant(d.uniform(0.0, 1.0));
  i.k_i = Vec6::Constant(d.chance(0.3) ? 0.0 : d.logUniform(0.1, 10.0));
  i.integral_limit = Vec6::Constant(d.uniform(1.0, 30.0));
  TankParams& t = p.tank;
  t.psi_low = d.logUniform(0.2, 10.0);
  t.psi_high = t.psi_low + d.logUniform(0.5, 100.0);
  // Often start close to the lower threshold, so that the tank runs dry.
  t.psi_initial =
      t.psi_low + (d.chance(0.5) ? d.uniform(0.0, 0.05) : d.uniform(0.0, 1.0)) * (t.psi_high - t.psi_low);
  t.psi_resume = t.psi_low + 0.5 * (t.psi_high - t.psi_low);  // no draw: the other draws stay as they were
  ArbitratorParams& a = p.arbitrator;
  a.a = d.uniform(0.5, 5.0);
  a.b = d.uniform(0.0, 5.0);
  a.c1 = d.uniform(0.0, 2.0);
  a.c2 = d.uniform(0.05, 2.0);
  a.g_plus = d.logUniform(1e-3, 1.0);
  a.g_minus = d.logUniform(5e-4, 0.5);
  MotionParams& m = p.motion;
  m.lambda_linear = Vec3::Constant(d.logUniform(0.5, 10.0));
  m.lambda_angular = Vec3::Constant(d.logUniform(0.5, 10.0));
  m.v_th = d.uniform(0.05, 0.5);
  m.omega_th = d.uniform(0.1, 1.5);
  m.w_th = d.uniform(0.005, 0.05);
  m.k_obs = d.logUniform(1e-4, 1e-1);
  m.rho = d.chance(0.5) ? 1e300 : d.uniform(0.03, 0.2);
  if (d.chance(0.5)) m.v_dir = d.vec3(0.2);
  ReferenceParams& r = p.reference;
  r.pull_gain = d.uniform(0.0, 40.0);
  r.anchor_gain = d.chance(0.5) ? 0.0 : d.uniform(0.0, 5.0);
  r.position_error_limit = d.uniform(0.01, 0.1);
  r.orientation_error_limit = d.uniform(0.05, 0.5);
  r.limit_gain = d.uniform(0.0, 100.0);
  r.acceleration_time_constant = d.chance(0.5) ? 0.0 : d.uniform(0.0, 0.03);
  r.linear_acceleration_limit = d.logUniform(3.0, 100.0);
  r.angular_acceleration_limit = d.logUniform(10.0, 300.0);
  p.null_space.stiffness.setZero();  // a non-redundant arm has no null space
  p.null_space.damping.setZero();
  p.task_regularization = 0.0;
  p.input.wrench_max = 1e4;
  p.input.velocity_factor = 1.0;
}

// The keys of the progress-aware nearest sample, eq (16)'s hysteresis, the tool side's
// low-pass and the reference's jerk limits, from a stream of their own (drawRun): every
// other draw of a run stays as it was without them.
void drawContactKeys(Draw& d, RunConfig& c) {
  MotionParams& m = c.params.motion;
  m.w_th_margin = d.uniform(0.0, 0.01);
  m.window = d.chance(0.25) ? 0 : d.integer(1, 80);
  m.window_distance = d.logUniform(0.002, 0.05);
  m.window_authority = d.uniform(0.0, 1.0);
  m.contact_force = d.logUniform(0.2, 10.0);
  m.lateral_weight = d.uniform(0.0, 1.0);
  m.contact_step = d.integer(1, 4);
  m.impact_rise = d.logUniform(0.5, 20.0);
  m.impact_speed = d.logUniform(0.002, 0.1);
  m.impact_braking = d.logUniform(0.5, 50.0);
  c.params.arbitrator.tool_time_constant = d.chance(0.25) ? 0.0 : d.uniform(0.0, 0.1);
  c.params.reference.linear_jerk_limit = d.logUniform(10.0, 1e4);
  c.params.reference.angular_jerk_limit = d.logUniform(100.0, 1e5);
}

void drawPlant(Draw& d, RunConfig& c) {
  plants::GantryInertias& g = c.inertias;
  for (double& m : g.carriage_mass) m = d.uniform(1.0, 15.0);
  for (int k = 0; k < 2; ++k) {
    g.wrist_mass[k] = d.uniform(0.05, 1.0);
    g.wrist_inertia[k] = d.inertia(1e-4, 1e-2);
  }
  g.tool_mass = d.uniform(0.2, 4.0);
  g.tool_com = d.vec3(0.1);
  g.tool_inertia = d.inertia(5e-4, 5e-2);
  // Rotor inertias like the FR3's (0.1 kg m^2): with D = 2 sqrt(K) in unit-mass form the
  // sampled damper needs D dt / I well below 2, or the discrete loop itself goes unstable.
  for (int k = 0; k < 6; ++k) g.drive_inertia[k] = k < 3 ? d.uniform(0.2, 5.0) : d.uniform(0.08, 0.2);
}

void drawEnvironment(Draw& d, RunConfig& c) {
  Environment& e = c.environment;
  const int events = d.integer(0, 4);
  for (int k = 0; k < events; ++k) {
    WrenchEvent w;
    w.start = d.uniform(0.0, c.duration);
    const int kind = d.integer(0, 2);  // pulse, step, sustained push
    // A step holds until the run ends or a while (a hand that pushes a compliant arm for
    // ever would push it out of its workspace).
    w.duration = kind == 0 ? d.uniform(0.005, 0.1) : kind == 1 ? d.uniform(0.3, 3.0) : d.uniform(0.1, 1.0);
    w.rise = kind == 2 ? d.uniform(0.02, 0.3) : 0.0;
    w.wrench = d.vec6(d.uniform(1.0, 20.0), d.uniform(0.02, 0.5));
    e.human_events.push_back(w);
  }
  if (d.chance(0.5)) {
    e.human_noise.amplitude = d.vec6(d.uniform(0.0, 5.0), d.uniform(0.0, 0.1)).cwiseAbs();
    for (auto& row : e.human_noise.phase) {
      for (double& ph : row) ph = d.uniform(0.0, 2.0 * M_PI);
    }
  }
}

void drawTask(Draw& d, RunConfig& c, const std::vector<std::string>& lasa_shapes) {
  static const char* tasks[] = {"button_press", "leaf_polish", "sample_loop", "sample_reach"};
  DemonstrationSource& s = c.demonstration;
  if (!lasa_shapes.empty() && d.chance(0.5)) {
    s.kind = "lasa";
    s.name = lasa_shapes[d.integer(0, static_cast<int>(lasa_shapes.size()) - 1)];
    s.lasa_demo = d.integer(1, 7);
    s.lasa_scale = d.uniform(0.002, 0.006);
    if (d.chance(0.5)) s.wrench_force = d.vec3(10.0);
  } else {
    s.kind = "task";
    s.name = tasks[d.integer(0, 3)];
    s.closed = s.name == "leaf_polish" || s.name == "sample_loop";
  }
  c.start_offset = d.vec3(0.05);
  c.goal_offset = d.vec3(0.05);
  if (d.chance(0.3)) {
    c.goal_motion = d.vec3(0.05);
    c.goal_frequency = d.uniform(0.1, 2.0);
  }
  c.closed_translation = d.vec3(0.05);
  const int obstacles = d.integer(0, 2);
  for (int k = 0; k < obstacles; ++k) {
    MovingObstacle o;
    o.obstacle.radius = d.uniform(0.01, 0.06);
    o.obstacle.active = true;
    o.detected_at = d.uniform(0.0, c.duration);
    o.velocity = d.chance(0.5) ? d.vec3(0.1) : Vec3::Zero();
    c.obstacles.push_back(o);  // the centre is placed near the path when the run starts
  }
  c.initial_offset = d.vec3(0.04);
  c.initial_rotation = d.vec3(0.2);
  c.initial_twist = d.vec6(0.1, 0.3);
  c.sensor_bias = d.vec6(1.0, 0.05);
  c.sensor_noise = d.uniform(0.0, 1.0);
  // A stiff surface under the start, sometimes: the tool starts on it or reaches it.
  if (d.chance(0.4)) {
    Surface& f = c.environment.surface;
    f.present = true;
    f.height = d.uniform(-0.03, 0.01);  // relative to the start's height; set when placed
    f.stiffness = d.logUniform(1e3, 1e5);
    f.damping = d.uniform(0.0, 100.0);
    f.friction = d.uniform(0.0, 30.0);
  }
}

// After the standard draw, so that a standard run's draws do not depend on this. A run in
// which the tank matters on either port: the tank starts just above psi_low; a hand pushes
// the arm a few centimetres off its reference and takes the authority (K(t) falls to about 0,
// only Kbar resists), then lets go and gives the authority back within a few ticks, so that
// K(t) rises to K_max on the stretched spring before the arm returns. The energy
// 1/2 e^T (K_max - K) e is what the tank must pay (on the error port through the bracket of
// eq (22)), well above its head room; lightly damped, so that the dampers (which refill the
// error port's tank) cannot pay it back in time.
void drawDepletion(Draw& d, RunConfig& c) {
  TankParams& t = c.params.tank;
  // A small psi_low, so that energy the tank does not have would take psi below 0 (the
  // storage check sees it, not only the tank-bound check).
  t.psi_low = d.logUniform(0.01, 0.2);
  t.psi_high = t.psi_low + d.logUniform(0.5, 100.0);
  t.psi_resume = t.psi_low + 0.5 * (t.psi_high - t.psi_low);
  t.psi_initial = t.psi_low + d.logUniform(1e-4, 1e-1);
  ImpedanceParams& i = c.params.impedance;
  for (int k = 0; k < 6; ++k) {
    i.k_bar[k] = d.uniform(0.05, 0.2) * i.k_max[k];  // most of the stiffness variable
    i.d_bar[k] = d.uniform(0.1, 0.5) * 2.0 * std::sqrt(i.k_bar[k]);
  }
  i.damping_ratio = d.uniform(0.1, 0.5);
  c.duration = std::max(c.duration, 2.5);
  c.initial_twist.setZero();  // its energy would refill the error port's tank through Dbar
  WrenchEvent push;
  push.start = d.uniform(0.05, 0.3);
  push.duration = d.uniform(0.3, 0.8);
  push.rise = d.uniform(0.02, 0.1);
  // Sized on Kbar (the stiffness left under the hand's authority): a displacement of 2-6 cm
  // and 0.05-0.2 rad, not out of the workspace.
  const Vec3 linear = d.vec3(1.0).normalized() * d.uniform(0.02, 0.06);
  const Vec3 angular = d.vec3(1.0).normalized() * d.uniform(0.05, 0.2);
  for (int k = 0; k < 3; ++k) {
    push.wrench[k] = i.k_bar[k] * linear[k];
    push.wrench[3 + k] = i.k_bar[3 + k] * angular[k];
  }
  c.environment.human_events.assign(1, push);  // this push alone
  c.environment.human_noise = WrenchNoise{};
  // The arbitrator sees the push (c1 |w_s - w_est| of eq 17) well above its dead band, and
  // nothing else: no tool-force term, the sensors' bias and noise far below the threshold.
  const double hand = push.wrench.norm();
  ArbitratorParams& a = c.params.arbitrator;
  a.c1 = 1.0;
  a.c2 = 0.0;
  a.a = d.uniform(0.05, 0.15) * hand;
  a.b = d.uniform(0.0, 0.2) * hand;
  a.g_plus = d.uniform(0.01, 0.2);
  a.g_minus = d.uniform(0.05, 0.5);
  c.sensor_bias *= 0.01 * hand;
  c.sensor_noise *= 0.01 * hand;
  // The reference stays where the push leaves it (no re-anchoring under authority).
  c.params.reference.pull_gain = 0.0;
  c.params.reference.anchor_gain = 0.0;
}

}  // namespace

// After the standard draw (see Sweep::kPolishing).
void drawPolishing(Draw& d, RunConfig& c) {
  DemonstrationSource& s = c.demonstration;
  s = DemonstrationSource{};
  s.kind = "task";
  s.name = d.chance(0.5) ? "leaf_polish" : "sample_loop";
  s.closed = true;
  c.obstacles.clear();
  c.initial_offset = Vec3(d.uniform(-0.005, 0.005), d.uniform(-0.005, 0.005), 0.0);
  c.initial_rotation = d.vec3(0.05);
  c.initial_twist = d.vec6(0.02, 0.05);
  Surface& f = c.environment.surface;
  f.present = true;
  f.height = d.uniform(0.0, 0.004);  // the tool starts on it, pressed in up to 4 mm
  f.stiffness = d.logUniform(3e3, 5e4);
  f.damping = d.uniform(20.0, 200.0);
  f.friction = d.uniform(0.0, 20.0);
  f.coulomb = d.uniform(0.2, 0.8);
  TankParams& t = c.params.tank;
  t.psi_initial = std::min(t.psi_high, t.psi_low + d.logUniform(0.01, 0.5));
  c.duration = d.uniform(2.0, 3.0);
}

RunConfig drawRun(std::uint64_t seed, const std::vector<std::string>& lasa_shapes, Sweep sweep) {
  Draw d(seed);
  RunConfig c;
  c.seed = seed;
  c.duration = d.uniform(1.0, 3.0);
  drawController(d, c);
  Draw contact(runSeed(seed, 0xC0A7AC7));
  drawContactKeys(contact, c);
  drawPlant(d, c);
  drawEnvironment(d, c);
  drawTask(d, c, lasa_shapes);
  if (sweep == Sweep::kDepleting) drawDepletion(d, c);
  if (sweep == Sweep::kPolishing) drawPolishing(d, c);
  return c;
}

std::string describe(const RunConfig& c) {
  std::ostringstream s;
  const auto& i = c.params.impedance;
  s << c.demonstration.kind << ":" << c.demonstration.name;
  if (c.demonstration.kind == "lasa") s << "#" << c.demonstration.lasa_demo;
  s << " dt=" << c.dt << " T=" << c.duration << " Kmax=" << i.k_max[0] << " Kbar=" << i.k_bar[0] << " psi=["
    << c.params.tank.psi_low << "," << c.params.tank.psi_high << "]@" << c.params.tank.psi_initial
    << " events=" << c.environment.human_events.size() << " obstacles=" << c.obstacles.size()
    << (c.environment.surface.present ? " surface" : "")
    << (c.environment.surface.coulomb > 0.0 ? " coulomb" : "");
  return s.str();
}

}  // namespace tandem::verification
