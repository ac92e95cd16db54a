// tandem-lasa: the LASA handwriting benchmark of the project's motion generator against
// SEDS and LPV-DS (the paper's Fig. 4, on every shape and with numbers).
//
//   tandem-lasa --out DIR [--data FOLDER] [--shapes A,B,...] [--figures A,B,...]
//               [--trainings N] [--jobs J]
//
// Writes DIR/results.csv (one row per shape, method and training), DIR/results.md (the
// per-shape and overall tables beside the published figures: means over the trainings,
// spreads over shapes and trainings), DIR/results.json, and for each figure
// shape DIR/fig4/<shape>/fig4.png with its data (streamlines, demonstrations,
// reproductions). Progress goes to stderr.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <thread>

#include "benchmark.hpp"
#include "gnuplot.hpp"
#include "published.hpp"
#include "streamlines.hpp"
#include "tandem_codegen/lasa.hpp"
#include "tandem_codegen/output.hpp"

namespace fs = std::filesystem;
using namespace tandem::lasa;

namespace {

std::vector<std::string> allShapes(const std::string& folder) {
  std::vector<std::string> shapes = tandem::codegen::lasaShapes(folder);
  if (shapes.empty()) throw std::runtime_error(folder + ": no LASA .mat files");
  return shapes;
}

std::string significant(double v, int digits) {
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

bool singlePattern(const std::string& shape) { return shape.rfind("Multi_Models", 0) != 0; }

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

struct ShapeResult {
  std::string shape;
  std::vector<MethodScores> methods;
};

std::string csvText(const std::vector<ShapeResult>& results) {
  std::ostringstream s;
  s << std::setprecision(8)
    << "shape,single_pattern,method,demonstration,training,components,train_s,query_us,rmse,edot,dtwd,rms_"
       "error,"
       "dtwd_from_20th,swept_area,converged_tests,test_starts,grid_converged,grid_starts\n";
  for (const ShapeResult& r : results) {
    for (const MethodScores& m : r.methods) {
      s << r.shape << ',' << singlePattern(r.shape) << ',' << m.method << ',' << m.demonstration << ','
        << m.training << ',' << m.components << ',' << m.train_seconds << ',' << 1e6 * m.query_seconds << ','
        << m.scores.rmse << ',' << m.scores.edot << ',' << m.scores.dtwd << ',' << m.scores.rms_error << ','
        << m.scores.dtwd_from_20th << ',' << m.scores.swept_area << ',' << m.scores.converged_tests << ",3,"
        << m.scores.grid_converged << ',' << m.scores.grid_starts << '\n';
    }
  }
  return s.str();
}

struct Overall {
  int shapes = 0, rows = 0, converged_tests = 0, test_starts = 0;
  double rmse_sq = 0, edot_sq = 0, dtwd_sq = 0;              // sums of squares (the spreads)
  double rmse_spread = 0, edot_spread = 0, dtwd_spread = 0;  // over shapes and trainings
  double rmse = 0, edot = 0, dtwd = 0, rms_error = 0, dtwd_from_20th = 0, swept_area = 0, train_s = 0,
         query_us = 0;
  double grid_min = 1.0, grid_mean = 0.0;
};

// Means per method (in the order methods appear) over every shape and training, or the
// single-pattern shapes'; the spreads (standard deviations) over the same rows, as the
// published figures give theirs.
std::vector<std::pair<std::string, Overall>> overall(const std::vector<ShapeResult>& results,
                                                     bool single_only) {
  std::vector<std::pair<std::string, Overall>> out;
  for (const ShapeResult& r : results) {
    if (single_only && !singlePattern(r.shape)) continue;
    for (const MethodScores& m : r.methods) {
      auto it = std::find_if(out.begin(), out.end(), [&](const auto& p) { return p.first == m.method; });
      if (it == out.end()) it = out.insert(out.end(), {m.method, Overall{}});
      Overall& o = it->second;
      if (m.training == 0) ++o.shapes;
      ++o.rows;
      o.rmse_sq += m.scores.rmse * m.scores.rmse;
      o.edot_sq += m.scores.edot * m.scores.edot;
      o.dtwd_sq += m.scores.dtwd * m.scores.dtwd;
      o.rmse += m.scores.rmse;
      o.edot += m.scores.edot;
      o.dtwd += m.scores.dtwd;
      o.rms_error += m.scores.rms_error;
      o.dtwd_from_20th += m.scores.dtwd_from_20th;
      o.swept_area += m.scores.swept_area;
      o.train_s += m.train_seconds;
      o.query_us += 1e6 * m.query_seconds;
      o.converged_tests += m.scores.converged_tests;
      o.test_starts += 3;
      o.grid_min = std::min(o.grid_min, m.scores.grid_converged);
      o.grid_mean += m.scores.grid_converged;
    }
  }
  for (auto& [name, o] : out) {
    const double n = o.rows;
    o.rmse /= n, o.edot /= n, o.dtwd /= n, o.rms_error /= n, o.dtwd_from_20th /= n, o.swept_area /= n,
        o.train_s /= n, o.query_us /= n, o.grid_mean /= n;
    const auto spread = [n](double sq, double mean) {
      return std::sqrt(std::max(0.0, sq / n - mean * mean));
    };
    o.rmse_spread = spread(o.rmse_sq, o.rmse);
    o.edot_spread = spread(o.edot_sq, o.edot);
    o.dtwd_spread = spread(o.dtwd_sq, o.dtwd);
  }
  return out;
}

// Per shape, each method's scores averaged over its trainings (one row per method).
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
      const TestScores& t = m.scores;
      s.rmse += t.rmse, s.edot += t.edot, s.dtwd += t.dtwd, s.rms_error += t.rms_error;
      s.dtwd_from_20th += t.dtwd_from_20th, s.swept_area += t.swept_area,
          s.grid_converged += t.grid_converged;
      s.converged_tests = std::min(s.converged_tests, t.converged_tests);  // the worst training
      it->components += m.components;
      it->train_seconds += m.train_seconds;
      it->query_seconds += m.query_seconds;
      ++counts[k];
    }
    for (std::size_t k = 0; k < mean.methods.size(); ++k) {
      MethodScores& m = mean.methods[k];
      const double n = counts[k];
      TestScores& s = m.scores;
      s.rmse /= n, s.edot /= n, s.dtwd /= n, s.rms_error /= n, s.dtwd_from_20th /= n, s.swept_area /= n,
          s.grid_converged /= n;
      m.components = static_cast<int>(std::lround(m.components / n));
      m.train_seconds /= n;
      m.query_seconds /= n;
    }
    out.push_back(std::move(mean));
  }
  return out;
}

