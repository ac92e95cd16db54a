// The LPV-DS authors' split of one LASA shape (their evaluation protocol; "protocol" alone
// names the link's wire format, firmware/protocol): demonstrations 1-4 train,
// 5-7 test, every 2nd sample kept (Figueroa and Billard, CoRL 2018, and their public
// evaluation code's conventions as summarized in ../shared/data/lasa/NOTES.md).
#pragma once

#include <string>
#include <vector>

#include "tandem/codegen/lasa.hpp"
#include "tandem/lasa/mixture_ds.hpp"

namespace tandem::lasa {

// One demonstration after subsampling: positions, velocities and times (from 0).
struct Trajectory {
  std::vector<Vec2> x, v;
  std::vector<double> t;
};

struct ShapeSplit {
  std::string shape;
  std::vector<Trajectory> train, test;  // demonstrations 1-4 and 5-7
  std::vector<Vec2> train_x, train_v;   // all training samples, concatenated
  std::vector<Vec2> test_x, test_v;     // all test samples, concatenated
  // The test demonstrations as the published figures keep them (every 2nd sample from the
  // first: the last kept one is still moving), and their samples concatenated.
  std::vector<Trajectory> published_test;
  std::vector<Vec2> published_test_x, published_test_v;
  Vec2 target = Vec2::Zero();  // where every demonstration ends
};

constexpr int kTrainDemos = 4;
constexpr int kSubsample = 2;
// The reproduction starts at this kept sample of a test demonstration (0-based 19: the
// "20th kept sample" of the protocol).
constexpr int kReproductionStart = 19;

// Splits a shape's seven demonstrations. Throws std::invalid_argument naming the shape
// if it does not have seven.
ShapeSplit splitShape(const std::string& shape, const std::vector<codegen::LasaDemo>& demos);

// Every 2nd sample of one demonstration from its first. Ending::Last replaces the final kept
// sample by the demonstration's last (the target, at rest: the training data);
// Ending::AsPublished keeps MATLAB's 1:2:end, as the published figures do (the test metrics).
enum class Ending { Last, AsPublished };
Trajectory subsample(const codegen::LasaDemo& demo, Ending ending = Ending::Last);

}  // namespace tandem::lasa
