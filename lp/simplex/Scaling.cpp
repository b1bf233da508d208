#include "lp/simplex/Scaling.h"

#include <algorithm>
#include <cmath>

namespace lp::detail {

namespace {
double powerOfTwo(double s) {
  if (!(s > 0.0) || !std::isfinite(s)) return 1.0;
  return std::ldexp(1.0, static_cast<int>(std::lround(std::log2(s))));
}
}  // namespace

void computeScaling(const SparseMatrix& A, std::vector<double>& rowScale,
                    std::vector<double>& colScale) {
  const int m = A.numRows, n = A.numCols;
  rowScale.assign(m, 1.0);
  colScale.assign(n, 1.0);
  // Entries negligible against what their row's and column's largest predict take no part in
  // the factors (header: kScalingNegligibleEntry).
  std::vector<double> rowMin(m), rowMax(m, 0.0), colMax(n, 0.0);
  double matrixMax = 0.0;
  for (int j = 0; j < n; ++j)
    for (int p = A.colStart[j]; p < A.colStart[j + 1]; ++p) {
      const double v = std::fabs(A.value[p]);
      colMax[j] = std::max(colMax[j], v);
      rowMax[A.rowIndex[p]] = std::max(rowMax[A.rowIndex[p]], v);
      matrixMax = std::max(matrixMax, v);
    }
  std::vector<char> counts(A.value.size());
  for (int j = 0; j < n; ++j)
    for (int p = A.colStart[j]; p < A.colStart[j + 1]; ++p) {
      const double v = std::fabs(A.value[p]);
      // rowMax · colMax / matrixMax in this order: no overflow for entries up to ~1e154.
      const double predicted = rowMax[A.rowIndex[p]] / matrixMax * colMax[j];
      counts[p] = v != 0.0 && !(v < kScalingNegligibleEntry * predicted);
    }
  auto spread = [&]() {
    double lo = HUGE_VAL, hi = 0.0;
    for (int j = 0; j < n; ++j)
      for (int p = A.colStart[j]; p < A.colStart[j + 1]; ++p) {
        if (!counts[p]) continue;
        const double v = std::fabs(A.value[p]) * rowScale[A.rowIndex[p]] * colScale[j];
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    return hi > 0.0 ? hi / lo : 1.0;
  };
  double previous = spread();
  for (int pass = 0; pass < kScalePasses && previous > 1.0; ++pass) {
    // Rows.
    std::fill(rowMin.begin(), rowMin.end(), HUGE_VAL);
    std::fill(rowMax.begin(), rowMax.end(), 0.0);
    for (int j = 0; j < n; ++j)
      for (int p = A.colStart[j]; p < A.colStart[j + 1]; ++p) {
        if (!counts[p]) continue;
        const double v = std::fabs(A.value[p]) * colScale[j];
        const int i = A.rowIndex[p];
        rowMin[i] = std::min(rowMin[i], v);
        rowMax[i] = std::max(rowMax[i], v);
      }
    for (int i = 0; i < m; ++i)
      rowScale[i] = rowMax[i] > 0.0 ? 1.0 / std::sqrt(rowMin[i] * rowMax[i]) : 1.0;
    // Columns.
    for (int j = 0; j < n; ++j) {
      double lo = HUGE_VAL, hi = 0.0;
      for (int p = A.colStart[j]; p < A.colStart[j + 1]; ++p) {
        if (!counts[p]) continue;
        const double v = std::fabs(A.value[p]) * rowScale[A.rowIndex[p]];
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
      colScale[j] = hi > 0.0 ? 1.0 / std::sqrt(lo * hi) : 1.0;
    }
    const double now = spread();
    if (now > kScaleImprovement * previous) {
      previous = now;
      break;
    }
    previous = now;
  }
  // Equilibrate columns to max |a'| = 1, then round everything to powers of two.
  for (int i = 0; i < m; ++i) rowScale[i] = powerOfTwo(rowScale[i]);
  for (int j = 0; j < n; ++j) {
    double hi = 0.0;
    for (int p = A.colStart[j]; p < A.colStart[j + 1]; ++p)
      hi = std::max(hi, std::fabs(A.value[p]) * rowScale[A.rowIndex[p]]);
    colScale[j] = hi > 0.0 ? powerOfTwo(1.0 / hi) : 1.0;
  }
}

}  // namespace lp::detail
