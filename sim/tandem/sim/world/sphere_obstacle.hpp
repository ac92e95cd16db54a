// A sphere obstacle that moves with a constant velocity and becomes "detected" (reported to
// the controller) at a given time; the perception the paper used (ArUco markers) reports
// its centre every tick from then on. It has no contact: the metrics measure clearance.
#pragma once

#include "tandem/obstacle.hpp"

namespace tandem::sim {

struct SphereObstacle {
  Vec3 center = Vec3::Zero();    // at t = 0 (m)
  Vec3 velocity = Vec3::Zero();  // m/s
  double radius = 0.03;          // m
  double detected_at = 0.0;      // s

  Vec3 centerAt(double t) const { return center + t * velocity; }
  Obstacle sensed(double t) const { return Obstacle{centerAt(t), radius, t >= detected_at}; }
};

}  // namespace tandem::sim
