#include "tandem/lasa/streamlines.hpp"

#include <sstream>

namespace tandem::lasa {

std::vector<Streamline> streamlines(const Field& f, const Vec2& low, const Vec2& high, int seeds) {
  const double diagonal = (high - low).norm();
  const double step = diagonal / 400.0;
  const int steps = 100;  // a quarter of the diagonal
  std::vector<Streamline> lines;
  for (int i = 0; i < seeds; ++i) {
    for (int j = 0; j < seeds; ++j) {
      const Vec2 u((i + 0.5) / seeds, (j + 0.5) / seeds);
      Streamline line;
      Vec2 x = low + u.cwiseProduct(high - low);
      line.points.push_back(x);
      for (int k = 0; k < steps; ++k) {
        const Vec2 v = f(x);
        if (!(v.norm() > 1e-9)) break;
        x += step * v.normalized();
        if ((x.array() < low.array()).any() || (x.array() > high.array()).any()) break;
        line.points.push_back(x);
      }
      if (line.points.size() < 3) continue;
      const std::size_t mid = line.points.size() / 2;
      line.arrow_at = line.points[mid];
      line.arrow_direction = (line.points[mid + 1] - line.points[mid - 1]).normalized();
      lines.push_back(std::move(line));
    }
  }
  return lines;
}

std::string curvesText(const std::vector<std::vector<Vec2>>& curves) {
  std::ostringstream s;
  for (const auto& c : curves) {
    for (const Vec2& p : c) s << p.x() << ' ' << p.y() << '\n';
    s << "\n\n";
  }
  return s.str();
}

std::string arrowsText(const std::vector<Streamline>& lines, double length) {
  std::ostringstream s;
  for (const Streamline& l : lines) {
    const Vec2 tail = l.arrow_at - 0.5 * length * l.arrow_direction;
    s << tail.x() << ' ' << tail.y() << ' ' << length * l.arrow_direction.x() << ' '
      << length * l.arrow_direction.y() << '\n';
  }
  return s.str();
}

}  // namespace tandem::lasa
