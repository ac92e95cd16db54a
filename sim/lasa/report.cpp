#include "tandem/lasa/report.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <type_traits>
#include <utility>

#include "tandem/lasa/evaluation.hpp"
#include "tandem/lasa/published.hpp"

namespace tandem::lasa {

bool singlePattern(const std::string& shape) { return shape.rfind("Multi_Models", 0) != 0; }

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

std::string resultsCsv(const std::vector<ShapeResult>& results) {
  std::ostringstream s;
  s << std::setprecision(8);
  const char* comma = "";
  visitColumns(ShapeResult{}, MethodScores{}, [&](const char* name, const auto&) {
    s << comma << name;
    comma = ",";
  });
  s << '\n';
  for (const ShapeResult& r : results) {
    for (const MethodScores& m : r.methods) {
      comma = "";
      visitColumns(r, m, [&](const char*, const auto& value) {
        s << comma << value;
        comma = ",";
      });
      s << '\n';
    }
  }
  return s.str();
}

nlohmann::json resultsJson(const std::vector<ShapeResult>& results) {
  nlohmann::json j = nlohmann::json::array();
  for (const ShapeResult& r : results) {
    for (const MethodScores& m : r.methods) {
      nlohmann::json row;
      visitColumns(r, m, [&](const char* name, const auto& value) { row[name] = value; });
      j.push_back(std::move(row));
    }
  }
  return j;
}

namespace {

std::string significant(double v, int digits) {
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

template <class T>
constexpr bool isDouble = std::is_same_v<std::decay_t<T>, double>;

// A method's scores over every shape and training (or the single-pattern shapes').
struct Overall {
  int shapes = 0, rows = 0, test_starts = 0;
  TestScores mean;     // the means (the counts: their totals)
  TestScores spread;   // the standard deviations over the same rows (the counts: unused)
  TestScores squares;  // sums of squares, for the spreads
  double train_s = 0, query_us = 0;
  double grid_min = 1.0;
};

// Means per method (in the order methods appear) over every shape and training, or the
// single-pattern shapes'; the spreads (standard deviations) over the same rows, as the
// published figures give theirs.
std::vector<std::pair<Method, Overall>> overall(const std::vector<ShapeResult>& results, bool single_only) {
  std::vector<std::pair<Method, Overall>> out;
  for (const ShapeResult& r : results) {
    if (single_only && !singlePattern(r.shape)) continue;
    for (const MethodScores& m : r.methods) {
      auto it = std::find_if(out.begin(), out.end(), [&](const auto& p) { return p.first == m.method; });
      if (it == out.end()) it = out.insert(out.end(), {m.method, Overall{}});
      Overall& o = it->second;
      if (m.training == 0) ++o.shapes;
      ++o.rows;
      TestScores::members([&](const char*, auto member) {
        o.mean.*member += m.scores.*member;
        o.squares.*member += m.scores.*member * m.scores.*member;
      });
      o.train_s += m.train_seconds;
      o.query_us += 1e6 * m.query_seconds;
      o.test_starts += 3;
      o.grid_min = std::min(o.grid_min, m.scores.grid_converged);
    }
  }
  for (auto& [method, o] : out) {
    const double n = o.rows;
    TestScores::members([&](const char*, auto member) {
      if constexpr (isDouble<decltype(o.mean.*member)>) {
        o.mean.*member /= n;
        o.spread.*member = std::sqrt(std::max(0.0, o.squares.*member / n - o.mean.*member * o.mean.*member));
      }
    });
    o.train_s /= n, o.query_us /= n;
  }
  return out;
}

// Per shape, each method's scores averaged over its trainings (one row per method; the
// counts: the worst training's).
std::vector<ShapeResult> meanOverTrainings(const std::vector<ShapeResult>& results) {
  std::vector<ShapeResult> out;
  for (const ShapeResult& r : results) {
    ShapeResult mean{r.shape, {}};
    std::vector<int> counts;
    for (const MethodScores& m : r.methods) {
      auto it = std::find_if(mean.methods.begin(), mean.methods.end(),
                             [&](const MethodScores& x) { return x.method == m.method; });
      if (it == mean.methods.end()) {
        mean.methods.push_back(m);
        counts.push_back(1);
        continue;
      }
      const std::size_t k = static_cast<std::size_t>(it - mean.methods.begin());
      TestScores& s = it->scores;
      TestScores::members([&](const char*, auto member) {
        if constexpr (isDouble<decltype(s.*member)>) {
          s.*member += m.scores.*member;
        } else {
          s.*member = std::min(s.*member, m.scores.*member);
        }
      });
      it->components += m.components;
      it->train_seconds += m.train_seconds;
      it->query_seconds += m.query_seconds;
      ++counts[k];
    }
    for (std::size_t k = 0; k < mean.methods.size(); ++k) {
      MethodScores& m = mean.methods[k];
      const double n = counts[k];
      TestScores::members([&](const char*, auto member) {
        if constexpr (isDouble<decltype(m.scores.*member)>) m.scores.*member /= n;
      });
      m.components = static_cast<int>(std::lround(m.components / n));
      m.train_seconds /= n;
      m.query_seconds /= n;
    }
    out.push_back(std::move(mean));
  }
  return out;
}

std::string overallTable(const std::vector<std::pair<Method, Overall>>& rows, bool with_published) {
  std::ostringstream s;
  s << "| method | shapes x trainings | RMSE | edot | DTWD | RMS error | DTWD from the 20th sample | swept "
       "area | "
       "converged from test starts | grid converged, mean / worst shape | training s | query us |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [name, o] : rows) {
    const TestScores& m = o.mean;
    s << "| " << methodName(name) << " | " << o.shapes << " x " << o.rows / std::max(o.shapes, 1) << " | "
      << fixed(m.rmse, 3) << " ± " << fixed(o.spread.rmse, 2) << " | " << fixed(m.edot, 4) << " ± "
      << fixed(o.spread.edot, 3) << " | " << fixed(m.dtwd, 0) << " ± " << fixed(o.spread.dtwd, 0) << " | "
      << fixed(m.rms_error, 3) << " | " << fixed(m.dtwd_from_20th, 0) << " | " << fixed(m.swept_area, 0)
      << " | " << m.converged_tests << " / " << o.test_starts << " | " << fixed(100 * m.grid_converged, 1)
      << " % / " << fixed(100 * o.grid_min, 0) << " % | " << significant(o.train_s, 3) << " | "
      << fixed(o.query_us, 2) << " |\n";
  }
  if (with_published) {
    for (const PublishedFigure& p : kPublished) {
      s << "| published: " << p.method << " | 26 | " << p.rmse << " | " << p.edot << " | " << p.dtwd
        << " | | | | | | | |\n";
    }
  }
  return s.str();
}

}  // namespace

std::string resultsMarkdown(const std::vector<ShapeResult>& results, const BenchmarkOptions& o) {
  std::ostringstream s;
  s << "# LASA benchmark: the project's virtual potential field (VPF) against SEDS and LPV-DS\n\n"
    << "Protocol: demonstrations 1-4 train, 5-7 test, every 2nd sample. VPF (mean) encodes the "
       "sample-by-sample mean of demonstrations 1-4 (the paper's choice); VPF (best single) the training "
       "demonstration whose field has the smallest velocity RMSE over all training samples. VPF: Lambda_L = "
    << o.vpf.lambda << " I 1/s, v_th = " << o.vpf.speed_factor
    << " x the encoded demonstration's top speed. SEDS: "
    << (o.seds.components > 0 ? std::to_string(o.seds.components)
                              : "BIC elbow over 1.." + std::to_string(o.seds.max_components))
    << " Gaussians over [x; xdot], the authors' start, "
    << (o.seds.objective == SedsObjective::MeanSquaredError ? "MSE" : "likelihood")
    << " objective, SLSQP with analytic gradients, " << o.seds.evaluations
    << " evaluations, eigenvalue margin " << o.seds.margin
    << ". LPV-DS: position GMM, K at the BIC minimum over 1.." << o.lpv_ds.max_components
    << " on every 4th sample, A_k by an SDP (DSDP) under "
    << (o.lpv_ds.constraint == LpvDsConstraint::O1 ? "O1 (A_k + A_k^T < 0)"
        : o.lpv_ds.constraint == LpvDsConstraint::O3
            ? "O3 (A_k^T P + P A_k < 0, P from the data)"
            : "O1 and O3, the one with the smaller training error kept")
    << ". Reproductions: forward Euler, dt " << kEulerStep << " s, at most " << kMaxSteps
    << " steps, from the 20th kept sample of each test demonstration; converged = within " << kArrivalRadius
    << " unit of the target. Grid: " << o.grid << " x " << o.grid
    << " starts over the demonstrations' bounding box grown by 25 % per side. RMSE, edot and DTWD are "
       "computed as the published figures are (sim/lasa/README.md): RMSE the mean over test samples of "
       "|error| / sqrt(2); DTWD each whole test demonstration against the reproduction from its 20th kept "
       "sample, the three simulated together until every velocity component is below "
    << kStopSpeed << " for " << kStopSteps << " steps or " << kMaxStates
    << " states. Beside them the benchmark's own: the RMS error sqrt(mean |error|^2) and the DTWD from the "
       "20th sample. DTWD and swept area are means over the three test demonstrations, then over shapes. "
       "Units: the dataset's (mm), s.\n\n";
  const auto single = overall(results, true);
  if (!single.empty()) {
    s << "## Overall, single-pattern shapes (the published figures' set)\n\n"
      << overallTable(single, true) << "\n";
  }
  if (!single.empty()) {
    // Each baseline's RMSE against its published figure and the target it was built to meet.
    struct Target {
      Method ours;
      const PublishedFigure& published;
      double tolerance;
    };
    const Target targets[] = {{Method::kSeds, kPublished[0], 0.05},
                              {Method::kLpvDs, kPublished[1], 0.05},
                              {Method::kLpvDsPcGmm, kPublished[2], 0.10}};
    s << "## The baselines against their published figures (RMSE; single-pattern shapes)\n\n"
         "| ours | published | ours | published | ratio | target | met |\n|---|---|---|---|---|---|---|\n";
    for (const Target& t : targets) {
      const auto it =
          std::find_if(single.begin(), single.end(), [&](const auto& p) { return p.first == t.ours; });
      if (it == single.end()) continue;
      const double ratio = it->second.mean.rmse / t.published.rmse;
      s << "| " << methodName(t.ours) << " | " << t.published.method << " | "
        << fixed(it->second.mean.rmse, 3) << " | " << t.published.rmse << " | " << fixed(ratio, 3)
        << " | <= " << fixed(1.0 + t.tolerance, 2) << " | " << (ratio <= 1.0 + t.tolerance ? "yes" : "no")
        << " |\n";
    }
    s << "\n";
  }
  s << "## Overall, every evaluated shape\n\n" << overallTable(overall(results, false), false) << "\n";
  const std::vector<ShapeResult> per_shape = meanOverTrainings(results);
  s << "## SEDS on Leaf_1 and Leaf_2 beside its published figures\n\n| shape | RMSE (ours / published) | "
       "DTWD "
       "(ours / published) |\n|---|---|---|\n";
  for (const PublishedShapeFigure& p : kPublishedSeds) {
    for (const ShapeResult& r : per_shape) {
      if (r.shape != p.shape) continue;
      const MethodScores& m = r.methods.front();
      s << "| " << p.shape << " | " << fixed(m.scores.rmse, 2) << " / " << p.rmse << " | "
        << fixed(m.scores.dtwd, 0) << " / " << p.dtwd << " |\n";
    }
  }
  // Where each VPF is better (lower) than each baseline's mean over its trainings, per metric.
  s << "\n## Single-pattern shapes where the VPF is better than a baseline (means over its trainings)\n\n"
       "| VPF | baseline | RMSE | edot | DTWD | of shapes |\n|---|---|---|---|---|---|\n";
  for (const Method vpf : kVpfs) {
    for (const Method baseline : kBaselines) {
      int rmse = 0, edot = 0, dtwd = 0, shapes = 0;
      for (const ShapeResult& r : per_shape) {
        if (!singlePattern(r.shape)) continue;
        const auto find = [&r](Method name) {
          return std::find_if(r.methods.begin(), r.methods.end(),
                              [name](const MethodScores& m) { return m.method == name; });
        };
        const auto v = find(vpf), b = find(baseline);
        if (v == r.methods.end() || b == r.methods.end()) continue;
        ++shapes;
        rmse += v->scores.rmse < b->scores.rmse;
        edot += v->scores.edot < b->scores.edot;
        dtwd += v->scores.dtwd < b->scores.dtwd;
      }
      s << "| " << methodName(vpf) << " | " << methodName(baseline) << " | " << rmse << " | " << edot << " | "
        << dtwd << " | " << shapes << " |\n";
    }
  }
  s << "\n## Per shape\n\n| shape | method | demonstration | components | RMSE | edot | DTWD | RMS error | "
       "DTWD from the 20th | swept area | converged tests | grid converged | training s | query us |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ShapeResult& r : per_shape) {
    for (const MethodScores& m : r.methods) {
      s << "| " << r.shape << " | " << methodName(m.method) << " | " << m.demonstration << " | "
        << m.components << " | " << fixed(m.scores.rmse, 3) << " | " << fixed(m.scores.edot, 4) << " | "
        << fixed(m.scores.dtwd, 0) << " | " << fixed(m.scores.rms_error, 3) << " | "
        << fixed(m.scores.dtwd_from_20th, 0) << " | " << fixed(m.scores.swept_area, 0) << " | "
        << m.scores.converged_tests << " / 3 | " << fixed(100 * m.scores.grid_converged, 0) << " % | "
        << significant(m.train_seconds, 3) << " | " << fixed(1e6 * m.query_seconds, 2) << " |\n";
    }
  }
  return s.str();
}

std::string overallText(const std::vector<ShapeResult>& results) {
  return overallTable(overall(results, false), false);
}

}  // namespace tandem::lasa
