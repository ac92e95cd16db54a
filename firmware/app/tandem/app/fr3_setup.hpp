// How the image configures the controller for a Franka Research 3, shared with the host
// reference that must compute the same commands: the robot's interface adds gravity
// compensation itself, and the null space holds the FR3's "ready" posture. On the path the
// nearest sample comes from the window ahead of the last one (MotionParams::window, exact
// within it); eq (4)'s kd search, where it decides, is bounded to 4 leaves and 128 nodes a
// tick (a bounded worst case). On the path it is
// exact; within 2 cm of it, moving along it at up to 3 m/s, at most 0.6 % of the ticks
// return a sample at most 0.13 % farther than the nearest; far from it the result is never
// worse than the last tick's nearest point (unit.BoundedSearch; firmware/core/README.md).
#pragma once

#include "tandem/controller.hpp"

namespace tandem::firmware {

inline void configureForFr3(ControllerParams<7>& params) {
  params.gravity_in_command = false;
  params.null_space.posture << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785;
  params.motion.search_leaf_budget = 4;
  params.motion.search_node_budget = 128;
}

// The board's controller on a generated task: the task's parameters (`apply_params`, the
// generated applyParams), then the settings above, then initialize().
// `params` is the caller's (the board's is static, not on the stack); the model keeps a copy.
template <class Robot>
Validation initializeForFr3(void (*apply_params)(ControllerParams<7>&), const Robot& robot,
                            const Demonstration& demo, const Placement& placement,
                            ControllerParams<7>& params, ControllerModel<Robot>& model,
                            ControllerState<7>& state) {
  apply_params(params);
  configureForFr3(params);
  return initialize(robot, params, demo, placement, model, state);
}

}  // namespace tandem::firmware
