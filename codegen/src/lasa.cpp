#include "tandem/codegen/lasa.hpp"

#include <matio.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>

namespace tandem::codegen {
namespace {

// A 2-D double matrix field of a struct, as rows x columns (column-major data).
const double* field(const std::string& file, matvar_t* demo, const char* name, size_t rows, size_t& columns,
                    size_t index) {
  matvar_t* f = Mat_VarGetStructFieldByName(demo, name, 0);
  const std::string where = file + ": demos{" + std::to_string(index + 1) + "}." + name;
  if (!f) throw std::runtime_error(where + ": missing");
  if (f->class_type != MAT_C_DOUBLE || f->rank != 2 || f->isComplex || f->dims[0] != rows || !f->data) {
    throw std::runtime_error(where + ": expected a real double matrix with " + std::to_string(rows) +
                             " rows");
  }
  columns = f->dims[1];
  return static_cast<const double*>(f->data);
}

}  // namespace

std::vector<LasaDemo> readLasa(const std::string& mat_file) {
  std::unique_ptr<mat_t, int (*)(mat_t*)> mat(Mat_Open(mat_file.c_str(), MAT_ACC_RDONLY), Mat_Close);
  if (!mat) throw std::runtime_error(mat_file + ": cannot open as a MATLAB file");
  std::unique_ptr<matvar_t, void (*)(matvar_t*)> demos(Mat_VarRead(mat.get(), "demos"), Mat_VarFree);
  if (!demos) throw std::runtime_error(mat_file + ": no variable 'demos'");
  if (demos->class_type != MAT_C_CELL) throw std::runtime_error(mat_file + ": 'demos' is not a cell array");
  size_t count = 1;
  for (int i = 0; i < demos->rank; ++i) count *= demos->dims[i];
  std::vector<LasaDemo> out;
  for (size_t i = 0; i < count; ++i) {
    matvar_t* d = Mat_VarGetCell(demos.get(), static_cast<int>(i));
    if (!d || d->class_type != MAT_C_STRUCT) {
      throw std::runtime_error(mat_file + ": demos{" + std::to_string(i + 1) + "} is not a struct");
    }
    size_t n_pos = 0, n_vel = 0, n_t = 0;
    const double* pos = field(mat_file, d, "pos", 2, n_pos, i);
    const double* vel = field(mat_file, d, "vel", 2, n_vel, i);
    const double* t = field(mat_file, d, "t", 1, n_t, i);
    if (n_pos != n_vel || n_pos != n_t || n_pos < 2) {
      throw std::runtime_error(mat_file + ": demos{" + std::to_string(i + 1) +
                               "}: pos, vel and t differ in length");
    }
    LasaDemo demo;
    for (size_t k = 0; k < n_pos; ++k) {
      demo.t.push_back(t[k]);
      demo.pos.push_back({pos[2 * k], pos[2 * k + 1]});
      demo.vel.push_back({vel[2 * k], vel[2 * k + 1]});
    }
    out.push_back(std::move(demo));
  }
  return out;
}

std::string lasaFolder(const std::string& fallback) {
  const char* env = std::getenv("TANDEM_LASA_DIR");
  return env && *env ? std::string(env) : fallback;
}

DemonstrationRecording lasaDemonstration(const std::vector<LasaDemo>& demos, const std::vector<int>& which,
                                         double scale, const Vec3& origin, const Mat3& rotation,
                                         const std::array<double, 6>& wrench) {
  if (which.empty()) throw std::invalid_argument("no LASA demonstration chosen");
  for (int w : which) {
    if (w < 1 || w > static_cast<int>(demos.size())) {
      throw std::invalid_argument("LASA demonstration " + std::to_string(w) + " does not exist (1.." +
                                  std::to_string(demos.size()) + ")");
    }
  }
  const size_t n = demos[static_cast<size_t>(which[0] - 1)].t.size();
  for (int w : which) {
    if (demos[static_cast<size_t>(w - 1)].t.size() != n) {
      throw std::invalid_argument("LASA demonstrations to average differ in length");
    }
  }
  DemonstrationRecording rec;
  rec.has_velocities = true;
  const double k = 1.0 / static_cast<double>(which.size());
  for (size_t i = 0; i < n; ++i) {
    double t = 0.0, x = 0.0, y = 0.0, vx = 0.0, vy = 0.0;
    for (int w : which) {
      const LasaDemo& d = demos[static_cast<size_t>(w - 1)];
      t += k * (d.t[i] - d.t[0]);
      x += k * d.pos[i][0];
      y += k * d.pos[i][1];
      vx += k * d.vel[i][0];
      vy += k * d.vel[i][1];
    }
    const Vec3 p = origin + scale * (rotation * Vec3(x, y, 0.0));
    const Vec3 v = scale * (rotation * Vec3(vx, vy, 0.0));
    rec.time.push_back(t);
    rec.position.push_back({p.x(), p.y(), p.z()});
    rec.velocity.push_back({v.x(), v.y(), v.z()});
    rec.angular_velocity.push_back({0.0, 0.0, 0.0});
    rec.orientation.push_back({1.0, 0.0, 0.0, 0.0});
    rec.wrench.push_back(wrench);
  }
  return rec;
}

std::vector<std::string> lasaShapes(const std::string& folder) {
  namespace fs = std::filesystem;
  std::vector<std::string> shapes;
  std::error_code error;
  if (!fs::is_directory(folder, error)) return shapes;
  for (const auto& e : fs::directory_iterator(folder, error)) {
    if (e.path().extension() == ".mat") shapes.push_back(e.path().stem().string());
  }
  std::sort(shapes.begin(), shapes.end());
  return shapes;
}

}  // namespace tandem::codegen
