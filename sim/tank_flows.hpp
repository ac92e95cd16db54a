// Where the tank's energy goes, term by term, for the in-process core (a host-side
// diagnostic; the board computes only the sums). Powers in W, positive into the tank, so
// that over one tick dt * sum() = psi_k+1 - psi_k:
//   dbar     gamma e_dot^T Dbar e_dot                      eq (25), first bracket
//   phi      -gamma phi e_dot^T w_ref                      (dissipative reference wrench)
//   damper   zeta e_dot^T D(t) e_dot                       eq (25), zeta bracket, term by term
//   w_ref    -zeta (1 - phi) e_dot^T w_ref
//   k_w      -zeta e_dot^T K_w (w_ref - w_s)
//   k_i      -zeta e_dot^T K_i integral(w_ref - w_s)
//   spring   -zeta e_dot^T (-K(t) e): the rest of zeta P_u (the variable spring of eq 22)
//   limiter  the torque limits' work, paid or credited (controller.hpp, payLimiter)
//   cap      what the psi_high cap let go
#pragma once

#include "tandem/controller.hpp"

namespace tandem::sim {

struct TankFlows {
  double dbar = 0.0, phi = 0.0, damper = 0.0, w_ref = 0.0, k_w = 0.0, k_i = 0.0, spring = 0.0, limiter = 0.0,
         cap = 0.0;
  double sum() const { return dbar + phi + damper + w_ref + k_w + k_i + spring + limiter + cap; }
};

// From the state before and after one tick on measurement `m`.
template <int N>
TankFlows tankFlows(const ControllerParams<N>& p, const ControllerState<N>& before,
                    const ControllerState<N>& after, const Measurement<N>& m) {
  TankFlows f;
  if (after.safe) return f;  // no tank account in the safe state
  const ImpedanceOutput& o = after.impedance;
  const ImpedanceParams& ip = p.impedance;
  const Vec6& e_dot = o.e_dot;
  const Vec6& w_ref = after.motion.w_ref;
  const Vec6 k = (1.0 - after.alpha_h) * ip.k_max;
  const Vec6 d = 2.0 * ip.damping_ratio * k.cwiseSqrt();
  f.dbar = o.gamma * e_dot.dot(ip.d_bar.cwiseProduct(e_dot));
  f.phi = -o.gamma * o.phi * e_dot.dot(w_ref);
  f.damper = o.zeta * e_dot.dot(d.cwiseProduct(e_dot));
  f.w_ref = -o.zeta * (1.0 - o.phi) * e_dot.dot(w_ref);
  f.k_w = -o.zeta * e_dot.dot(ip.k_w.cwiseProduct(w_ref - m.w_s));
  f.k_i = -o.zeta * e_dot.dot(ip.k_i.cwiseProduct(before.force_integral));
  f.spring = -o.zeta * o.power_u - (f.damper + f.w_ref + f.k_w + f.k_i);
  f.limiter = (after.psi - o.psi_next) / p.dt;
  f.cap = (after.psi - before.psi) / p.dt - (f.dbar + f.phi - o.zeta * o.power_u + f.limiter);
  return f;
}

}  // namespace tandem::sim
