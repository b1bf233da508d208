#include "lp/simplex/PivotRow.h"

#include <cstdint>

#include "lp/simplex/SimplexConstants.h"

namespace lp::detail {

void PivotRow::setup(int N) {
  value.assign(N, 0.0);
  list.assign(N, 0);  // capacity N, pages touched now
  list.clear();
  listBuffer.assign(N, 0);
  mark.assign(N, 0);
  touched_.assign(static_cast<std::size_t>(N) / 64 + 1, 0);
}

bool PivotRow::columnsAscending(const ScaledLp& lp) {
  if (lp.patternStamp != 0 && lp.patternStamp == ascendingStamp_) return ascending_;
  bool ascending = true;
  for (int j = 0; j < lp.n && ascending; ++j)
    for (int p = lp.aStart[j] + 1; p < lp.aStart[j + 1]; ++p)
      if (lp.aIndex[p] <= lp.aIndex[p - 1]) {
        ascending = false;
        break;
      }
  ascendingStamp_ = lp.patternStamp;
  ascending_ = ascending;
  return ascending;
}

// The ordered row-wise pass (PivotRow.h), issue 20, callgrind of bench/profile_horizon class
// pivot1 (mass-offset H = 50, the 193 one-pivot samples; ρ_r is priced once a pivot): price
// 6.81 k -> 5.73 k instructions a pivot with kOrderedRowFraction = 0.5 (0.35: 6.01 k, 0.7:
// 5.74 k; every row that way: 6.43 k: on a dense ρ the row pass's per-entry basis test and
// bitmap cost more than the column sums). ~34 of m = 100 rows non-zero, ~200 row entries.
void PivotRow::price(const SparseVector& v, const ScaledLp& lp, const BasisState& basis) {
  // Raw pointers and a local list cursor: mark is a char array, and a char store may alias any
  // object, so the loops through the vectors reloaded their data pointers after every mark
  // store (issue 20). The list is written into a buffer of size N and copied into list at the
  // end (one memcpy; a list.resize(N) first cost 2 instructions per variable: price +15 % on
  // arm-offset H = 50).
  const int m = lp.m, n = lp.n;
  const double* rho = v.value.data();
  double* val = value.data();
  char* mk = mark.data();
  int* out = listBuffer.data();
  int count = 0;
  if (v.count >= 0 && v.count < kDenseRowFraction * m) {
    const int* arStart = lp.arStart.data();
    const int* arIndex = lp.arIndex.data();
    const double* arValue = lp.arValue.data();
    const int* rowIndex = v.index.data();
    for (int t = 0; t < v.count; ++t) {
      const int i = rowIndex[t];
      const double ri = rho[i];
      const int last = arStart[i + 1];
      for (int q = arStart[i]; q < last; ++q) {
        const int j = arIndex[q];
        if (!mk[j]) {
          mk[j] = 1;
          out[count++] = j;
        }
        val[j] += ri * arValue[q];
      }
      const int li = n + i;
      if (!mk[li]) {
        mk[li] = 1;
        out[count++] = li;
      }
      val[li] = -ri;
    }
  } else if (orderedRows_ && v.count >= 0 && v.count < kOrderedRowFraction * m &&
             columnsAscending(lp)) {
    // The column-wise result row by row (header): rows ascending, non-basic columns only.
    const int* arStart = lp.arStart.data();
    const int* arIndex = lp.arIndex.data();
    const double* arValue = lp.arValue.data();
    const int* basisPos = basis.basisPos.data();
    const int* logicalPos = basisPos + n;
    std::uint64_t* bits = touched_.data();
    int* logicalOut = out + n;  // the logicals' part of the list (out has room for N = n + m)
    int logicals = 0;
    for (int i = 0; i < m; ++i) {
      const double ri = rho[i];
      if (ri == 0.0) continue;
      const int last = arStart[i + 1];
      for (int q = arStart[i]; q < last; ++q) {
        const int j = arIndex[q];
        if (basisPos[j] >= 0) continue;
        bits[j >> 6] |= std::uint64_t{1} << (j & 63);
        val[j] += ri * arValue[q];
      }
      if (logicalPos[i] < 0) {
        val[n + i] = -ri;
        mk[n + i] = 1;
        logicalOut[logicals++] = n + i;
      }
    }
    const int words = (n + 63) / 64;
    for (int w = 0; w < words; ++w) {
      std::uint64_t b = bits[w];
      if (b == 0) continue;
      bits[w] = 0;
      do {
        const int j = w * 64 + __builtin_ctzll(b);
        b &= b - 1;
        if (val[j] != 0.0) {  // else it is +0, as the column-wise path leaves it
          mk[j] = 1;
          out[count++] = j;
        }
      } while (b != 0);
    }
    for (int t = 0; t < logicals; ++t) out[count + t] = logicalOut[t];  // count <= n: no overlap
    count += logicals;                                                   // (forward copy)
  } else {
    const int* aStart = lp.aStart.data();
    const int* aIndex = lp.aIndex.data();
    const double* aValue = lp.aValue.data();
    const int* basisPos = basis.basisPos.data();
    for (int j = 0; j < n; ++j) {
      if (basisPos[j] >= 0) continue;
      double a = 0.0;
      const int last = aStart[j + 1];
      for (int p = aStart[j]; p < last; ++p) a += aValue[p] * rho[aIndex[p]];
      if (a != 0.0) {
        val[j] = a;
        mk[j] = 1;
        out[count++] = j;
      }
    }
    const int* logicalPos = basisPos + n;
    for (int i = 0; i < m; ++i) {
      if (rho[i] == 0.0 || logicalPos[i] >= 0) continue;
      val[n + i] = -rho[i];
      mk[n + i] = 1;
      out[count++] = n + i;
    }
  }
  list.assign(out, out + count);
}

}  // namespace lp::detail
