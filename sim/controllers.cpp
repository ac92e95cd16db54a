#include "tandem/sim/controllers.hpp"

#include <algorithm>
#include <stdexcept>
#include <thread>

#include "tandem/app/fr3_setup.hpp"
#include "tandem/so3.hpp"

namespace tandem::sim {

TaskSetup loadTask(const std::string& task_file, const std::string& demonstration) {
  return taskSetup(codegen::readTaskFile(task_file, {demonstration}));
}

TaskSetup taskSetup(codegen::TaskDescription task, bool fr3_settings) {
  TaskSetup t;
  t.model = std::move(task);
  t.tables = std::make_unique<codegen::TaskTables>(t.model.recording, t.model.closed, t.model.limits);
  codegen::applyTaskParams(t.model.params, t.params);
  if (fr3_settings) firmware::configureForFr3(t.params);
  t.placement = codegen::taskPlacement(t.model);
  return t;
}

CoreController::CoreController(const TaskSetup& task) : task_(task) {
  const Validation c =
      initialize(robot_, task_.params, task_.tables->demonstration(), task_.placement, model_, state_);
  if (!c.ok()) throw std::runtime_error(task_.model.path + ": " + c.field + ": " + c.reason);
}

void CoreController::exchange(const Measurement<7>& m, Command<7>& cmd) { tick(model_, state_, m, cmd); }

void GuidingController::exchange(const Measurement<7>& m, Command<7>& cmd) {
  cmd = Command<7>{};
  cmd.tau = -damping_ * m.qdot;
  if (rotation_stiffness_ > 0.0 || rotation_damping_ > 0.0) {
    robot_.computeTerms(m.q, m.qdot, terms_);
    const Quat& r = terms_.flange.orientation;
    if (!have_hold_) hold_ = r;
    have_hold_ = true;
    const Vec3 error = logMap(hold_ * r.conjugate());  // world frame
    const Vec3 omega = terms_.jacobian.bottomRows<3>() * m.qdot;
    cmd.tau += terms_.jacobian.bottomRows<3>().transpose() *
               (rotation_stiffness_ * error - rotation_damping_ * omega);
  }
  cmd.status = kStatusOk;
  cmd.alpha_h = 1.0;  // the human leads
}

namespace {
host::QemuOptions firmwareOptions(const std::string& image, std::uint32_t watchdog_ms) {
  host::QemuOptions o;
  o.image = image;
  o.settings = {"watchdog_ms=" + std::to_string(watchdog_ms)};
  return o;
}
// How long the host waits for an answer that can come. A measurement the transport
// delivered is always answered (QEMU takes about 0.1-0.3 ms), and the simulated robot's
// time stands still while the host waits: so this is a liveness bound, long enough that a
// loaded machine never turns a late answer into a held command. Measurements the fault
// injector dropped or corrupted are not waited for (lastSendDelivered).
constexpr double kReplyTimeoutS = 5.0;
// Missed commands the interface bridges with the last one before it commands zero torque.
constexpr std::uint64_t kHoldPeriods = 10;
}  // namespace

FirmwareController::FirmwareController(const std::string& image, const std::string& faults,
                                       std::uint32_t watchdog_ms, double period_s)
    : board_(firmwareOptions(image, watchdog_ms)),
      injector_(faults.empty()
                    ? nullptr
                    : std::make_unique<host::FaultInjector>(board_, host::parseFaultRates(faults))),
      link_(injector_ ? static_cast<host::Transport&>(*injector_) : board_, board_.key()),
      period_s_(period_s),
      next_send_(std::chrono::steady_clock::now()) {
  held_.tau.setZero();
  // The session opens past the injector: its faults are the run's measurements'.
  if (injector_) injector_->setActive(false);
  if (!link_.handshake(kReplyTimeoutS))
    throw std::runtime_error("no session with the board (no welcome to the hello); " + board_.diagnostics());
  if (injector_) injector_->setActive(true);
}

void FirmwareController::exchange(const Measurement<7>& m, Command<7>& cmd) {
  ++exchanges_;
  last_measurement_ = m;
  if (period_s_ > 0) {  // a real host's rate: the next period, never a burst to catch up
    const auto now = std::chrono::steady_clock::now();
    if (now < next_send_) std::this_thread::sleep_until(next_send_);
    next_send_ = std::max(next_send_, now) + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                 std::chrono::duration<double>(period_s_));
  }
  const auto reply = link_.tryExchange(m, kReplyTimeoutS);
  if (reply) {
    consecutive_missed_ = 0;
    held_ = reply->command;
    recovering_ += (held_.status & kStatusRecovering) != 0 ? 1 : 0;
    safe_ += (held_.status & kStatusSafeState) != 0 ? 1 : 0;
    cmd = held_;
    return;
  }
  // No answer: the robot's interface holds the last command for a few periods, then
  // commands zero torque (it keeps compensating gravity), as the board's safe state does.
  ++missed_;
  if (++consecutive_missed_ > kHoldPeriods) held_.tau.setZero();
  cmd = held_;
}

LinkReport FirmwareController::finish() {
  LinkReport r;
  if (injector_ && exchanges_ > 0) {
    injector_->setActive(false);
    const std::uint64_t answers = link_.answers();
    if (!link_.tryExchange(last_measurement_, 1.0))
      throw std::runtime_error("the board did not answer the run's closing measurement; " +
                               board_.diagnostics());
    r.closing_answer = link_.answers() - answers;
  }
  r.exchanges = exchanges_;
  r.missed = missed_;
  r.answers = link_.answers() - r.closing_answer;
  r.stale_answers = link_.staleAnswers();
  r.heartbeats = link_.heartbeats();
  r.handshakes = link_.handshakes();
  r.host_session = link_.sessionCounters();
  r.recovering = recovering_;
  r.safe = safe_;
  r.last_status = held_.status;
  if (injector_) r.faults = injector_->counts();
  if (const auto& last = link_.lastCommand()) {
    r.board = last->counters;
    r.board_net = last->net;
  }
  return r;
}

}  // namespace tandem::sim
