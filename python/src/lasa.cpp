// The LASA benchmark's field of the project's generator (sim/lasa/tandem/lasa/vpf_field.hpp) from
// Python: the protocol's split of a shape, the mean demonstration, the field on points and
// on a grid (Fig. 4's streamlines).
#include <pybind11/stl.h>

#include <memory>

#include "bindings.hpp"
#include "tandem/codegen/lasa.hpp"
#include "tandem/codegen/output.hpp"
#include "tandem/lasa/shape_split.hpp"
#include "tandem/lasa/vpf_field.hpp"

namespace tandem::python {

namespace {

using lasa::Vec2;

py::array_t<double> pointsOf(const std::vector<Vec2>& v) {
  py::array_t<double> out({static_cast<py::ssize_t>(v.size()), static_cast<py::ssize_t>(2)});
  auto w = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < v.size(); ++i) {
    w(static_cast<py::ssize_t>(i), 0) = v[i].x();
    w(static_cast<py::ssize_t>(i), 1) = v[i].y();
  }
  return out;
}

py::dict trajectoryDict(const lasa::Trajectory& t) {
  py::dict d;
  d["x"] = pointsOf(t.x);
  d["v"] = pointsOf(t.v);
  d["t"] = vectorOf(t.t);
  return d;
}

lasa::Trajectory trajectoryOf(const Array& x, const Array& v, const Array& t) {
  checkShape(x, "x", -1, 2);
  checkShape(v, "v", x.shape(0), 2);
  checkLength(t, "t", x.shape(0));
  lasa::Trajectory tr;
  for (py::ssize_t i = 0; i < x.shape(0); ++i) {
    tr.x.emplace_back(x.at(i, 0), x.at(i, 1));
    tr.v.emplace_back(v.at(i, 0), v.at(i, 1));
    tr.t.push_back(t.at(i));
  }
  return tr;
}

lasa::Trajectory trajectoryOf(const py::dict& d) {
  for (const char* key : {"x", "v", "t"}) {
    if (!d.contains(key)) throw std::invalid_argument(std::string("trajectory: no '") + key + "'");
  }
  return trajectoryOf(py::cast<Array>(d["x"]), py::cast<Array>(d["v"]), py::cast<Array>(d["t"]));
}

}  // namespace

void bindLasa(py::module_& m) {
  using namespace pybind11::literals;
  m.def(
      "_lasa_split",
      [](const std::string& mat_file) {
        const std::string shape =
            codegen::fileName(mat_file).substr(0, codegen::fileName(mat_file).rfind('.'));
        const lasa::ShapeSplit s = lasa::splitShape(shape, codegen::readLasa(mat_file));
        py::dict d;
        d["shape"] = s.shape;
        py::list train, test;
        for (const auto& t : s.train) train.append(trajectoryDict(t));
        for (const auto& t : s.test) test.append(trajectoryDict(t));
        d["train"] = train;
        d["test"] = test;
        d["target"] = arrayOf(s.target);
        return d;
      },
      "mat_file"_a);
  m.def(
      "_lasa_mean",
      [](const py::list& trajectories) {
        std::vector<lasa::Trajectory> all;
        for (const py::handle& t : trajectories) all.push_back(trajectoryOf(py::cast<py::dict>(t)));
        return trajectoryDict(lasa::meanTrajectory(all));
      },
      "trajectories"_a);
  py::class_<lasa::VpfField>(m, "VpfField",
                             "The project's motion generator (eqs 4-14, the core's evaluateMotion) as a 2-D "
                             "field of one demonstration, in the dataset's units.")
      .def(
          py::init([](const Array& x, const Array& v, const Array& t, double lambda, double speed_factor) {
            return std::make_unique<lasa::VpfField>(trajectoryOf(x, v, t),
                                                    lasa::VpfOptions{lambda, speed_factor});
          }),
          "x"_a, "v"_a, "t"_a, "lambda_"_a = lasa::VpfOptions{}.lambda,
          "speed_factor"_a = lasa::VpfOptions{}.speed_factor,
          "x, v: (n, 2) positions and velocities, t: (n,) times; lambda_: Lambda_L (1/s); speed_factor: v_th "
          "over the demonstration's top speed.")
      .def(
          "velocity",
          [](const lasa::VpfField& f, const Array& points) {
            checkShape(points, "points", -1, 2);
            const py::ssize_t n = points.shape(0);
            py::array_t<double> out({n, static_cast<py::ssize_t>(2)});
            const double* in = points.data();
            double* o = out.mutable_data();
            py::gil_scoped_release release;
            for (py::ssize_t i = 0; i < n; ++i) {
              const Vec2 v = f.velocity(Vec2(in[2 * i], in[2 * i + 1]));
              o[2 * i] = v.x();
              o[2 * i + 1] = v.y();
            }
            return out;
          },
          "points"_a, "The field at (n, 2) points: (n, 2) velocities.")
      .def(
          "grid",
          [](const lasa::VpfField& f, const Array& xs, const Array& ys) {
            checkLength(xs, "xs", -1);
            checkLength(ys, "ys", -1);
            const py::ssize_t nx = xs.shape(0), ny = ys.shape(0);
            py::array_t<double> u({ny, nx}), w({ny, nx});
            const double *px = xs.data(), *py_ = ys.data();
            double *pu = u.mutable_data(), *pw = w.mutable_data();
            {
              py::gil_scoped_release release;
              for (py::ssize_t r = 0; r < ny; ++r) {
                for (py::ssize_t c = 0; c < nx; ++c) {
                  const Vec2 v = f.velocity(Vec2(px[c], py_[r]));
                  pu[r * nx + c] = v.x();
                  pw[r * nx + c] = v.y();
                }
              }
            }
            return py::make_tuple(u, w);
          },
          "xs"_a, "ys"_a,
          "The field on the grid xs x ys: (U, V), each (len(ys), len(xs)), as matplotlib's streamplot takes "
          "them.")
      .def_property_readonly("demonstration",
                             [](const lasa::VpfField& f) { return trajectoryDict(f.demonstration()); });
}

}  // namespace tandem::python
