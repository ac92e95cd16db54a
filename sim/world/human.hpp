// A human acting on a point of the arm (any link; the flange side of the wrist sensor
// unless on_tool), between `start` and `end`, faded in and out over `ramp` seconds:
//   push: a scripted force (world frame), f(t) = s(t) force;
//   drag: a hand modelled as an impedance that guides the point along a target path,
//         f = s(t) (K (target(t) - p) - D (v - target_dot(t))); the target moves from the
//         grasp point (the point's position at `start`) by `offset`, minimum-jerk over the
//         first `travel` fraction of the action, and holds there until the hand lets go.
#pragma once

#include <algorithm>

#include "tandem/types.hpp"

namespace tandem::sim {

struct HumanAction {
  enum class Kind { kPush, kDrag };
  Kind kind = Kind::kPush;
  int link = 6;                               // 0-based link index (6: the link the flange is on)
  Vec3 station = Vec3::Zero();                // in that link's frame (m)
  bool on_tool = false;                       // beyond the wrist sensor (it measures the load)
  double start = 0.0, end = 0.0, ramp = 0.1;  // s
  Vec3 force = Vec3::Zero();                  // push (N)
  Vec3 offset = Vec3::Zero();                 // drag: target - grasp point (m)
  double stiffness = 300.0, damping = 40.0;   // drag (N/m, N s/m)
  double travel = 0.7;                        // drag: fraction of the action spent moving

  // The grasp point once grasped (set by the simulation at `start`).
  bool grasped = false;
  Vec3 grasp = Vec3::Zero();

  // Minimum-jerk progress along the drag (0 to 1) and its rate (1/s).
  void progress(double t, double& u, double& u_dot) const {
    const double span = std::max(travel * (end - start), 1e-9);
    const double r = std::clamp((t - start) / span, 0.0, 1.0);
    u = r * r * r * (10.0 - 15.0 * r + 6.0 * r * r);
    u_dot = (r <= 0.0 || r >= 1.0) ? 0.0 : 30.0 * r * r * (1.0 - r) * (1.0 - r) / span;
  }

  double fade(double t) const {
    if (t < start || t > end) return 0.0;
    const double r = std::max(ramp, 1e-9);
    return std::min({1.0, (t - start) / r, (end - t) / r});
  }
  bool active(double t) const { return t >= start && t <= end; }

  Vec3 load(double t, const Vec3& p, const Vec3& v) const {
    const double s = fade(t);
    if (s == 0.0) return Vec3::Zero();
    if (kind == Kind::kPush) return s * force;
    if (!grasped) return Vec3::Zero();
    double u = 0.0, u_dot = 0.0;
    progress(t, u, u_dot);
    return s * (stiffness * (grasp + u * offset - p) - damping * (v - u_dot * offset));
  }
};

}  // namespace tandem::sim
