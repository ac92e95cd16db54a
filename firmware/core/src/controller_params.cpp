#include "tandem/controller_params.hpp"

#include <cmath>

namespace tandem {
namespace {

bool positive(double v) { return std::isfinite(v) && v > 0.0; }
bool nonNegative(double v) { return std::isfinite(v) && v >= 0.0; }

}  // namespace

Validation validate(const MotionParams& p) {
  if (!p.lambda_linear.allFinite() || !(p.lambda_linear.array() > 0.0).all()) {
    return fail("motion.lambda_linear", "must be finite and > 0 (positive definite)");
  }
  if (!p.lambda_angular.allFinite() || !(p.lambda_angular.array() > 0.0).all()) {
    return fail("motion.lambda_angular", "must be finite and > 0 (positive definite)");
  }
  if (!positive(p.v_th)) return fail("motion.v_th", "must be finite and > 0");
  if (!positive(p.omega_th)) return fail("motion.omega_th", "must be finite and > 0");
  if (!nonNegative(p.w_th)) return fail("motion.w_th", "must be finite and >= 0");
  if (!nonNegative(p.w_th_margin)) return fail("motion.w_th_margin", "must be finite and >= 0");
  if (!nonNegative(p.k_obs)) return fail("motion.k_obs", "must be finite and >= 0");
  if (!(p.rho > 0.0)) return fail("motion.rho", "must be > 0");
  if (!positive(p.clearance_min)) return fail("motion.clearance_min", "must be finite and > 0");
  if (!p.v_dir.allFinite()) return fail("motion.v_dir", "must be finite");
  if (!positive(p.v_ff_min)) return fail("motion.v_ff_min", "must be finite and > 0");
  if (p.window < 0) return fail("motion.window", "must be >= 0 (0: eq (4) alone)");
  if (!positive(p.window_distance)) return fail("motion.window_distance", "must be finite and > 0");
  if (!(p.window_authority >= 0.0 && p.window_authority <= 1.0)) {
    return fail("motion.window_authority", "must be in [0, 1]");
  }
  if (!positive(p.contact_force)) return fail("motion.contact_force", "must be finite and > 0");
  if (!(p.lateral_weight >= 0.0 && p.lateral_weight <= 1.0)) {
    return fail("motion.lateral_weight", "must be in [0, 1]");
  }
  if (p.contact_step < 1) return fail("motion.contact_step", "must be >= 1");
  if (!positive(p.impact_rise)) return fail("motion.impact_rise", "must be finite and > 0");
  if (!positive(p.impact_speed)) return fail("motion.impact_speed", "must be finite and > 0");
  if (!positive(p.impact_braking)) return fail("motion.impact_braking", "must be finite and > 0");
  if (p.search_leaf_budget < 0) return fail("motion.search_leaf_budget", "must be >= 0");
  if (p.search_node_budget != 0 && p.search_node_budget < kKdStackSize) {
    return fail("motion.search_node_budget", "must be 0 (no bound) or >= 64 (the deepest tree's first leaf)");
  }
  return Validation{};
}

Validation validate(const InputLimits& p) {
  if (!nonNegative(p.joint_margin)) return fail("input.joint_margin", "must be finite and >= 0");
  if (!positive(p.velocity_factor)) return fail("input.velocity_factor", "must be finite and > 0");
  if (!positive(p.wrench_max)) return fail("input.wrench_max", "must be finite and > 0");
  if (!positive(p.position_max)) return fail("input.position_max", "must be finite and > 0");
  if (p.recovery_ticks < 1) return fail("input.recovery_ticks", "must be >= 1");
  return Validation{};
}

Validation validateCommon(double dt, double task_regularization) {
  if (!(dt > 0.0 && dt <= 0.1)) return fail("dt", "must be in (0, 0.1] s");
  if (!nonNegative(task_regularization)) {
    return fail("task_regularization", "must be finite and >= 0");
  }
  return Validation{};
}

}  // namespace tandem
