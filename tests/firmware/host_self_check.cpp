// The firmware's self-check built for the host: prints the same lines as the image under
// QEMU, so that toolchain/firmware.sh can compare host and target.
#include <cstdio>

#include "tandem/app/self_check.hpp"
#include "tandem/robots/Fr3_dynamics.hpp"
#include "tandem/tasks/button_press_task.hpp"

int main() {
  using namespace tandem;
  static const robots::Fr3 robot;
  static ControllerParams<7> params;
  static ControllerState<7> state;
  static Measurement<7> m;
  static Command<7> cmd;
  tasks::button_press::applyParams(params);
  double tank_energy = 0.0, checksum = 0.0;
  const int bad = firmware::selfCheck(robot, params, tasks::button_press::demonstration,
                                      tasks::button_press::placement(), state, m, cmd, tank_energy, checksum);
  std::printf("tank energy (uJ): %lld\nchecksum (1e-9 Nm): %lld\nbad ticks: %d\n",
              static_cast<long long>(1e6 * tank_energy), static_cast<long long>(1e9 * checksum), bad);
  return bad == 0 ? 0 : 1;
}
