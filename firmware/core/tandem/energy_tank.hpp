// The energy tank of eqs (25)-(27), in discrete time.
//
// The state is the tank energy psi = s^2 / 2 (no division by s). Per tick of length dt:
//   gamma = 1 iff psi_k <= psi_high                                          eq (26)
//   candidate = psi_k + dt (gamma P_in - P_u)                                eq (25)
//   zeta  = 1 iff candidate >= psi_low (else the tick runs in low impedance) eq (27)
//   psi_k+1 = min(psi_high, psi_k + dt (gamma P_in - zeta P_u))
// with P_in >= 0 the dissipation flowing in and P_u the power drawn by the parts of the
// command that are neither conservative nor dissipative (which parts: the port, below, and
// tank_flows.hpp). Deciding zeta on the same floating-point expression that becomes psi_k+1
// keeps psi >= psi_low exactly, every tick; the min() discards (dissipates) energy above
// psi_high, which passivity allows.
//
// On the physical port this rule decides the sampled negative control only: the tick books
// the held command's work instead (held_work.hpp). The error port runs it as written.
//
// Low impedance is latched (lowImpedanceAtStart): once zeta = 0, the controller stays in it
// until psi has been refilled to psi_resume (interpretation.md, "The tank's port").
#pragma once

#include "tandem/validation.hpp"

namespace tandem {

// How zeta is decided. Only kDiscrete may run a robot (validate() rejects the others): they
// are the negative controls of the passivity suite (verification/), which must fail it.
enum class TankRule {
  kDiscrete,           // zeta on the candidate psi_k+1 (above): psi_low <= psi always
  kSampledContinuous,  // zeta = 1 iff psi_k >= psi_low: eq (27) sampled, psi may undershoot
  kDisabled,           // zeta = 1 always: the tank only keeps account
};

// Which port the tank keeps passive (interpretation.md, "The tank's port").
enum class TankPort {
  kPhysical,  // (qdot, tau_ext) of the whole robot: the tank pays every non-conservative,
              // non-dissipative part of the command on the real motion (the default)
  kError,     // (e_dot, w_env): eq (25) as the paper writes it (comparison, negative control)
};

// What the tank books on the physical port (interpretation.md, "The tank's books").
enum class TankBooking {
  kHeldWork,      // the held command's exact work at the next sample (held_work.hpp); on the
                  // error port eq (25) as the paper writes it (the only port it is defined on)
  kSampledPower,  // physical port: dt times the power at the sample, blind to what the held
                  // torque does between samples (the passivity suite's negative control)
};

struct TankParams {
  double psi_low = 10.0;      // lower threshold of eq (27) (J), > 0
  double psi_high = 100.0;    // upper threshold of eq (26) (J), > psi_low
  double psi_initial = 50.0;  // psi(0) (J), in [psi_low, psi_high]
  double psi_resume = 20.0;   // low impedance ends once psi >= psi_resume (J), in (psi_low, psi_high]
  TankPort port = TankPort::kPhysical;
  TankRule rule = TankRule::kDiscrete;
  TankBooking booking = TankBooking::kHeldWork;

  // The task keys `tank.<name>`, in order (visitTaskSections, controller_params.hpp).
  // Not in it: rule and booking, the negative controls' seam (negative_controls.hpp).
  template <class Self, class Visitor>
  static void visit(Self& p, Visitor&& key) {
    key("psi_low", p.psi_low);
    key("psi_high", p.psi_high);
    key("psi_initial", p.psi_initial);
    key("psi_resume", p.psi_resume);
    key("port", p.port);
  }
};

Validation validate(const TankParams& p);

struct TankStep {
  double zeta = 0.0;       // eq (27)
  double gamma = 0.0;      // eq (26)
  double psi_next = 0.0;   // tank energy after the tick
  double discarded = 0.0;  // J that gamma and the psi_high cap let go (>= 0)
};

// One tick of eqs (25)-(27): power_in (>= 0) flows in below psi_high, power_u is drawn if
// the tank keeps psi_low (zeta = 1), else nothing is drawn (zeta = 0). A non-finite psi,
// power_in or power_u (NaN or +-Inf) gives zeta = 0 and a NaN psi_next (never a full tank,
// never a quiet low-impedance step: the tick faults on it).
TankStep stepTank(const TankParams& p, double psi, double dt, double power_in, double power_u);

// Whether a tick starts in low impedance: the last tick ended in it and psi has not yet
// been refilled to psi_resume (a NaN psi keeps it).
// Written once for any scalar (the proofs instantiate it on the solver's terms).
template <class B, class S>
auto lowAtStart(const B& low_impedance, const S& psi, const S& psi_resume) {
  return low_impedance && !(psi >= psi_resume);
}
inline bool lowImpedanceAtStart(const TankParams& p, bool low_impedance, double psi) {
  return lowAtStart(low_impedance, psi, p.psi_resume);
}

}  // namespace tandem
