#include "tandem/lasa/seds_objective.hpp"

#include <algorithm>
#include <cmath>

namespace tandem::lasa {
namespace {

// A lower-triangular 2 x 2 factor stored as log l00, l10, log l11.
struct Cholesky {
  double l00, l10, l11;

  explicit Cholesky(const double* p) : l00(std::exp(p[0])), l10(p[1]), l11(std::exp(p[2])) {}

  Mat2 covariance() const {
    Mat2 l;
    l << l00, 0.0, l10, l11;
    return l * l.transpose();
  }
};

// log N(d; 0, L L^T) and its derivative with respect to the factor's three parameters
// (log l00, l10, log l11): with z = L^-1 d and w = L^-T z = Sigma^-1 d,
// d/dL (-|z|^2 / 2 - log l00 - log l11) = lower(w z^T) - diag(1 / l00, 1 / l11).
struct LogGaussian {
  double value;
  Vec2 w;        // Sigma^-1 d: the derivative with respect to the mean
  double dl[3];  // with respect to (log l00, l10, log l11)

  LogGaussian(const Cholesky& c, const Vec2& d) {
    const double z0 = d[0] / c.l00;
    const double z1 = (d[1] - c.l10 * z0) / c.l11;
    w[1] = z1 / c.l11;
    w[0] = (z0 - c.l10 * w[1]) / c.l00;
    value = -0.5 * (z0 * z0 + z1 * z1) - std::log(c.l00) - std::log(c.l11) - std::log(2.0 * M_PI);
    dl[0] = (w[0] * z0 - 1.0 / c.l00) * c.l00;
    dl[1] = w[1] * z0;
    dl[2] = (w[1] * z1 - 1.0 / c.l11) * c.l11;
  }
};

struct Component {
  double logit;
  Vec2 mu;
  Cholesky sigma_x;
  Mat2 a;
  Cholesky sigma_c;

