// lp::Model — a linear program in the bounded form used throughout lpctl:
//
//     minimise    cᵀx + objectiveOffset
//     subject to  rowLower ≤ A x ≤ rowUpper
//                 colLower ≤   x ≤ colUpper
//
// Any bound may be ±infinity (lp::kInf). A is stored column-wise (compressed sparse columns).
// The model is plain data: no solver state lives here. Building it through the checked helpers
// (addColumn/addRow/setters) or calling validate() rejects NaN data, lower > upper, and
// mismatched sizes with a message naming the offending row or column.
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace lp {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// Compressed sparse column matrix. Column j holds entries colStart[j] .. colStart[j+1]-1 of
// rowIndex/value. Row indices within a column are unique (not necessarily sorted).
struct SparseMatrix {
  int numRows = 0;
  int numCols = 0;
  std::vector<int> colStart{0};
  std::vector<int> rowIndex;
  std::vector<double> value;

  int numNonzeros() const { return static_cast<int>(rowIndex.size()); }
  // Index into rowIndex/value of entry (row, col), or -1 if it is not stored. O(column length).
  int find(int row, int col) const;
};

class Model {
 public:
  Model() = default;

  int numRows() const { return static_cast<int>(rowLower.size()); }
  int numCols() const { return static_cast<int>(colLower.size()); }

  // Appends a row with no entries yet (entries come with addColumn or setCoefficient).
  // Returns the row index.
  int addRow(double lower, double upper, std::string name = {});
  // Appends a column with its cost, bounds and entries (rows must already exist).
  // Returns the column index.
  int addColumn(double cost, double lower, double upper, const std::vector<int>& rows,
                const std::vector<double>& values, std::string name = {});
  // Sets A(row, col); inserts the entry if it is not stored yet (O(nnz) in that case).
  void setCoefficient(int row, int col, double value);

  // Throws std::invalid_argument naming the first offending row/column/entry when a value is
  // NaN, a lower bound exceeds its upper bound, a bound is +inf below or -inf above, a cost is
  // infinite, or the sizes of the vectors and the matrix disagree.
  void validate() const;

  std::string rowName(int i) const;  // given name or "R<i>"
  std::string colName(int j) const;  // given name or "C<j>"

  // Data (public on purpose: solvers and formulations read it directly).
  std::string name;
  double objectiveOffset = 0.0;  // constant term (e.g. MPS objective-row RHS, negated)
  std::vector<double> cost;
  std::vector<double> colLower, colUpper;
  std::vector<double> rowLower, rowUpper;
  SparseMatrix A;
  std::vector<std::string> rowNames, colNames;  // may be empty or partial
};

}  // namespace lp
