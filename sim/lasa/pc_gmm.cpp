#include "tandem/lasa/pc_gmm.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace tandem::lasa {
namespace {

constexpr double kMinSimilarity = 1e-4;  // links of smaller prior weight are not considered

struct Stats {
  double n = 0.0;
  Vec2 sum = Vec2::Zero();
  Mat2 squares = Mat2::Zero();
  void add(const Vec2& x) {
    n += 1.0;
    sum += x;
    squares += x * x.transpose();
  }
  Stats merged(const Stats& o) const { return {n + o.n, sum + o.sum, squares + o.squares}; }
};

struct Prior {
  Vec2 mu0;
  double kappa0, nu0;
  Mat2 lambda0;
  double logMarginal(const Stats& s) const {
    return niwLogMarginal(s.n, s.sum, s.squares, mu0, kappa0, nu0, lambda0);
  }
};

// The samples' link graph and its connected groups (tables).
struct Restaurant {
  std::vector<int> link;                    // c_i
  std::vector<std::vector<int>> linked_by;  // the i with c_i = j, per j
  std::vector<int> table;                   // each sample's table
  std::vector<std::vector<int>> members;    // per table (empty when unused)
  std::vector<Stats> stats;                 // per table
  std::vector<double> log_marginal;         // per table

  void setLink(int i, int j) {
    link[static_cast<std::size_t>(i)] = j;
    linked_by[static_cast<std::size_t>(j)].push_back(i);
  }
  void clearLink(int i) {
    const int j = link[static_cast<std::size_t>(i)];
    auto& by = linked_by[static_cast<std::size_t>(j)];
    by.erase(std::find(by.begin(), by.end(), i));
    link[static_cast<std::size_t>(i)] = i;
    linked_by[static_cast<std::size_t>(i)].push_back(i);
  }
};

// The NIW posterior's scale matrix Lambda_n after n points with sum and sum of squares.
Mat2 niwPosteriorScale(double n, const Vec2& sum, const Mat2& sum_squares, const Vec2& mu0, double kappa0,
                       const Mat2& lambda0) {
  if (!(n > 0.0)) return lambda0;
  const Vec2 mean = sum / n, offset = mean - mu0;
  return lambda0 + (sum_squares - n * mean * mean.transpose()) +
         (kappa0 * n / (kappa0 + n)) * offset * offset.transpose();
}

}  // namespace

double niwLogMarginal(double n, const Vec2& sum, const Mat2& sum_squares, const Vec2& mu0, double kappa0,
                      double nu0, const Mat2& lambda0) {
  constexpr double d = 2.0;
  const auto log_gamma2 = [](double a) {
    return 0.5 * std::log(M_PI) + std::lgamma(a) + std::lgamma(a - 0.5);
  };
  const double kappa_n = kappa0 + n, nu_n = nu0 + n;
  const Mat2 lambda_n = niwPosteriorScale(n, sum, sum_squares, mu0, kappa0, lambda0);
  return -0.5 * n * d * std::log(M_PI) + log_gamma2(0.5 * nu_n) - log_gamma2(0.5 * nu0) +
         0.5 * nu0 * std::log(lambda0.determinant()) - 0.5 * nu_n * std::log(lambda_n.determinant()) +
         0.5 * d * (std::log(kappa0) - std::log(kappa_n));
}

namespace {

using Links = std::vector<std::vector<std::pair<int, double>>>;  // per sample: (j, log weight)

// The ddCRP prior's log weights: log alpha for the self link, log Delta_ij for the others
// (the velocities' directional similarity times a Gaussian of the distance).
Links priorLinks(const std::vector<Vec2>& x, const std::vector<Vec2>& v, const PcGmmOptions& o) {
  const int n = static_cast<int>(x.size());
  Links candidates(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    auto& c = candidates[static_cast<std::size_t>(i)];
    c.emplace_back(i, std::log(o.alpha));
    const double vi = v[static_cast<std::size_t>(i)].norm();
    for (int j = 0; j < n; ++j) {
      const double vj = v[static_cast<std::size_t>(j)].norm();
      if (j == i || vi <= 0.0 || vj <= 0.0) continue;
      const double cosine = v[static_cast<std::size_t>(i)].dot(v[static_cast<std::size_t>(j)]) / (vi * vj);
      const double distance = (x[static_cast<std::size_t>(i)] - x[static_cast<std::size_t>(j)]).squaredNorm();
      const double delta =
          0.5 * (1.0 + cosine) * std::exp(-distance / (2.0 * o.length_scale * o.length_scale));
      if (delta > kMinSimilarity) c.emplace_back(j, std::log(delta));
    }
  }
  return candidates;
}

// The Gibbs sampler over the links: the restaurant and its scratch space.
class LinkSampler {
 public:
  LinkSampler(const std::vector<Vec2>& x, const Links& candidates, const Prior& prior)
      : x_(x), candidates_(candidates), prior_(prior) {
    const std::size_t n = x.size();
    r_.link.resize(n);
    r_.linked_by.resize(n);
    r_.table.resize(n);
    for (int i = 0; i < static_cast<int>(n); ++i) {  // every sample alone at first
      r_.setLink(i, i);
      r_.table[static_cast<std::size_t>(i)] = i;
      r_.members.push_back({i});
      Stats s;
      s.add(x[static_cast<std::size_t>(i)]);
      r_.stats.push_back(s);
      r_.log_marginal.push_back(prior.logMarginal(s));
    }
    seen_.assign(n, -1);
    gain_.assign(n, 0.0);
    gain_stamp_.assign(n, -1);
  }

