// One run of the campaign, on either plant (cvode_run.hpp, simbody_run.hpp): the core's
// tick (the firmware's discrete controller) in closed loop with the plant, checked by
// StorageCheck. Its options and its result.
#pragma once

#include <cstdint>
#include <string>

#include "tandem/energy_tank.hpp"
#include "tandem/verification/cvode_plant.hpp"
#include "tandem/verification/storage_check.hpp"

namespace tandem::verification {

struct RunOptions {
  TankRule rule = TankRule::kDiscrete;
  TankBooking booking = TankBooking::kHeldWork;  // kSampledPower: the physical port's negative control
  TankPort port = TankPort::kPhysical;           // the controller's (tank.port)
  TankPort check_port = TankPort::kPhysical;     // the port the storage is checked on
  CheckTolerance tolerance;
  std::string trace_file;     // per-tick CSV of the storage account, if not empty
  bool torque_limits = true;  // Simbody FR3: its torque and torque-rate limits in the loop
  // The kd search's leaf budget (motion.search_leaf_budget): 0 searches exactly; 4 is the
  // flashed configuration (firmware/app/tandem/app/fr3_setup.hpp).
  int search_leaf_budget = 0;
  bool fp_traps = false;  // the tick under floating-point traps (fp_traps.hpp)
  // The CVODE plant's integrator (cvode_plant.hpp).
  CvodeMethod cvode_method = CvodeMethod::kAdams;
};

struct RunResult {
  CheckSummary check;
  long ticks = 0;
  long safe_ticks = 0;                  // the controller in its safe state (intervals not checked)
  std::uint32_t first_safe_status = 0;  // the status that took it there first
  long depleted_ticks = 0;              // zeta = 0
  long limited_ticks = 0;               // a joint torque or its rate clipped (the FR3 has real limits)
  long inexact_ticks = 0;               // the leaf budget ran out before the search was exact
  double alpha_max = 0.0;
  double wall_seconds = 0.0;
  long plant_evaluations = 0;        // right-hand sides (CVODE) or RK stages (Simbody)
  double friction_dissipated = 0.0;  // J the plant's joint friction took (Simbody FR3)
  double sampling_error = 0.0;  // J the sampled-power books would miss (physical port, storage_account.hpp)
  double integration_error = 0.0;  // J the plant's integrator allowed (CVODE: its energy residual)
};

}  // namespace tandem::verification
