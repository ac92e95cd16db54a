// The firmware image's application (for now: the self-check of self_check.hpp under QEMU).
// Prints the tank energy and a checksum of the commands through semihosting; exits 0 when
// every command is finite and no tick fell into the safe state.
#include <cstdint>

#include "tandem/app/self_check.hpp"
#include "tandem/board/semihosting.hpp"
#include "tandem/controller.hpp"
#include "tandem/robots/Fr3_dynamics.hpp"
#include "tandem/tasks/button_press_task.hpp"

namespace {

using namespace tandem;
constexpr int N = 7;

const robots::Fr3 robot;
ControllerParams<N> params;
ControllerState<N> state;
Measurement<N> measurement;
Command<N> command;

}  // namespace

extern "C" int firmware_main() {
  tasks::button_press::applyParams(params);
  double tank_energy = 0.0, checksum = 0.0;
  const int bad =
      firmware::selfCheck(robot, params, tasks::button_press::demonstration, tasks::button_press::placement(),
                          state, measurement, command, tank_energy, checksum);
  if (bad < 0) {
    board::semihostingWrite("initialize failed\n");
    return 2;
  }
  board::semihostingWriteNumber("tank energy (uJ): ", static_cast<long long>(1e6 * tank_energy));
  board::semihostingWriteNumber("checksum (1e-9 Nm): ", static_cast<long long>(1e9 * checksum));
  board::semihostingWriteNumber("bad ticks: ", bad);
  return bad == 0 ? 0 : 1;
}
