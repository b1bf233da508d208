#include "lp/simplex/PivotRow.h"

#include "lp/simplex/SimplexConstants.h"

namespace lp::detail {

void PivotRow::setup(int N) {
  value.assign(N, 0.0);
  list.assign(N, 0);  // capacity N, pages touched now
  list.clear();
  mark.assign(N, 0);
}

void PivotRow::price(const SparseVector& v, const ScaledLp& lp, const BasisState& basis) {
  const int m = lp.m, n = lp.n;
  const double* rho = v.value.data();
  list.clear();
  if (v.count >= 0 && v.count < kDenseRowFraction * m) {
    for (int t = 0; t < v.count; ++t) {
      const int i = v.index[t];
      const double ri = rho[i];
      for (int q = lp.arStart[i]; q < lp.arStart[i + 1]; ++q) {
        const int j = lp.arIndex[q];
        if (!mark[j]) {
          mark[j] = 1;
          list.push_back(j);
        }
        value[j] += ri * lp.arValue[q];
      }
      const int li = n + i;
      if (!mark[li]) {
        mark[li] = 1;
        list.push_back(li);
      }
      value[li] = -ri;
    }
  } else {
    for (int j = 0; j < n; ++j) {
      if (basis.isBasic(j)) continue;
      double a = 0.0;
      for (int p = lp.aStart[j]; p < lp.aStart[j + 1]; ++p) a += lp.aValue[p] * rho[lp.aIndex[p]];
      if (a != 0.0) {
        value[j] = a;
        mark[j] = 1;
        list.push_back(j);
      }
    }
    for (int i = 0; i < m; ++i) {
      if (rho[i] == 0.0 || basis.isBasic(n + i)) continue;
      value[n + i] = -rho[i];
      mark[n + i] = 1;
      list.push_back(n + i);
    }
  }
}

}  // namespace lp::detail
