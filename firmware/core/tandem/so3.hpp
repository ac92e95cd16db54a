// Rotation helpers: exponential and logarithm maps of SO(3) with unit quaternions.
#pragma once

#include "tandem/types.hpp"

namespace tandem {

Mat3 skew(const Vec3& v);

// The rotation by `angle` about the unit vector `axis` (Rodrigues).
Mat3 axisRotation(const Vec3& axis, double angle);

// Unit quaternion of the rotation vector `phi` (angle |phi| about phi/|phi|).
Quat expMap(const Vec3& phi);

// Rotation vector of the unit quaternion `q`, angle in [0, pi] (shortest rotation).
Vec3 logMap(const Quat& q);

}  // namespace tandem
