// libFuzzer target for the tick itself, with floating-point traps (fp_traps.hpp): arbitrary
// measurements into the FR3's controller on the button task, on the physical and the error
// port. A value is two bytes mapped into a little more than what the tick accepts (the
// joint limits and their margin, the velocity and wrench bounds), or, after 0xFFFF, any
// eight bytes as a double: NaN, infinities and huge values are screened by the tick and must
// not trap. Checks that every command is finite; a trap is the failure this target looks for.
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "fp_traps.hpp"
#include "tandem/app/fr3_setup.hpp"
#include "tandem/controller.hpp"
#include "tandem/robots/Fr3_dynamics.hpp"
#include "tandem/tasks/button_press_task.hpp"

using namespace tandem;

namespace {

constexpr int N = 7;

// Reads the input as values: two bytes scaled into [lo, hi], or 0xFFFF and eight raw bytes.
class Values {
 public:
  Values(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool more() const { return at_ + 2 <= size_; }
  std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
  double next(double lo, double hi) {
    if (at_ + 2 > size_) return 0.5 * (lo + hi);
    const unsigned v = static_cast<unsigned>(data_[at_]) | (static_cast<unsigned>(data_[at_ + 1]) << 8);
    at_ += 2;
    if (v != 0xFFFF) return lo + (hi - lo) * (static_cast<double>(v) / 65534.0);
    double raw = 0.0;
    if (at_ + sizeof raw <= size_) std::memcpy(&raw, data_ + at_, sizeof raw);
    at_ += sizeof raw;
    return raw;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fuzz::trapFloatingPointFaults();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace task = tasks::button_press;
  static const robots::Fr3 robot;
  Values in(data, size);
  const std::uint8_t setup = in.byte();
  ControllerParams<N> params;
  static ControllerModel<robots::Fr3> model;
  static ControllerState<N> state;
  task::applyParams<N>(params);
  firmware::configureForFr3(params);
  if (setup & 1) params.tank.port = TankPort::kError;
  params.gravity_in_command = (setup & 2) != 0;
  if (!initialize(robot, params, task::demonstration, task::placement(), model, state).ok()) std::abort();

  const RobotLimits<N>& limits = robot.limits();
  const double margin = 2.0 * params.input.joint_margin;
  const double v_max = 1.2 * params.input.velocity_factor;
  const double w_max = 1.2 * params.input.wrench_max;
  const double p_max = 1.2 * params.input.position_max;
  Measurement<N> m;
  Command<N> cmd;
  std::uint32_t counter = 0;
  while (in.more()) {
    const std::uint8_t flags = in.byte();
    if ((flags & 1) == 0) ++counter;  // else stale
    m.counter = counter;
    for (int j = 0; j < N; ++j) m.q[j] = in.next(limits.q_lower[j] - margin, limits.q_upper[j] + margin);
    for (int j = 0; j < N; ++j) m.qdot[j] = in.next(-v_max * limits.qdot_max[j], v_max * limits.qdot_max[j]);
    for (int j = 0; j < 6; ++j) m.w_est[j] = in.next(-w_max, w_max);
    for (int j = 0; j < 6; ++j) m.w_s[j] = in.next(-w_max, w_max);
    m.obstacle_count = (flags & 2) ? 1 : 0;
    if (m.obstacle_count == 1) {
      for (int j = 0; j < 3; ++j) m.obstacles[0].center[j] = in.next(-1.0, 1.0);
      m.obstacles[0].radius = in.next(-0.01, 0.3);
    }
    m.has_start_goal = (flags & 4) != 0;
    if (m.has_start_goal) {
      for (int j = 0; j < 3; ++j) m.x_start[j] = in.next(-p_max, p_max);
      for (int j = 0; j < 3; ++j) m.x_goal[j] = in.next(-p_max, p_max);
    }
    tick(model, state, m, cmd);
    if (!allFinite(cmd.tau) || !std::isfinite(cmd.alpha_h) || !std::isfinite(cmd.tank_energy)) {
      std::abort();  // the controller must never output NaN
    }
  }
  return 0;
}
