// Demonstrations as numpy arrays: the model/ CSV format and the LASA dataset's MATLAB files.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "demonstrations.hpp"
#include "tandem/codegen/demonstration_csv.hpp"
#include "tandem/codegen/lasa.hpp"

namespace tandem::python {

py::dict recordingDict(const codegen::DemonstrationRecording& r) {
  py::dict d;
  d["time"] = vectorOf(r.time);
  d["position"] = matrixOf(r.position);
  d["orientation"] = matrixOf(r.orientation);
  d["wrench"] = matrixOf(r.wrench);
  d["velocity"] = matrixOf(r.velocity);
  d["angular_velocity"] = matrixOf(r.angular_velocity);
  d["has_velocities"] = r.has_velocities;
  return d;
}

void bindDemonstrations(py::module_& m) {
  using namespace pybind11::literals;
  m.def(
      "read_demonstration",
      [](const std::string& path, bool differentiate, bool closed) {
        codegen::DemonstrationRecording r = codegen::readDemonstrationCsv(path);
        if (differentiate && !r.has_velocities) codegen::differentiate(r, closed);
        return recordingDict(r);
      },
      "path"_a, "differentiate"_a = true, "closed"_a = false,
      "A demonstration CSV (model/README.md's columns) as a dict of arrays: time (n,), position (n, 3), "
      "orientation (n, 4: w, x, y, z), wrench (n, 6, exerted by the robot), velocity and angular_velocity "
      "(n, 3; differentiated as the code generator does when the file has none and `differentiate`), "
      "has_velocities. Raises ValueError naming the file, line and field on bad input.");
  m.def(
      "read_lasa",
      [](const std::string& mat_file) {
        py::list demos;
        for (const codegen::LasaDemo& d : codegen::readLasa(mat_file)) {
          py::dict demo;
          demo["t"] = vectorOf(d.t);
          demo["pos"] = matrixOf(d.pos);
          demo["vel"] = matrixOf(d.vel);
          demos.append(demo);
        }
        return demos;
      },
      "mat_file"_a,
      "The demonstrations of a LASA shape file: a list of dicts with t (n,), pos (n, 2) and vel (n, 2), in "
      "the dataset's units.");
  m.def(
      "lasa_folder", []() { return codegen::lasaFolder(sourceDir() + "/../shared/data/lasa"); },
      "The LASA dataset's folder: $TANDEM_LASA_DIR, else ../shared/data/lasa beside the repository.");
  m.def("lasa_shapes", &codegen::lasaShapes, "folder"_a, "The shape names in a LASA folder, sorted.");
}

}  // namespace tandem::python
