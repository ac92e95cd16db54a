// A valid FR3 measurement near the board's ready posture, every joint moving at `speed`,
// k milliseconds along.
#pragma once

#include "tandem/app/fr3_setup.hpp"

namespace tandem::test {

inline Measurement<7> readyMeasurement(int k, double speed = 0.01) {
  ControllerParams<7> p;
  firmware::configureForFr3(p);
  Measurement<7> m;
  m.qdot.setConstant(speed);
  m.q = p.null_space.posture + 0.001 * k * m.qdot;
  return m;
}

}  // namespace tandem::test
