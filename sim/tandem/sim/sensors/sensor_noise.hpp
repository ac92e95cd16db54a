// What a real sensor adds to a true value: a constant bias, white Gaussian noise, and a
// first-order low-pass at `cutoff_hz` (0: none), sampled every dt. Seeded: a run repeats.
#pragma once

#include <cmath>
#include <random>

#include <Eigen/Core>

namespace tandem::sim {

template <int Size>
class SensorNoise {
 public:
  using Vector = Eigen::Matrix<double, Size, 1>;
  Vector bias = Vector::Zero();
  Vector stddev = Vector::Zero();
  double cutoff_hz = 0.0;

  explicit SensorNoise(unsigned seed = 1) : rng_(seed) {}

  Vector measure(const Vector& truth, double dt) {
    Vector raw = truth + bias;
    for (int i = 0; i < Size; ++i) {
      if (stddev[i] > 0.0) raw[i] += stddev[i] * normal_(rng_);
    }
    if (cutoff_hz <= 0.0) return raw;
    const double a = 1.0 - std::exp(-2.0 * M_PI * cutoff_hz * dt);
    if (!primed_) filtered_ = raw;
    primed_ = true;
    filtered_ += a * (raw - filtered_);
    return filtered_;
  }

 private:
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Vector filtered_ = Vector::Zero();
  bool primed_ = false;
};

}  // namespace tandem::sim
