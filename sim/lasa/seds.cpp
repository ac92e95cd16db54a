#include "seds.hpp"

#include <cmath>
#include <nlopt.hpp>

#include "cobyla.hpp"

#include "gmm.hpp"
#include "scaled_data.hpp"

namespace tandem::lasa {
namespace {

constexpr int kPerComponent = 10;  // log prior, mean (2), log-Cholesky of Sigma (3), A (4)

MixtureDs unpack(const std::vector<double>& t, int components) {
  MixtureDs ds;
  double total = 0.0;
  for (int k = 0; k < components; ++k) total += std::exp(t[kPerComponent * k]);
  for (int k = 0; k < components; ++k) {
    const double* p = &t[kPerComponent * k];
    ds.priors.push_back(std::exp(p[0]) / total);
    ds.means.emplace_back(p[1], p[2]);
    Mat2 l;
    l << std::exp(p[3]), 0.0, p[4], std::exp(p[5]);
    ds.covariances.push_back(l * l.transpose());
    Mat2 a;
    a << p[6], p[8], p[7], p[9];
    ds.a.push_back(a);
  }
  return ds;
}

struct Problem {
  const ScaledData& data;
  int components;
  double margin;
  int evaluations = 0;
};

double objective(const std::vector<double>& t, std::vector<double>&, void* user) {
  auto* p = static_cast<Problem*>(user);
  ++p->evaluations;
  return meanSquaredError(unpack(t, p->components), p->data.x, p->data.v);
}

struct ConstraintData {
  Problem* problem;
  int k;
};

// lambda_max(A_k + A_k^T) + margin <= 0
double stability(const std::vector<double>& t, std::vector<double>&, void* user) {
  const auto* c = static_cast<ConstraintData*>(user);
  const double* p = &t[kPerComponent * c->k];
  Mat2 a;
  a << p[6], p[8], p[7], p[9];
  return largestEigenvalue(a + a.transpose()) + c->problem->margin;
}

}  // namespace

SedsResult learnSeds(const std::vector<Vec2>& positions, const std::vector<Vec2>& velocities,
                     const Vec2& target, const SedsOptions& o) {
  const ScaledData data(positions, velocities, target);
  Eigen::MatrixXd joint(4, static_cast<Eigen::Index>(data.x.size()));
  for (std::size_t i = 0; i < data.x.size(); ++i)
    joint.col(static_cast<Eigen::Index>(i)) << data.x[i], data.v[i];
  const Gmm g = fitGmm(joint, o.components, o.seed);

  // Initial guess from the EM fit: A_k = Sigma_vx Sigma_x^-1, shifted into the feasible set.
  std::vector<double> t(kPerComponent * o.components);
  for (int k = 0; k < o.components; ++k) {
    double* p = &t[kPerComponent * k];
    const Mat2 sxx = g.covariances[k].topLeftCorner<2, 2>();
    const Mat2 svx = g.covariances[k].bottomLeftCorner<2, 2>();
    // The regression's A_k is a poor start where a component is thin across the motion (its
    // Sigma_x nearly singular); -I (in normalized units) is feasible and of the data's scale.
    Mat2 a = svx * sxx.inverse();
    const double worst = largestEigenvalue(a + a.transpose());
    if (worst > -2.0 * o.margin || a.norm() > 10.0) a = -Mat2::Identity();
    const Eigen::LLT<Mat2> llt(sxx);
    const Mat2 l = llt.matrixL();
    p[0] = std::log(g.priors[k]);
    p[1] = g.means[k][0];
    p[2] = g.means[k][1];
    p[3] = std::log(l(0, 0));
    p[4] = l(1, 0);
    p[5] = std::log(l(1, 1));
    p[6] = a(0, 0);
    p[7] = a(1, 0);
    p[8] = a(0, 1);
    p[9] = a(1, 1);
  }
  Problem problem{data, o.components, o.margin};
  SedsResult result;
  std::vector<double> unused;
  result.initial_mse = objective(t, unused, &problem) * data.velocity_scale * data.velocity_scale;

  nlopt::opt opt(nlopt::LN_COBYLA, static_cast<unsigned>(t.size()));
  opt.set_min_objective(objective, &problem);
  std::vector<ConstraintData> constraints;
  for (int k = 0; k < o.components; ++k) constraints.push_back({&problem, k});
  for (ConstraintData& c : constraints) opt.add_inequality_constraint(stability, &c, 0.0);
  runCobyla(opt, t, o.evaluations, 1e-6, 0.05);
  // COBYLA may end marginally infeasible: pull each A_k back into the constraint.
  for (int k = 0; k < o.components; ++k) {
    double* p = &t[kPerComponent * k];
    Mat2 a;
    a << p[6], p[8], p[7], p[9];
    const double worst = largestEigenvalue(a + a.transpose());
    if (worst > -o.margin) {
      a -= (0.5 * (worst + o.margin)) * Mat2::Identity();
      p[6] = a(0, 0);
      p[9] = a(1, 1);
    }
  }
  result.ds = data.toDataUnits(unpack(t, o.components), target);
  result.final_mse = meanSquaredError(result.ds, positions, velocities);
  result.evaluations = problem.evaluations;
  return result;
}

}  // namespace tandem::lasa
