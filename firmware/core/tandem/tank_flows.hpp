// The tank's account of one tick, term by term: the powers (W) flowing INTO the tank, so
// that dt * sum() = psi_k+1 - psi_k (to rounding). One formula for each term, here; the
// tick decides zeta on these very numbers, and simulations and the suite read them from
// ControllerState::tank_flows.
//
// The port velocity v is xi_dot on the physical port, e_dot on the error port
// (interpretation.md, "The tank's port"). With s_bar the Kbar spring's wrench (the command
// applies -s_bar), on the physical port the whole command's power on the robot plus the
// Kbar spring's storage rate, qdot^T (tau - g) + e_dot^T s_bar, is exactly -sum() less the
// cap, so that H = 1/2 qdot^T M qdot + U(Kbar) + psi changes only by the supply
// qdot^T tau_ext (and the arm's own losses). On the error port only eq (25)'s terms count.
#pragma once

#include "tandem/types.hpp"

namespace tandem {

struct TankFlows {
  double dissipation =
      0.0;           // e_dot^T Dbar e_dot (>= 0); in low impedance xi_dot^T Dbar xi_dot + null-space damping
  double phi = 0.0;  // -phi v^T w_ref (>= 0: phi = 1 only where v^T w_ref < 0, eq 28)
  double feed_forward = 0.0;  // -xi_dot^T (Lambda xi_ddot_ref + C_x terms)                    physical
  double reference = 0.0;     // xi_dot_ref^T (s_bar + Dbar e_dot): Kbar, Dbar on the moving ref physical
  double spring = 0.0;        // the bracket of eq (22), term by term, -zeta v^T (.): -K(t) e
  double damper = 0.0;        //   -D(t) e_dot
  double w_ref = 0.0;         //   (1 - phi) w_ref
  double k_w = 0.0;           //   K_w e_w
  double k_i = 0.0;           //   K_i integral(e_w)
  double null_space = 0.0;    // -qdot^T N^T tau_null                                             physical
  double limiter = 0.0;       // -(the torque limits' power): paid, or credited
  double safe_ramp = 0.0;     // -(the safe command's power, qdot^T (tau - g))                   physical
  double cap = 0.0;           // -(what gamma and the psi_high cap let go) / dt (<= 0)
  // The held command's books (held_work.hpp): the account of a tick is then that of the
  // period that ended at it, the terms above as sampled when its command went out, and
  double sampling = 0.0;  // -W / dt less their sum: what the held torque did between samples
  double unpaid = 0.0;    // the work the tank could not pay below psi_low / dt (>= 0, flagged)

  // What the tank takes in (>= 0) and what the normal mode's parts draw from it.
  double inflow() const { return dissipation + phi; }
  double drawn() const {
    return -(feed_forward + reference + spring + damper + w_ref + k_w + k_i + null_space);
  }
  double sum() const {
    return dissipation + phi + feed_forward + reference + spring + damper + w_ref + k_w + k_i + null_space +
           limiter + safe_ramp + cap + sampling + unpaid;
  }
};

}  // namespace tandem
