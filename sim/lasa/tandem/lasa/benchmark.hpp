// One shape of the LASA benchmark: the six fields learned from the training demonstrations
// (method.hpp: SEDS, LPV-DS with two mixtures, and the project's generator on the mean
// demonstration, on the single best one and cross-validated), timed, and scored on the test
// demonstrations.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "tandem/lasa/evaluation.hpp"
#include "tandem/lasa/lpv_ds.hpp"
#include "tandem/lasa/method.hpp"
#include "tandem/lasa/seds.hpp"
#include "tandem/lasa/vpf_field.hpp"

namespace tandem::lasa {

struct BenchmarkOptions {
  SedsOptions seds;
  LpvDsOptions lpv_ds;
  VpfOptions vpf;
  int grid = 10;      // convergence from grid x grid starts
  int trainings = 1;  // SEDS and LPV-DS trained this often per shape (seeds seed, seed + 1, ...)
  // The cross-validated VPF's candidates (Lambda_L in 1/s, v_th / top speed).
  std::vector<double> cv_lambdas{0.5, 1.0, 2.0, 4.0}, cv_speed_factors{1.0, 1.5, 2.0, 3.0};
};

struct LearnedField {
  Method method = Method::kSeds;
  std::string demonstration;  // what it was learned from
  int training = 0;           // which of the trainings (0 for the VPF: deterministic, once)
  int components = 0;         // Gaussians (SEDS, LPV-DS); demonstration samples (VPF)
  double train_seconds = 0.0;
  Field field;
  std::shared_ptr<const void> owner;  // keeps what `field` refers to alive
  std::vector<Vec2> encoded;          // the demonstration a VPF encodes (empty otherwise)
};

struct MethodScores {
  Method method = Method::kSeds;
  std::string demonstration;
  int training = 0;
  int components = 0;
  double train_seconds = 0.0, query_seconds = 0.0;  // learning; one evaluation of f
  TestScores scores;
};

// The fields of a shape, each timed: the baselines once per training (their seeds advanced
// by the training's index), then the three VPFs once.
std::vector<LearnedField> learnFields(const ShapeSplit& split, const BenchmarkOptions& options);

// Scores and the time per query (mean over repeated passes over the test samples).
MethodScores scoreField(const LearnedField& learned, const ShapeSplit& split, int grid);

}  // namespace tandem::lasa
