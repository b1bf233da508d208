// NumPy <-> C++ conversions shared by the bindings (python/src/Bindings.h).
#include <stdexcept>

#include "Bindings.h"

namespace lpctl_python {

namespace {

// NumPy would read None as NaN: it is no array of numbers here. Array::ensure returns a null
// array (error cleared) for anything else that does not convert.
Array asArray(const py::handle& values, const std::string& what) {
  if (values.is_none()) throw std::invalid_argument(what + ": expected an array of numbers, got None");
  return Array::ensure(values);
}

std::string shapeText(const Array& a) {
  std::string s = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) s += (d ? ", " : "") + std::to_string(a.shape(d));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

}  // namespace

std::vector<double> toVector(const py::handle& values, const std::string& what, long size) {
  const Array a = asArray(values, what);
  if (!a || a.ndim() > 1 || (size >= 0 && a.size() != size))
    throw std::invalid_argument(what + ": expected " + (size >= 0 ? std::to_string(size) + " values" : "a 1-D array") +
                                ", got shape " + (a ? shapeText(a) : std::string("none")));
  return std::vector<double>(a.data(), a.data() + a.size());
}

void toEigen(const py::handle& values, const std::string& what, long size, Eigen::VectorXd* out) {
  const Array a = asArray(values, what);
  if (!a || a.ndim() > 1 || (size >= 0 && a.size() != size))
    throw std::invalid_argument(what + ": expected " + (size >= 0 ? std::to_string(size) + " values" : "a 1-D array") +
                                ", got shape " + (a ? shapeText(a) : std::string("none")));
  if (out->size() != a.size()) out->resize(a.size());
  const double* p = a.data();
  for (py::ssize_t i = 0; i < a.size(); ++i) (*out)[i] = p[i];
}

void toEigen(const py::handle& values, const std::string& what, long rows, long cols, Eigen::MatrixXd* out) {
  const Array a = asArray(values, what);
  if (!a || a.ndim() != 2 || (rows >= 0 && a.shape(0) != rows) || (cols >= 0 && a.shape(1) != cols))
    throw std::invalid_argument(what + ": expected a 2-D array of shape (" +
                                (rows >= 0 ? std::to_string(rows) : std::string("any")) + ", " +
                                (cols >= 0 ? std::to_string(cols) : std::string("any")) + "), got shape " +
                                (a ? shapeText(a) : std::string("none")));
  const py::ssize_t r = a.shape(0), c = a.shape(1);
  if (out->rows() != r || out->cols() != c) out->resize(r, c);
  const double* p = a.data();
  for (py::ssize_t i = 0; i < r; ++i)
    for (py::ssize_t j = 0; j < c; ++j) (*out)(i, j) = p[i * c + j];
}

Eigen::SparseMatrix<double> toSparse(const py::handle& matrix, const std::string& what, long rows, long cols) {
  py::object m = py::reinterpret_borrow<py::object>(matrix);
  if (py::hasattr(m, "tocsc") && py::hasattr(m, "shape")) {  // a SciPy sparse matrix
    py::object csc = m.attr("tocsc")();
    const py::tuple shape = csc.attr("shape");
    m = py::make_tuple(csc.attr("data"), csc.attr("indices"), csc.attr("indptr"), shape);
  }
  // Only a tuple is a compressed-column triple: a list of lists is a dense matrix.
  if (py::isinstance<py::tuple>(m)) {
    const py::sequence t = m;
    if (t.size() != 3 && t.size() != 4)
      throw std::invalid_argument(what + ": expected a dense 2-D array, a SciPy sparse matrix or a tuple "
                                  "(data, indices, indptr[, (rows, cols)]), got a sequence of " +
                                  std::to_string(t.size()));
    const std::vector<double> data = toVector(t[0], what + " data");
    const std::vector<double> indices = toVector(t[1], what + " indices", static_cast<long>(data.size()));
    const std::vector<double> indptr = toVector(t[2], what + " indptr");
    long r = rows, c = static_cast<long>(indptr.size()) - 1;
    if (t.size() == 4) {
      const py::sequence shape = t[3];
      if (shape.size() != 2) throw std::invalid_argument(what + ": expected a shape (rows, cols)");
      r = shape[0].cast<long>();
      c = shape[1].cast<long>();
    }
    if (r < 0) throw std::invalid_argument(what + ": a (data, indices, indptr) tuple needs its shape: give (data, indices, indptr, (rows, cols))");
    if ((rows >= 0 && r != rows) || (cols >= 0 && c != cols) || static_cast<long>(indptr.size()) != c + 1)
      throw std::invalid_argument(what + ": expected " + std::to_string(rows >= 0 ? rows : r) + " x " +
                                  std::to_string(cols >= 0 ? cols : c) + " with indptr of cols + 1 entries, got " +
                                  std::to_string(r) + " x " + std::to_string(c) + " with " +
                                  std::to_string(indptr.size()) + " indptr entries");
    if (indptr.front() != 0 || indptr.back() != static_cast<double>(data.size()))
      throw std::invalid_argument(what + ": indptr must start at 0 and end at len(data)");
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(data.size());
    for (long j = 0; j < c; ++j) {
      if (indptr[j + 1] < indptr[j]) throw std::invalid_argument(what + ": indptr must not decrease (column " + std::to_string(j) + ")");
      for (long k = static_cast<long>(indptr[j]); k < static_cast<long>(indptr[j + 1]); ++k) {
        const double i = indices[k];
        if (!(i >= 0 && i < r) || i != static_cast<double>(static_cast<long>(i)))
          throw std::invalid_argument(what + ": row index " + py::repr(py::float_(i)).cast<std::string>() +
                                      " in column " + std::to_string(j) + " outside 0.." + std::to_string(r - 1));
        entries.emplace_back(static_cast<int>(i), static_cast<int>(j), data[k]);
      }
    }
    Eigen::SparseMatrix<double> s(r, c);
    // Duplicates would be summed silently: a pattern lists each entry once.
    s.setFromTriplets(entries.begin(), entries.end());
    if (s.nonZeros() != static_cast<Eigen::Index>(entries.size()))
      throw std::invalid_argument(what + ": an entry (row, column) is given twice");
    s.makeCompressed();
    return s;
  }
  Eigen::MatrixXd dense;
  toEigen(m, what, rows, cols, &dense);
  Eigen::SparseMatrix<double> s = dense.sparseView(0.0, 0.0);  // exactly the non-zero entries
  s.makeCompressed();
  return s;
}

py::tuple fromSparse(const Eigen::SparseMatrix<double>& m) {
  Eigen::SparseMatrix<double> c = m;
  c.makeCompressed();
  py::array_t<double> data(c.nonZeros());
  py::array_t<int> indices(c.nonZeros()), indptr(c.cols() + 1);
  for (Eigen::Index k = 0; k < c.nonZeros(); ++k) {
    data.mutable_at(k) = c.valuePtr()[k];
    indices.mutable_at(k) = c.innerIndexPtr()[k];
  }
  for (Eigen::Index j = 0; j <= c.cols(); ++j) indptr.mutable_at(j) = c.outerIndexPtr()[j];
  return py::make_tuple(data, indices, indptr, py::make_tuple(c.rows(), c.cols()));
}

py::array_t<double> fromVector(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

py::array_t<double> fromEigen(const Eigen::VectorXd& v) {
  py::array_t<double> a(v.size());
  std::copy(v.data(), v.data() + v.size(), a.mutable_data());
  return a;
}

py::array_t<double> fromEigen(const Eigen::MatrixXd& m) {
  py::array_t<double> a({m.rows(), m.cols()});
  double* p = a.mutable_data();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) p[i * m.cols() + j] = m(i, j);
  return a;
}

}  // namespace lpctl_python
