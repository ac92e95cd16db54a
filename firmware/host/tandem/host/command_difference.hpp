// How far two commands are apart: the largest absolute difference of their numbers
// (torques, alpha_h, tank energy, reference position and wrench); infinity when their
// status flags or nearest samples differ.
#pragma once

#include <algorithm>
#include <cmath>

#include "tandem/controller.hpp"

namespace tandem::host {

template <int N>
double commandDifference(const Command<N>& a, const Command<N>& b) {
  if (a.status != b.status || a.i_min != b.i_min) return INFINITY;
  return std::max({(a.tau - b.tau).cwiseAbs().maxCoeff(), std::abs(a.alpha_h - b.alpha_h),
                   std::abs(a.tank_energy - b.tank_energy), (a.x_ref - b.x_ref).cwiseAbs().maxCoeff(),
                   (a.w_ref - b.w_ref).cwiseAbs().maxCoeff()});
}

}  // namespace tandem::host
