#include "tandem/impedance_controller.hpp"

#include <cmath>

#include "tandem/spatial_spring.hpp"

namespace tandem {
namespace {

bool finiteAtLeast(const Vec6& v, double lower) { return v.allFinite() && (v.array() >= lower).all(); }

}  // namespace

Validation validate(const ImpedanceParams& p) {
  if (!finiteAtLeast(p.k_max, 0.0)) return fail("impedance.k_max", "must be finite and >= 0");
  if (!p.k_bar.allFinite() || !(p.k_bar.array() > 0.0).all()) {
    return fail("impedance.k_bar", "must be finite and > 0 (positive definite)");
  }
  if (!p.d_bar.allFinite() || !(p.d_bar.array() > 0.0).all()) {
    return fail("impedance.d_bar", "must be finite and > 0 (positive definite)");
  }
  if (!std::isfinite(p.damping_ratio) || !(p.damping_ratio > 0.0)) {
    return fail("impedance.damping_ratio", "must be finite and > 0");
  }
  if (!finiteAtLeast(p.k_w, 0.0)) return fail("impedance.k_w", "must be finite and >= 0");
  if (!finiteAtLeast(p.k_i, 0.0)) return fail("impedance.k_i", "must be finite and >= 0");
  if (!finiteAtLeast(p.integral_limit, 0.0)) {
    return fail("impedance.integral_limit", "must be finite and >= 0");
  }
  return Validation{};
}

Vec6 variableStiffness(const ImpedanceParams& p, double alpha_h) { return (1.0 - alpha_h) * p.k_max; }

Vec6 variableDamping(const ImpedanceParams& p, const Vec6& stiffness) {
  return 2.0 * p.damping_ratio * stiffness.cwiseSqrt();
}

void computeImpedanceTerms(const ImpedanceParams& p, TankPort port, const ImpedanceInput& in,
                           const Vec6& force_integral, ImpedanceTerms& out, TankFlows& flows) {
  const Vec6& xi_dot = in.xi_dot;
  const Vec6& xi_dot_ref = in.xi_dot_ref;
  out.e_dot = xi_dot - xi_dot_ref;
  const Vec6& e_dot = out.e_dot;
  const bool physical = port == TankPort::kPhysical;
  const Vec6& v = physical ? xi_dot : e_dot;  // the port's velocity

  // Variable impedance: K(t) = (1 - alpha_h) K_max, D(t) = 2 d sqrt(K(t)).
  const Vec6 k = variableStiffness(p, in.alpha_h);
  const Vec6 d = variableDamping(p, k);

  out.phi = v.dot(in.w_ref) < 0.0 ? 1.0 : 0.0;  // eq (28) on the port's velocity

  Vec6 spring_k;  // K(t)'s
  springWrenches(p.k_bar, k, in.difference, out.spring_bar, spring_k);
  const Vec6 damper_bar = p.d_bar.cwiseProduct(e_dot);
  out.passive = -out.spring_bar - damper_bar;

  // eq (22), inside zeta, part by part.
  out.e_w = in.w_ref - in.w_s;  // force error, negative feedback
  const Vec6 spring = -spring_k;
  const Vec6 damper = -d.cwiseProduct(e_dot);
  const Vec6 w_ref = (1.0 - out.phi) * in.w_ref;
  const Vec6 k_w = p.k_w.cwiseProduct(out.e_w);
  // The integral's output fades with the authority as w_ref does (eq 16's (1 - alpha_h)^2):
  // frozen while beta = 0, it would otherwise go on pressing, unscaled, under a human's hand.
  const double fade = (1.0 - in.alpha_h) * (1.0 - in.alpha_h);
  const Vec6 k_i = fade * p.k_i.cwiseProduct(force_integral);
  out.bracket = spring + damper + w_ref + k_w + k_i;

  flows.dissipation = e_dot.dot(damper_bar);  // eq (25), first bracket
  flows.phi = -(out.phi * v.dot(in.w_ref));   // >= 0
  flows.reference = physical ? xi_dot_ref.dot(out.spring_bar + damper_bar) : 0.0;
  flows.spring = -v.dot(spring);
  flows.damper = -v.dot(damper);
  flows.w_ref = -v.dot(w_ref);
  flows.k_w = -v.dot(k_w);
  flows.k_i = -v.dot(k_i);
}

Vec6 lowImpedanceWrench(const ImpedanceParams& p, const ImpedanceInput& in, ImpedanceTerms& out,
                        TankFlows& flows) {
  out.e_dot = in.xi_dot;
  const Vec6& xi_dot = out.e_dot;
  out.phi = xi_dot.dot(in.w_ref) < 0.0 ? 1.0 : 0.0;  // eq (28)
  out.spring_bar = springWrench(p.k_bar, in.difference);
  const Vec6 damper_bar = p.d_bar.cwiseProduct(xi_dot);
  flows.dissipation = xi_dot.dot(damper_bar);
  flows.phi = -(out.phi * xi_dot.dot(in.w_ref));
  return -out.spring_bar - damper_bar + out.phi * in.w_ref;
}

void integrateForce(const ImpedanceParams& p, double dt, const Vec6& e_w, Vec6& force_integral) {
  force_integral += dt * e_w;
  force_integral = force_integral.cwiseMax(-p.integral_limit).cwiseMin(p.integral_limit);
}

}  // namespace tandem
