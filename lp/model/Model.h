// lp::Model — a linear program in the bounded form used throughout lpctl:
//
//     minimise    cᵀx + objectiveOffset
//     subject to  rowLower ≤ A x ≤ rowUpper
//                 colLower ≤   x ≤ colUpper
//
// Any bound may be ±infinity (lp::kInf). A is stored column-wise (compressed sparse columns).
// Huge bounds: a bound of magnitude >= lp::kInfiniteBound (1e20) means "no bound" for every solver
// (see solverBound below); Model::validate() and the solvers' setters judge bounds by that reading.
// The model is plain data: no solver state lives here. Building it through the checked helpers
// (addColumn/addRow/setters) or calling validate() rejects NaN data, lower > upper, and
// mismatched sizes with a message naming the offending row or column.
#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace lp {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// Bounds at or beyond ±kInfiniteBound are infinite, for the in-house simplex, GLPK and CLP alike
// (HiGHS's `infinite_bound` convention). Why one threshold, and this one: CLP silently reads
// bounds beyond ±1e27 as infinite while GLPK and the in-house simplex kept them finite, so the
// three solved different LPs (seen: a bound of 1e50 "optimal" at the bound in CLP, a CLP
// assertion at 1e101, where the others found the finite optimum); and a finite bound that large
// is no bound in double precision anyway (a non-basic variable sitting at it swamps every basic
// value it touches: |bound| · 1e-16 > 1e4). The MPS reader's own 1e30 convention lies beyond it.
inline constexpr double kInfiniteBound = 1e20;

// A bound value as every solver reads it: +inf for v >= 1e20, -inf for v <= -1e20, else v (NaN
// stays NaN). So a lower bound of 1e25 reads as +inf and is rejected like lower = +inf.
inline double solverBound(double v) {
  return std::fabs(v) >= kInfiniteBound ? std::copysign(kInf, v) : v;
}
// The bound pair check shared by Model::validate() and every solver's setters, on the values as
// solvers read them: true for NaN, lower > upper, lower >= 1e20 (+inf) or upper <= -1e20 (-inf).
inline bool badSolverBoundPair(double lower, double upper) {
  return !(solverBound(lower) - solverBound(upper) <= 0.0);
}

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