  const std::vector<int>& tables() const { return r_.table; }

  // Takes i's link away; its table may fall in two.
  void unlink(int i) {
    const std::size_t si = static_cast<std::size_t>(i);
    if (r_.link[si] == i) return;
    r_.clearLink(i);
    const int t = r_.table[si];
    queue_.assign(1, i);
    seen_[si] = ++stamp_;
    for (std::size_t q = 0; q < queue_.size(); ++q) {
      const int m = queue_[q];
      const auto visit = [&](int k) {
        if (seen_[static_cast<std::size_t>(k)] != stamp_) {
          seen_[static_cast<std::size_t>(k)] = stamp_;
          queue_.push_back(k);
        }
      };
      visit(r_.link[static_cast<std::size_t>(m)]);
      for (int k : r_.linked_by[static_cast<std::size_t>(m)]) visit(k);
    }
    auto& old_members = r_.members[static_cast<std::size_t>(t)];
    if (queue_.size() < old_members.size()) {  // split: i's part becomes a new table
      old_members.erase(std::remove_if(old_members.begin(), old_members.end(),
                                       [&](int m) { return seen_[static_cast<std::size_t>(m)] == stamp_; }),
                        old_members.end());
      recompute(t);
      int fresh = 0;
      while (!r_.members[static_cast<std::size_t>(fresh)].empty()) ++fresh;
      r_.members[static_cast<std::size_t>(fresh)] = queue_;
      for (int m : queue_) r_.table[static_cast<std::size_t>(m)] = fresh;
      recompute(fresh);
    }
  }

  // Draws i's new link: prior weight times the likelihood gain of any merge it makes.
  void relink(int i, std::mt19937_64& rng) {
    const std::size_t si = static_cast<std::size_t>(i);
    const int ti = r_.table[si];
    ++stamp_;
    const auto& c = candidates_[si];
    score_.resize(c.size());
    double top = -std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < c.size(); ++k) {
      const int tj = r_.table[static_cast<std::size_t>(c[k].first)];
      double s = c[k].second;
      if (tj != ti) {
        if (gain_stamp_[static_cast<std::size_t>(tj)] != stamp_) {
          gain_stamp_[static_cast<std::size_t>(tj)] = stamp_;
          gain_[static_cast<std::size_t>(tj)] =
              prior_.logMarginal(
                  r_.stats[static_cast<std::size_t>(ti)].merged(r_.stats[static_cast<std::size_t>(tj)])) -
              r_.log_marginal[static_cast<std::size_t>(ti)] - r_.log_marginal[static_cast<std::size_t>(tj)];
        }
        s += gain_[static_cast<std::size_t>(tj)];
      }
      score_[k] = s;
      top = std::max(top, s);
    }
    double total = 0.0;
    for (double& s : score_) total += (s = std::exp(s - top));
    double pick = uniform_(rng) * total;
    std::size_t chosen = 0;
    while (chosen + 1 < score_.size() && (pick -= score_[chosen]) > 0.0) ++chosen;
    const int j = c[chosen].first;
    if (j == i) return;
    auto& self = r_.linked_by[si];
    self.erase(std::find(self.begin(), self.end(), i));
    r_.setLink(i, j);
    const int tj = r_.table[static_cast<std::size_t>(j)];
    if (tj != ti) {  // merge i's table into j's
      auto& into = r_.members[static_cast<std::size_t>(tj)];
      for (int m : r_.members[static_cast<std::size_t>(ti)]) {
        r_.table[static_cast<std::size_t>(m)] = tj;
        into.push_back(m);
      }
      r_.members[static_cast<std::size_t>(ti)].clear();
      r_.stats[static_cast<std::size_t>(tj)] =
          r_.stats[static_cast<std::size_t>(tj)].merged(r_.stats[static_cast<std::size_t>(ti)]);
      r_.log_marginal[static_cast<std::size_t>(tj)] =
          prior_.logMarginal(r_.stats[static_cast<std::size_t>(tj)]);
    }
  }

  // The draw's log posterior (up to the prior's per-sample normalizers).
  double logPosterior() const {
    double lp = 0.0;
    for (std::size_t i = 0; i < candidates_.size(); ++i) {
      for (const auto& [j, w] : candidates_[i]) {
        if (j == r_.link[i]) {
          lp += w;
          break;
        }
      }
    }
    for (std::size_t t = 0; t < r_.members.size(); ++t)
      if (!r_.members[t].empty()) lp += r_.log_marginal[t];
    return lp;
  }

