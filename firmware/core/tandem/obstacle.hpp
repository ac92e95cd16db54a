// A sphere obstacle (its bounding sphere, eqs 7-12); centres may move every tick.
#pragma once

#include "tandem/types.hpp"

namespace tandem {

struct Obstacle {
  Vec3 center = Vec3::Zero();  // x_obs (m)
  double radius = 0.0;         // r (m), >= 0
  bool active = false;         // detected
};

}  // namespace tandem
