#include "pc_gmm.hpp"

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

PcGmmResult fitPcGmm(const std::vector<Vec2>& x, const std::vector<Vec2>& v, const PcGmmOptions& o) {
  if (x.empty() || x.size() != v.size())
    throw std::invalid_argument("fitPcGmm: positions and velocities must be non-empty and of one length");
  if (!(o.alpha > 0.0) || !(o.length_scale > 0.0) || !(o.prior_width > 0.0) || o.sweeps < 1 || o.min_size < 1)
    throw std::invalid_argument("fitPcGmm: alpha, length_scale, prior_width > 0; sweeps, min_size >= 1");
  const int n = static_cast<int>(x.size());

  // The ddCRP prior's log weights: log alpha for the self link, log Delta_ij for the others.
  std::vector<std::vector<std::pair<int, double>>> candidates(static_cast<std::size_t>(n));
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

  Vec2 mean = Vec2::Zero();
  for (const Vec2& xi : x) mean += xi / n;
  const double nu0 = 4.0;  // d + 2: the inverse-Wishart's mean Lambda0 / (nu0 - d - 1) exists
  const Prior prior{mean, 0.01, nu0, (nu0 - 3.0) * o.prior_width * o.prior_width * Mat2::Identity()};

  // Every sample alone at first.
  Restaurant r;
  r.link.resize(static_cast<std::size_t>(n));
  r.linked_by.resize(static_cast<std::size_t>(n));
  r.table.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    r.setLink(i, i);
    r.table[static_cast<std::size_t>(i)] = i;
    r.members.push_back({i});
    Stats s;
    s.add(x[static_cast<std::size_t>(i)]);
    r.stats.push_back(s);
    r.log_marginal.push_back(prior.logMarginal(s));
  }
  const auto recompute = [&](int t) {
    Stats s;
    for (int m : r.members[static_cast<std::size_t>(t)]) s.add(x[static_cast<std::size_t>(m)]);
    r.stats[static_cast<std::size_t>(t)] = s;
    r.log_marginal[static_cast<std::size_t>(t)] = prior.logMarginal(s);
  };

  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  PcGmmResult best;
  best.log_posterior = -std::numeric_limits<double>::infinity();
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
  std::vector<int> queue, seen(static_cast<std::size_t>(n), -1);
  std::vector<double> score;
  std::vector<double> gain(static_cast<std::size_t>(n));
  std::vector<int> gain_stamp(static_cast<std::size_t>(n), -1);
  int stamp = 0;
  for (int sweep = 0; sweep < o.sweeps; ++sweep) {
    std::shuffle(order.begin(), order.end(), rng);
    for (int i : order) {
      const std::size_t si = static_cast<std::size_t>(i);
      // Take i's link away; its table may fall in two.
      if (r.link[si] != i) {
        r.clearLink(i);
        const int t = r.table[si];
        queue.assign(1, i);
        seen[si] = ++stamp;
        for (std::size_t q = 0; q < queue.size(); ++q) {
          const int m = queue[q];
          const auto visit = [&](int k) {
            if (seen[static_cast<std::size_t>(k)] != stamp) {
              seen[static_cast<std::size_t>(k)] = stamp;
              queue.push_back(k);
            }
          };
          visit(r.link[static_cast<std::size_t>(m)]);
          for (int k : r.linked_by[static_cast<std::size_t>(m)]) visit(k);
        }
        auto& old_members = r.members[static_cast<std::size_t>(t)];
        if (queue.size() < old_members.size()) {  // split: i's part becomes a new table
          old_members.erase(std::remove_if(old_members.begin(), old_members.end(),
                                           [&](int m) { return seen[static_cast<std::size_t>(m)] == stamp; }),
                            old_members.end());
          recompute(t);
          int fresh = 0;
          while (!r.members[static_cast<std::size_t>(fresh)].empty()) ++fresh;
          r.members[static_cast<std::size_t>(fresh)] = queue;
          for (int m : queue) r.table[static_cast<std::size_t>(m)] = fresh;
          recompute(fresh);
        }
      }
      // Choose i's new link: prior weight times the likelihood gain of any merge it makes.
      const int ti = r.table[si];
      ++stamp;
      const auto& c = candidates[si];
      score.resize(c.size());
      double top = -std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < c.size(); ++k) {
        const int tj = r.table[static_cast<std::size_t>(c[k].first)];
        double s = c[k].second;
        if (tj != ti) {
          if (gain_stamp[static_cast<std::size_t>(tj)] != stamp) {
            gain_stamp[static_cast<std::size_t>(tj)] = stamp;
            gain[static_cast<std::size_t>(tj)] =
                prior.logMarginal(
                    r.stats[static_cast<std::size_t>(ti)].merged(r.stats[static_cast<std::size_t>(tj)])) -
                r.log_marginal[static_cast<std::size_t>(ti)] - r.log_marginal[static_cast<std::size_t>(tj)];
          }
          s += gain[static_cast<std::size_t>(tj)];
        }
        score[k] = s;
        top = std::max(top, s);
      }
      double total = 0.0;
      for (double& s : score) total += (s = std::exp(s - top));
      double pick = uniform(rng) * total;
      std::size_t chosen = 0;
      while (chosen + 1 < score.size() && (pick -= score[chosen]) > 0.0) ++chosen;
      const int j = c[chosen].first;
      if (j != i) {
        auto& self = r.linked_by[si];
        self.erase(std::find(self.begin(), self.end(), i));
        r.setLink(i, j);
        const int tj = r.table[static_cast<std::size_t>(j)];
        if (tj != ti) {  // merge i's table into j's
          auto& into = r.members[static_cast<std::size_t>(tj)];
          for (int m : r.members[static_cast<std::size_t>(ti)]) {
            r.table[static_cast<std::size_t>(m)] = tj;
            into.push_back(m);
          }
          r.members[static_cast<std::size_t>(ti)].clear();
          r.stats[static_cast<std::size_t>(tj)] =
              r.stats[static_cast<std::size_t>(tj)].merged(r.stats[static_cast<std::size_t>(ti)]);
          r.log_marginal[static_cast<std::size_t>(tj)] =
              prior.logMarginal(r.stats[static_cast<std::size_t>(tj)]);
        }
      }
    }
    // The draw's log posterior (up to the prior's per-sample normalizers): keep the best.
    double lp = 0.0;
    for (int i = 0; i < n; ++i) {
      for (const auto& [j, w] : candidates[static_cast<std::size_t>(i)]) {
        if (j == r.link[static_cast<std::size_t>(i)]) {
          lp += w;
          break;
        }
      }
    }
    for (std::size_t t = 0; t < r.members.size(); ++t)
      if (!r.members[t].empty()) lp += r.log_marginal[t];
    if (lp > best.log_posterior) {
      best.log_posterior = lp;
      best.assignment = r.table;
    }
  }

  // Clusters of the best draw; the small ones' samples go to the nearest large cluster.
  std::vector<int> size(static_cast<std::size_t>(n), 0);
  for (int t : best.assignment) ++size[static_cast<std::size_t>(t)];
  const int largest = *std::max_element(size.begin(), size.end());
  const int keep_from = std::min(o.min_size, largest);
  std::vector<int> index(static_cast<std::size_t>(n), -1);
  std::vector<Stats> clusters;
  for (int i = 0; i < n; ++i) {
    const int t = best.assignment[static_cast<std::size_t>(i)];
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
    const int t = best.assignment[static_cast<std::size_t>(i)];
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
  result.log_posterior = best.log_posterior;
  for (const Stats& s : final_stats) {  // the NIW posterior's mean Gaussian
    const double kappa_n = prior.kappa0 + s.n, nu_n = prior.nu0 + s.n;
    const Mat2 lambda_n = niwPosteriorScale(s.n, s.sum, s.squares, prior.mu0, prior.kappa0, prior.lambda0);
    result.gmm.priors.push_back(s.n / n);
    result.gmm.means.emplace_back((prior.kappa0 * prior.mu0 + s.sum) / kappa_n);
    result.gmm.covariances.emplace_back(lambda_n / (nu_n - 3.0));
  }
  return result;
}

}  // namespace tandem::lasa
