// The cost breakdown image: runs the parts of one tick on the generated FR3 and the
// image's task for a synthetic motion and prints each part's executed instructions (run
// under QEMU with -icount shift=7: 3.2 counts of the 25 MHz timer per instruction), the
// worst of `iterations=N` (200) ticks; `only_tick=1` runs only ticks (for execution traces).
// `toolchain/firmware.sh <host build> --cost` runs it.
#include <cstdint>

#include "tandem/robots/Fr3_dynamics.hpp"
#include TANDEM_TASK_HEADER
#include "tandem/app/fr3_setup.hpp"
#include "tandem/board/clock.hpp"
#include "tandem/board/semihosting.hpp"
#include "tandem/controller.hpp"
#include "tandem/so3.hpp"
#include "tandem/spatial_spring.hpp"

namespace {

using namespace tandem;
namespace task = tasks::TANDEM_TASK_NAME;

const robots::Fr3 robot;
ControllerParams<7> params;
ControllerState<7> state;
ControllerModel<robots::Fr3> model;
ControllerState<7> emptied;  // a copy of `state` with an empty tank (below)
Measurement<7> m;
Command<7> cmd;

// Timer counts as instructions: counts / 3.2, rounded.
void print(const char* label, std::uint32_t counts) {
  board::semihostingWriteNumber(label, (counts * 5ll + 8) / 16);
}

template <class F>
std::uint32_t measure(F&& f) {
  const std::uint32_t mask = board::disableInterrupts();
  const std::uint32_t start = board::timerCounts();
  f();
  const std::uint32_t stop = board::timerCounts();
  board::restoreInterrupts(mask);
  return stop - start;
}

}  // namespace

extern "C" int firmware_main() {
  board::clockInit();
  task::applyParams(params);
  firmware::configureForFr3(params);
  if (!initialize(robot, params, task::demonstration, task::placement(), model, state).ok()) return 2;
  m.q = params.null_space.posture;
  std::uint32_t worst[14] = {};
  const std::uint32_t empty = measure([] {});
  std::uint32_t iterations = 200, only_tick = 0;  // only_tick=1: ticks alone (for traces)
  board::semihostingSetting("iterations", iterations);
  board::semihostingSetting("only_tick", only_tick);
  for (std::uint32_t k = 1; k <= iterations; ++k) {
    m.counter = k;
    m.qdot.setConstant(0.1);
    m.q += params.dt * m.qdot;
    if (only_tick != 0) {
      tick(model, state, m, cmd);
      continue;
    }
    RobotTerms<7> terms;
    TaskSpace<7> ts;
    MotionOutput motion;
    Vec6 coriolis;
    JointVector<7> tau;
    ImpedanceInput in;
    in.difference = poseDifference(terms.flange, state.reference.pose);
    in.xi_dot = Vec6::Zero();
    in.w_s = Vec6::Zero();
    in.xi_dot_ref = asVector(state.reference.twist);
    in.w_ref = state.motion.w_ref;
    ImpedanceTerms impedance;
    TankFlows flows;
    ReferenceState reference = state.reference;
    Vec6 e = Vec6::Zero();
    const std::uint32_t c[14] = {
        measure([&] { robot.computeTerms(m.q, m.qdot, terms); }),
        measure([&] { computeTaskSpace(terms, params.task_regularization, ts); }),
        measure([&] {
          evaluateMotion(params.motion, task::demonstration, state.placement, terms.flange, 0.0, m.obstacles,
                         0, motion);
        }),
        measure([&] { coriolis = taskCoriolis(terms, ts, Vec6::Ones()); }),
        measure([&] { tau = jointTorque(terms, ts, Vec6::Ones(), m.qdot); }),
        measure([&] { tick(model, state, m, cmd); }),
        measure([&] {
          const Vec3 x = state.placement.toDemo(terms.flange.position);
          const double q[3] = {x.x(), x.y(), x.z()};
          motion.i_min = kdNearest(task::demonstration.tree, q).index;
        }),
        measure([&] { motion.omega_fb = logMap(terms.flange.orientation); }),
        measure([&] {
          computeImpedanceTerms(params.impedance, params.tank.port, in, state.force_integral, impedance,
                                flows);
        }),
        measure([&] {
          const Twist d =
              referenceTwist(params.reference, reference, terms.flange, 0.0, Vec3::Ones(), Vec3::Ones());
          updateAcceleration(params.reference, params.dt, d, reference);
        }),
        measure([&] { e = poseError(terms.flange, reference.pose); }),
        // The windowed search over a whole free-motion window (from the first sample), and
        // the speed bound's scan of a window in contact (near the end of the press).
        measure([&] {
          const Vec3 x = state.placement.toDemo(terms.flange.position);
          const double q[3] = {x.x(), x.y(), x.z()};
          motion.i_min = windowedNearest(params.motion, task::demonstration, 0, q, 1.0);
        }),
        measure([&] {
          motion.speed_limit = approachSpeedLimit(params.motion, task::demonstration, state.placement,
                                                  task::demonstration.count - 20, terms.flange.position);
        }),
        measure(
            [&] { motion.i_min = windowedNearest(params.motion, task::demonstration, -1, nullptr, 1.0); }),
    };
    volatile double sink = ts.k(0, 0) + motion.omega_fb[0] + motion.i_min + coriolis[0] + tau[0] +
                           impedance.bracket[0] + flows.spring + reference.acceleration[0] + e[0] +
                           motion.speed_limit;
    (void)sink;
    for (int i = 0; i < 14; ++i) worst[i] = c[i] - empty > worst[i] ? c[i] - empty : worst[i];
  }
  // The tick that enters low impedance (the normal mode computed, then refused by the tank:
  // the most work one tick does) and the next, latched in it: from the state above with the
  // tank at psi_low, the arm moving at 0.5 rad/s in one joint either way (14 motions; those
  // on which the normal mode would draw enter), the worst of those that entered.
  std::uint32_t entry = 0, latched = 0, entered = 0;
  for (int k = 0; k < 14; ++k) {
    emptied = state;
    emptied.psi = params.tank.psi_low;
    m.qdot.setZero();
    m.qdot[k / 2] = k % 2 == 0 ? 0.5 : -0.5;
    m.counter = iterations + 1 + 2 * k;
    const std::uint32_t c0 = measure([] { tick(model, emptied, m, cmd); }) - empty;
    if (!emptied.low_impedance) continue;
    ++entered;
    m.counter += 1;
    const std::uint32_t c1 = measure([] { tick(model, emptied, m, cmd); }) - empty;
    entry = c0 > entry ? c0 : entry;
    latched = c1 > latched ? c1 : latched;
  }
  print("computeTerms: ", worst[0]);
  print("computeTaskSpace: ", worst[1]);
  print("evaluateMotion (no warm start, leaf budget): ", worst[2]);
  print("taskCoriolis: ", worst[3]);
  print("jointTorque: ", worst[4]);
  print("tick: ", worst[5]);
  print("kdNearest (exact, no warm start): ", worst[6]);
  print("logMap: ", worst[7]);
  print("computeImpedanceTerms: ", worst[8]);
  print("referenceTwist + updateAcceleration: ", worst[9]);
  print("poseError: ", worst[10]);
  print("windowedNearest (a free-motion window): ", worst[11]);
  print("approachSpeedLimit (a window in contact): ", worst[12]);
  print("windowedNearest (no last sample: the call alone): ", worst[13]);
  print("tick entering low impedance: ", entry);
  print("tick in low impedance (latched): ", latched);
  board::semihostingWriteNumber("motions of 14 that entered low impedance: ", entered);
  return 0;
}