std::string overallTable(const std::vector<std::pair<std::string, Overall>>& rows, bool with_published) {
  std::ostringstream s;
  s << "| method | shapes x trainings | RMSE | edot | DTWD | RMS error | DTWD from the 20th sample | swept "
       "area | "
       "converged from test starts | grid converged, mean / worst shape | training s | query us |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [name, o] : rows) {
    s << "| " << name << " | " << o.shapes << " x " << o.rows / std::max(o.shapes, 1) << " | "
      << fixed(o.rmse, 3) << " ± " << fixed(o.rmse_spread, 2) << " | " << fixed(o.edot, 4) << " ± "
      << fixed(o.edot_spread, 3) << " | " << fixed(o.dtwd, 0) << " ± " << fixed(o.dtwd_spread, 0) << " | "
      << fixed(o.rms_error, 3) << " | " << fixed(o.dtwd_from_20th, 0) << " | " << fixed(o.swept_area, 0)
      << " | " << o.converged_tests << " / " << o.test_starts << " | " << fixed(100 * o.grid_mean, 1)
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

std::string markdown(const std::vector<ShapeResult>& results, const BenchmarkOptions& o) {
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
      const char* ours;
      const PublishedFigure& published;
      double tolerance;
    };
    const Target targets[] = {{"SEDS", kPublished[0], 0.05},
                              {"LPV-DS", kPublished[1], 0.05},
                              {"LPV-DS (PC-GMM)", kPublished[2], 0.10}};
    s << "## The baselines against their published figures (RMSE; single-pattern shapes)\n\n"
         "| ours | published | ours | published | ratio | target | met |\n|---|---|---|---|---|---|---|\n";
    for (const Target& t : targets) {
      const auto it =
          std::find_if(single.begin(), single.end(), [&](const auto& p) { return p.first == t.ours; });
      if (it == single.end()) continue;
      const double ratio = it->second.rmse / t.published.rmse;
      s << "| " << t.ours << " | " << t.published.method << " | " << fixed(it->second.rmse, 3) << " | "
        << t.published.rmse << " | " << fixed(ratio, 3) << " | <= " << fixed(1.0 + t.tolerance, 2) << " | "
        << (ratio <= 1.0 + t.tolerance ? "yes" : "no") << " |\n";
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
  for (const char* vpf : {"VPF (mean)", "VPF (best single)", "VPF (cross-validated mean)"}) {
    for (const char* baseline : {"SEDS", "LPV-DS", "LPV-DS (PC-GMM)"}) {
      int rmse = 0, edot = 0, dtwd = 0, shapes = 0;
      for (const ShapeResult& r : per_shape) {
        if (!singlePattern(r.shape)) continue;
        const auto find = [&r](const char* name) {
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
      s << "| " << vpf << " | " << baseline << " | " << rmse << " | " << edot << " | " << dtwd << " | "
        << shapes << " |\n";
    }
  }
  s << "\n## Per shape\n\n| shape | method | demonstration | components | RMSE | edot | DTWD | RMS error | "
       "DTWD from the 20th | swept area | converged tests | grid converged | training s | query us |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ShapeResult& r : per_shape) {
    for (const MethodScores& m : r.methods) {
      s << "| " << r.shape << " | " << m.method << " | " << m.demonstration << " | " << m.components << " | "
        << fixed(m.scores.rmse, 3) << " | " << fixed(m.scores.edot, 4) << " | " << fixed(m.scores.dtwd, 0)
        << " | " << fixed(m.scores.rms_error, 3) << " | " << fixed(m.scores.dtwd_from_20th, 0) << " | "
        << fixed(m.scores.swept_area, 0) << " | " << m.scores.converged_tests << " / 3 | "
        << fixed(100 * m.scores.grid_converged, 0) << " % | " << significant(m.train_seconds, 3) << " | "
        << fixed(1e6 * m.query_seconds, 2) << " |\n";
    }
  }
  return s.str();
}

nlohmann::json jsonOf(const std::vector<ShapeResult>& results) {
  nlohmann::json j = nlohmann::json::array();
  for (const ShapeResult& r : results) {
    for (const MethodScores& m : r.methods) {
      j.push_back({{"shape", r.shape},
                   {"method", m.method},
                   {"demonstration", m.demonstration},
                   {"training", m.training},
                   {"components", m.components},
                   {"train_s", m.train_seconds},
                   {"query_s", m.query_seconds},
                   {"rmse", m.scores.rmse},
                   {"edot", m.scores.edot},
                   {"dtwd", m.scores.dtwd},
                   {"rms_error", m.scores.rms_error},
                   {"dtwd_from_20th", m.scores.dtwd_from_20th},
                   {"swept_area", m.scores.swept_area},
                   {"converged_tests", m.scores.converged_tests},
                   {"grid_converged", m.scores.grid_converged}});
    }
  }
  return j;
}

// Fig. 4 for one shape: per method its streamlines, the demonstrations, the encoded
// demonstration (VPF) and the reproductions from every demonstration's start.
void writeFigure(const std::string& dir, const ShapeSplit& split, const std::vector<LearnedField>& fields) {
  fs::create_directories(dir);
  Vec2 low, high;
  boundingBox(split, 0.1, low, high);
  std::vector<std::vector<Vec2>> demos;
  for (const auto* set : {&split.train, &split.test}) {
    for (const Trajectory& tr : *set) demos.push_back(tr.x);
  }
  tandem::codegen::writeAtomically(dir + "/demonstrations.dat", curvesText(demos));
  for (std::size_t m = 0; m < fields.size(); ++m) {
    const std::string k = std::to_string(m);
    const auto lines = streamlines(fields[m].field, low, high, 18);
    std::vector<std::vector<Vec2>> curves, reproductions;
    for (const auto& l : lines) curves.push_back(l.points);
    for (const auto& d : demos) reproductions.push_back(reproduce(fields[m].field, d.front(), split.target));
    tandem::codegen::writeAtomically(dir + "/streamlines_" + k + ".dat", curvesText(curves));
    tandem::codegen::writeAtomically(dir + "/arrows_" + k + ".dat",
                                     arrowsText(lines, 0.02 * (high - low).norm()));
    tandem::codegen::writeAtomically(dir + "/reproductions_" + k + ".dat", curvesText(reproductions));
    std::vector<std::vector<Vec2>> encoded;
    if (!fields[m].encoded.empty()) encoded.push_back(fields[m].encoded);
    tandem::codegen::writeAtomically(dir + "/encoded_" + k + ".dat", curvesText(encoded));
  }
  tandem::sim::GnuplotCall plot(TANDEM_SOURCE_DIR + std::string("/sim/lasa/plot_fig4.gp"));
  plot.text("dir", dir).text("shape", split.shape);
  plot.number("xlo", low.x()).number("xhi", high.x()).number("ylo", low.y()).number("yhi", high.y());
  for (std::size_t m = 0; m < fields.size(); ++m) plot.text("t" + std::to_string(m), fields[m].method);
  plot.run();
}

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream s(list);
  for (std::string item; std::getline(s, item, ',');) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string data = tandem::codegen::lasaFolder(std::string(TANDEM_SOURCE_DIR) + "/../shared/data/lasa");
  std::string out, shapes_list, figures_list = "Leaf_1,Leaf_2,Sshape,Snake,Worm,heee";
  BenchmarkOptions options;
  CLI::App app{"The LASA benchmark: the project's motion generator against SEDS and LPV-DS"};
  app.add_option("--out", out, "output folder (created)")->required();
  app.add_option("--data", data, "the dataset's folder (default $TANDEM_LASA_DIR or ../shared/data/lasa)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--shapes", shapes_list, "comma-separated shapes (default: every .mat in --data)");
  app.add_option("--figures", figures_list, "shapes to draw as Fig. 4 (among those evaluated)");
  app.add_option("--grid", options.grid, "convergence grid: n x n starts")->check(CLI::Range(1, 100));
  app.add_option("--lambda", options.vpf.lambda, "VPF feedback gain Lambda_L (1/s)")
      ->check(CLI::Range(1e-3, 1e3));
  app.add_option("--speed-factor", options.vpf.speed_factor, "VPF v_th / top demonstrated speed")
      ->check(CLI::Range(0.1, 100.0));
  app.add_option("--seds-components", options.seds.components, "SEDS Gaussians (0: the BIC elbow)")
      ->check(CLI::Range(0, 20));
  app.add_option("--seds-max-components", options.seds.max_components, "SEDS: the BIC elbow's largest K")
      ->check(CLI::Range(3, 30));
  const std::map<std::string, SedsObjective> objectives{{"mse", SedsObjective::MeanSquaredError},
                                                        {"likelihood", SedsObjective::Likelihood}};
  app.add_option("--seds-objective", options.seds.objective, "SEDS objective: mse or likelihood")
      ->transform(CLI::CheckedTransformer(objectives, CLI::ignore_case));
  app.add_option("--seds-evaluations", options.seds.evaluations, "SLSQP budget of SEDS")
      ->check(CLI::Range(10, 1000000));
  app.add_option("--seds-min-width", options.seds.min_width,
                 "SEDS: smallest standard deviation of a Gaussian (the data's RMS extent is 1)")
      ->check(CLI::Range(1e-4, 0.5));
  app.add_option("--seds-margin", options.seds.margin,
                 "SEDS: lambda_max(A_k + A_k^T) <= -margin (normalized units)")
      ->check(CLI::Range(1e-6, 10.0));
  app.add_option("--evaluations", options.lpv_ds.evaluations, "LPV-DS: COBYLA budget of P (O3)")
      ->check(CLI::Range(10, 1000000));
  app.add_option("--pc-alpha", options.lpv_ds.pc_gmm.alpha, "PC-GMM: the ddCRP's self-link weight")
      ->check(CLI::Range(1e-6, 1e6));
  app.add_option("--pc-length-scale", options.lpv_ds.pc_gmm.length_scale,
                 "PC-GMM: the similarity's length scale (the data's RMS extent is 1)")
      ->check(CLI::Range(1e-3, 10.0));
  app.add_option("--pc-prior-width", options.lpv_ds.pc_gmm.prior_width,
                 "PC-GMM: the NIW prior's cluster width (same units)")
      ->check(CLI::Range(1e-3, 10.0));
  app.add_option("--pc-sweeps", options.lpv_ds.pc_gmm.sweeps, "PC-GMM: Gibbs sweeps")
      ->check(CLI::Range(1, 10000));
  app.add_option("--lpv-margin", options.lpv_ds.margin,
                 "LPV-DS: lambda_max(A_k^T P + P A_k) <= -margin (normalized units)")
      ->check(CLI::Range(1e-6, 10.0));
  app.add_option("--lpv-max-components", options.lpv_ds.max_components, "LPV-DS: BIC's largest K")
      ->check(CLI::Range(1, 30));
  const std::map<std::string, LpvDsConstraint> constraints{
      {"o1", LpvDsConstraint::O1}, {"o3", LpvDsConstraint::O3}, {"best", LpvDsConstraint::BestOfO1O3}};
  app.add_option("--lpv-constraint", options.lpv_ds.constraint, "LPV-DS: o1, o3 or best (of the two)")
      ->transform(CLI::CheckedTransformer(constraints, CLI::ignore_case));
  app.add_option("--trainings", options.trainings, "SEDS and LPV-DS trainings per shape (seeds 1, 2, ...)")
      ->check(CLI::Range(1, 100));
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  app.add_option("--jobs", jobs, "shapes learned in parallel (default: the cores)")
      ->check(CLI::Range(1, 256));
  CLI11_PARSE(app, argc, argv);

  try {
    const std::vector<std::string> shapes = shapes_list.empty() ? allShapes(data) : split(shapes_list);
    const std::vector<std::string> figures = split(figures_list);
    fs::create_directories(out);
    const auto started = std::chrono::steady_clock::now();
    // Shapes in parallel (`jobs` workers), each learned and scored alone; results in the
    // shapes' order, progress as each shape is done. The first error stops the others.
    std::vector<ShapeResult> results(shapes.size());
    std::vector<std::optional<std::pair<ShapeSplit, std::vector<LearnedField>>>> drawn(shapes.size());
    std::atomic<std::size_t> next{0};
    std::atomic<bool> failed{false};
    std::mutex progress;
    std::size_t done = 0;
    std::string error;
    const auto work = [&] {
      for (std::size_t i = next++; i < shapes.size() && !failed; i = next++) {
        try {
          const std::string& shape = shapes[i];
          const ShapeSplit sp = splitShape(shape, tandem::codegen::readLasa(data + "/" + shape + ".mat"));
          std::vector<LearnedField> fields = learnFields(sp, options);
          ShapeResult r{shape, {}};
          std::ostringstream line;
          for (const LearnedField& f : fields) {
            r.methods.push_back(scoreField(f, sp, options.grid));
            if (f.training == 0) {
              line << " " << f.method << " RMSE " << fixed(r.methods.back().scores.rmse, 2) << " ("
                   << fixed(f.train_seconds, 2) << " s);";
            }
          }
          results[i] = std::move(r);
          if (std::find(figures.begin(), figures.end(), shape) != figures.end()) {
            drawn[i] = std::make_pair(sp, std::move(fields));
          }
          const std::lock_guard<std::mutex> lock(progress);
          std::cerr << "[" << ++done << "/" << shapes.size() << "] " << shape << ":" << line.str() << "\n";
        } catch (const std::exception& e) {
          const std::lock_guard<std::mutex> lock(progress);
          if (!failed.exchange(true)) error = e.what();
        }
      }
    };
    std::vector<std::thread> workers;
    for (int w = 0; w < std::min<int>(jobs, static_cast<int>(shapes.size())); ++w) workers.emplace_back(work);
    for (std::thread& t : workers) t.join();
    if (failed) throw std::runtime_error(error);
    tandem::codegen::writeAtomically(out + "/results.csv", csvText(results));
    tandem::codegen::writeAtomically(out + "/results.md", markdown(results, options));
    tandem::codegen::writeAtomically(out + "/results.json", jsonOf(results).dump(2) + "\n");
    std::cout << overallTable(overall(results, false), false);
    std::cout << "tandem-lasa: " << shapes.size() << " shapes in "
              << fixed(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(), 1)
              << " s; " << out << "/results.md, results.csv, results.json\n";
    for (const auto& d : drawn) {
      if (!d) continue;
      std::vector<LearnedField> first;  // the first training of each method
      for (const LearnedField& f : d->second) {
        if (f.training == 0 && f.method != "VPF (cross-validated mean)" && f.method != "LPV-DS (PC-GMM)")
          first.push_back(f);  // Fig. 4's four
      }
      writeFigure(out + "/fig4/" + d->first.shape, d->first, first);
      std::cout << "tandem-lasa: figure " << out << "/fig4/" << d->first.shape << "/fig4.png\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "\ntandem-lasa: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
