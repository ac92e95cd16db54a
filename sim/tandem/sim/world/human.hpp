// A human acting on a point of the arm (any link; the flange side of the wrist sensor
// unless on_tool), between `start` and `end`, faded in and out over `ramp` seconds:
//   push: a scripted force (world frame), f(t) = s(t) force;
//   drag: a hand modelled as an impedance that guides the point along a target path,
//         f = s(t) (K (target(t) - p) - D (v - target_dot(t))); the target moves from the
//         grasp point (the point's position at `start`) through `path` (offsets from the
//         grasp point, or world positions if `absolute`), minimum-jerk on each segment,
//         over the first `travel` fraction of the action, and holds at the last point until
//         the hand lets go; or, `smooth`, one minimum-jerk timing over the path's length,
//         so that the hand passes its waypoints without stopping at them (as a
//         demonstrator does: a pause in a demonstration is a pause in its reproduction).
#pragma once

#include <algorithm>
#include <vector>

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
  std::vector<Vec3> path;                     // drag: where the hand takes the point (m)
  bool absolute = false;                      // path in world positions, not offsets
  double stiffness = 300.0, damping = 40.0;   // drag (N/m, N s/m)
  double travel = 0.7;                        // drag: fraction of the action spent moving
  bool smooth = false;                        // drag: no stop at the waypoints

  // The grasp point once grasped (set by the simulation at `start`).
  bool grasped = false;
  Vec3 grasp = Vec3::Zero();

  // The hand's target and its velocity at t (minimum jerk on each segment of the path).
  void target(double t, Vec3& x, Vec3& x_dot) const {
    x = grasp;
    x_dot.setZero();
    if (path.empty()) return;
    const int segments = static_cast<int>(path.size());
    const auto point = [this](int i) {
      return i == 0 ? grasp : (absolute ? path[i - 1] : grasp + path[i - 1]);
    };
    if (smooth) {
      double length = 0.0;
      for (int i = 0; i < segments; ++i) length += (point(i + 1) - point(i)).norm();
      const double duration = std::max(travel * (end - start), 1e-9);
      const double r = std::clamp((t - start) / duration, 0.0, 1.0);
      const double u = r * r * r * (10.0 - 15.0 * r + 6.0 * r * r);
      const double u_dot = (r <= 0.0 || r >= 1.0) ? 0.0 : 30.0 * r * r * (1.0 - r) * (1.0 - r) / duration;
      double s = u * length;  // arc length along the path
      for (int i = 0; i < segments; ++i) {
        const Vec3 a = point(i), b = point(i + 1);
        const double l = (b - a).norm();
        if (s <= l || i == segments - 1) {
          const Vec3 direction = l > 0.0 ? Vec3((b - a) / l) : Vec3::Zero();
          x = a + std::min(s, l) * direction;
          x_dot = u_dot * length * direction;
          return;
        }
        s -= l;
      }
      return;
    }
    const double span = std::max(travel * (end - start), 1e-9) / segments;
    const double r_all = std::clamp((t - start) / span, 0.0, static_cast<double>(segments));
    const int k = std::min(static_cast<int>(r_all), segments - 1);
    const double r = r_all - k;
    const Vec3 a = point(k), b = point(k + 1);
    const double u = r * r * r * (10.0 - 15.0 * r + 6.0 * r * r);
    const double u_dot = (r <= 0.0 || r >= 1.0) ? 0.0 : 30.0 * r * r * (1.0 - r) * (1.0 - r) / span;
    x = a + u * (b - a);
    x_dot = u_dot * (b - a);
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
    Vec3 x, x_dot;
    target(t, x, x_dot);
    return s * (stiffness * (x - p) - damping * (v - x_dot));
  }
};

}  // namespace tandem::sim
