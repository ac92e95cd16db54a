#include "tandem/lasa/seds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <stdexcept>

#include "tandem/lasa/gmm.hpp"
#include "tandem/lasa/scaled_data.hpp"
#include "tandem/lasa/seds_objective.hpp"

namespace tandem::lasa {
namespace {

// The authors' safe start from an EM fit of [x; xdot] (normalized units): every block of
// Sigma_k diagonal, the cross-covariance's diagonal negative, so that
// A_k = Sigma_xdot-x Sigma_x^-1 = diag(-|s_vx,i| / s_x,i) is stable; mu_xdot = A_k mu_k.
std::vector<double> initialGuess(const Gmm& g, double margin) {
  std::vector<double> theta(static_cast<std::size_t>(kSedsPerComponent * g.components()), 0.0);
  for (int k = 0; k < g.components(); ++k) {
    double* p = &theta[static_cast<std::size_t>(kSedsPerComponent * k)];
    const Eigen::MatrixXd& s = g.covariances[k];
    p[0] = std::log(g.priors[k]);
    p[1] = g.means[k][0];
    p[2] = g.means[k][1];
    for (int i = 0; i < 2; ++i) {
      const double sx = s(i, i), svx = s(i + 2, i), sv = s(i + 2, i + 2);
      const double a = -std::max(std::abs(svx) / sx, margin);  // 2 a + margin < 0
      p[3 + 2 * i] = 0.5 * std::log(sx);                       // log l00, log l11
      p[6 + 3 * i] = a;                                        // a00, a11
      p[10 + 2 * i] = 0.5 * std::log(std::max(sv - a * a * sx, 1e-3 * sv));
    }
  }
  return theta;
}

struct Problem {
  const ScaledData& data;
  SedsObjective objective;
  double margin;
  int evaluations = 0;
  std::vector<double> best;
  double best_value = std::numeric_limits<double>::infinity();

  double value(const std::vector<double>& theta, std::vector<double>& gradient) const {
    return objective == SedsObjective::MeanSquaredError ? sedsMeanSquaredError(theta, data, gradient)
                                                        : sedsNegativeLogLikelihood(theta, data, gradient);
  }
  bool feasible(const std::vector<double>& theta) const {
    std::vector<double> none;
    for (int k = 0; k < static_cast<int>(theta.size()) / kSedsPerComponent; ++k) {
      if (!(sedsTraceConstraint(theta, k, margin, none) <= 0.0) ||
          !(sedsDeterminantConstraint(theta, k, margin, none) <= 0.0))
        return false;
    }
    return true;
  }
};

double objective(const std::vector<double>& theta, std::vector<double>& gradient, void* user) {
  auto* p = static_cast<Problem*>(user);
  ++p->evaluations;
  const double v = p->value(theta, gradient);
  if (std::isfinite(v) && v < p->best_value && p->feasible(theta)) {
    p->best_value = v;
    p->best = theta;
  }
  return v;
}

struct ConstraintData {
  double margin;
  int k;
  bool determinant;
};

double stability(const std::vector<double>& theta, std::vector<double>& gradient, void* user) {
  const auto* c = static_cast<const ConstraintData*>(user);
  return c->determinant ? sedsDeterminantConstraint(theta, c->k, c->margin, gradient)
                        : sedsTraceConstraint(theta, c->k, c->margin, gradient);
}

// Box bounds that keep the optimizer among meaningful mixtures (normalized units: the data
// lie within a few units of the origin), the diagonal of Sigma_x's factor at least
// `min_width`. The start is clamped into them.
void setBounds(nlopt::opt& opt, std::vector<double>& theta, double min_width) {
  const double w = std::log(min_width);
  const double lower[kSedsPerComponent] = {-20, -10, -10, w, -50, w, -100, -100, -100, -100, -8, -50, -8};
  const double upper[kSedsPerComponent] = {20, 10, 10, 4, 50, 4, 100, 100, 100, 100, 4, 50, 4};
  std::vector<double> lo, hi;
  for (std::size_t j = 0; j < theta.size(); ++j) {
    lo.push_back(lower[j % kSedsPerComponent]);
    hi.push_back(upper[j % kSedsPerComponent]);
    theta[j] = std::clamp(theta[j], lo.back(), hi.back());
  }
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
}

}  // namespace

SedsResult learnSeds(const std::vector<Vec2>& positions, const std::vector<Vec2>& velocities,
                     const Vec2& target, const SedsOptions& o) {
  if (o.components < 0 || o.max_components < 1 || o.evaluations < 1 || !(o.margin > 0.0) ||
      !(o.min_width > 0.0 && o.min_width < 1.0))
    throw std::invalid_argument(
        "learnSeds: components >= 0, max_components >= 1, evaluations >= 1, margin > 0, 0 < min_width < 1");
  const ScaledData data(positions, velocities, target);
  Eigen::MatrixXd joint(4, static_cast<Eigen::Index>(data.x.size()));
  for (std::size_t i = 0; i < data.x.size(); ++i)
    joint.col(static_cast<Eigen::Index>(i)) << data.x[i], data.v[i];

  SedsResult result;
  Gmm g;
  if (o.components > 0) {
    g = fitGmm(joint, o.components, o.seed);
  } else {
    std::vector<Gmm> fits;
    for (int k = 1; k <= o.max_components; ++k) {
      fits.push_back(fitGmm(joint, k, o.seed));
      result.bic.push_back(bic(fits.back(), joint));
    }
    g = fits[static_cast<std::size_t>(bicElbow(result.bic) - 1)];
  }

  std::vector<double> theta = initialGuess(g, o.margin);
  nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(theta.size()));
  setBounds(opt, theta, o.min_width);
  Problem problem{data, o.objective, o.margin, 0, {}, std::numeric_limits<double>::infinity()};
  std::vector<double> none;
  result.initial_mse = sedsMeanSquaredError(theta, data, none) * data.velocity_scale * data.velocity_scale;
  objective(theta, none, &problem);  // the start is feasible: the best so far
  if (problem.best.empty()) throw std::logic_error("learnSeds: the initial guess violates the constraints");

  opt.set_min_objective(objective, &problem);
  std::vector<ConstraintData> constraints;
  for (int k = 0; k < g.components(); ++k) {
    constraints.push_back({2.0 * o.margin, k, false});
    constraints.push_back({2.0 * o.margin, k, true});
  }
  for (ConstraintData& c : constraints) opt.add_inequality_constraint(stability, &c, 0.0);
  opt.set_maxeval(o.evaluations);
  opt.set_ftol_rel(1e-10);
  opt.set_xtol_rel(1e-8);
  double value = 0.0;
  try {
    opt.optimize(theta, value);
  } catch (const std::runtime_error&) {  // roundoff or a failed line search: keep the best point
  }
  theta = problem.best;

  MixtureDs scaled = sedsMixture(theta);
  result.ds = data.toDataUnits(scaled, target);
  result.largest_eigenvalue = -std::numeric_limits<double>::infinity();
  for (const Mat2& a : result.ds.a)
    result.largest_eigenvalue = std::max(result.largest_eigenvalue, largestEigenvalue(a + a.transpose()));
  if (!(result.largest_eigenvalue < 0.0))
    throw std::logic_error("learnSeds: an A_k + A_k^T is not negative definite");
  result.final_mse = meanSquaredError(result.ds, positions, velocities);
  result.evaluations = problem.evaluations;
  return result;
}

}  // namespace tandem::lasa
