#include "tandem/so3.hpp"

#include <cmath>

#include "tandem/elementary.hpp"

namespace tandem {

Mat3 skew(const Vec3& v) {
  Mat3 s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

Mat3 axisRotation(const Vec3& axis, double angle) {
  double s, c;
  sinCos(angle, s, c);
  const Mat3 k = skew(axis);
  return Mat3::Identity() + s * k + (1.0 - c) * (k * k);  // Rodrigues
}

Quat expMap(const Vec3& phi) {
  const double angle = phi.norm();
  const double half = 0.5 * angle;
  // sin(half)/angle, with its Taylor series near zero.
  double sine, cosine;
  sinCos(half, sine, cosine);
  const double k = angle < 1e-8 ? 0.5 - angle * angle / 48.0 : sine / angle;
  return Quat(cosine, k * phi.x(), k * phi.y(), k * phi.z());
}

Vec3 logMap(const Quat& q) {
  double w = q.w();
  Vec3 v = q.vec();
  if (w < 0.0) {  // the other cover: same rotation, shortest angle
    w = -w;
    v = -v;
  }
  const double s = v.norm();
  const double angle = 2.0 * atan2Deterministic(s, w);
  // angle / sin(angle/2), with its Taylor series near zero.
  const double k = s < 1e-8 ? 2.0 / w * (1.0 - s * s / (3.0 * w * w)) : angle / s;
  return k * v;
}

}  // namespace tandem
