#include "tandem/lasa/lpv_ds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <stdexcept>

#include "tandem/lasa/cobyla.hpp"

#include "tandem/lasa/gmm.hpp"
#include "tandem/lasa/scaled_data.hpp"
#include "tandem/lasa/stable_least_squares.hpp"

namespace tandem::lasa {
namespace {

Mat2 lyapunovMatrix(const std::vector<double>& t) {  // P = L L^T / trace, so that trace(P) = 1
  Mat2 l;
  l << std::exp(t[0]), 0.0, t[1], std::exp(t[2]);
  const Mat2 p = l * l.transpose();
  return p / p.trace();
}

struct LyapunovProblem {
  const ScaledData& data;
};

// How much the demonstrations climb V = x^T P x: the squared positive part of the
// normalized rate v^T P x / (|v| |x|), summed.
double lyapunovViolation(const std::vector<double>& t, std::vector<double>&, void* user) {
  const auto* p = static_cast<LyapunovProblem*>(user);
  const Mat2 pm = lyapunovMatrix(t);
  double sum = 0.0;
  for (std::size_t i = 0; i < p->data.x.size(); ++i) {
    const double n = p->data.v[i].norm() * p->data.x[i].norm();
    if (n <= 0.0) continue;
    const double rate = p->data.v[i].dot(pm * p->data.x[i]) / n;
    if (rate > 0.0) sum += rate * rate;
  }
  return sum / static_cast<double>(p->data.x.size());
}

}  // namespace

LpvDsResult learnLpvDs(const std::vector<Vec2>& positions, const std::vector<Vec2>& velocities,
                       const Vec2& target, const LpvDsOptions& o) {
  if (o.max_components < 1 || o.evaluations < 1 || !(o.margin > 0.0))
    throw std::invalid_argument("learnLpvDs: max_components >= 1, evaluations >= 1, margin > 0");
  const ScaledData data(positions, velocities, target);
  Eigen::MatrixXd x(2, static_cast<Eigen::Index>(data.x.size()));
  for (std::size_t i = 0; i < data.x.size(); ++i) x.col(static_cast<Eigen::Index>(i)) = data.x[i];
  // K at the BIC minimum over 1..max on every 4th sample (as the authors select it), then the
  // fit of that K on every sample. (The elbow instead, as for SEDS, measured on the 26
  // single-pattern shapes: RMSE 6.53, edot 0.097, DTWD 2747 against 5.98, 0.091, 2205.)
  Gmm g;
  if (o.mixture == LpvDsMixture::PhysicallyConsistent) {
    std::vector<Vec2> x4, v4;
    for (std::size_t i = 0; i < data.x.size(); i += 4) {
      x4.push_back(data.x[i]);
      v4.push_back(data.v[i]);
    }
    PcGmmOptions pc = o.pc_gmm;
    pc.seed = o.seed;
    g = fitPcGmm(x4, v4, pc).gmm;
  } else {
    Eigen::MatrixXd every_4th(2, (x.cols() + 3) / 4);
    for (Eigen::Index i = 0; i < every_4th.cols(); ++i) every_4th.col(i) = x.col(4 * i);
    std::vector<double> bics;
    for (int k = 1; k <= std::min<int>(o.max_components, static_cast<int>(every_4th.cols())); ++k)
      bics.push_back(bic(fitGmm(every_4th, k, o.seed + static_cast<std::uint64_t>(k)), every_4th));
    const int components = static_cast<int>(std::min_element(bics.begin(), bics.end()) - bics.begin()) + 1;
    g = fitGmm(x, components, o.seed + static_cast<std::uint64_t>(components));
  }
  std::vector<Eigen::VectorXd> h;
  for (const Vec2& xi : data.x) h.push_back(g.posteriors(xi));

  LpvDsResult result;
  std::vector<std::pair<LpvDsConstraint, Mat2>> variants;
  if (o.constraint != LpvDsConstraint::O3) variants.emplace_back(LpvDsConstraint::O1, Mat2::Identity());
  if (o.constraint != LpvDsConstraint::O1) {
    // P first: the quadratic Lyapunov function the data violate least.
    LyapunovProblem lp{data};
    std::vector<double> tp = {0.0, 0.0, 0.0};
    nlopt::opt opt(nlopt::LN_COBYLA, 3);
    opt.set_min_objective(lyapunovViolation, &lp);
    result.evaluations += runCobyla(opt, tp, o.evaluations, 1e-8, 0.2);
    variants.emplace_back(LpvDsConstraint::O3, lyapunovMatrix(tp));
  }
  double best_mse = std::numeric_limits<double>::infinity();
  std::vector<Mat2> best_a;
  for (const auto& [constraint, p] : variants) {
    const StableLeastSquares fit = solveStableLeastSquares(data.x, data.v, h, p, o.margin);
    result.evaluations += fit.iterations;
    result.converged = result.converged && fit.converged;
    if (fit.mse < best_mse) {
      best_mse = fit.mse;
      best_a = fit.a;
      result.p = p;
      result.kept = constraint;
    }
  }
  MixtureDs scaled;
  for (int k = 0; k < g.components(); ++k) {
    scaled.priors.push_back(g.priors[k]);
    scaled.means.emplace_back(g.means[k]);
    scaled.covariances.emplace_back(g.covariances[k]);
    scaled.a.push_back(best_a[static_cast<std::size_t>(k)]);
  }
  result.ds = data.toDataUnits(scaled, target);
  result.final_mse = meanSquaredError(result.ds, positions, velocities);
  return result;
}

}  // namespace tandem::lasa
