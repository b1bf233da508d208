// Internal: lp::detail::PivotRow — a priced row vᵀ[A' −I] over the non-basic variables (PRICE):
// the pivotal row α_r = ρ_rᵀ[A' −I] of a dual or primal iteration, or the dual change of a
// split-twin exchange. HiGHS keeps the same thing in row_ap / row_ep. Not part of the public API.
//
// Invariant between uses: value is zero and mark clear everywhere, list empty (clear() restores
// it in O(entries set)).
#pragma once

#include <cstdint>
#include <vector>

#include "lp/factor/SparseVector.h"
#include "lp/simplex/BasisState.h"
#include "lp/simplex/ScaledLp.h"

namespace lp::detail {

struct PivotRow {
  std::vector<double> value;  // size N: α_j for listed j, 0 elsewhere
  std::vector<int> list;      // the j with value set (non-basic at pricing time)
  std::vector<char> mark;     // size N
  std::vector<int> listBuffer;  // size N: price() writes the list here first

  void setup(int N);
  // For tests: false prices every row at least kDenseRowFraction·m dense column by column (the
  // reference that the ordered row-wise pass reproduces bit for bit). Default true.
  void setOrderedRows(bool on) { orderedRows_ = on; }
  // value_j = vᵀ[A' −I]_j for non-basic j (logicals: −v_i), for v with a known pattern. Sparse v
  // (fewer than kDenseRowFraction·m entries) is priced row-wise through A' by rows, O(entries of
  // its rows), which also sets and lists basic j (every user skips them); denser v column-wise,
  // O(nnz(A')), listing only the non-basic j with a non-zero result.
  // The column-wise result is also computed row by row when that touches fewer entries (v with
  // fewer than kOrderedRowFraction·m listed entries; A' with every column's rows ascending):
  // the rows with v_i ≠ 0 in ascending i, each adding v_i·a_ij to value_j of its non-basic j,
  // then the touched j with a non-zero value listed in ascending j (a bitmap), then the
  // logicals. Each value_j then receives the products of its column's non-zero v_i in the
  // column's order, starting from +0 as the column-wise sum does; the products with v_i = 0
  // that the column-wise sum also adds are ±0 and leave a sum that is never −0 unchanged (x + ±0
  // = x for x ≠ 0; +0 + ±0 = +0), so the same bits, and the same list in the same order
  // (TestPivotRow: OrderedRowsReproduceTheColumnwisePriceBitForBit). Issue 20, callgrind of
  // bench/profile_horizon class pivot1: see PivotRow.cpp.
  void price(const SparseVector& v, const ScaledLp& lp, const BasisState& basis);
  static constexpr double kOrderedRowFraction = 0.5;
  // Whether every column of lp's A' lists its rows strictly ascending (cached by pattern stamp).
  bool columnsAscending(const ScaledLp& lp);
  void clear() {
    double* val = value.data();
    char* mk = mark.data();
    for (const int j : list) {
      val[j] = 0.0;
      mk[j] = 0;
    }
    list.clear();
  }

 private:
  std::vector<std::uint64_t> touched_;  // bitmap over j < n, all zero between calls
  std::uint64_t ascendingStamp_ = 0;     // pattern stamp columnsAscending last checked (0: none)
  bool ascending_ = false;
  bool orderedRows_ = true;
};

}  // namespace lp::detail
