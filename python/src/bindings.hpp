// What the Python module's parts share: the binders, the numpy conversions and the errors.
// Each bind*() adds one workflow's names to the native module `tandem._tandem`.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "tandem/types.hpp"

namespace tandem::python {

namespace py = pybind11;

// A parameter set to a value its table does not allow (Python: tandem.ParameterError).
class ParameterError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

void bindErrors(py::module_& m);
void bindDemonstrations(py::module_& m);
void bindTasks(py::module_& m);
void bindController(py::module_& m);
void bindSimulation(py::module_& m);
void bindVerification(py::module_& m);
void bindLasa(py::module_& m);

// The repository the module was built from (model/, sim/scenarios, ../shared/data).
inline std::string sourceDir() { return TANDEM_SOURCE_DIR; }

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// Checks that `a` has the shape (rows, columns) (rows < 0: any); throws std::invalid_argument
// (Python: ValueError) naming the argument otherwise.
void checkShape(const Array& a, const char* name, py::ssize_t rows, py::ssize_t columns);
// Checks that `a` is one-dimensional of `n` entries (n < 0: any).
void checkLength(const Array& a, const char* name, py::ssize_t n);

// Rows of fixed width as an (n, C) array, and back.
template <std::size_t C>
py::array_t<double> matrixOf(const std::vector<std::array<double, C>>& rows) {
  py::array_t<double> out({static_cast<py::ssize_t>(rows.size()), static_cast<py::ssize_t>(C)});
  auto w = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (std::size_t k = 0; k < C; ++k)
      w(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(k)) = rows[i][k];
  }
  return out;
}

py::array_t<double> vectorOf(const std::vector<double>& v);

template <class Derived>
py::array_t<double> arrayOf(const Eigen::MatrixBase<Derived>& v) {
  py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
  auto w = out.mutable_unchecked<1>();
  for (Eigen::Index i = 0; i < v.size(); ++i) w(i) = v(i);
  return out;
}

// A sequence of exactly N finite numbers (a list, a tuple, an array) as a vector; throws
// std::invalid_argument naming `name` otherwise. `finite` false: NaN and infinities pass (a
// measurement's, which the controller screens itself).
template <int N>
Eigen::Matrix<double, N, 1> fixedVector(const py::handle& value, const std::string& name,
                                        bool finite = true) {
  Array a;
  try {
    a = py::cast<Array>(value);
  } catch (const py::cast_error&) {
    throw std::invalid_argument(name + ": expected " + std::to_string(N) + " numbers");
  }
  if (a.ndim() != 1 || a.shape(0) != N) {
    throw std::invalid_argument(name + ": expected " + std::to_string(N) + " numbers, found " +
                                std::to_string(a.size()));
  }
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v(i) = a.at(i);
  if (finite && !v.allFinite()) throw std::invalid_argument(name + ": expected finite numbers");
  return v;
}

}  // namespace tandem::python
