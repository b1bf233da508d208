#include "lp/simplex/ScaledLp.h"

#include <algorithm>
#include <cmath>

#include "lp/simplex/Scaling.h"
#include "lp/simplex/SimplexConstants.h"

namespace lp::detail {

void ScaledLp::load(const Model& model) {
  m = model.numRows();
  n = model.numCols();
  N = n + m;
  computeScaling(model.A, rowScale, colScale);
  invColScale.resize(colScale.size());
  for (std::size_t j = 0; j < colScale.size(); ++j) invColScale[j] = 1.0 / colScale[j];
  const SparseMatrix& A = model.A;
  aStart = A.colStart;
  aIndex = A.rowIndex;
  patternStamp = nextPatternStamp();
  aValue.resize(A.value.size());
  for (int j = 0; j < n; ++j)
    for (int p = A.colStart[j]; p < A.colStart[j + 1]; ++p)
      aValue[p] = A.value[p] * rowScale[A.rowIndex[p]] * colScale[j];
  // Row-wise copy.
  arStart.assign(m + 1, 0);
  for (int p = 0; p < A.numNonzeros(); ++p) ++arStart[A.rowIndex[p] + 1];
  for (int i = 0; i < m; ++i) arStart[i + 1] += arStart[i];
  arIndex.resize(A.numNonzeros());
  arValue.resize(A.numNonzeros());
  cscToCsr.resize(A.numNonzeros());
  {
    std::vector<int> fill(arStart.begin(), arStart.end() - 1);
    for (int j = 0; j < n; ++j)
      for (int p = A.colStart[j]; p < A.colStart[j + 1]; ++p) {
        const int q = fill[A.rowIndex[p]]++;
        arIndex[q] = j;
        arValue[q] = aValue[p];
        cscToCsr[p] = q;
      }
  }
  lower.assign(N, 0.0);
  upper.assign(N, 0.0);
  cost.assign(N, 0.0);
  tolP.assign(N, 0.0);
  tolD.assign(N, 0.0);
  for (int j = 0; j < n; ++j) {
    lower[j] = solverBound(model.colLower[j]) / colScale[j];  // from ±1e20 on: ±inf
    upper[j] = solverBound(model.colUpper[j]) / colScale[j];
    cost[j] = model.cost[j] * colScale[j];
  }
  for (int i = 0; i < m; ++i) {
    lower[n + i] = solverBound(model.rowLower[i]) * rowScale[i];
    upper[n + i] = solverBound(model.rowUpper[i]) * rowScale[i];
    cost[n + i] = 0.0;
  }
}

void ScaledLp::setTolerances(const SolverOptions& options) {
  for (int j = 0; j < N; ++j) {
    const double scale = j < n ? colScale[j] : 1.0 / rowScale[j - n];
    // x = x'·scale: a scaled violation v is v·scale in model units.
    tolP[j] = kToleranceSafety * options.primalFeasibilityTolerance *
              std::clamp(1.0 / scale, kMinToleranceFactor, 1.0);
    // d = d'/scale for columns (y = y'·R for rows): a scaled dual error e is e/scale in model units.
    tolD[j] = kToleranceSafety * options.dualFeasibilityTolerance *
              std::clamp(scale, kMinToleranceFactor, 1.0);
  }
}

bool ScaledLp::boxed(int j) const { return std::isfinite(lower[j]) && std::isfinite(upper[j]); }

}  // namespace lp::detail
