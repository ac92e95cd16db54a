// Published reference figures for the comparison, as given in ../shared/data/lasa/NOTES.md
// (from the LPV-DS authors' public evaluation files: 26 single-pattern shapes,
// demonstrations 1-4 train, 5-7 test). Facts used with their source named, not code.
#pragma once

namespace tandem::lasa {

struct PublishedFigure {
  const char* method;
  double rmse, edot, dtwd;
};

constexpr PublishedFigure kPublished[] = {
    {"SEDS", 6.344, 0.0992, 3954},
    {"LPV-DS, EM-GMM, best of O1-O3", 6.520, 0.079, 1990},
    {"LPV-DS, PC-GMM, best of O1-O3", 5.193, 0.062, 1749},
};

// SEDS on single shapes (test demonstrations): RMSE and DTWD.
struct PublishedShapeFigure {
  const char* shape;
  double rmse, dtwd;
};
constexpr PublishedShapeFigure kPublishedSeds[] = {{"Leaf_1", 5.81, 7768}, {"Leaf_2", 3.35, 6025}};

}  // namespace tandem::lasa
