// A horizontal table top at height z = height: a penetration spring-damper for the normal
// force (never pulling) and regularized Coulomb friction for the tangential one,
//   f_n = max(0, k d - c d_dot),   f_t = -mu f_n v_t / sqrt(|v_t|^2 + v_eps^2).
#pragma once

#include <algorithm>
#include <cmath>

#include "tandem/types.hpp"

namespace tandem::sim {

struct Table {
  double height = 0.15;    // m
  double stiffness = 2e4;  // N/m
  double damping = 200.0;  // N s/m
  double mu = 0.3;         // friction coefficient
  double v_eps = 0.005;    // m/s, friction regularization
  Vec3 force(const Vec3& p, const Vec3& v) const {
    const double d = height - p.z();
    if (d <= 0.0) return Vec3::Zero();
    const double f_n = std::max(0.0, stiffness * d - damping * v.z());
    const Vec3 v_t(v.x(), v.y(), 0.0);
    const Vec3 f_t = -mu * f_n * v_t / std::sqrt(v_t.squaredNorm() + v_eps * v_eps);
    return Vec3(f_t.x(), f_t.y(), f_n);
  }
};

}  // namespace tandem::sim
