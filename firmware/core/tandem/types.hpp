// Basic types, capacities and status flags of the controller core.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace tandem {

// The arithmetic the host's core and the board's agree on bit for bit: IEEE 754 binary64,
// every operation rounded to double (no wider intermediates); -ffp-contract=off (no fused
// multiply-add: toolchain/scan_fused_multiply_add.py) and round-to-nearest without
// flush-to-zero (the board checks its FPU at reset) complete it.
static_assert(std::numeric_limits<double>::is_iec559 && sizeof(double) == 8, "the core computes in binary64");
static_assert(FLT_EVAL_METHOD == 0, "each operation rounds to its own type");

using Vec3 = Eigen::Matrix<double, 3, 1>;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix<double, 3, 3>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Quat = Eigen::Quaternion<double>;

// Whether x is finite, decided on its bits (the exponent is not all ones): no floating-point
// operation, so no exception is raised even for a signaling NaN. Inputs are screened with it
// where floating-point traps are on (the fuzz targets, `tandem-verify --fp-traps`), so that
// only a NaN or an infinity the tick computes traps.
inline bool isFinite(double x) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &x, sizeof bits);
  constexpr std::uint64_t kExponent = 0x7FF0000000000000ULL;
  return (bits & kExponent) != kExponent;
}

// Whether every coefficient is finite, each decided by isFinite.
template <class Derived>
bool allFinite(const Eigen::MatrixBase<Derived>& v) {
  for (Eigen::Index c = 0; c < v.cols(); ++c) {
    for (Eigen::Index r = 0; r < v.rows(); ++r) {
      if (!isFinite(v.coeff(r, c))) return false;
    }
  }
  return true;
}

// Compile-time capacities. Override with -DTANDEM_MAX_OBSTACLES=<n>.
#ifndef TANDEM_MAX_OBSTACLES
#define TANDEM_MAX_OBSTACLES 4
#endif
constexpr int kMaxObstacles = TANDEM_MAX_OBSTACLES;

// A pose: position and orientation (unit quaternion), world frame.
struct Pose {
  Vec3 position = Vec3::Zero();
  Quat orientation = Quat::Identity();
};

// A twist (linear, angular velocity), world frame.
struct Twist {
  Vec3 linear = Vec3::Zero();
  Vec3 angular = Vec3::Zero();
};

// [linear; angular], the order of the Jacobian's rows and of every Vec6 twist and wrench.
inline Vec6 asVector(const Twist& t) {
  Vec6 v;
  v << t.linear, t.angular;
  return v;
}

// Status flags of a command (bitwise OR).
enum Status : std::uint32_t {
  kStatusOk = 0,
  kStatusSafeState = 1u << 0,         // the command is the safe command
  kStatusInputNonFinite = 1u << 1,    // NaN/Inf in the measurement
  kStatusInputOutOfRange = 1u << 2,   // a measured value outside its admitted range
  kStatusInputStale = 1u << 3,        // the measurement counter did not advance
  kStatusPlacementInvalid = 1u << 4,  // start/goal update rejected, previous kept
  kStatusNumericalFault = 1u << 5,    // a non-finite intermediate result
  kStatusTankDepleted = 1u << 6,      // zeta = 0: low-impedance mode (latched until psi >= psi_resume)
  kStatusTorqueLimited = 1u << 7,     // a joint torque was clipped
  kStatusRateLimited = 1u << 8,       // a joint torque rate was clipped
  kStatusRecovering = 1u << 9,        // valid input again, waiting to leave the safe state
  kStatusNotInitialized = 1u << 10,   // parameters were never validated
  kStatusLimiterUnpaid = 1u << 11,    // the tank could not pay the torque limiter's work
  kStatusSafeRampUnpaid =
      1u << 12,  // physical port: the tank could not pay (or know) the safe command's ramp
  kStatusNearestInexact = 1u << 13,  // the kd search's leaf budget ran out (MotionOutput::nearest_exact)
  kStatusWorkUnpaid = 1u << 14,      // physical port: the held command's work exceeded psi - psi_low
  kStatusWorkUnknown = 1u << 15,     // physical port: the last period's work is not known (no fresh q)
};

}  // namespace tandem
