// The suite's wrench sensors: the wrist sensor (w_s) with its bias and white noise, the
// joint-torque estimate (w_est) with white noise; seeded, one draw per component and sample
// (w_s's, then w_est's, component by component).
#pragma once

#include <random>

#include "tandem/controller.hpp"

namespace tandem::verification {

struct WrenchSensors {
  Vec6 bias;
  double stddev;  // N, Nm
  std::mt19937_64 rng;
  std::normal_distribution<double> noise{0.0, 1.0};

  // `w_s`, `w_est`: the true wrenches exerted by the robot (tool side, all contacts).
  template <int N>
  void measure(const Vec6& w_s, const Vec6& w_est, Measurement<N>& m) {
    for (int i = 0; i < 6; ++i) {
      m.w_s[i] = w_s[i] + bias[i] + stddev * noise(rng);
      m.w_est[i] = w_est[i] + stddev * noise(rng);
    }
  }
};

}  // namespace tandem::verification