  explicit Component(const double* p)
      : logit(p[0]),
        mu(p[1], p[2]),
        sigma_x(p + 3),
        a((Mat2() << p[6], p[8], p[7], p[9]).finished()),
        sigma_c(p + 10) {}
};

std::vector<Component> components(const std::vector<double>& theta) {
  std::vector<Component> c;
  for (std::size_t k = 0; k + kSedsPerComponent <= theta.size(); k += kSedsPerComponent)
    c.emplace_back(&theta[k]);
  return c;
}

// Softmax in place, returning the log of the normalizer.
double softmax(std::vector<double>& l) {
  const double m = *std::max_element(l.begin(), l.end());
  double sum = 0.0;
  for (double& v : l) sum += (v = std::exp(v - m));
  for (double& v : l) v /= sum;
  return m + std::log(sum);
}

void addMatrix(double* g, const Mat2& m, double scale) {  // A's entries, column-major
  g[0] += scale * m(0, 0);
  g[1] += scale * m(1, 0);
  g[2] += scale * m(0, 1);
  g[3] += scale * m(1, 1);
}

}  // namespace

MixtureDs sedsMixture(const std::vector<double>& theta) {
  MixtureDs ds;
  const std::vector<Component> c = components(theta);
  std::vector<double> priors;
  for (const Component& ck : c) priors.push_back(ck.logit);
  softmax(priors);
  for (std::size_t k = 0; k < c.size(); ++k) {
    ds.priors.push_back(priors[k]);
    ds.means.push_back(c[k].mu);
    ds.covariances.push_back(c[k].sigma_x.covariance());
    ds.a.push_back(c[k].a);
  }
  return ds;
}

Mat2 sedsConditionalCovariance(const std::vector<double>& theta, int k) {
  return Cholesky(&theta[static_cast<std::size_t>(kSedsPerComponent * k + 10)]).covariance();
}

double sedsMeanSquaredError(const std::vector<double>& theta, const ScaledData& data,
                            std::vector<double>& gradient) {
  const std::vector<Component> c = components(theta);
  const std::size_t k_count = c.size();
  const double n = static_cast<double>(data.x.size());
  if (!gradient.empty()) std::fill(gradient.begin(), gradient.end(), 0.0);
  std::vector<double> h(k_count);
  std::vector<Vec2> y(k_count);
  std::vector<LogGaussian> lg;
  double sum = 0.0;
  for (std::size_t i = 0; i < data.x.size(); ++i) {
    const Vec2& x = data.x[i];
    lg.clear();
    for (std::size_t k = 0; k < k_count; ++k) {
      lg.emplace_back(c[k].sigma_x, x - c[k].mu);
      h[k] = c[k].logit + lg[k].value;  // log pi_k up to the normalizer, which h cancels
      y[k] = c[k].a * x;
    }
    softmax(h);
    Vec2 f = Vec2::Zero();
    for (std::size_t k = 0; k < k_count; ++k) f += h[k] * y[k];
    const Vec2 r = f - data.v[i];
    sum += r.squaredNorm();
    if (gradient.empty()) continue;
    // dE/dg_k = (2/N) h_k r.(y_k - f) for g_k = t_k + log N(x; mu_k, Sigma_k); dE/dA_k = (2/N) h_k r x^T.
    for (std::size_t k = 0; k < k_count; ++k) {
      double* g = &gradient[kSedsPerComponent * k];
      const double ck = 2.0 / n * h[k] * r.dot(y[k] - f);
      g[0] += ck;
      g[1] += ck * lg[k].w[0];
      g[2] += ck * lg[k].w[1];
      for (int j = 0; j < 3; ++j) g[3 + j] += ck * lg[k].dl[j];
      addMatrix(g + 6, r * x.transpose(), 2.0 / n * h[k]);
    }
  }
  return sum / n;
}

double sedsNegativeLogLikelihood(const std::vector<double>& theta, const ScaledData& data,
                                 std::vector<double>& gradient) {
  const std::vector<Component> c = components(theta);
  const std::size_t k_count = c.size();
  const double n = static_cast<double>(data.x.size());
  if (!gradient.empty()) std::fill(gradient.begin(), gradient.end(), 0.0);
  std::vector<double> prior(k_count);
  for (std::size_t k = 0; k < k_count; ++k) prior[k] = c[k].logit;
  const double log_normalizer = softmax(prior);
  std::vector<double> gamma(k_count);
  std::vector<LogGaussian> gx, gv;
  double sum = 0.0;
  for (std::size_t i = 0; i < data.x.size(); ++i) {
    const Vec2& x = data.x[i];
    gx.clear();
    gv.clear();
    for (std::size_t k = 0; k < k_count; ++k) {
      gx.emplace_back(c[k].sigma_x, x - c[k].mu);
      gv.emplace_back(c[k].sigma_c, data.v[i] - c[k].a * x);
      gamma[k] = c[k].logit - log_normalizer + gx[k].value + gv[k].value;
    }
    sum += softmax(gamma);  // log p(x_i, xdot_i); gamma now the responsibilities
    if (gradient.empty()) continue;
    for (std::size_t k = 0; k < k_count; ++k) {
      double* g = &gradient[kSedsPerComponent * k];
      const double s = -gamma[k] / n;
      g[0] += -(gamma[k] - prior[k]) / n;
      g[1] += s * gx[k].w[0];
      g[2] += s * gx[k].w[1];
      for (int j = 0; j < 3; ++j) g[3 + j] += s * gx[k].dl[j];
      addMatrix(g + 6, gv[k].w * x.transpose(), s);  // d/dA log N(xdot; A x, Sigma) = Sigma^-1 e x^T
      for (int j = 0; j < 3; ++j) g[10 + j] += s * gv[k].dl[j];
    }
  }
  return -sum / n;
}

double sedsTraceConstraint(const std::vector<double>& theta, int k, double margin,
                           std::vector<double>& gradient) {
  const double* p = &theta[static_cast<std::size_t>(kSedsPerComponent * k)];
  if (!gradient.empty()) {
    std::fill(gradient.begin(), gradient.end(), 0.0);
    gradient[kSedsPerComponent * k + 6] = 2.0;
    gradient[kSedsPerComponent * k + 9] = 2.0;
  }
  return 2.0 * p[6] + 2.0 * p[9] + 2.0 * margin;
}

double sedsDeterminantConstraint(const std::vector<double>& theta, int k, double margin,
                                 std::vector<double>& gradient) {
  const double* p = &theta[static_cast<std::size_t>(kSedsPerComponent * k)];
  const double t00 = 2.0 * p[6] + margin, t11 = 2.0 * p[9] + margin, t01 = p[7] + p[8];
  if (!gradient.empty()) {
    std::fill(gradient.begin(), gradient.end(), 0.0);
    double* g = &gradient[static_cast<std::size_t>(kSedsPerComponent * k)];
    g[6] = -2.0 * t11;
    g[9] = -2.0 * t00;
    g[7] = 2.0 * t01;
    g[8] = 2.0 * t01;
  }
  return -(t00 * t11 - t01 * t01);
}

}  // namespace tandem::lasa
