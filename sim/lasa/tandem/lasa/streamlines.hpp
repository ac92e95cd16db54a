// Streamlines of a 2-D field for the Fig. 4 panels: curves traced from a grid of seeds
// along the field's direction (fixed arc-length steps), each with an arrow at its middle.
#pragma once

#include <string>
#include <vector>

#include "tandem/lasa/evaluation.hpp"

namespace tandem::lasa {

struct Streamline {
  std::vector<Vec2> points;
  Vec2 arrow_at = Vec2::Zero(), arrow_direction = Vec2::Zero();  // unit direction
};

// Seeds on a seeds x seeds grid over [low, high]; each line runs forward up to 1/4 of the
// box's diagonal and stops at the box's edge or where the field vanishes.
std::vector<Streamline> streamlines(const Field& f, const Vec2& low, const Vec2& high, int seeds);

// gnuplot data: curves separated by blank lines ("x y"), and arrows ("x y dx dy").
std::string curvesText(const std::vector<std::vector<Vec2>>& curves);
std::string arrowsText(const std::vector<Streamline>& lines, double length);

}  // namespace tandem::lasa
