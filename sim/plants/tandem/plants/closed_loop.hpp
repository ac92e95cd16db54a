// The one closed loop of the simulation, the passivity suite and the recorder: a plant, a
// controller and observers, closed at the control rate with a zero-order hold. Each period k:
//   1. the plant is sensed: `plant.sense(k, m)` fills the measurement (its sensors: the
//      joints, the wrist sensor, the joint-torque estimate, the obstacles; m.counter is k + 1);
//   2. every observer's `beforeControl(k, m)` (e.g. the storage account's state before the tick);
//   3. the controller answers: `controller.exchange(m, cmd)` (the core in-process, or the
//      image under QEMU over the link);
//   4. every observer's `afterControl(k, m, cmd)` (the storage account, traces, records,
//      metrics, progress);
//   5. the plant holds the command over the period: `plant.hold(cmd, dt)`.
// Observers that need the plant's or the controller's internals hold references to them.
#pragma once

#include <cstdint>

#include "tandem/controller.hpp"

namespace tandem::plants {

// The core in-process: tick() on a validated model and its state.
template <class Model, class State>
struct InProcessController {
  const Model& model;
  State& state;
  template <class M, class C>
  void exchange(const M& m, C& cmd) {
    tick(model, state, m, cmd);
  }
};

// An observer that does nothing before the tick (derive or write both).
struct AfterControlOnly {
  template <class M>
  void beforeControl(long, const M&) {}
};

template <int N, class Plant, class Controller, class... Observers>
void runClosedLoop(long ticks, double dt, Plant& plant, Controller& controller, Observers&... observers) {
  Measurement<N> m;
  Command<N> cmd;
  for (long k = 0; k < ticks; ++k) {
    m.counter = static_cast<std::uint32_t>(k + 1);
    plant.sense(k, m);
    (observers.beforeControl(k, m), ...);
    controller.exchange(m, cmd);
    (observers.afterControl(k, m, cmd), ...);
    plant.hold(cmd, dt);
  }
}

}  // namespace tandem::plants
