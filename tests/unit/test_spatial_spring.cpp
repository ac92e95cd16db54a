#include <random>

#include "tandem/so3.hpp"
#include "tandem/spatial_spring.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;

TEST_GROUP(SpatialSpring){};

TEST(SpatialSpring, TranslationAndSmallRotationByHand) {
  const Vec6 k = (Vec6() << 100, 200, 300, 10, 20, 30).finished();
  Pose ref, pose;
  pose.position = Vec3(0.01, -0.02, 0.03);
  pose.orientation = expMap(Vec3(0, 0, 1e-4));
  const Vec6 w = springWrench(k, pose, ref);
  DOUBLES_EQUAL(1.0, w[0], 1e-12);
  DOUBLES_EQUAL(-4.0, w[1], 1e-12);
  DOUBLES_EQUAL(9.0, w[2], 1e-12);
  DOUBLES_EQUAL(30.0 * 1e-4, w[5], 1e-10);  // ~ K_r * angle for small angles
  const Vec6 e = poseError(pose, ref);
  DOUBLES_EQUAL(1e-4, e[5], 1e-15);
  DOUBLES_EQUAL(0.5 * (100 * 1e-4 + 200 * 4e-4 + 300 * 9e-4) + 2.0 * 30.0 * std::pow(std::sin(0.5e-4), 2),
                springEnergy(k, pose, ref), 1e-15);
}

TEST(SpatialSpring, LargeRotationByHand) {
  // Isotropic K_r = 10: m = 2 K eta eps = K sin(angle) axis; U = 2 K sin^2(angle / 2).
  const Vec6 k = (Vec6() << 0, 0, 0, 10, 10, 10).finished();
  Pose ref, pose;
  ref.orientation = expMap(Vec3(0.3, 0.0, 0.0));
  pose.orientation = expMap(Vec3(0.0, 0.0, 1.2)) * ref.orientation;  // 1.2 rad about world z
  const Vec6 w = springWrench(k, pose, ref);
  DOUBLES_EQUAL(0.0, w[3], 1e-12);
  DOUBLES_EQUAL(0.0, w[4], 1e-12);
  DOUBLES_EQUAL(10.0 * std::sin(1.2), w[5], 1e-12);
  DOUBLES_EQUAL(20.0 * std::pow(std::sin(0.6), 2), springEnergy(k, pose, ref), 1e-12);
  DOUBLES_EQUAL(1.2, poseError(pose, ref)[5], 1e-12);
}

TEST(SpatialSpring, DerivesFromItsPotential) {
  // d/dt U = (omega - omega_ref)^T m for an anisotropic K_r and large errors: the rate of
  // the potential along a random motion of pose and reference equals the wrench's power.
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vec6 k = (Vec6() << 120, 80, 300, 7, 15, 40).finished();
  const double h = 1e-6;
  for (int i = 0; i < 500; ++i) {
    Pose pose, ref;
    pose.position = Vec3(u(rng), u(rng), u(rng));
    ref.position = Vec3(u(rng), u(rng), u(rng));
    pose.orientation = expMap(2.5 * Vec3(u(rng), u(rng), u(rng)) / std::sqrt(3.0));
    ref.orientation = expMap(2.5 * Vec3(u(rng), u(rng), u(rng)) / std::sqrt(3.0));
    const Vec3 v(u(rng), u(rng), u(rng)), v_ref(u(rng), u(rng), u(rng));
    const Vec3 w(u(rng), u(rng), u(rng)), w_ref(u(rng), u(rng), u(rng));
    auto moved = [&](double t, Pose& p, Pose& r) {
      p.position = pose.position + t * v;
      r.position = ref.position + t * v_ref;
      p.orientation = expMap(t * w) * pose.orientation;
      r.orientation = expMap(t * w_ref) * ref.orientation;
    };
    Pose p1, r1, p0, r0;
    moved(h, p1, r1);
    moved(-h, p0, r0);
    const double rate = (springEnergy(k, p1, r1) - springEnergy(k, p0, r0)) / (2.0 * h);
    Vec6 e_dot;
    e_dot << v - v_ref, w - w_ref;
    const double power = e_dot.dot(springWrench(k, pose, ref));
    DOUBLES_EQUAL(power, rate, 1e-6 * (1.0 + std::fabs(power)));
  }
}
