#include "tandem/motion_generator.hpp"

#include <algorithm>
#include <cmath>

#include "tandem/so3.hpp"

namespace tandem {

double repulsionGain(const MotionParams& p, double distance, double radius) {
  const double clearance = std::max(distance - radius, p.clearance_min);
  return p.k_obs * std::max(0.0, 1.0 / clearance - 1.0 / p.rho);  // eq (9)
}

Vec3 obstacleVelocity(const MotionParams& p, const Obstacle& obstacle, const Vec3& x, const Vec3& v_ff) {
  const Vec3 offset = x - obstacle.center;
  const double distance = offset.norm();
  // eq (7); at the centre itself the normal is undefined: push along +z.
  const Vec3 n = distance > 1e-12 ? Vec3(offset / distance) : Vec3::UnitZ();
  const double lambda = repulsionGain(p, distance, obstacle.radius);
  if (lambda == 0.0) return Vec3::Zero();
  const Vec3 v_r = lambda * n;  // eq (8)
  const double v_ff_norm = v_ff.norm();
  Vec3 v_proj = p.v_dir - p.v_dir.dot(n) * n;  // eq (11), v_dir part
  if (v_ff_norm > p.v_ff_min) {
    const Vec3 u = v_ff / v_ff_norm;
    v_proj += u - u.dot(n) * n;  // eq (11), v_ff part (absent near the goal)
  }
  const double k_g = v_ff.dot(n) <= 0.0 ? 1.0 : 0.0;  // eq (12)
  return v_r + lambda * k_g * v_proj;                 // v_r + v_g, eq (10)
}

Vec3 limitNorm(const Vec3& v, double limit) {
  const double n = v.norm();
  return n <= limit ? v : Vec3(v * (limit / n));  // eq (14)
}

std::int32_t feedForwardIndex(const Demonstration& demo, std::int32_t i_min) {
  return (demo.closed && i_min == demo.count - 1) ? 0 : i_min;
}

namespace {

// How many samples after `i` a window of `reach` covers: wrapping on a closed loop (at most
// once round), clipped at an open demonstration's end.
std::int32_t windowSpan(const Demonstration& demo, std::int32_t i, std::int32_t reach) {
  const std::int32_t ahead = demo.count - 1 - (demo.closed ? 0 : i);
  return reach < ahead ? reach : ahead;
}

// The k-th sample after `i` (k <= windowSpan): a closed loop goes on from the first sample.
std::int32_t windowSample(const Demonstration& demo, std::int32_t i, std::int32_t k) {
  const std::int32_t j = i + k;
  return j >= demo.count ? j - demo.count : j;
}

}  // namespace

std::int32_t windowedNearest(const MotionParams& p, const Demonstration& demo, std::int32_t last,
                             const double query[3], double scale) {
  if (p.window <= 0 || last < 0 || last >= demo.count) return -1;
  // The metric of the last nearest sample: in contact (|f_d| > contact_force) the distance
  // along f_d counts fully and the lateral one by lateral_weight, so that the depth of a
  // press, not the demonstrator's sideways drift, decides which force follows.
  const double* f = demo.wrench[last];
  const double f_norm = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
  const bool contact = f_norm > p.contact_force;
  // In contact the index advances at most contact_step samples a tick: a demonstrated force
  // rise at one depth (an impact) is replayed as a ramp, not skipped in one step.
  const std::int32_t span = windowSpan(demo, last, contact ? p.contact_step : p.window);
  std::int32_t best = last;
  double best_squared = 0.0;
  if (contact) {
    const double lateral = p.lateral_weight;
    const double n[3] = {f[0] / f_norm, f[1] / f_norm, f[2] / f_norm};
    double best_metric = 0.0;
    for (std::int32_t k = 0; k <= span; ++k) {
      const std::int32_t j = windowSample(demo, last, k);
      const double* x = demo.position[j];
      const double d[3] = {x[0] - query[0], x[1] - query[1], x[2] - query[2]};
      const double squared = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      const double along = d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
      const double metric = (1.0 - lateral) * along * along + lateral * squared;
      if (k == 0 || metric < best_metric) {
        best = j;
        best_metric = metric;
        best_squared = squared;
      }
    }
  } else {
    // Free motion: the squared distance, over the window's one or two contiguous runs.
    best_squared = kdSquaredDistance(demo.position[last], query);
    const std::int32_t end = last + span;  // beyond count - 1 on a closed loop: wraps
    const std::int32_t first_end = end < demo.count ? end : demo.count - 1;
    for (std::int32_t j = last + 1; j <= first_end; ++j) {
      const double squared = kdSquaredDistance(demo.position[j], query);
      if (squared < best_squared) {
        best_squared = squared;
        best = j;
      }
    }
    for (std::int32_t j = 0; j <= end - demo.count; ++j) {
      const double squared = kdSquaredDistance(demo.position[j], query);
      if (squared < best_squared) {
        best_squared = squared;
        best = j;
      }
    }
    // The robot outran the window: eq (4) decides.
    if (span == p.window && best == windowSample(demo, last, span)) return -1;
  }
  // The robot left the path: eq (4) decides.
  if (!(std::sqrt(best_squared) * scale <= p.window_distance)) return -1;
  return best;
}

double approachSpeedLimit(const MotionParams& p, const Demonstration& demo, const Placement& placement,
                          std::int32_t i, const Vec3& x) {
  auto squared_force = [&demo](std::int32_t j) {  // compared squared: no root per sample
    const double* f = demo.wrench[j];
    return f[0] * f[0] + f[1] * f[1] + f[2] * f[2];
  };
  const double force = std::sqrt(squared_force(i));
  if (!(force > p.contact_force)) return p.v_th;  // the first touch is the demonstration's own
  const double rise_at = (force + p.impact_rise) * (force + p.impact_rise);
  const std::int32_t span = windowSpan(demo, i, p.window);
  for (std::int32_t k = 1; k <= span; ++k) {
    const std::int32_t j = windowSample(demo, i, k);
    if (squared_force(j) > rise_at) {
      const double* xd = demo.position[j];
      const double d = (placement.toWorld(Vec3(xd[0], xd[1], xd[2])) - x).norm();
      return std::min(p.v_th, p.impact_speed + p.impact_braking * d);
    }
  }
  return p.v_th;
}

std::uint32_t evaluateMotion(const MotionParams& p, const Demonstration& demo, const Placement& placement,
                             const Pose& pose, double alpha_h, const Obstacle* obstacles, int obstacle_count,
                             MotionOutput& out) {
  std::uint32_t status = 0;
  const Vec3& x = pose.position;
  if (!(alpha_h >= 0.0 && alpha_h <= 1.0)) {
    status |= kStatusInputOutOfRange;
    alpha_h = alpha_h < 0.0 ? 0.0 : 1.0;  // NaN: 1
  }

  // eq (4), searched in the demonstration's frame: in the window ahead of the last nearest
  // sample while the robot follows the path with the authority, else over all samples.
  const Vec3 query = placement.toDemo(x);
  const double q[3] = {query.x(), query.y(), query.z()};
  const bool last_valid = out.i_min >= 0 && out.i_min < demo.count;
  std::int32_t i = -1;
  out.nearest_exact = true;
  out.windowed = false;
  if (allFinite(query)) {  // a NaN query would keep the warm start's index and look valid
    // The window is tried where it can hold the robot: its last sample came from the window,
    // or lies within twice window_distance of the robot (joining the path from afar, eq 4
    // alone decides and the window's scan is not paid).
    const bool near_path = out.windowed || (last_valid && (out.x_nearest - x).squaredNorm() <=
                                                              4.0 * p.window_distance * p.window_distance);
    if (alpha_h <= p.window_authority && near_path)
      i = windowedNearest(p, demo, out.i_min, q, placement.scale);
    out.windowed = i >= 0;
    if (i < 0) {
      KdStart start;
      if (last_valid) start = KdStart{out.i_min, demo.position[out.i_min]};
      const KdNearest nearest = kdNearest(demo.tree, q, start, p.search_leaf_budget, p.search_node_budget);
      i = nearest.index;
      out.nearest_exact = nearest.exact;
    }
  }
  out.i_min = i;
  if (i < 0 || i >= demo.count) {  // nothing to follow: at rest
    out = MotionOutput{};          // i_min = -1
    out.x_nearest = x;
    out.orientation_nearest = pose.orientation;
    return status | kStatusNumericalFault;
  }

  const double* pd = demo.position[i];
  const double* od = demo.orientation[i];
  out.x_nearest = placement.toWorld(Vec3(pd[0], pd[1], pd[2]));  // eq (3)
  out.orientation_nearest = Quat(od[0], od[1], od[2], od[3]);

  // eq (5): attraction to the nearest point and its orientation.
  out.v_fb = p.lambda_linear.cwiseProduct(out.x_nearest - x);
  const Vec3 orientation_error = logMap(out.orientation_nearest * pose.orientation.conjugate());
  out.omega_fb = p.lambda_angular.cwiseProduct(orientation_error);

  // eq (6): recorded velocities, scaled and rotated like the positions.
  const std::int32_t f = feedForwardIndex(demo, i);
  const double* vd = demo.velocity[f];
  const double* wd = demo.angular_velocity[f];
  out.v_ff = placement.velocityToWorld(Vec3(vd[0], vd[1], vd[2]));
  out.omega_ff = Vec3(wd[0], wd[1], wd[2]);

  // eqs (7)-(12), summed over the detected obstacles.
  out.v_obs.setZero();
  for (int k = 0; k < obstacle_count; ++k) {
    const Obstacle& o = obstacles[k];
    if (!o.active) continue;
    if (!allFinite(o.center) || !(o.radius >= 0.0 && o.radius <= 1e300)) {
      status |= kStatusInputOutOfRange;
      continue;
    }
    out.v_obs += obstacleVelocity(p, o, x, out.v_ff);
  }

  // eqs (13)-(14) and the angular reference.
  const double authority = (1.0 - alpha_h) * (1.0 - alpha_h);
  out.speed_limit = out.windowed ? approachSpeedLimit(p, demo, placement, i, x) : p.v_th;
  out.xdot_ref = limitNorm(authority * (out.v_fb + out.v_ff + out.v_obs), out.speed_limit);
  out.omega_ref = limitNorm(authority * (out.omega_fb + out.omega_ff), p.omega_th);

  // eqs (15)-(16): the wrench only near the demonstrated pose; an open gate closes only
  // beyond w_th + w_th_margin (hysteresis: no chatter of the force reference at the edge).
  const double pose_error = (out.x_nearest - x).norm() + orientation_error.norm();
  out.gate_open = pose_error <= (out.gate_open ? p.w_th + p.w_th_margin : p.w_th);
  out.beta = out.gate_open ? authority : 0.0;
  const double* wr = demo.wrench[i];
  for (int k = 0; k < 6; ++k) out.w_ref[k] = out.beta * wr[k];
  if (p.rotate_wrench) {
    out.w_ref.head<3>() = placement.rotation * out.w_ref.head<3>().eval();
    out.w_ref.tail<3>() = placement.rotation * out.w_ref.tail<3>().eval();
  }
  return status;
}

}  // namespace tandem
