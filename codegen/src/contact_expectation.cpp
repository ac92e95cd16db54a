#include "tandem/codegen/contact_expectation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "tandem/codegen/demonstration_csv.hpp"

namespace tandem::codegen {
namespace {

std::string show(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

double forceNorm(const std::array<double, 6>& w) {
  return std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
}

}  // namespace

std::string invalidExpectation(const ContactExpectation& c) {
  if (!(std::isfinite(c.snap_force) && c.snap_force >= 0.0)) return "snap_force";
  if (!(std::isfinite(c.holding_force) && c.holding_force >= 0.0)) return "holding_force";
  if (!(std::isfinite(c.hold_s) && c.hold_s > 0.0)) return "hold_s";
  if (c.snap_force > 0.0 && !(c.holding_force < c.snap_force)) return "holding_force";
  return "";
}

namespace {

// The teaching snapped the contact if its force reached snap_force, or if it gave way: the
// force rose above the midpoint of snap_force and holding_force and later fell below it
// with the tool deeper in along the press (a filtered wrist signal can show a snap's peak
// a little below the data sheet's force; a lift-off falls while the tool moves back out).
bool snapped(const DemonstrationRecording& demo, const ContactExpectation& c) {
  const double mid = 0.5 * (c.snap_force + c.holding_force);
  std::size_t peak = 0;  // the largest force so far
  for (std::size_t i = 0; i < demo.wrench.size(); ++i) {
    const double f = forceNorm(demo.wrench[i]);
    if (f >= c.snap_force) return true;
    if (f > forceNorm(demo.wrench[peak])) peak = i;
    const double peak_force = forceNorm(demo.wrench[peak]);
    if (peak_force > mid && f < mid) {
      double deeper = 0.0;  // (x_i - x_peak) along the peak's force direction
      for (int k = 0; k < 3; ++k)
        deeper += (demo.position[i][k] - demo.position[peak][k]) * demo.wrench[peak][k] / peak_force;
      if (deeper > 0.0) return true;
    }
  }
  return false;
}

}  // namespace

std::vector<std::string> contactWarnings(const DemonstrationRecording& demo, const ContactExpectation& c) {
  std::vector<std::string> warnings;
  const std::size_t n = demo.wrench.size();
  if (n == 0 || demo.time.size() != n || demo.position.size() != n) return warnings;
  if (c.snap_force > 0.0 && !snapped(demo, c)) {
    std::size_t peak = 0;
    for (std::size_t i = 1; i < n; ++i) {
      if (forceNorm(demo.wrench[i]) > forceNorm(demo.wrench[peak])) peak = i;
    }
    warnings.push_back("contact.snap_force: the demonstration's largest force is " +
                       show(forceNorm(demo.wrench[peak])) + " N (sample " + std::to_string(peak) + ", t = " +
                       show(demo.time[peak]) + " s), below the contact's snap force " + show(c.snap_force) +
                       " N, and the contact never gives way in it: the teaching never snaps it, and "
                       "the reproduction cannot press through");
  }
  if (c.holding_force > 0.0) {
    std::vector<double> hold;  // |f| over the final hold_s
    for (std::size_t i = 0; i < n; ++i) {
      if (demo.time[i] >= demo.time.back() - c.hold_s) hold.push_back(forceNorm(demo.wrench[i]));
    }
    std::nth_element(hold.begin(), hold.begin() + static_cast<long>(hold.size() / 2), hold.end());
    const double median = hold[hold.size() / 2];
    if (!(median > c.holding_force)) {
      warnings.push_back("contact.holding_force: the demonstration holds with " + show(median) +
                         " N (the median |f| of its last " + show(c.hold_s) +
                         " s), no stronger than the contact's own holding force " + show(c.holding_force) +
                         " N: the contact pushes the arm back along the path and the press cycles");
    }
  }
  return warnings;
}

}  // namespace tandem::codegen
