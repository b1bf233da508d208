#include "lp/simplex/Scaling.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>

namespace lp::detail {

namespace {
double powerOfTwo(double s) {
  if (!(s > 0.0) || !std::isfinite(s)) return 1.0;
  return std::ldexp(1.0, static_cast<int>(std::lround(std::log2(s))));
}
// Largest magnitude at or below the first gap of `ratio` or more in the descending order of
// magnitudes (0 when there is no such gap). Sorts `magnitudes`.
double belowGap(std::vector<double>& magnitudes, double ratio) {
  std::sort(magnitudes.begin(), magnitudes.end(), std::greater<double>());
  for (std::size_t k = 1; k < magnitudes.size(); ++k)
    if (magnitudes[k] > 0.0 && magnitudes[k - 1] >= ratio * magnitudes[k]) return magnitudes[k];
  return 0.0;
}

}  // namespace

std::vector<char> scalingEntries(const SparseMatrix& A) {
  const int m = A.numRows, n = A.numCols;
  std::vector<std::vector<double>> byRow(m);
  std::vector<double> colCut(n), rowCut(m), magnitudes;
  for (int j = 0; j < n; ++j) {
    magnitudes.clear();
    for (int p = A.colStart[j]; p < A.colStart[j + 1]; ++p) {
      const double v = std::fabs(A.value[p]);
      magnitudes.push_back(v);
      byRow[A.rowIndex[p]].push_back(v);
    }
    colCut[j] = belowGap(magnitudes, kScalingNegligibleGap);
  }
  for (int i = 0; i < m; ++i) rowCut[i] = belowGap(byRow[i], kScalingNegligibleGap);
  std::vector<char> counts(A.value.size());
  for (int j = 0; j < n; ++j)
    for (int p = A.colStart[j]; p < A.colStart[j + 1]; ++p) {
      const double v = std::fabs(A.value[p]);
      counts[p] = v != 0.0 && !(v <= colCut[j] && v <= rowCut[A.rowIndex[p]]);
    }
  return counts;
}

void computeScaling(const SparseMatrix& A, std::vector<double>& rowScale,
                    std::vector<double>& colScale) {
  const int m = A.numRows, n = A.numCols;
  rowScale.assign(m, 1.0);
  colScale.assign(n, 1.0);
  // Entries below a magnitude gap in both their row and their column take no part in the
  // factors (header: kScalingNegligibleGap).
  std::vector<double> rowMin(m), rowMax(m);
  const std::vector<char> counts = scalingEntries(A);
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
