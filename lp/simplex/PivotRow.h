// Internal: lp::detail::PivotRow — a priced row vᵀ[A' −I] over the non-basic variables (PRICE):
// the pivotal row α_r = ρ_rᵀ[A' −I] of a dual or primal iteration, or the dual change of a
// split-twin exchange. HiGHS keeps the same thing in row_ap / row_ep. Not part of the public API.
//
// Invariant between uses: value is zero and mark clear everywhere, list empty (clear() restores
// it in O(entries set)).
#pragma once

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
  // value_j = vᵀ[A' −I]_j for non-basic j (logicals: −v_i), for v with a known pattern. Sparse v
  // (fewer than kDenseRowFraction·m entries) is priced row-wise through A' by rows, O(entries of
  // its rows), which also sets and lists basic j (every user skips them); denser v column-wise,
  // O(nnz(A')), listing only the non-basic j with a non-zero result.
  void price(const SparseVector& v, const ScaledLp& lp, const BasisState& basis);
  void clear() {
    double* val = value.data();
    char* mk = mark.data();
    for (const int j : list) {
      val[j] = 0.0;
      mk[j] = 0;
    }
    list.clear();
  }
};

}  // namespace lp::detail
