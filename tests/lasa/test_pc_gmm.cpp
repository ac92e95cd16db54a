// The physically-consistent GMM (pc_gmm.hpp): its Normal-inverse-Wishart marginal against the
// textbook Student-t predictive densities (written out here, not the code's formula), and its
// clusters on data whose answer is known: two lanes side by side moving in opposite
// directions (position alone cannot split them; the similarity's direction term does), and
// three separate groups moving alike.
#include <cmath>
#include <random>
#include <set>
#include <stdexcept>
#include <vector>

#include "tandem/lasa/pc_gmm.hpp"

// CppUTest last: its leak detector redefines new.
#include <CppUTest/TestHarness.h>

using namespace tandem::lasa;

namespace {

// log of the bivariate Student-t density with nu degrees of freedom, location m, scale S.
double logStudentT(const Vec2& x, double nu, const Vec2& m, const Mat2& s) {
  const Vec2 d = x - m;
  return std::lgamma(0.5 * (nu + 2.0)) - std::lgamma(0.5 * nu) - std::log(nu * M_PI) -
         0.5 * std::log(s.determinant()) - 0.5 * (nu + 2.0) * std::log1p(d.dot(s.inverse() * d) / nu);
}

// The NIW posterior predictive: Student-t with nu - 1 degrees of freedom, location mu and
// scale Lambda (kappa + 1) / (kappa (nu - 1)) (d = 2).
double logPredictive(const Vec2& x, const Vec2& mu, double kappa, double nu, const Mat2& lambda) {
  return logStudentT(x, nu - 1.0, mu, lambda * (kappa + 1.0) / (kappa * (nu - 1.0)));
}

std::vector<Vec2> lane(double y, double direction, int count, std::vector<Vec2>& v, std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<Vec2> x;
  for (int i = 0; i < count; ++i) {
    x.emplace_back(-1.0 + 2.0 * i / (count - 1.0) + noise(rng), y + noise(rng));
    v.emplace_back(direction, 0.0);
  }
  return x;
}

}  // namespace

TEST_GROUP(PcGmm){};

TEST(PcGmm, NiwMarginalIsTheChainOfStudentTPredictives) {
  const Vec2 mu0(0.3, -0.2);
  const double kappa0 = 0.5, nu0 = 4.0;
  const Mat2 lambda0 = (Mat2() << 0.2, 0.05, 0.05, 0.1).finished();
  const std::vector<Vec2> x = {{0.1, 0.0}, {0.5, -0.4}, {-0.2, 0.3}};
  // Chain rule: log p(x1, x2, x3) = sum_i log p(x_i | x_1..x_{i-1}), each a predictive under
  // the posterior updated by hand.
  double chain = 0.0;
  Vec2 mu = mu0;
  double kappa = kappa0, nu = nu0;
  Mat2 lambda = lambda0;
  Vec2 sum = Vec2::Zero();
  Mat2 squares = Mat2::Zero();
  for (std::size_t i = 0; i < x.size(); ++i) {
    chain += logPredictive(x[i], mu, kappa, nu, lambda);
    lambda += (kappa / (kappa + 1.0)) * (x[i] - mu) * (x[i] - mu).transpose();
    mu = (kappa * mu + x[i]) / (kappa + 1.0);
    kappa += 1.0;
    nu += 1.0;
    sum += x[i];
    squares += x[i] * x[i].transpose();
    DOUBLES_EQUAL(chain, niwLogMarginal(static_cast<double>(i + 1), sum, squares, mu0, kappa0, nu0, lambda0),
                  1e-10);
  }
  DOUBLES_EQUAL(0.0, niwLogMarginal(0.0, Vec2::Zero(), Mat2::Zero(), mu0, kappa0, nu0, lambda0), 1e-12);
}

TEST(PcGmm, LanesSideBySideInOppositeDirectionsAreNeverMixed) {
  std::mt19937_64 rng(5);
  std::vector<Vec2> v;
  std::vector<Vec2> x = lane(0.0, 1.0, 60, v, rng);
  const std::vector<Vec2> other = lane(0.05, -1.0, 60, v, rng);  // 0.05 apart, l = 0.25
  x.insert(x.end(), other.begin(), other.end());
  const PcGmmResult r = fitPcGmm(x, v, PcGmmOptions{});
  LONGS_EQUAL(x.size(), r.assignment.size());
  std::vector<std::set<double>> directions(r.gmm.components());
  for (std::size_t i = 0; i < x.size(); ++i)
    directions[static_cast<std::size_t>(r.assignment[i])].insert(v[i][0]);
  for (const auto& d : directions) LONGS_EQUAL(1, d.size());  // every cluster one direction
  CHECK(r.gmm.components() >= 2);
  double total = 0.0;
  for (double p : r.gmm.priors) total += p;
  DOUBLES_EQUAL(1.0, total, 1e-12);
}

TEST(PcGmm, SeparateGroupsMovingAlikeAreTheirOwnClusters) {
  std::mt19937_64 rng(9);
  std::normal_distribution<double> noise(0.0, 0.03);
  const std::vector<Vec2> centres = {{-2.0, 0.0}, {0.0, 1.5}, {2.0, 0.0}};  // many length scales apart
  std::vector<Vec2> x, v;
  for (const Vec2& c : centres) {
    for (int i = 0; i < 40; ++i) {
      x.push_back(c + Vec2(noise(rng), noise(rng)));
      v.emplace_back(0.0, -1.0);
    }
  }
  const PcGmmResult r = fitPcGmm(x, v, PcGmmOptions{});
  LONGS_EQUAL(3, r.gmm.components());
  for (int g = 0; g < 3; ++g) {
    const int first = r.assignment[static_cast<std::size_t>(40 * g)];
    for (int i = 0; i < 40; ++i) LONGS_EQUAL(first, r.assignment[static_cast<std::size_t>(40 * g + i)]);
    CHECK((r.gmm.means[static_cast<std::size_t>(first)] - centres[static_cast<std::size_t>(g)]).norm() <
          0.05);
  }
}

TEST(PcGmm, OneSeedOneAnswerAndBadInputIsRejected) {
  std::mt19937_64 rng(5);
  std::vector<Vec2> v;
  const std::vector<Vec2> x = lane(0.0, 1.0, 50, v, rng);
  CHECK(fitPcGmm(x, v, PcGmmOptions{}).assignment == fitPcGmm(x, v, PcGmmOptions{}).assignment);
  PcGmmOptions bad;
  bad.length_scale = 0.0;
  CHECK_THROWS(std::invalid_argument, fitPcGmm(x, v, bad));
  CHECK_THROWS(std::invalid_argument, fitPcGmm(x, std::vector<Vec2>(v.begin(), v.end() - 1), PcGmmOptions{}));
}
