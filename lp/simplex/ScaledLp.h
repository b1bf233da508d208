// Internal: lp::detail::ScaledLp — the problem lp::Simplex iterates on: the loaded model scaled by
// powers of two (lp/simplex/Scaling.h), in the internal form [A' −I](x'; s') = 0 with one logical
// per row. Variables 0..n-1 are the columns, n..n+m-1 the row logicals (column −e_i, value the
// scaled row activity):
//     x'_j = x_j / C_j,   s'_i = R_i s_i,   c'_j = C_j c_j,   A' = R A C.
// Scaling and unscaling are exact (powers of two), so a bound set in model units is the same bound.
//
// Owns the scaled matrix (by columns and by rows), the working bounds, the costs and the
// per-variable tolerances. lower/upper are the working bounds: the setters write them, and the
// dual phase 1 and the primal's bound perturbation replace them for a while and restore them
// before they return. Not part of the public API.
#pragma once

#include <cstdint>
#include <vector>

#include "lp/factor/BasisFactor.h"
#include "lp/factor/SparseVector.h"
#include "lp/model/Model.h"
#include "lp/solver/Solver.h"

namespace lp::detail {

struct ScaledLp {
  int m = 0, n = 0, N = 0;  // rows, columns, variables (n + m)
  std::vector<double> rowScale, colScale, invColScale;  // R, C and 1/C
  std::vector<int> aStart, aIndex;  // A' by columns (the model's pattern)
  std::vector<double> aValue;
  std::uint64_t patternStamp = 0;  // fresh per load(): aStart/aIndex are fixed in between
  std::vector<int> arStart, arIndex;  // A' by rows
  std::vector<double> arValue;
  std::vector<int> cscToCsr;  // entry p by columns → the same entry by rows
  std::vector<double> lower, upper;  // size N, working bounds (logicals: the scaled row bounds)
  std::vector<double> cost;          // size N, c' (logicals: 0)
  // Size N: a basic value counts as infeasible beyond lower − tolP / upper + tolP, a reduced
  // cost as wrong-signed beyond ±tolD (see setTolerances).
  std::vector<double> tolP, tolD;

  // Scales model (validated by the caller) and fills everything above but the tolerances.
  void load(const Model& model);
  // tolP_j = kToleranceSafety · tol_P · clamp(1/scale_j, kMinToleranceFactor, 1) and
  // tolD_j = kToleranceSafety · tol_D · clamp(scale_j, kMinToleranceFactor, 1), scale_j = C_j for
  // a column and 1/R_i for a logical: bounds on the unscaled violation as far as the clamp allows.
  void setTolerances(const SolverOptions& options);
  // Entry p (by columns) of A' becomes scaled, in both copies.
  void setEntry(int p, double scaled) {
    aValue[p] = scaled;
    arValue[cscToCsr[p]] = scaled;
  }
  ColumnView columns() const {
    return ColumnView{m, n, aStart.data(), aIndex.data(), aValue.data(), patternStamp};
  }
  // Appends column j of [A' −I] to v (zero on j's rows, known pattern).
  void loadColumn(int j, SparseVector& v) const {
    if (j < n) {
      for (int p = aStart[j]; p < aStart[j + 1]; ++p) v.push(aIndex[p], aValue[p]);
    } else {
      v.push(j - n, -1.0);
    }
  }
  // How far value xj of variable j lies outside its bounds beyond tolP (0 when within).
  double primalInfeasibility(int j, double xj) const {
    if (xj < lower[j] - tolP[j]) return lower[j] - xj;
    if (xj > upper[j] + tolP[j]) return xj - upper[j];
    return 0.0;
  }
  bool boxed(int j) const;  // both bounds finite
};

}  // namespace lp::detail
