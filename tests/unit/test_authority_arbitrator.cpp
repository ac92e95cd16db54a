#include <cmath>
#include <random>

#include "tandem/authority_arbitrator.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem;

TEST_GROUP(AuthorityArbitrator) { ArbitratorParams p; };

TEST(AuthorityArbitrator, WrenchDifferenceByHand) {
  Vec6 w_s = Vec6::Zero(), w_est = Vec6::Zero(), w_ref = Vec6::Zero();
  w_s[0] = 3.0;
  w_est[1] = 4.0;  // |w_s - w_est| = 5
  w_ref[0] = 3.0;
  w_ref[5] = 2.0;                                                      // |w_ref - w_s| = 2
  DOUBLES_EQUAL(5.0, humanSideDifference(p, w_s, w_est), 1e-15);       // eq (17), c1 = 1
  DOUBLES_EQUAL(0.5 * 2.0, toolSideDifference(p, w_s, w_ref), 1e-15);  // c2 = 0.5
}

TEST(AuthorityArbitrator, TransitionFunctionByHand) {
  // a = b = 2: alpha_hat = 0.5 (1 + tanh(1.5 (w_diff - 4))).
  DOUBLES_EQUAL(0.5, authorityTarget(p, 4.0), 1e-15);
  DOUBLES_EQUAL(0.5 * (1.0 + std::tanh(-6.0)), authorityTarget(p, 0.0), 1e-15);
  DOUBLES_EQUAL(0.5 * (1.0 + std::tanh(3.0)), authorityTarget(p, 6.0), 1e-15);
  CHECK(authorityTarget(p, 0.0) < 1e-5);  // inside the dead band
  CHECK(authorityTarget(p, 10.0) > 1.0 - 1e-7);
}

TEST(AuthorityArbitrator, RecursiveFilterByHand) {
  // Rising: g+ = 0.02, eq (18).
  DOUBLES_EQUAL(0.2 + 0.02 * 0.3, updateAuthority(p, 0.2, 0.5), 1e-15);
  // Falling: g = g- + g- (1 - 0.5)^2 = 0.0025, eq (19).
  DOUBLES_EQUAL(0.5 - 0.0025 * 0.5, updateAuthority(p, 0.5, 0.0), 1e-15);
  DOUBLES_EQUAL(0.0, updateAuthority(p, 0.0, 0.0), 0.0);
  p.g_plus = 1.0;
  DOUBLES_EQUAL(1.0, updateAuthority(p, 0.3, 1.0), 0.0);
}

TEST(AuthorityArbitrator, StaysInTheUnitIntervalForAdmittedParameters) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 100000; ++i) {
    p.g_plus = 1e-6 + (1.0 - 1e-6) * u(rng);
    p.g_minus = 1e-6 + (0.5 - 1e-6) * u(rng);
    const double alpha = updateAuthority(p, u(rng), u(rng));
    CHECK(alpha >= 0.0 && alpha <= 1.0);
  }
}

TEST(AuthorityArbitrator, ValidationNamesTheField) {
  CHECK(validate(p).ok());
  ArbitratorParams bad = p;
  bad.g_minus = 0.6;  // g_alpha would exceed 1 at alpha = 0
  STRCMP_EQUAL("arbitrator.g_minus", validate(bad).field);
  bad = p;
  bad.a = 0.0;
  STRCMP_EQUAL("arbitrator.a", validate(bad).field);
  bad = p;
  bad.b = -1.0;
  STRCMP_EQUAL("arbitrator.b", validate(bad).field);
  bad = p;
  bad.c1 = NAN;
  STRCMP_EQUAL("arbitrator.c1", validate(bad).field);
  bad = p;
  bad.c2 = -0.1;
  STRCMP_EQUAL("arbitrator.c2", validate(bad).field);
  bad = p;
  bad.c1 = bad.c2 = 0.0;
  STRCMP_EQUAL("arbitrator.c1", validate(bad).field);
  bad = p;
  bad.g_plus = 1.5;
  STRCMP_EQUAL("arbitrator.g_plus", validate(bad).field);
  CHECK(validate(bad).reason != nullptr);
}

TEST(AuthorityArbitrator, ANaNGivesTheHumanTheAuthority) {
  // The clamp std::min(1, std::max(0, NaN)) gave 0: the robot's full authority.
  DOUBLES_EQUAL(1.0, updateAuthority(p, 0.3, NAN), 0.0);
  DOUBLES_EQUAL(1.0, updateAuthority(p, NAN, 0.5), 0.0);
  DOUBLES_EQUAL(1.0, updateAuthority(p, 0.0, authorityTarget(p, NAN)), 0.0);
}
