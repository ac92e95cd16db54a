// Variable impedance and force control made passive by the energy tank, eqs (21)-(28).
//
// This part computes, from the pose error and the reference wrench, the task wrench
//   w_imp = -Kbar e - Dbar edot + u                                           eq (21)
//   u     = zeta (-K(t) e - D(t) edot + (1 - phi) w_ref + K_w e_w + K_i int e_w)
//           + phi w_ref                                                       eq (22)
// with e_w = w_ref - w_s (the force error as negative feedback; see the interpretation),
// K(t) = (1 - alpha_h) K_max, D(t) = 2 d sqrt(K(t)), and the tank of eqs (25)-(27).
// The stiffness terms act through spatial_spring.hpp (they derive from a potential).
// The model terms M_x xi_ddot_ref + C_x xi_dot_ref + g_x of eq (21) are added by the caller.
#pragma once

#include "tandem/check.hpp"
#include "tandem/energy_tank.hpp"
#include "tandem/types.hpp"

namespace tandem {

struct ImpedanceParams {
  Vec6 k_max = (Vec6() << 800, 800, 800, 40, 40, 40).finished();  // K_max (N/m, Nm/rad), >= 0
  Vec6 k_bar = (Vec6() << 50, 50, 50, 2, 2, 2).finished();        // Kbar, > 0
  Vec6 d_bar = (Vec6() << 14, 14, 14, 2.8, 2.8, 2.8).finished();  // Dbar (N s/m, Nm s/rad), > 0
  double damping_ratio = 1.0;                  // d of D(t) = 2 d sqrt(K(t)) (paper: 1), > 0
  Vec6 k_w = Vec6::Constant(0.5);              // K_w, force proportional gain (1), >= 0
  Vec6 k_i = Vec6::Constant(2.0);              // K_i, force integral gain (1/s), >= 0
  Vec6 integral_limit = Vec6::Constant(10.0);  // |int e_w| clamp (N s, Nm s), >= 0
};

Check validate(const ImpedanceParams& p);

struct ImpedanceInput {
  Pose pose;                  // xi (measured)
  Twist twist;                // xi_dot (measured)
  Pose reference;             // xi_ref
  Twist reference_twist;      // xi_dot_ref
  Vec6 w_ref = Vec6::Zero();  // reference wrench, exerted on the environment
  Vec6 w_s = Vec6::Zero();    // wrist sensor, exerted by the robot on the tool side
  double alpha_h = 0.0;
  double beta = 0.0;  // gate of eq (16): the integral runs only while beta > 0
};

struct ImpedanceOutput {
  Vec6 e = Vec6::Zero();       // pose error (rotation vector part), for reporting
  Vec6 e_dot = Vec6::Zero();   // xi_dot - xi_dot_ref
  Vec6 wrench = Vec6::Zero();  // -Kbar e - Dbar edot + u
  double phi = 0.0;            // eq (28)
  double zeta = 0.0;           // eq (27)
  double gamma = 0.0;          // eq (26)
  double power_u = 0.0;        // edot^T (bracket of eq 22)
  double power_in = 0.0;       // edot^T Dbar edot - phi edot^T w_ref
  double psi_next = 0.0;
};

// One tick: the wrench, the tank and the force integral (updated in place).
void computeImpedance(const ImpedanceParams& p, const TankParams& tank, double dt, const ImpedanceInput& in,
                      double psi, Vec6& force_integral, ImpedanceOutput& out);

}  // namespace tandem
