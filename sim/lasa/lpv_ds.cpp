#include "lpv_ds.hpp"

#include <cmath>
#include <limits>
#include <nlopt.hpp>

#include "cobyla.hpp"

#include "gmm.hpp"
#include "scaled_data.hpp"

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

struct DynamicsProblem {
  const ScaledData& data;
  const std::vector<Eigen::VectorXd>& h;  // posteriors of each sample (fixed: the GMM is)
  Mat2 p;
  double margin;
  int components;
  int evaluations = 0;
};

Mat2 matrixA(const std::vector<double>& t, int k) {
  Mat2 a;
  a << t[4 * k], t[4 * k + 2], t[4 * k + 1], t[4 * k + 3];
  return a;
}

double dynamicsError(const std::vector<double>& t, std::vector<double>&, void* user) {
  auto* p = static_cast<DynamicsProblem*>(user);
  ++p->evaluations;
  std::vector<Mat2> a;
  for (int k = 0; k < p->components; ++k) a.push_back(matrixA(t, k));
  double sum = 0.0;
  for (std::size_t i = 0; i < p->data.x.size(); ++i) {
    Vec2 f = Vec2::Zero();
    for (int k = 0; k < p->components; ++k) f += p->h[i][k] * (a[k] * p->data.x[i]);
    sum += (f - p->data.v[i]).squaredNorm();
  }
  return sum / static_cast<double>(p->data.x.size());
}

struct ConstraintData {
  DynamicsProblem* problem;
  int k;
};

// lambda_max(A_k^T P + P A_k) + margin <= 0
double pqlf(const std::vector<double>& t, std::vector<double>&, void* user) {
  const auto* c = static_cast<ConstraintData*>(user);
  const Mat2 a = matrixA(t, c->k);
  return largestEigenvalue(a.transpose() * c->problem->p + c->problem->p * a) + c->problem->margin;
}

}  // namespace

LpvDsResult learnLpvDs(const std::vector<Vec2>& positions, const std::vector<Vec2>& velocities,
                       const Vec2& target, const LpvDsOptions& o) {
  const ScaledData data(positions, velocities, target);
  Eigen::MatrixXd x(2, static_cast<Eigen::Index>(data.x.size()));
  for (std::size_t i = 0; i < data.x.size(); ++i) x.col(static_cast<Eigen::Index>(i)) = data.x[i];
  Gmm g;
  double best_bic = std::numeric_limits<double>::infinity();
  for (int k = 1; k <= o.max_components; ++k) {
    Gmm candidate = fitGmm(x, k, o.seed + static_cast<std::uint64_t>(k));
    const double b = bic(candidate, x);
    if (b < best_bic) {
      best_bic = b;
      g = std::move(candidate);
    }
  }
  const int components = g.components();

  LpvDsResult result;
  // P first: the quadratic Lyapunov function the data violate least.
  LyapunovProblem lp{data};
  std::vector<double> tp = {0.0, 0.0, 0.0};
  {
    nlopt::opt opt(nlopt::LN_COBYLA, 3);
    opt.set_min_objective(lyapunovViolation, &lp);
    result.evaluations += runCobyla(opt, tp, 2000, 1e-8, 0.2);
  }
  const Mat2 p = lyapunovMatrix(tp);

  std::vector<Eigen::VectorXd> h;
  for (const Vec2& xi : data.x) h.push_back(g.posteriors(xi));
  DynamicsProblem dp{data, h, p, o.margin, components};
  std::vector<double> ta(4 * components);
  for (int k = 0; k < components; ++k) {  // A_k = -I: feasible (A^T P + P A = -2P)
    ta[4 * k] = -1.0;
    ta[4 * k + 3] = -1.0;
  }
  nlopt::opt opt(nlopt::LN_COBYLA, static_cast<unsigned>(ta.size()));
  opt.set_min_objective(dynamicsError, &dp);
  std::vector<ConstraintData> constraints;
  for (int k = 0; k < components; ++k) constraints.push_back({&dp, k});
  for (ConstraintData& c : constraints) opt.add_inequality_constraint(pqlf, &c, 0.0);
  runCobyla(opt, ta, o.evaluations, 1e-7, 0.2);
  MixtureDs scaled;
  for (int k = 0; k < components; ++k) {
    Mat2 a = matrixA(ta, k);
    // COBYLA may end marginally infeasible: A - cI shifts A^T P + P A by -2cP.
    const double worst = largestEigenvalue(a.transpose() * p + p * a);
    if (worst > -o.margin) {
      const double p_min = -largestEigenvalue(-p);  // smallest eigenvalue of P
      a -= ((worst + o.margin) / (2.0 * p_min)) * Mat2::Identity();
    }
    scaled.priors.push_back(g.priors[k]);
    scaled.means.emplace_back(g.means[k]);
    scaled.covariances.emplace_back(g.covariances[k]);
    scaled.a.push_back(a);
  }
  result.ds = data.toDataUnits(scaled, target);
  result.p = p;
  result.final_mse = meanSquaredError(result.ds, positions, velocities);
  result.evaluations += dp.evaluations;
  return result;
}

}  // namespace tandem::lasa
