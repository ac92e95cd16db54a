// What the tick reads and writes: the measurement in, the command out, and the controller's
// state between ticks (controller.hpp runs the tick on them).
#pragma once

#include <cstdint>

#include "tandem/held_work.hpp"
#include "tandem/impedance_controller.hpp"
#include "tandem/motion_generator.hpp"
#include "tandem/placement.hpp"
#include "tandem/reference_integrator.hpp"
#include "tandem/tank_flows.hpp"
#include "tandem/types.hpp"

namespace tandem {

template <int N>
struct Measurement {
  std::uint32_t counter = 0;  // must advance every tick (else the input is stale)
  JointVector<N> q = JointVector<N>::Zero();
  JointVector<N> qdot = JointVector<N>::Zero();
  Vec6 w_est = Vec6::Zero();  // joint-torque-based external wrench, exerted by the robot
  Vec6 w_s = Vec6::Zero();    // wrist force-torque sensor, exerted by the robot (tool side)
  int obstacle_count = 0;     // in [0, kMaxObstacles]
  Obstacle obstacles[kMaxObstacles];
  bool has_start_goal = false;  // open tasks: new x_start, x_goal this tick
  Vec3 x_start = Vec3::Zero();
  Vec3 x_goal = Vec3::Zero();
};

template <int N>
struct Command {
  JointVector<N> tau = JointVector<N>::Zero();
  double alpha_h = 0.0;
  double tank_energy = 0.0;  // psi
  std::uint32_t status = kStatusNotInitialized;
  std::int32_t i_min = -1;
  Vec3 x_ref = Vec3::Zero();  // the reference position after this tick (diagnostics)
  Vec6 w_ref = Vec6::Zero();  // the reference wrench of eq (15) this tick (diagnostics)
};

template <int N>
struct ControllerState {
  bool initialized = false;
  Placement placement;
  ReferenceState reference;
  double alpha_h = 0.0;
  double tool_difference = 0.0;  // eq (17)'s tool-side term, low-passed (filterToolSide)
  double psi = 0.0;
  bool low_impedance = false;  // latched until psi >= tank.psi_resume (lowImpedanceAtStart)
  Vec6 force_integral = Vec6::Zero();
  JointVector<N> tau_previous = JointVector<N>::Zero();
  JointVector<N> q_last_valid = JointVector<N>::Zero();
  bool have_valid_q = false;
  std::uint32_t last_counter = 0;
  bool have_counter = false;
  bool safe = false;
  int valid_streak = 0;
  // Diagnostics of the last tick (for logging and tests).
  MotionOutput motion;
  ImpedanceOutput impedance;
  Twist reference_twist;
  Vec6 task_wrench = Vec6::Zero();
  TankFlows tank_flows;                // the tank's account of this tick, by term (tank_flows.hpp)
  Vec6 limiter_wrench = Vec6::Zero();  // error port: Jbar^T (tau applied - tau computed), the limits' share
  // J the tank could not pay: held work, the last period's (kStatusWorkUnpaid); sampled power,
  // the next period's (limits, safe ramp: kStatusLimiterUnpaid, kStatusSafeRampUnpaid).
  double unpaid_work = 0.0;
  // The held command's books (held_work.hpp): the period under way, and its terms as sampled.
  HeldCommand<N> held;
  TankFlows planned_flows;
};

// The command without a valid model or state: zero torque, the safe state's flag.
template <int N>
void notInitializedCommand(Command<N>& cmd) {
  cmd = Command<N>{};
  cmd.status = kStatusNotInitialized | kStatusSafeState;
}

namespace detail {

// The command's reports (cmd.tau is set by its caller): the state after the tick, its status,
// the nearest sample and the reference wrench (-1 and zero in the safe state).
template <int N>
void fillCommand(const ControllerState<N>& s, std::uint32_t status, std::int32_t i_min, const Vec6& w_ref,
                 Command<N>& cmd) {
  cmd.alpha_h = s.alpha_h;
  cmd.tank_energy = s.psi;
  cmd.status = status;
  cmd.i_min = i_min;
  cmd.x_ref = s.reference.pose.position;
  cmd.w_ref = w_ref;
}

}  // namespace detail
}  // namespace tandem
