// The storage account as an observer of the closed loop (plants/closed_loop.hpp): the
// controller's state before each tick, the plant's energy sample and the interval's check
// after it, a trace row. The plant side gives what it sensed: `now` (s), `terms` (the
// robot model's at the sensed state) and `sample(m)` (its energies, PlantSample).
#pragma once

#include "tandem/controller.hpp"
#include "tandem/verification/storage_account.hpp"
#include "tandem/verification/trace_file.hpp"

namespace tandem::verification {

template <int N, class Side>
struct StorageObserver {
  StorageAccount<N>& account;
  TraceFile& trace;
  const ControllerParams<N>& params;
  const ControllerState<N>& state;
  Side& side;
  RunResult& result;

  void beforeControl(long, const Measurement<N>&) { account.beforeTick(state); }
  void afterControl(long, const Measurement<N>& m, const Command<N>& cmd) {
    const PlantSample<N> sample = side.sample(m);
    const IntervalResult r = account.afterTick(params, side.terms, state, cmd, sample, result);
    trace.row(side.now, account.lastSample(), r, state.impedance.zeta, state.alpha_h, cmd.status);
  }
};

}  // namespace tandem::verification
