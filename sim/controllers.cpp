#include "controllers.hpp"

#include <stdexcept>

#include "fr3_setup.hpp"

namespace tandem::sim {

TaskSetup loadTask(const std::string& task_file) {
  TaskSetup t;
  t.model = codegen::readTaskFile(task_file);
  t.tables = std::make_unique<codegen::TaskTables>(t.model.recording, t.model.closed, t.model.limits);
  codegen::applyTaskParams(t.model.params, t.params);
  firmware::configureForFr3(t.params);
  t.placement = codegen::taskPlacement(t.model);
  return t;
}

CoreController::CoreController(const TaskSetup& task) : task_(task) {
  const Check c = initialize(task_.params, task_.tables->demonstration(), task_.placement, state_);
  if (!c.ok()) throw std::runtime_error(task_.model.path + ": " + c.field + ": " + c.reason);
}

Command<7> CoreController::exchange(const Measurement<7>& m) {
  Command<7> cmd;
  tick(robot_, task_.params, task_.tables->demonstration(), state_, m, cmd);
  return cmd;
}

Command<7> GuidingController::exchange(const Measurement<7>& m) {
  Command<7> cmd;
  cmd.tau = -damping_ * m.qdot;
  cmd.status = kStatusOk;
  cmd.alpha_h = 1.0;  // the human leads
  return cmd;
}

namespace {
host::QemuOptions firmwareOptions(const std::string& image) {
  host::QemuOptions o;
  o.image = image;
  // QEMU's UART carries about 60 exchanges a second: the board's watchdog (in its own
  // clock, which runs in real time) must not take the slow link for a lost host.
  o.settings = {"watchdog_ms=2000"};
  return o;
}
}  // namespace

FirmwareController::FirmwareController(const std::string& image)
    : board_(firmwareOptions(image)), link_(board_) {}

Command<7> FirmwareController::exchange(const Measurement<7>& m) { return link_.exchange(m).command; }

}  // namespace tandem::sim
