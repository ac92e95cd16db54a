// The two controllers a simulation can close its loop with, both set up exactly as the
// board sets itself up (firmware::configureForFr3):
//   core:     the core in-process, on tables built at run time from the task file (the
//             code generator's library; the same tables the image links as const arrays);
//   firmware: the real image under QEMU, through the host bridge (measurement frames out,
//             command frames back, in UDP datagrams over the emulated Ethernet), optionally
//             through a seeded fault injector.
#pragma once

#include <chrono>
#include <memory>
#include <string>

#include "tandem/codegen/task_file.hpp"
#include "tandem/codegen/task_tables.hpp"
#include "tandem/controller.hpp"
#include "tandem/host/fault_injector.hpp"
#include "tandem/host/firmware_link.hpp"
#include "tandem/host/qemu_board.hpp"
#include "tandem/robots/Fr3_dynamics.hpp"

namespace tandem::sim {

class Controller {
 public:
  virtual ~Controller() = default;
  // The command for the measurement (plants::runClosedLoop's controller).
  virtual void exchange(const Measurement<7>& m, Command<7>& cmd) = 0;
  // The tank's flows of the last exchange, where the controller's state is visible (core).
  virtual const TankFlows* tankFlows() const { return nullptr; }
};

// The task as the controller sees it: parameters, tables, placement.
struct TaskSetup {
  codegen::TaskDescription model;
  std::unique_ptr<codegen::TaskTables> tables;
  ControllerParams<7> params;
  Placement placement;
};

// Reads the task file and applies the board's settings; throws std::runtime_error naming
// the file on any error. `demonstration`: a taught one instead of the file's, at its own
// start and goal (codegen::TaskOverrides).
TaskSetup loadTask(const std::string& task_file, const std::string& demonstration = "");
// The same from a task already read (and perhaps changed since: the Python module's);
// `fr3_settings` false leaves the task's parameters as they are (for another robot).
TaskSetup taskSetup(codegen::TaskDescription task, bool fr3_settings = true);

class CoreController : public Controller {
 public:
  explicit CoreController(const TaskSetup& task);  // throws if initialize() rejects it
  void exchange(const Measurement<7>& m, Command<7>& cmd) override;
  const TankFlows* tankFlows() const override { return &state_.tank_flows; }
  const ControllerState<7>& state() const { return state_; }

 private:
  const TaskSetup& task_;
  robots::Fr3 robot_;
  ControllerModel<robots::Fr3> model_;
  ControllerState<7> state_;
};

// Guiding mode for kinesthetic teaching, as a Franka's: no controller, the interface's
// gravity compensation and a light joint damping, tau = -damping qdot; with the rotations
// locked (rotation_stiffness > 0) also tau += J_w^T (K_r log(R_0 R^T) - D_r omega), R_0
// the flange's orientation at the first exchange.
class GuidingController : public Controller {
 public:
  GuidingController(double damping, double rotation_stiffness = 0.0, double rotation_damping = 0.0)
      : damping_(damping), rotation_stiffness_(rotation_stiffness), rotation_damping_(rotation_damping) {}
  void exchange(const Measurement<7>& m, Command<7>& cmd) override;

 private:
  double damping_, rotation_stiffness_, rotation_damping_;
  robots::Fr3 robot_;
  RobotTerms<7> terms_;
  bool have_hold_ = false;
  Quat hold_ = Quat::Identity();
};

// What the firmware-in-the-loop link did over a run.
struct LinkReport {
  std::uint64_t exchanges = 0;             // measurements sent
  std::uint64_t missed = 0;                // steps without an answer (the last command held, then zero)
  std::uint64_t answers = 0;               // answers to the measurement just sent
  std::uint64_t stale_answers = 0;         // answers to an earlier measurement (a stale frame that acted)
  std::uint64_t heartbeats = 0;            // heartbeats received (board in its safe state)
  std::uint64_t handshakes = 0;            // sessions the host opened
  std::uint64_t recovering = 0;            // answers with kStatusRecovering
  std::uint64_t safe = 0;                  // answers with kStatusSafeState
  std::uint32_t last_status = 0;           // the last answer's controller status
  std::uint64_t closing_answer = 0;        // 1 if the closing exchange (past the injector) ran
  host::FaultCounts faults;                // what the injector did
  protocol::SessionCounters host_session;  // what the host's session took and dropped
  protocol::LinkCounters board;            // the board's counters, from its last command frame
  net::NetCounters board_net;

  // The link's own counts by name (the report's; the counters' structs have their own).
  template <class Self, class Visitor>
  static void visit(Self& r, Visitor&& count) {
    count("exchanges", r.exchanges);
    count("missed", r.missed);
    count("answers", r.answers);
    count("stale_answers", r.stale_answers);
    count("heartbeats", r.heartbeats);
    count("handshakes", r.handshakes);
    count("recovering_answers", r.recovering);
    count("safe_answers", r.safe);
    count("last_status", r.last_status);
    count("closing_answer", r.closing_answer);
  }
};

class FirmwareController : public Controller {
 public:
  // `faults`: the injector's settings (parseFaultRates), empty for none; `watchdog_ms` the
  // board's (its clock is the host's real time: see firmware/README.md).
  // `period_s` > 0: measurements go out no sooner than one period apart in wall time (a
  // real host's rate); 0: as soon as the last one is answered.
  FirmwareController(const std::string& image, const std::string& faults, std::uint32_t watchdog_ms,
                     double period_s = 0.0);
  void exchange(const Measurement<7>& m, Command<7>& cmd) override;
  // Ends the run: one more exchange of the last measurement past the fault injector (the
  // board's counters then cover every faulted datagram), and what the link did.
  LinkReport finish();

 private:
  host::QemuBoard board_;
  std::unique_ptr<host::FaultInjector> injector_;
  host::FirmwareLink<7> link_;
  Command<7> held_;
  Measurement<7> last_measurement_;
  double period_s_;
  std::chrono::steady_clock::time_point next_send_;
  std::uint64_t exchanges_ = 0, missed_ = 0, consecutive_missed_ = 0, recovering_ = 0, safe_ = 0;
};

}  // namespace tandem::sim
