// The benchmark's metrics on one learned field (see NOTES.md of the dataset for the
// protocol they follow):
//   velocity RMSE  sqrt(mean_i |xdot_i - f(x_i)|^2) over the test samples;
//   edot           mean_i |1 - cos angle(f(x_i), xdot_i)| (samples where either velocity
//                  is zero, the demonstrations' last ones, are left out);
//   DTWD           dynamic-time-warping distance (sum of Euclidean distances along the best
//                  warping path) between a test demonstration from its 20th kept sample and
//                  the reproduction simulated from there (forward Euler, dt 0.01 s, at most
//                  3000 steps, ending within kArrivalRadius of the target);
//   swept area     sum over the demonstration's kept samples of the area of the
//                  quadrilateral (d_i, d_i+1, r_i+1, r_i), r the reproduction at the
//                  demonstration's times (Khansari-Zadeh and Billard's swept error area);
//   convergence    the reproduction ends within kArrivalRadius of the target in 3000 steps.
#pragma once

#include <functional>
#include <vector>

#include "mixture_ds.hpp"
#include "shape_split.hpp"

namespace tandem::lasa {

using Field = std::function<Vec2(const Vec2&)>;

constexpr double kEulerStep = 0.01;  // s
constexpr int kMaxSteps = 3000;
constexpr double kArrivalRadius = 1.0;  // dataset units (mm): 1 % of the workspace

double velocityRmse(const Field& f, const std::vector<Vec2>& x, const std::vector<Vec2>& v);
double meanEdot(const Field& f, const std::vector<Vec2>& x, const std::vector<Vec2>& v);

// Forward Euler from `start`: the states, `start` first; stops on arrival or after kMaxSteps.
std::vector<Vec2> reproduce(const Field& f, const Vec2& start, const Vec2& target);

// Sum of Euclidean distances along the best warping path between two paths.
double dtwDistance(const std::vector<Vec2>& a, const std::vector<Vec2>& b);

// The swept error area between `demo` (from sample `first`) and `reproduction`, the states
// every kEulerStep from demo.x[first] that reproduce() returns (held at its last state once
// it has arrived), taken at the demonstration's times.
double sweptErrorArea(const Trajectory& demo, int first, const std::vector<Vec2>& reproduction);

bool converges(const Field& f, const Vec2& start, const Vec2& target);

struct TestScores {
  double rmse = 0.0, edot = 0.0;
  double dtwd = 0.0, swept_area = 0.0;  // means over the test demonstrations
  int converged_tests = 0;              // of the test demonstrations
  double grid_converged = 0.0;          // fraction of the grid's starts
  int grid_starts = 0;
};

// Every metric on the split's test demonstrations, and convergence from an n x n grid of
// starts over the demonstrations' bounding box grown by a quarter on each side.
TestScores score(const Field& f, const ShapeSplit& split, int grid_n);

// The bounding box of all demonstrations, grown by `margin` of its size on each side.
void boundingBox(const ShapeSplit& split, double margin, Vec2& low, Vec2& high);

}  // namespace tandem::lasa
