// lp::detail::PivotRow (lp/simplex/PivotRow.h): the ordered row-wise price (issue 20) against the
// column-wise price it replaces for rows of moderate density, bit for bit: the same values at
// every variable (the sign of zero included), the same list in the same order, the same marks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "lp/factor/SparseVector.h"
#include "lp/simplex/BasisState.h"
#include "lp/simplex/PivotRow.h"
#include "lp/simplex/ScaledLp.h"
#include "lp/simplex/SimplexConstants.h"

namespace {

using lp::detail::BasisState;
using lp::detail::PivotRow;
using lp::detail::ScaledLp;
using lp::detail::SparseVector;

// A random A' (m × n, rows ascending in each column unless `shuffled`), values over many binary
// orders of magnitude (so that a different summation order would show in the bits), both copies.
ScaledLp randomLp(int m, int n, int perColumn, bool shuffled, std::mt19937& gen) {
  ScaledLp lp;
  lp.m = m;
  lp.n = n;
  lp.N = n + m;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> expo(-20, 20), len(1, perColumn);
  lp.aStart.push_back(0);
  std::vector<int> rows(m);
  std::iota(rows.begin(), rows.end(), 0);
  for (int j = 0; j < n; ++j) {
    std::shuffle(rows.begin(), rows.end(), gen);
    std::vector<int> col(rows.begin(), rows.begin() + std::min(m, len(gen)));
    if (!shuffled) std::sort(col.begin(), col.end());
    for (const int i : col) {
      lp.aIndex.push_back(i);
      lp.aValue.push_back(gen() % 17 == 0 ? 0.0 : std::ldexp(u(gen), expo(gen)));  // explicit 0s
    }
    lp.aStart.push_back(static_cast<int>(lp.aIndex.size()));
  }
  const int nnz = lp.aStart[n];
  lp.arStart.assign(m + 1, 0);
  for (int p = 0; p < nnz; ++p) ++lp.arStart[lp.aIndex[p] + 1];
  for (int i = 0; i < m; ++i) lp.arStart[i + 1] += lp.arStart[i];
  lp.arIndex.resize(nnz);
  lp.arValue.resize(nnz);
  std::vector<int> fill(lp.arStart.begin(), lp.arStart.end() - 1);
  for (int j = 0; j < n; ++j)
    for (int p = lp.aStart[j]; p < lp.aStart[j + 1]; ++p) {
      const int q = fill[lp.aIndex[p]]++;
      lp.arIndex[q] = j;
      lp.arValue[q] = lp.aValue[p];
    }
  static std::uint64_t stamp = 1000;
  lp.patternStamp = ++stamp;
  return lp;
}

void expectSameRow(const PivotRow& a, const PivotRow& b, const char* what) {
  ASSERT_EQ(a.list.size(), b.list.size()) << what;
  for (std::size_t t = 0; t < a.list.size(); ++t) ASSERT_EQ(a.list[t], b.list[t]) << what << " " << t;
  for (std::size_t j = 0; j < a.value.size(); ++j) {
    ASSERT_TRUE(a.value[j] == b.value[j] && std::signbit(a.value[j]) == std::signbit(b.value[j]))
        << what << ": value " << j << ": " << a.value[j] << " vs " << b.value[j];
    ASSERT_EQ(a.mark[j], b.mark[j]) << what << ": mark " << j;
  }
}

}  // namespace

TEST(PivotRow, OrderedRowsReproduceTheColumnwisePriceBitForBit) {
  std::mt19937 gen(20261224);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> expo(-20, 20);
  int priced = 0;
  for (const int m : {10, 40, 100, 170}) {
    for (const bool shuffled : {false, true}) {
      const int n = 2 * m + static_cast<int>(gen() % 50);
      const ScaledLp lp = randomLp(m, n, 6, shuffled, gen);
      PivotRow ordered, columnwise;
      ordered.setup(lp.N);
      columnwise.setup(lp.N);
      columnwise.setOrderedRows(false);
      BasisState basis;
      basis.setup(m, n);
      for (int trial = 0; trial < 60; ++trial) {
        // A random basis: m of the N variables.
        std::vector<int> vars(lp.N);
        std::iota(vars.begin(), vars.end(), 0);
        std::shuffle(vars.begin(), vars.end(), gen);
        std::fill(basis.basisPos.begin(), basis.basisPos.end(), -1);
        for (int k = 0; k < m; ++k) {
          basis.basicVar[k] = vars[k];
          basis.basisPos[vars[k]] = k;
        }
        // ρ with a pattern of kDenseRowFraction·m .. m entries, some listed ones exactly ±0.
        SparseVector rho;
        rho.setup(m);
        std::vector<int> rows(m);
        std::iota(rows.begin(), rows.end(), 0);
        std::shuffle(rows.begin(), rows.end(), gen);
        const int lo = static_cast<int>(std::ceil(lp::detail::kDenseRowFraction * m));
        const int count = lo + static_cast<int>(gen() % (m - lo + 1));
        for (int t = 0; t < count; ++t) {
          const int kind = static_cast<int>(gen() % 12);
          rho.push(rows[t], kind == 0 ? 0.0 : kind == 1 ? -0.0 : std::ldexp(u(gen), expo(gen)));
        }
        ordered.price(rho, lp, basis);
        columnwise.price(rho, lp, basis);
        expectSameRow(ordered, columnwise, shuffled ? "shuffled columns" : "ascending columns");
        if (HasFailure()) return;
        ordered.clear();
        columnwise.clear();
        for (std::size_t j = 0; j < ordered.value.size(); ++j) {
          ASSERT_EQ(ordered.value[j], 0.0);
          ASSERT_EQ(ordered.mark[j], 0);
        }
        priced += count < PivotRow::kOrderedRowFraction * m;
      }
    }
  }
  EXPECT_GT(priced, 150);  // rows the ordered pass took (with ascending columns: half of them)
}
