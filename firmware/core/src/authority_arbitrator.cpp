#include "tandem/authority_arbitrator.hpp"

#include "tandem/authority_step.hpp"

#include <algorithm>
#include <cmath>

#include "tandem/elementary.hpp"

namespace tandem {

Validation validate(const ArbitratorParams& p) {
  if (!(p.a > 0.0) || !std::isfinite(p.a)) return fail("arbitrator.a", "must be finite and > 0");
  if (!(p.b >= 0.0) || !std::isfinite(p.b)) return fail("arbitrator.b", "must be finite and >= 0");
  if (!(p.c1 >= 0.0) || !std::isfinite(p.c1)) return fail("arbitrator.c1", "must be finite and >= 0");
  if (!(p.c2 >= 0.0) || !std::isfinite(p.c2)) return fail("arbitrator.c2", "must be finite and >= 0");
  if (!(p.c1 + p.c2 > 0.0)) return fail("arbitrator.c1", "c1 + c2 must be > 0");
  if (!(p.g_plus > 0.0 && p.g_plus <= 1.0)) return fail("arbitrator.g_plus", "must be in (0, 1]");
  if (!(p.g_minus > 0.0 && p.g_minus <= 0.5)) {
    return fail("arbitrator.g_minus", "must be in (0, 0.5] so that g_alpha of eq (19) stays <= 1");
  }
  if (!(p.tool_time_constant >= 0.0) || !std::isfinite(p.tool_time_constant)) {
    return fail("arbitrator.tool_time_constant", "must be finite and >= 0");
  }
  return Validation{};
}

double humanSideDifference(const ArbitratorParams& p, const Vec6& w_s, const Vec6& w_est) {
  return p.c1 * (w_s - w_est).norm();  // eq (17), first term
}

double toolSideDifference(const ArbitratorParams& p, const Vec6& w_s, const Vec6& w_ref) {
  return p.c2 * (w_ref - w_s).norm();  // eq (17), second term
}

double filterToolSide(const ArbitratorParams& p, double dt, double filtered_previous, double tool) {
  const double gain = dt / (p.tool_time_constant + dt);  // 1 with no time constant: eq (17) as written
  return filtered_previous + gain * (tool - filtered_previous);
}

double authorityTarget(const ArbitratorParams& p, double w_diff) {
  return 0.5 * (1.0 + tanhDeterministic(3.0 / p.a * (w_diff - p.a - p.b)));  // eq (17)
}

double updateAuthority(const ArbitratorParams& p, double alpha_previous, double alpha_target) {
  return authorityStep(DoubleArithmetic{}, p.g_plus, p.g_minus, alpha_previous,
                       alpha_target);  // eqs (18)-(19)
}

AuthorityUpdate arbitrate(const ArbitratorParams& p, double dt, const Vec6& w_s, const Vec6& w_est,
                          const Vec6& w_ref, double tool_difference_previous, double alpha_previous) {
  AuthorityUpdate u;
  u.tool_difference = filterToolSide(p, dt, tool_difference_previous, toolSideDifference(p, w_s, w_ref));
  u.alpha_target = authorityTarget(p, humanSideDifference(p, w_s, w_est) + u.tool_difference);
  u.alpha_h = updateAuthority(p, alpha_previous, u.alpha_target);
  return u;
}

}  // namespace tandem
