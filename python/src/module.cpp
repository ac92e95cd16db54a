// The native part of the Python package `tandem` (python/tandem/ holds the rest).
#include "bindings.hpp"

#include "tandem/codegen/task_file.hpp"

namespace tandem::python {

void checkShape(const Array& a, const char* name, py::ssize_t rows, py::ssize_t columns) {
  if (a.ndim() != 2 || (rows >= 0 && a.shape(0) != rows) || a.shape(1) != columns) {
    std::string found = "(";
    for (py::ssize_t d = 0; d < a.ndim(); ++d) found += (d ? ", " : "") + std::to_string(a.shape(d));
    found += a.ndim() == 1 ? ",)" : ")";
    throw std::invalid_argument(std::string(name) + ": expected shape (" +
                                (rows >= 0 ? std::to_string(rows) : std::string("n")) + ", " +
                                std::to_string(columns) + "), found " + found);
  }
}

void checkLength(const Array& a, const char* name, py::ssize_t n) {
  if (a.ndim() != 1 || (n >= 0 && a.shape(0) != n)) {
    throw std::invalid_argument(std::string(name) + ": expected a one-dimensional array" +
                                (n >= 0 ? " of " + std::to_string(n) : std::string()) + ", found " +
                                std::to_string(a.ndim()) + " dimensions of " + std::to_string(a.size()));
  }
}

py::array_t<double> vectorOf(const std::vector<double>& v) {
  py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

void bindErrors(py::module_& m) {
  // std::invalid_argument becomes ValueError and std::runtime_error RuntimeError (pybind11);
  // these are ValueErrors too, with the C++ message (file, line, key).
  py::register_exception<codegen::TaskFileError>(m, "TaskFileError", PyExc_ValueError);
  py::register_exception<ParameterError>(m, "ParameterError", PyExc_ValueError);
}

}  // namespace tandem::python

PYBIND11_MODULE(_tandem, m) {
  using namespace tandem::python;
  m.doc() = "Tandem's library code: demonstrations, tasks, the controller, simulation, verification, LASA";
  m.attr("source_dir") = sourceDir();
  bindErrors(m);
  bindDemonstrations(m);
  bindTasks(m);
  bindController(m);
  bindSimulation(m);
  bindVerification(m);
  bindLasa(m);
}
