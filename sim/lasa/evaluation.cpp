#include "tandem/lasa/evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tandem::lasa {

double publishedRmse(const Field& f, const std::vector<Vec2>& x, const std::vector<Vec2>& v) {
  double sum = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) sum += std::sqrt((f(x[i]) - v[i]).squaredNorm() / 2.0);
  return sum / static_cast<double>(x.size());
}

double rmsVelocityError(const Field& f, const std::vector<Vec2>& x, const std::vector<Vec2>& v) {
  double sum = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) sum += (f(x[i]) - v[i]).squaredNorm();
  return std::sqrt(sum / static_cast<double>(x.size()));
}

double meanEdot(const Field& f, const std::vector<Vec2>& x, const std::vector<Vec2>& v) {
  double sum = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Vec2 fi = f(x[i]);
    const double norms = fi.norm() * v[i].norm();
    if (!(norms > 0.0)) continue;
    sum += std::abs(1.0 - fi.dot(v[i]) / norms);
    ++count;
  }
  return count ? sum / count : 0.0;
}

std::vector<Vec2> reproduce(const Field& f, const Vec2& start, const Vec2& target) {
  std::vector<Vec2> path{start};
  Vec2 x = start;
  for (int i = 0; i < kMaxSteps && (x - target).norm() > kArrivalRadius; ++i) {
    x += kEulerStep * f(x);
    if (!x.allFinite()) break;
    path.push_back(x);
  }
  return path;
}

std::vector<std::vector<Vec2>> simulateTogether(const Field& f, const std::vector<Vec2>& starts) {
  std::vector<std::vector<Vec2>> paths;
  for (const Vec2& s : starts) paths.push_back({s});
  int slow_steps = 0;  // consecutive steps on which every component of every velocity was slow
  while (!starts.empty() && static_cast<int>(paths.front().size()) < kMaxStates) {
    bool slow = true, finite = true;
    std::vector<Vec2> next;
    for (const std::vector<Vec2>& p : paths) {
      const Vec2 v = f(p.back());
      slow = slow && v.cwiseAbs().maxCoeff() < kStopSpeed;
      next.push_back(p.back() + kEulerStep * v);
      finite = finite && next.back().allFinite();
    }
    slow_steps = slow ? slow_steps + 1 : 0;
    // The states whose velocities were slow are kept; the step they lead to is not taken.
    if (slow_steps >= kStopSteps || !finite) break;
    for (std::size_t k = 0; k < paths.size(); ++k) paths[k].push_back(next[k]);
  }
  return paths;
}

double dtwDistance(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> previous(b.size() + 1, inf), current(b.size() + 1, inf);
  previous[0] = 0.0;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = inf;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const double d = (a[i - 1] - b[j - 1]).norm();
      current[j] = d + std::min({previous[j], current[j - 1], previous[j - 1]});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

namespace {

// Twice the signed area of a polygon (shoelace).
double shoelace(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const Vec2 p[4] = {a, b, c, d};
  double s = 0.0;
  for (int i = 0; i < 4; ++i) s += p[i].x() * p[(i + 1) % 4].y() - p[(i + 1) % 4].x() * p[i].y();
  return s;
}

}  // namespace

double sweptErrorArea(const Trajectory& demo, int first, const std::vector<Vec2>& reproduction) {
  const std::size_t i0 = static_cast<std::size_t>(first);
  const double t0 = demo.t[i0];
  // The reproduction at the demonstration's times (linear interpolation between states).
  std::vector<Vec2> r;
  for (std::size_t i = i0; i < demo.x.size(); ++i) {
    const double s = (demo.t[i] - t0) / kEulerStep;
    const std::size_t k = static_cast<std::size_t>(s);
    if (k + 1 >= reproduction.size()) {
      r.push_back(reproduction.back());
    } else {
      r.push_back(reproduction[k] + (s - static_cast<double>(k)) * (reproduction[k + 1] - reproduction[k]));
    }
  }
  double area = 0.0;
  for (std::size_t k = 0; k + 1 < r.size(); ++k) {
    area += 0.5 * std::abs(shoelace(demo.x[i0 + k], demo.x[i0 + k + 1], r[k + 1], r[k]));
  }
  return area;
}

bool converges(const Field& f, const Vec2& start, const Vec2& target) {
  return (reproduce(f, start, target).back() - target).norm() <= kArrivalRadius;
}

void boundingBox(const ShapeSplit& split, double margin, Vec2& low, Vec2& high) {
  low = Vec2::Constant(std::numeric_limits<double>::infinity());
  high = -low;
  for (const auto* set : {&split.train, &split.test}) {
    for (const Trajectory& tr : *set) {
      for (const Vec2& x : tr.x) {
        low = low.cwiseMin(x);
        high = high.cwiseMax(x);
      }
    }
  }
  const Vec2 grow = margin * (high - low);
  low -= grow;
  high += grow;
}

TestScores score(const Field& f, const ShapeSplit& split, int grid_n) {
  TestScores s;
  s.rmse = publishedRmse(f, split.published_test_x, split.published_test_v);
  s.rms_error = rmsVelocityError(f, split.published_test_x, split.published_test_v);
  s.edot = meanEdot(f, split.published_test_x, split.published_test_v);
  std::vector<Vec2> starts;
  for (const Trajectory& demo : split.published_test) starts.push_back(demo.x[kReproductionStart]);
  const std::vector<std::vector<Vec2>> together = simulateTogether(f, starts);
  for (std::size_t k = 0; k < together.size(); ++k) {
    s.dtwd += dtwDistance(together[k], split.published_test[k].x) / static_cast<double>(together.size());
  }
  for (const Trajectory& demo : split.test) {
    const std::vector<Vec2> reference(demo.x.begin() + kReproductionStart, demo.x.end());
    const std::vector<Vec2> path = reproduce(f, reference.front(), split.target);
    s.dtwd_from_20th += dtwDistance(reference, path) / static_cast<double>(split.test.size());
    s.swept_area += sweptErrorArea(demo, kReproductionStart, path) / static_cast<double>(split.test.size());
    if ((path.back() - split.target).norm() <= kArrivalRadius) ++s.converged_tests;
  }
  Vec2 low, high;
  boundingBox(split, 0.25, low, high);
  int converged = 0;
  for (int i = 0; i < grid_n; ++i) {
    for (int j = 0; j < grid_n; ++j) {
      const Vec2 u((i + 0.5) / grid_n, (j + 0.5) / grid_n);
      if (converges(f, low + u.cwiseProduct(high - low), split.target)) ++converged;
    }
  }
  s.grid_starts = grid_n * grid_n;
  s.grid_converged = s.grid_starts ? static_cast<double>(converged) / s.grid_starts : 0.0;
  return s;
}

}  // namespace tandem::lasa
