#include "tandem/reference_integrator.hpp"

#include <algorithm>
#include <cmath>

#include "tandem/motion_generator.hpp"
#include "tandem/so3.hpp"
#include "tandem/spatial_spring.hpp"

namespace tandem {
namespace {

bool finiteNonNegative(double v) { return std::isfinite(v) && v >= 0.0; }

double pullFactor(const ReferenceParams& p, double alpha_h, double error_norm, double limit) {
  const double excess = std::max(0.0, error_norm - limit);
  return p.anchor_gain + p.pull_gain * alpha_h + (excess > 0.0 ? p.limit_gain * excess / error_norm : 0.0);
}

// One part of xi_ddot_ref while the reference ramps up (updateAcceleration): the velocity
// error's deadbeat acceleration, but no more than the largest a from which a stop at the jerk
// limit j (this tick's a dt, then a^2 / 2j) still ends at the desired twist,
// j (sqrt(dt^2 + 2 |error| / j) - dt), reached from the last tick's at the jerk limit.
// `settled`: the deadbeat law is within one jerk step of the last tick's acceleration, so the
// ramp may end without a step.
Vec3 rampedAcceleration(const Vec3& error, const Vec3& previous, double lag, double limit, double jerk,
                        double dt, bool& settled) {
  const double e = error.norm();
  const double deadbeat = std::min(e / lag, limit);
  const double stop = jerk * (std::sqrt(dt * dt + 2.0 * e / jerk) - dt);
  const Vec3 direction = e > 0.0 ? Vec3(error / e) : Vec3::Zero();
  const double step = jerk * dt;
  settled = settled && (deadbeat * direction - previous).norm() <= step;
  return previous + limitNorm(std::min(deadbeat, stop) * direction - previous, step);
}

}  // namespace

Validation validate(const ReferenceParams& p) {
  if (!finiteNonNegative(p.pull_gain)) return fail("reference.pull_gain", "must be finite and >= 0");
  if (!finiteNonNegative(p.anchor_gain)) return fail("reference.anchor_gain", "must be finite and >= 0");
  if (!std::isfinite(p.position_error_limit) || !(p.position_error_limit > 0.0)) {
    return fail("reference.position_error_limit", "must be finite and > 0");
  }
  if (!std::isfinite(p.orientation_error_limit) || !(p.orientation_error_limit > 0.0)) {
    return fail("reference.orientation_error_limit", "must be finite and > 0");
  }
  if (!finiteNonNegative(p.limit_gain)) return fail("reference.limit_gain", "must be finite and >= 0");
  if (!finiteNonNegative(p.acceleration_time_constant)) {
    return fail("reference.acceleration_time_constant", "must be finite and >= 0");
  }
  if (!std::isfinite(p.linear_acceleration_limit) || !(p.linear_acceleration_limit > 0.0)) {
    return fail("reference.linear_acceleration_limit", "must be finite and > 0");
  }
  if (!std::isfinite(p.angular_acceleration_limit) || !(p.angular_acceleration_limit > 0.0)) {
    return fail("reference.angular_acceleration_limit", "must be finite and > 0");
  }
  if (!std::isfinite(p.linear_jerk_limit) || !(p.linear_jerk_limit > 0.0)) {
    return fail("reference.linear_jerk_limit", "must be finite and > 0");
  }
  if (!std::isfinite(p.angular_jerk_limit) || !(p.angular_jerk_limit > 0.0)) {
    return fail("reference.angular_jerk_limit", "must be finite and > 0");
  }
  return Validation{};
}

void anchorReference(const Pose& measured, ReferenceState& state) {
  state.pose = measured;
  state.twist = Twist{};
  state.acceleration.setZero();
  state.primed = true;
  state.ramping = true;
}

Twist referenceTwist(const ReferenceParams& p, const ReferenceState& state, const Pose& measured,
                     double alpha_h, const Vec3& xdot_generated, const Vec3& omega_generated) {
  return referenceTwist(p, poseError(measured, state.pose), alpha_h, xdot_generated, omega_generated);
}

Twist referenceTwist(const ReferenceParams& p, const Vec6& e, double alpha_h, const Vec3& xdot_generated,
                     const Vec3& omega_generated) {
  const Vec3 e_t = e.head<3>();
  const Vec3 e_r = e.tail<3>();
  Twist t;
  t.linear = xdot_generated + pullFactor(p, alpha_h, e_t.norm(), p.position_error_limit) * e_t;
  t.angular = omega_generated + pullFactor(p, alpha_h, e_r.norm(), p.orientation_error_limit) * e_r;
  return t;
}

void updateAcceleration(const ReferenceParams& p, double dt, const Twist& desired, ReferenceState& state) {
  const double lag = p.acceleration_time_constant + dt;
  const Vec3 linear_error = desired.linear - state.twist.linear;
  const Vec3 angular_error = desired.angular - state.twist.angular;
  if (!state.ramping) {
    state.acceleration << limitNorm(linear_error / lag, p.linear_acceleration_limit),
        limitNorm(angular_error / lag, p.angular_acceleration_limit);
    return;
  }
  bool settled = true;
  const Vec3 linear = rampedAcceleration(linear_error, state.acceleration.head<3>(), lag,
                                         p.linear_acceleration_limit, p.linear_jerk_limit, dt, settled);
  const Vec3 angular = rampedAcceleration(angular_error, state.acceleration.tail<3>(), lag,
                                          p.angular_acceleration_limit, p.angular_jerk_limit, dt, settled);
  state.acceleration << linear, angular;
  state.ramping = !settled;
}

void advanceReference(double dt, ReferenceState& state) {
  const Vec3 a = state.acceleration.head<3>();
  const Vec3 alpha = state.acceleration.tail<3>();
  state.pose.position += dt * state.twist.linear + (0.5 * dt * dt) * a;
  state.pose.orientation =
      (expMap(dt * state.twist.angular + (0.5 * dt * dt) * alpha) * state.pose.orientation).normalized();
  state.twist.linear += dt * a;
  state.twist.angular += dt * alpha;
}

}  // namespace tandem
