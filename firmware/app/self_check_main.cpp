// The firmware image's application (for now: the self-check of self_check.hpp under QEMU).
// Prints the tank energy and a checksum of the commands through semihosting; exits 0 when
// every command is finite and no tick fell into the safe state.
#include <cstdint>

#include "Fr3_dynamics.hpp"
#include "button_press_task.hpp"
#include "self_check.hpp"
#include "semihosting.hpp"
#include "tandem/controller.hpp"

namespace {

using namespace tandem;
constexpr int N = 7;

const robots::Fr3 robot;
ControllerParams<N> params;
ControllerState<N> state;
Measurement<N> measurement;
Command<N> command;

void writeNumber(const char* label, long long value) {
  char text[48];
  int n = 0;
  for (const char* c = label; *c; ++c) text[n++] = *c;
  if (value < 0) {
    text[n++] = '-';
    value = -value;
  }
  char digits[24];
  int d = 0;
  do {
    digits[d++] = static_cast<char>('0' + value % 10);
    value /= 10;
  } while (value > 0);
  while (d > 0) text[n++] = digits[--d];
  text[n++] = '\n';
  text[n] = '\0';
  board::semihostingWrite(text);
}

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
  writeNumber("tank energy (uJ): ", static_cast<long long>(1e6 * tank_energy));
  writeNumber("checksum (1e-9 Nm): ", static_cast<long long>(1e9 * checksum));
  writeNumber("bad ticks: ", bad);
  return bad == 0 ? 0 : 1;
}
