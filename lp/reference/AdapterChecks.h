// Argument checks shared by the GLPK and CLP adapters (internal to lpctl_lp_reference).
// GLPK aborts the process on bad input (xerror), so every argument is checked here before it
// reaches a library; the checks throw std::invalid_argument naming the solver, index and value.
#pragma once

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "lp/model/Model.h"
#include "lp/solver/Solver.h"

namespace lp::detail {

inline void requireLoaded(bool loaded, const std::string& solver, const char* what) {
  if (!loaded)
    throw std::invalid_argument(solver + "::" + what + ": no model loaded (call load() first)");
}

// `where` names the caller in messages: a C string, a std::string, or a callable returning one
// (built only when a check fails, so that per-sample setters do not allocate).
inline std::string whereText(const char* where) { return where; }
inline std::string whereText(const std::string& where) { return where; }
template <class F, class = decltype(std::declval<const F&>()())>
std::string whereText(const F& where) {
  return where();
}

template <class Where>
void checkRowIndex(const Model& m, int row, const Where& where) {
  if (row < 0 || row >= m.numRows())
    throw std::invalid_argument(whereText(where) + ": row " + std::to_string(row) + " outside 0.." +
                                std::to_string(m.numRows() - 1));
}

template <class Where>
void checkColIndex(const Model& m, int col, const Where& where) {
  if (col < 0 || col >= m.numCols())
    throw std::invalid_argument(whereText(where) + ": column " + std::to_string(col) +
                                " outside 0.." + std::to_string(m.numCols() - 1));
}

template <class Where>
void checkBoundPair(double lower, double upper, const Where& where) {
  if (badSolverBoundPair(lower, upper)) {
    std::ostringstream os;
    os << whereText(where) << ": invalid bounds [" << lower << ", " << upper
       << "] (expected lower <= upper, no NaN, lower < 1e20, upper > -1e20: magnitudes from 1e20 "
          "on are infinite)";
    throw std::invalid_argument(os.str());
  }
}

template <class Where>
void checkFiniteValue(double v, const Where& where) {
  if (!std::isfinite(v))
    throw std::invalid_argument(whereText(where) +
                                ": value is not finite (expected a finite number)");
}

// Model::validate() does not check that row indices within a column are unique; both libraries
// misbehave (GLPK aborts) on duplicates, so the adapters reject them.
inline void checkNoDuplicateEntries(const Model& m, const std::string& solver) {
  std::vector<int> lastColumn(m.numRows(), -1);
  for (int j = 0; j < m.numCols(); ++j)
    for (int p = m.A.colStart[j]; p < m.A.colStart[j + 1]; ++p) {
      const int i = m.A.rowIndex[p];
      if (lastColumn[i] == j)
        throw std::invalid_argument(solver + "::load: column " + m.colName(j) +
                                    " has two entries in row " + m.rowName(i) +
                                    " (expected unique row indices per column)");
      lastColumn[i] = j;
    }
}

inline void checkOptions(const SolverOptions& o, const std::string& solver) {
  if (o.iterationLimit < 0)
    throw std::invalid_argument(solver + "::setOptions: iterationLimit " +
                                std::to_string(o.iterationLimit) + " (expected >= 0)");
  if (!(o.timeLimitSeconds > 0))
    throw std::invalid_argument(solver + "::setOptions: timeLimitSeconds must be > 0");
  if (!(o.primalFeasibilityTolerance > 0 && o.primalFeasibilityTolerance < 1))
    throw std::invalid_argument(solver +
                                "::setOptions: primalFeasibilityTolerance must be in (0, 1)");
  if (!(o.dualFeasibilityTolerance > 0 && o.dualFeasibilityTolerance < 1))
    throw std::invalid_argument(solver + "::setOptions: dualFeasibilityTolerance must be in (0, 1)");
}

inline void checkBasisSizes(const Model& m, const Basis& b, const std::string& solver) {
  if (b.empty()) return;
  if (static_cast<int>(b.colStatus.size()) != m.numCols() ||
      static_cast<int>(b.rowStatus.size()) != m.numRows())
    throw std::invalid_argument(solver + "::setBasis: basis has " +
                                std::to_string(b.colStatus.size()) + " column and " +
                                std::to_string(b.rowStatus.size()) + " row statuses (expected " +
                                std::to_string(m.numCols()) + " and " +
                                std::to_string(m.numRows()) + ")");
}

}  // namespace lp::detail
