// The benchmark's metrics on one learned field. Those that sit beside a published figure
// are computed as the published figures are (the LPV-DS authors' evaluation code, as
// ../shared/data/lasa/NOTES.md describes it), on the published test samples (every 2nd
// sample of demonstrations 5-7 from the first, ShapeSplit::published_test):
//   RMSE           mean_i |xdot_i - f(x_i)| / sqrt(2): per sample the root of the mean over
//                  the two coordinates of the squared error, then the mean over samples;
//   edot           mean_i |1 - cos angle(f(x_i), xdot_i)| (a sample where either velocity
//                  is zero has no direction and is left out);
//   DTWD           dynamic-time-warping distance (sum of Euclidean distances along the best
//                  warping path) between each whole test demonstration and the reproduction
//                  from its 20th kept sample, the three starts simulated together (forward
//                  Euler, dt 0.01 s) until every velocity component of every start has been
//                  below 0.1 for 4 steps, or 2999 states (simulateTogether).
// Beside them, the benchmark's own:
//   RMS error      sqrt(mean_i |xdot_i - f(x_i)|^2), about 1.7 x the published RMSE here;
//   DTWD from the 20th sample  the test demonstration from its 20th kept sample against
//                  the reproduction from there, stopping within kArrivalRadius of the target
//                  or after 3000 steps (reproduce);
//   swept area     sum over the demonstration's kept samples of the area of the
//                  quadrilateral (d_i, d_i+1, r_i+1, r_i), r the reproduction at the
//                  demonstration's times (Khansari-Zadeh and Billard's swept error area);
//   convergence    the reproduction ends within kArrivalRadius of the target in 3000 steps.
#pragma once

#include <functional>
#include <vector>

#include "tandem/lasa/mixture_ds.hpp"
#include "tandem/lasa/shape_split.hpp"

namespace tandem::lasa {

using Field = std::function<Vec2(const Vec2&)>;

constexpr double kEulerStep = 0.01;  // s
constexpr int kMaxSteps = 3000;
constexpr double kArrivalRadius = 1.0;  // dataset units (mm): 1 % of the workspace
// The published reproductions' stop: every velocity component below kStopSpeed (mm/s) on
// the last kStopSteps steps, or kMaxStates states.
constexpr double kStopSpeed = 0.1;
constexpr int kStopSteps = 4;
constexpr int kMaxStates = 2999;

double publishedRmse(const Field& f, const std::vector<Vec2>& x, const std::vector<Vec2>& v);
double rmsVelocityError(const Field& f, const std::vector<Vec2>& x, const std::vector<Vec2>& v);
double meanEdot(const Field& f, const std::vector<Vec2>& x, const std::vector<Vec2>& v);

// Forward Euler at kEulerStep from every start together: the states of each start, its
// start first, until the published stop holds for all of them (a non-finite state stops it
// too).
std::vector<std::vector<Vec2>> simulateTogether(const Field& f, const std::vector<Vec2>& starts);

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
  double rmse = 0.0, edot = 0.0, dtwd = 0.0;     // as published
  double rms_error = 0.0, dtwd_from_20th = 0.0;  // the benchmark's own
  double swept_area = 0.0;                       // DTWDs and area: means over the test demonstrations
  int converged_tests = 0;                       // of the test demonstrations
  double grid_converged = 0.0;                   // fraction of the grid's starts
  int grid_starts = 0;

  // The scores by name, as members (the results' columns, their sums and means: report.hpp).
  template <class Visitor>
  static void members(Visitor&& member) {
    member("rmse", &TestScores::rmse);
    member("edot", &TestScores::edot);
    member("dtwd", &TestScores::dtwd);
    member("rms_error", &TestScores::rms_error);
    member("dtwd_from_20th", &TestScores::dtwd_from_20th);
    member("swept_area", &TestScores::swept_area);
    member("converged_tests", &TestScores::converged_tests);
    member("grid_converged", &TestScores::grid_converged);
    member("grid_starts", &TestScores::grid_starts);
  }
};

// Every metric on the split's test demonstrations, and convergence from an n x n grid of
// starts over the demonstrations' bounding box grown by a quarter on each side.
TestScores score(const Field& f, const ShapeSplit& split, int grid_n);

// The bounding box of all demonstrations, grown by `margin` of its size on each side.
void boundingBox(const ShapeSplit& split, double margin, Vec2& low, Vec2& high);

}  // namespace tandem::lasa
