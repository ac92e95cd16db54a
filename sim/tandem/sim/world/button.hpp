// An emergency-stop button with a snap-through force profile, pressed from above along -z
// by the tool (the flange point). Force on the tool (+z) against the travel d below the top:
//   d < d_peak:           f_peak d / d_peak                 (its spring, rising to about 15 N)
//   d_peak <= d < d_snap: falls linearly to f_snap           (it gives way)
//   d_snap <= d < d_stop: f_snap                             (travel to the latch)
//   d >= d_stop:          f_snap + k_stop (d - d_stop)       (the hard stop)
// plus c d_dot while pressed (viscous, both directions in the button, a stiffer one in the
// hard stop). Zero outside the button's radius or above its top.
#pragma once

#include <algorithm>

#include "tandem/types.hpp"

namespace tandem::sim {

struct Button {
  Vec3 top = Vec3(0.6, 0.2, 0.115);      // centre of the top surface (m)
  double radius = 0.03;                  // m
  double f_peak = 15.0, d_peak = 0.012;  // N, m
  double f_snap = 5.0, d_snap = 0.013;   // N, m
  double d_stop = 0.015;                 // m
  double k_stop = 5e4, c_stop = 200.0;   // N/m, N s/m
  double damping = 5.0;                  // N s/m

  double travel(const Vec3& p) const {
    if ((p - top).head<2>().norm() > radius) return 0.0;
    return std::max(0.0, top.z() - p.z());
  }

  // The force on the tool at p moving with v (world frame, N).
  Vec3 force(const Vec3& p, const Vec3& v) const {
    const double d = travel(p);
    if (d <= 0.0) return Vec3::Zero();
    double f;
    if (d < d_peak) {
      f = f_peak * d / d_peak;
    } else if (d < d_snap) {
      f = f_peak + (f_snap - f_peak) * (d - d_peak) / (d_snap - d_peak);
    } else {
      f = f_snap;
    }
    double c = damping;
    if (d >= d_stop) {
      f += k_stop * (d - d_stop);
      c = c_stop;
    }
    return Vec3(0.0, 0.0, std::max(0.0, f - c * v.z()));
  }
};

}  // namespace tandem::sim
