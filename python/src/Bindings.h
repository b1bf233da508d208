// The pieces of the extension module lpctl._lpctl (python/src/*.cpp), and the NumPy conversions
// they share. Bindings only: every function forwards to lpctl's C++ (app/, lp/); what a binding
// needed that app/ did not expose was added there (app::writeRunOutcome, app::recordHorizonTrace).
//
// Conventions of every binding:
//   - C++ std::invalid_argument becomes Python ValueError (pybind11's translation), with the C++
//     message; other std::exception become RuntimeError.
//   - Arrays cross as copies: NumPy → C++ once per call, C++ → NumPy as new arrays (float64).
//   - The GIL is released while C++ works (a run, a solve, a file write), so other Python threads
//     run meanwhile; each object that holds a solver serialises its own calls (a call while
//     another thread is inside the same object raises RuntimeError rather than racing).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

namespace lpctl_python {

namespace py = pybind11;

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

void bindRun(py::module_& m);       // RunBindings.cpp: scenarios, options, runs, traces
void bindLp(py::module_& lp);       // LpBindings.cpp: lpctl.lp Model, read_mps, Solver
void bindTracking(py::module_& m);  // TrackingBindings.cpp: HorizonLp, TrackingLp

// A 1-D array of `size` values (size < 0: any) named `what` in the ValueError otherwise.
std::vector<double> toVector(const py::handle& values, const std::string& what, long size = -1);
// The same into an Eigen vector (resized only when its size differs: no allocation per sample).
void toEigen(const py::handle& values, const std::string& what, long size, Eigen::VectorXd* out);
// A 2-D array of rows × cols (either < 0: any) into a column-major Eigen matrix.
void toEigen(const py::handle& values, const std::string& what, long rows, long cols, Eigen::MatrixXd* out);
// A matrix given as a dense 2-D array (pattern: its non-zero entries), a SciPy sparse matrix
// (pattern: its stored entries), or a compressed-column tuple (a tuple, never a list: a list of
// lists is a dense matrix) (data, indices, indptr) or
// (data, indices, indptr, (rows, cols)) (pattern: the stored entries, zeros included). rows and
// cols (< 0: any) are what the matrix must have; a 3-tuple needs rows >= 0.
Eigen::SparseMatrix<double> toSparse(const py::handle& matrix, const std::string& what, long rows, long cols);
// (data, indices, indptr, (rows, cols)) of a compressed-column matrix, as NumPy arrays.
py::tuple fromSparse(const Eigen::SparseMatrix<double>& m);

py::array_t<double> fromVector(const std::vector<double>& v);
py::array_t<double> fromEigen(const Eigen::VectorXd& v);
py::array_t<double> fromEigen(const Eigen::MatrixXd& m);  // rows × cols, C order

}  // namespace lpctl_python
