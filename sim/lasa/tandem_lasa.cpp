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

#include "tandem/codegen/lasa.hpp"
#include "tandem/codegen/output.hpp"
#include "tandem/lasa/benchmark.hpp"
#include "tandem/lasa/report.hpp"
#include "tandem/lasa/streamlines.hpp"
#include "tandem/sim/gnuplot.hpp"

namespace fs = std::filesystem;
using namespace tandem::lasa;

namespace {

std::vector<std::string> allShapes(const std::string& folder) {
  std::vector<std::string> shapes = tandem::codegen::lasaShapes(folder);
  if (shapes.empty()) throw std::runtime_error(folder + ": no LASA .mat files");
  return shapes;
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
  for (std::size_t m = 0; m < fields.size(); ++m)
    plot.text("t" + std::to_string(m), methodName(fields[m].method));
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

// A figure's shape: its split and its fields.
using Drawn = std::optional<std::pair<ShapeSplit, std::vector<LearnedField>>>;

// The shapes learned and scored, `jobs` at a time; results in the shapes' order, progress
// as each shape is done, and the fields of the `figures` shapes kept. The first error stops
// the others and is thrown.
std::vector<ShapeResult> evaluateShapes(const std::vector<std::string>& shapes, const std::string& data,
                                        const BenchmarkOptions& options,
                                        const std::vector<std::string>& figures, int jobs,
                                        std::vector<Drawn>& drawn) {
  std::vector<ShapeResult> results(shapes.size());
  drawn.assign(shapes.size(), Drawn{});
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
            line << " " << methodName(f.method) << " RMSE " << fixed(r.methods.back().scores.rmse, 2) << " ("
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
  return results;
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
    std::vector<Drawn> drawn;
    const std::vector<ShapeResult> results = evaluateShapes(shapes, data, options, figures, jobs, drawn);
    tandem::codegen::writeAtomically(out + "/results.csv", resultsCsv(results));
    tandem::codegen::writeAtomically(out + "/results.md", resultsMarkdown(results, options));
    tandem::codegen::writeAtomically(out + "/results.json", resultsJson(results).dump(2) + "\n");
    std::cout << overallText(results);
    std::cout << "tandem-lasa: " << shapes.size() << " shapes in "
              << fixed(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(), 1)
              << " s; " << out << "/results.md, results.csv, results.json\n";
    for (const auto& d : drawn) {
      if (!d) continue;
      std::vector<LearnedField> first;  // the first training of each method
      for (const LearnedField& f : d->second) {
        if (f.training == 0 && f.method != Method::kVpfCrossValidated && f.method != Method::kLpvDsPcGmm)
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
