// Training samples in the learners' normalized units: x^ = (x - x*) / s_x, v^ = v / s_v with
// s_x, s_v the root-mean-square position (about the target) and speed, so that one margin
// and one optimizer step size fit every shape.
#pragma once

#include <cmath>
#include <stdexcept>
#include <vector>

#include "tandem/lasa/mixture_ds.hpp"

namespace tandem::lasa {

struct ScaledData {
  std::vector<Vec2> x, v;
  double position_scale = 1.0, velocity_scale = 1.0;

  ScaledData(const std::vector<Vec2>& positions, const std::vector<Vec2>& velocities, const Vec2& target) {
    if (positions.size() != velocities.size() || positions.empty()) {
      throw std::invalid_argument(
          "training data: positions and velocities must be non-empty and of one length");
    }
    double sx = 0.0, sv = 0.0;
    for (std::size_t i = 0; i < positions.size(); ++i) {
      sx += (positions[i] - target).squaredNorm();
      sv += velocities[i].squaredNorm();
    }
    position_scale = std::sqrt(sx / positions.size());
    velocity_scale = std::sqrt(sv / positions.size());
    if (!(position_scale > 0.0) || !(velocity_scale > 0.0))
      throw std::invalid_argument("training data: degenerate");
    for (std::size_t i = 0; i < positions.size(); ++i) {
      x.push_back((positions[i] - target) / position_scale);
      v.push_back(velocities[i] / velocity_scale);
    }
  }

  // A mixture learned in normalized units, in the data's units.
  MixtureDs toDataUnits(const MixtureDs& scaled, const Vec2& target) const {
    MixtureDs ds = scaled;
    ds.target = target;
    for (int k = 0; k < ds.components(); ++k) {
      ds.means[k] = target + position_scale * scaled.means[k];
      ds.covariances[k] = position_scale * position_scale * scaled.covariances[k];
      ds.a[k] = scaled.a[k] * (velocity_scale / position_scale);
    }
    return ds;
  }
};

// Mean squared velocity error of a mixture over samples (in their units).
inline double meanSquaredError(const MixtureDs& ds, const std::vector<Vec2>& x, const std::vector<Vec2>& v) {
  double sum = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) sum += (ds.velocity(x[i]) - v[i]).squaredNorm();
  return sum / static_cast<double>(x.size());
}

}  // namespace tandem::lasa
