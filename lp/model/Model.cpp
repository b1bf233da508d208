#include "lp/model/Model.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace lp {

int SparseMatrix::find(int row, int col) const {
  for (int p = colStart[col]; p < colStart[col + 1]; ++p)
    if (rowIndex[p] == row) return p;
  return -1;
}

int Model::addRow(double lower, double upper, std::string rowNameIn) {
  const int i = numRows();
  if (std::isnan(lower) || std::isnan(upper) || lower > upper) {
    std::ostringstream os;
    os << "lp::Model: row " << (rowNameIn.empty() ? "R" + std::to_string(i) : rowNameIn)
       << " has invalid bounds [" << lower << ", " << upper << "] (expected lower <= upper, no NaN)";
    throw std::invalid_argument(os.str());
  }
  rowLower.push_back(lower);
  rowUpper.push_back(upper);
  if (!rowNameIn.empty() || !rowNames.empty()) {
    rowNames.resize(i);
    rowNames.push_back(std::move(rowNameIn));
  }
  A.numRows = numRows();
  return i;
}

int Model::addColumn(double c, double lower, double upper, const std::vector<int>& rows,
                     const std::vector<double>& values, std::string colNameIn) {
  const int j = numCols();
  const std::string label = colNameIn.empty() ? "C" + std::to_string(j) : colNameIn;
  if (rows.size() != values.size())
    throw std::invalid_argument("lp::Model: column " + label + " has " +
                                std::to_string(rows.size()) + " row indices but " +
                                std::to_string(values.size()) + " values");
  if (std::isnan(lower) || std::isnan(upper) || lower > upper) {
    std::ostringstream os;
    os << "lp::Model: column " << label << " has invalid bounds [" << lower << ", " << upper
       << "] (expected lower <= upper, no NaN)";
    throw std::invalid_argument(os.str());
  }
  if (!std::isfinite(c))
    throw std::invalid_argument("lp::Model: column " + label + " has a non-finite cost");
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (rows[k] < 0 || rows[k] >= numRows())
      throw std::invalid_argument("lp::Model: column " + label + " refers to row " +
                                  std::to_string(rows[k]) + " but the model has " +
                                  std::to_string(numRows()) + " rows");
    if (!std::isfinite(values[k]))
      throw std::invalid_argument("lp::Model: column " + label + " has a non-finite entry in row " +
                                  rowName(rows[k]));
  }
  cost.push_back(c);
  colLower.push_back(lower);
  colUpper.push_back(upper);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    A.rowIndex.push_back(rows[k]);
    A.value.push_back(values[k]);
  }
  A.colStart.push_back(A.numNonzeros());
  A.numCols = numCols();
  A.numRows = numRows();
  if (!colNameIn.empty() || !colNames.empty()) {
    colNames.resize(j);
    colNames.push_back(std::move(colNameIn));
  }
  return j;
}

void Model::setCoefficient(int row, int col, double v) {
  if (row < 0 || row >= numRows() || col < 0 || col >= numCols())
    throw std::invalid_argument("lp::Model::setCoefficient: entry (" + std::to_string(row) + ", " +
                                std::to_string(col) + ") is outside the " +
                                std::to_string(numRows()) + " x " + std::to_string(numCols()) +
                                " matrix");
  if (!std::isfinite(v))
    throw std::invalid_argument("lp::Model::setCoefficient: non-finite value for row " +
                                rowName(row) + ", column " + colName(col));
  const int p = A.find(row, col);
  if (p >= 0) {
    A.value[p] = v;
    return;
  }
  const int at = A.colStart[col + 1];
  A.rowIndex.insert(A.rowIndex.begin() + at, row);
  A.value.insert(A.value.begin() + at, v);
  for (int k = col + 1; k <= numCols(); ++k) ++A.colStart[k];
}

std::string Model::rowName(int i) const {
  if (i >= 0 && i < static_cast<int>(rowNames.size()) && !rowNames[i].empty()) return rowNames[i];
  return "R" + std::to_string(i);
}

std::string Model::colName(int j) const {
  if (j >= 0 && j < static_cast<int>(colNames.size()) && !colNames[j].empty()) return colNames[j];
  return "C" + std::to_string(j);
}

namespace {
void checkBounds(const char* what, const std::string& label, double lo, double hi) {
  if (badSolverBoundPair(lo, hi)) {
    std::ostringstream os;
    os << "lp::Model: " << what << " " << label << " has invalid bounds [" << lo << ", " << hi
       << "] (expected lower <= upper, no NaN, lower < 1e20, upper > -1e20: magnitudes from 1e20 "
          "on are infinite)";
    throw std::invalid_argument(os.str());
  }
}
}  // namespace

void Model::validate() const {
  const int m = numRows(), n = numCols();
  auto sizeError = [&](const std::string& what) {
    throw std::invalid_argument("lp::Model: size mismatch: " + what);
  };
  if (static_cast<int>(rowUpper.size()) != m) sizeError("rowLower and rowUpper differ in length");
  if (static_cast<int>(colUpper.size()) != n) sizeError("colLower and colUpper differ in length");
  if (static_cast<int>(cost.size()) != n) sizeError("cost has a different length from the columns");
  if (A.numRows != m || A.numCols != n)
    sizeError("matrix is " + std::to_string(A.numRows) + " x " + std::to_string(A.numCols) +
              " but bounds describe " + std::to_string(m) + " x " + std::to_string(n));
  if (static_cast<int>(A.colStart.size()) != n + 1 || A.colStart[0] != 0 ||
      A.colStart[n] != A.numNonzeros() || A.value.size() != A.rowIndex.size())
    sizeError("column pointers do not match the stored entries");
  for (int i = 0; i < m; ++i) checkBounds("row", rowName(i), rowLower[i], rowUpper[i]);
  for (int j = 0; j < n; ++j) {
    checkBounds("column", colName(j), colLower[j], colUpper[j]);
    if (!std::isfinite(cost[j]))
      throw std::invalid_argument("lp::Model: column " + colName(j) + " has a non-finite cost");
    if (A.colStart[j + 1] < A.colStart[j]) sizeError("column pointers decrease at " + colName(j));
    for (int p = A.colStart[j]; p < A.colStart[j + 1]; ++p) {
      if (A.rowIndex[p] < 0 || A.rowIndex[p] >= m)
        throw std::invalid_argument("lp::Model: column " + colName(j) + " refers to row " +
                                    std::to_string(A.rowIndex[p]) + " outside 0.." +
                                    std::to_string(m - 1));
      if (!std::isfinite(A.value[p]))
        throw std::invalid_argument("lp::Model: non-finite entry in row " +
                                    rowName(A.rowIndex[p]) + ", column " + colName(j));
    }
  }
  if (std::isnan(objectiveOffset)) throw std::invalid_argument("lp::Model: objective offset is NaN");
}

}  // namespace lp
