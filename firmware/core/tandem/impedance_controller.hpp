// Variable impedance and force control made passive by the energy tank, eqs (21)-(28).
//
// This part computes, from the pose error and the reference wrench, the task wrench
//   w_imp = -Kbar e - Dbar edot + u                                           eq (21)
//   u     = zeta (-K(t) e - D(t) edot + (1 - phi) w_ref + K_w e_w + (1 - alpha_h)^2 K_i int e_w)
//           + phi w_ref                                                       eq (22)
// with e_w = w_ref - w_s (the force error as negative feedback; see the interpretation),
// K(t) = (1 - alpha_h) K_max, D(t) = 2 d sqrt(K(t)), the integral's output faded with the
// authority as eq (16) fades w_ref (firmware/core/README.md), and the tank's flows of its parts
// (tank_flows.hpp) on the tank's port. The stiffness terms act through spatial_spring.hpp
// (they derive from a potential). The tick's modes (impedance_modes.hpp) add the
// model terms M_x xi_ddot_ref + C_x xi_dot_ref of eq (21), decide zeta with the tank and,
// when the tank cannot pay, run the low-impedance wrench instead.
#pragma once

#include "tandem/energy_tank.hpp"
#include "tandem/spatial_spring.hpp"
#include "tandem/tank_flows.hpp"
#include "tandem/types.hpp"
#include "tandem/validation.hpp"

namespace tandem {

struct ImpedanceParams {
  Vec6 k_max = (Vec6() << 800, 800, 800, 40, 40, 40).finished();  // K_max (N/m, Nm/rad), >= 0
  Vec6 k_bar = (Vec6() << 50, 50, 50, 2, 2, 2).finished();        // Kbar, > 0
  Vec6 d_bar = (Vec6() << 14, 14, 14, 2.8, 2.8, 2.8).finished();  // Dbar (N s/m, Nm s/rad), > 0
  double damping_ratio = 1.0;                  // d of D(t) = 2 d sqrt(K(t)) (paper: 1), > 0
  Vec6 k_w = Vec6::Constant(0.5);              // K_w, force proportional gain (1), >= 0
  Vec6 k_i = Vec6::Constant(2.0);              // K_i, force integral gain (1/s), >= 0
  Vec6 integral_limit = Vec6::Constant(10.0);  // |int e_w| clamp (N s, Nm s), >= 0

  // The task keys `impedance.<name>`, in order (visitTaskSections, controller_params.hpp).
  template <class Self, class Visitor>
  static void visit(Self& p, Visitor&& key) {
    key("k_max", p.k_max);
    key("k_bar", p.k_bar);
    key("d_bar", p.d_bar);
    key("damping_ratio", p.damping_ratio);
    key("k_w", p.k_w);
    key("k_i", p.k_i);
    key("integral_limit", p.integral_limit);
  }
};

Validation validate(const ImpedanceParams& p);

// K(t) = (1 - alpha_h) K_max and D(t) = 2 d sqrt(K(t)), elementwise.
Vec6 variableStiffness(const ImpedanceParams& p, double alpha_h);
Vec6 variableDamping(const ImpedanceParams& p, const Vec6& stiffness);

// The tick fills every field it uses (the vectors are left uninitialized here: zeroing them
// cost the board memset calls every tick that the tick's stores then overwrite).
struct ImpedanceInput {
  PoseDifference difference;  // xi against xi_ref (the tick's, spatial_spring.hpp)
  Vec6 xi_dot;                // measured [v; omega]
  Vec6 xi_dot_ref;            // reference [v; omega] (unused in low impedance)
  Vec6 w_ref;                 // reference wrench, exerted on the environment
  Vec6 w_s;                   // wrist sensor, exerted by the robot on the tool side
  double alpha_h = 0.0;
  double beta = 0.0;  // gate of eq (16): the integral runs only while beta > 0
};

// The parts of eqs (21)-(22) at one tick, before the tank decides zeta. Filled by the
// functions below (left uninitialized here: the tick builds one every tick on the board).
struct ImpedanceTerms {
  Vec6 e_dot;        // xi_dot - xi_dot_ref
  Vec6 spring_bar;   // the Kbar spring's wrench s_bar (the command applies -s_bar)
  Vec6 passive;      // -s_bar - Dbar e_dot                 (computeImpedanceTerms only)
  Vec6 bracket;      // eq (22) inside zeta                 (computeImpedanceTerms only)
  Vec6 e_w;          // w_ref - w_s                         (computeImpedanceTerms only)
  double phi = 0.0;  // eq (28), decided on the port's velocity
};

// The parts, and the tank's flows of Dbar, phi w_ref, the moving reference (physical port)
// and the bracket (zeta = 1) into `flows`; the other flows are left as they are.
void computeImpedanceTerms(const ImpedanceParams& p, TankPort port, const ImpedanceInput& in,
                           const Vec6& force_integral, ImpedanceTerms& out, TankFlows& flows);

// Low impedance (zeta = 0), either port: the reference stands still for the damper and the
// feed-forward, so w = -s_bar - Dbar xi_dot + phi w_ref with phi on xi_dot^T w_ref; every
// part dissipates. Sets out.e_dot (= xi_dot), out.spring_bar, out.phi, and the flows
// of Dbar and phi; returns the wrench.
Vec6 lowImpedanceWrench(const ImpedanceParams& p, const ImpedanceInput& in, ImpedanceTerms& out,
                        TankFlows& flows);

// The force integral, with anti-windup: only while the wrench is wanted (beta > 0) and the
// tank pays the bracket (zeta = 1); clamped to integral_limit.
void integrateForce(const ImpedanceParams& p, double dt, const Vec6& e_w, Vec6& force_integral);

// The diagnostics of the last tick kept in the controller's state.
struct ImpedanceOutput {
  Vec6 e = Vec6::Zero();       // pose error (rotation vector part), for reporting
  Vec6 e_dot = Vec6::Zero();   // the damper's velocity error (xi_dot in low impedance)
  Vec6 wrench = Vec6::Zero();  // -Kbar e - Dbar edot + u (low impedance: its wrench)
  double phi = 0.0;            // eq (28)
  double zeta = 0.0;           // eq (27): 0 in low impedance
  double gamma = 0.0;          // eq (26)
  double psi_next = 0.0;       // the tank after the impedance (before the limits' account)
};

}  // namespace tandem
