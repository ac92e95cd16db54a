#include "tandem/impedance_controller.hpp"

#include <cmath>

#include "tandem/spatial_spring.hpp"

namespace tandem {
namespace {

bool finiteAtLeast(const Vec6& v, double lower) { return v.allFinite() && (v.array() >= lower).all(); }

Vec6 twistVector(const Twist& t) {
  Vec6 v;
  v << t.linear, t.angular;
  return v;
}

}  // namespace

Check validate(const ImpedanceParams& p) {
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
  return Check{};
}

void computeImpedance(const ImpedanceParams& p, const TankParams& tank, double dt, const ImpedanceInput& in,
                      double psi, Vec6& force_integral, ImpedanceOutput& out) {
  out.e = poseError(in.pose, in.reference);
  out.e_dot = twistVector(in.twist) - twistVector(in.reference_twist);
  const Vec6& e_dot = out.e_dot;

  // Variable impedance: K(t) = (1 - alpha_h) K_max, D(t) = 2 d sqrt(K(t)).
  const Vec6 k = (1.0 - in.alpha_h) * p.k_max;
  const Vec6 d = 2.0 * p.damping_ratio * k.cwiseSqrt();

  out.phi = e_dot.dot(in.w_ref) < 0.0 ? 1.0 : 0.0;  // eq (28)

  const Vec6 e_w = in.w_ref - in.w_s;  // force error, negative feedback
  const Vec6 bracket = -springWrench(k, in.pose, in.reference) - d.cwiseProduct(e_dot) +
                       (1.0 - out.phi) * in.w_ref + p.k_w.cwiseProduct(e_w) +
                       p.k_i.cwiseProduct(force_integral);  // eq (22), inside zeta

  out.power_u = e_dot.dot(bracket);
  out.power_in = e_dot.dot(p.d_bar.cwiseProduct(e_dot)) - out.phi * e_dot.dot(in.w_ref);

  const TankStep step = stepTank(tank, psi, dt, out.power_in, out.power_u);  // eqs (25)-(27)
  out.zeta = step.zeta;
  out.gamma = step.gamma;
  out.psi_next = step.psi_next;

  const Vec6 u = out.zeta * bracket + out.phi * in.w_ref;  // eq (22)
  out.wrench = -springWrench(p.k_bar, in.pose, in.reference) - p.d_bar.cwiseProduct(e_dot) + u;

  // Anti-windup: integrate only while the wrench is wanted and the tank can pay.
  if (out.zeta == 1.0 && in.beta > 0.0) {
    force_integral += dt * e_w;
    force_integral = force_integral.cwiseMax(-p.integral_limit).cwiseMin(p.integral_limit);
  }
}

}  // namespace tandem
