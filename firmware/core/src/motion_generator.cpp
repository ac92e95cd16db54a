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

std::uint32_t evaluateMotion(const MotionParams& p, const Demonstration& demo, const Placement& placement,
                             const Pose& pose, double alpha_h, const Obstacle* obstacles, int obstacle_count,
                             MotionOutput& out) {
  std::uint32_t status = 0;
  const Vec3& x = pose.position;
  if (!(alpha_h >= 0.0 && alpha_h <= 1.0)) {
    status |= kStatusInputOutOfRange;
    alpha_h = alpha_h < 0.0 ? 0.0 : 1.0;  // NaN: 1
  }

  // eq (4), searched in the demonstration's frame.
  const Vec3 query = placement.toDemo(x);
  const double q[3] = {query.x(), query.y(), query.z()};
  KdStart start;
  if (out.i_min >= 0 && out.i_min < demo.count) start = KdStart{out.i_min, demo.position[out.i_min]};
  const KdNearest nearest = kdNearest(demo.tree, q, start, p.search_leaf_budget);
  const std::int32_t i = nearest.index;
  out.i_min = i;
  out.nearest_exact = nearest.exact;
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
    if (!o.center.allFinite() || !(o.radius >= 0.0 && o.radius <= 1e300)) {
      status |= kStatusInputOutOfRange;
      continue;
    }
    out.v_obs += obstacleVelocity(p, o, x, out.v_ff);
  }

  // eqs (13)-(14) and the angular reference.
  const double authority = (1.0 - alpha_h) * (1.0 - alpha_h);
  out.xdot_ref = limitNorm(authority * (out.v_fb + out.v_ff + out.v_obs), p.v_th);
  out.omega_ref = limitNorm(authority * (out.omega_fb + out.omega_ff), p.omega_th);

  // eqs (15)-(16): the wrench only near the demonstrated pose.
  const double pose_error = (out.x_nearest - x).norm() + orientation_error.norm();
  out.beta = pose_error <= p.w_th ? authority : 0.0;
  const double* wr = demo.wrench[i];
  for (int k = 0; k < 6; ++k) out.w_ref[k] = out.beta * wr[k];
  if (p.rotate_wrench) {
    out.w_ref.head<3>() = placement.rotation * out.w_ref.head<3>().eval();
    out.w_ref.tail<3>() = placement.rotation * out.w_ref.tail<3>().eval();
  }
  return status;
}

}  // namespace tandem
