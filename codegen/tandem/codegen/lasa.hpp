// Reads the LASA handwriting dataset's original MATLAB files (never copied into the
// project) and makes demonstrations from them.
//
// A shape file holds `demos`, a cell of 7 structs with `pos` (2 x 1000), `vel` (2 x 1000),
// `t` (1 x 1000). Units as published (mm by the usual reading; no unit is stated).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "tandem/codegen/demonstration_csv.hpp"
#include "tandem/types.hpp"

namespace tandem::codegen {

struct LasaDemo {
  std::vector<double> t;
  std::vector<std::array<double, 2>> pos;
  std::vector<std::array<double, 2>> vel;
};

// All demonstrations of a shape file. Throws std::runtime_error naming the file and field.
std::vector<LasaDemo> readLasa(const std::string& mat_file);

// The folder of the dataset: $TANDEM_LASA_DIR if set, else `fallback`.
std::string lasaFolder(const std::string& fallback);

// The shapes in a LASA folder: its .mat files' names without the extension, sorted; none if
// it is not a folder.
std::vector<std::string> lasaShapes(const std::string& folder);

// One demonstration (or the sample-by-sample mean of several, 1-based indices) placed on
// a plane in 3-D: world = origin + scale * R * (x, y, 0), velocities likewise; time is
// the (mean) recorded time; orientation identity; wrench `wrench` (exerted) throughout.
DemonstrationRecording lasaDemonstration(const std::vector<LasaDemo>& demos, const std::vector<int>& which,
                                         double scale, const Vec3& origin, const Mat3& rotation,
                                         const std::array<double, 6>& wrench);

}  // namespace tandem::codegen
