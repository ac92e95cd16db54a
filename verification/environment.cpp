#include "tandem/verification/environment.hpp"

#include <algorithm>
#include <cmath>

namespace tandem::verification {
namespace {

double envelope(const WrenchEvent& e, double t) {
  const double s = t - e.start;
  if (s < 0.0) return 0.0;
  if (e.rise <= 0.0) return s <= e.duration ? 1.0 : 0.0;
  auto smooth = [](double x) { return x <= 0.0 ? 0.0 : x >= 1.0 ? 1.0 : x * x * (3.0 - 2.0 * x); };
  return smooth(s / e.rise) * (1.0 - smooth((s - e.rise - e.duration) / e.rise));
}

}  // namespace

EnvironmentWrench Environment::evaluate(double t, const Vec3& flange, const Vec6& twist) const {
  EnvironmentWrench w;
  for (const WrenchEvent& e : human_events) w.human += envelope(e, t) * e.wrench;
  for (int c = 0; c < 6; ++c) {
    for (int k = 0; k < 4; ++k) {
      w.human[c] += human_noise.amplitude[c] *
                    std::sin(2.0 * M_PI * human_noise.frequency[k] * t + human_noise.phase[k][c]) / 2.0;
    }
  }
  if (surface.present) {
    const double penetration = surface.height - flange.z();
    if (penetration > 0.0) {
      const double normal = std::max(0.0, surface.stiffness * penetration - surface.damping * twist[2]);
      w.contact[2] = normal;
      w.contact[0] = -surface.friction * twist[0];
      w.contact[1] = -surface.friction * twist[1];
      const double speed = std::hypot(twist[0], twist[1]);
      if (surface.coulomb > 0.0 && speed > 0.0) {
        const double f = surface.coulomb * normal * std::tanh(speed / surface.coulomb_velocity) / speed;
        w.contact[0] -= f * twist[0];
        w.contact[1] -= f * twist[1];
      }
    }
  }
  return w;
}

}  // namespace tandem::verification