 private:
  void recompute(int t) {
    Stats s;
    for (int m : r_.members[static_cast<std::size_t>(t)]) s.add(x_[static_cast<std::size_t>(m)]);
    r_.stats[static_cast<std::size_t>(t)] = s;
    r_.log_marginal[static_cast<std::size_t>(t)] = prior_.logMarginal(s);
  }

  const std::vector<Vec2>& x_;
  const Links& candidates_;
  const Prior& prior_;
  Restaurant r_;
  std::vector<int> queue_, seen_, gain_stamp_;
  std::vector<double> score_, gain_;
  int stamp_ = 0;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
};

// The mixture of a draw's clusters: the small ones' samples go to the nearest large
// cluster; each cluster the NIW posterior's mean Gaussian.
PcGmmResult mixtureOf(const std::vector<int>& tables, double log_posterior, const std::vector<Vec2>& x,
                      const Prior& prior, const PcGmmOptions& o) {
  const int n = static_cast<int>(x.size());
  std::vector<int> size(static_cast<std::size_t>(n), 0);
  for (int t : tables) ++size[static_cast<std::size_t>(t)];
  const int largest = *std::max_element(size.begin(), size.end());
  const int keep_from = std::min(o.min_size, largest);
  std::vector<int> index(static_cast<std::size_t>(n), -1);
  std::vector<Stats> clusters;
  for (int i = 0; i < n; ++i) {
    const int t = tables[static_cast<std::size_t>(i)];
    if (size[static_cast<std::size_t>(t)] < keep_from) continue;
    if (index[static_cast<std::size_t>(t)] < 0) {
      index[static_cast<std::size_t>(t)] = static_cast<int>(clusters.size());
      clusters.emplace_back();
    }
    clusters[static_cast<std::size_t>(index[static_cast<std::size_t>(t)])].add(
        x[static_cast<std::size_t>(i)]);
  }
  std::vector<int> assignment(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const int t = tables[static_cast<std::size_t>(i)];
    int k = index[static_cast<std::size_t>(t)];
    if (k < 0) {
      double nearest = std::numeric_limits<double>::infinity();
      for (std::size_t c = 0; c < clusters.size(); ++c) {
        const double d = (clusters[c].sum / clusters[c].n - x[static_cast<std::size_t>(i)]).squaredNorm();
        if (d < nearest) {
          nearest = d;
          k = static_cast<int>(c);
        }
      }
    }
    assignment[static_cast<std::size_t>(i)] = k;
  }
  std::vector<Stats> final_stats(clusters.size());
  for (int i = 0; i < n; ++i)
    final_stats[static_cast<std::size_t>(assignment[static_cast<std::size_t>(i)])].add(
        x[static_cast<std::size_t>(i)]);
  PcGmmResult result;
  result.assignment = assignment;
  result.log_posterior = log_posterior;
  for (const Stats& s : final_stats) {  // the NIW posterior's mean Gaussian
    const double kappa_n = prior.kappa0 + s.n, nu_n = prior.nu0 + s.n;
    const Mat2 lambda_n = niwPosteriorScale(s.n, s.sum, s.squares, prior.mu0, prior.kappa0, prior.lambda0);
    result.gmm.priors.push_back(s.n / n);
    result.gmm.means.emplace_back((prior.kappa0 * prior.mu0 + s.sum) / kappa_n);
    result.gmm.covariances.emplace_back(lambda_n / (nu_n - 3.0));
  }
  return result;
}

}  // namespace

PcGmmResult fitPcGmm(const std::vector<Vec2>& x, const std::vector<Vec2>& v, const PcGmmOptions& o) {
  if (x.empty() || x.size() != v.size())
    throw std::invalid_argument("fitPcGmm: positions and velocities must be non-empty and of one length");
  if (!(o.alpha > 0.0) || !(o.length_scale > 0.0) || !(o.prior_width > 0.0) || o.sweeps < 1 || o.min_size < 1)
    throw std::invalid_argument("fitPcGmm: alpha, length_scale, prior_width > 0; sweeps, min_size >= 1");
  const int n = static_cast<int>(x.size());
  const Links candidates = priorLinks(x, v, o);
  Vec2 mean = Vec2::Zero();
  for (const Vec2& xi : x) mean += xi / n;
  const double nu0 = 4.0;  // d + 2: the inverse-Wishart's mean Lambda0 / (nu0 - d - 1) exists
  const Prior prior{mean, 0.01, nu0, (nu0 - 3.0) * o.prior_width * o.prior_width * Mat2::Identity()};

  LinkSampler sampler(x, candidates, prior);
  std::mt19937_64 rng(o.seed);
  std::vector<int> best_tables;
  double best = -std::numeric_limits<double>::infinity();
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
  for (int sweep = 0; sweep < o.sweeps; ++sweep) {
    std::shuffle(order.begin(), order.end(), rng);
    for (int i : order) {
      sampler.unlink(i);
      sampler.relink(i, rng);
    }
    const double lp = sampler.logPosterior();  // keep the best draw
    if (lp > best) {
      best = lp;
      best_tables = sampler.tables();
    }
  }
  return mixtureOf(best_tables, best, x, prior, o);
}

}  // namespace tandem::lasa
