// lp::detail::computeScaling (lp/simplex/Scaling.h): every factor a power of two, so scaling and
// unscaling are exact; empty rows and columns keep factor 1; columns equilibrated to a largest
// |a'| within a factor √2 of 1; row and column scalings by powers of two undone to within one
// binade; and on badly scaled matrices (entries over 23 decades) the spread max|a'|/min|a'|
// brought back near that of the unscaled core.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "lp/model/Model.h"
#include "lp/simplex/Scaling.h"

namespace {

using lp::SparseMatrix;
using lp::detail::computeScaling;

// m × n, each entry present with probability density, magnitude core(gen) · r_i · c_j.
SparseMatrix randomMatrix(int m, int n, double density, const std::vector<double>& rowFactor,
                          const std::vector<double>& colFactor, std::mt19937& gen) {
  SparseMatrix A;
  A.numRows = m;
  A.numCols = n;
  std::bernoulli_distribution present(density), negative(0.5);
  std::uniform_real_distribution<double> core(0.5, 2.0);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < m; ++i) {
      if (!present(gen)) continue;
      A.rowIndex.push_back(i);
      A.value.push_back((negative(gen) ? -1.0 : 1.0) * core(gen) * rowFactor[i] * colFactor[j]);
    }
    A.colStart.push_back(static_cast<int>(A.rowIndex.size()));
  }
  return A;
}

// count random factors 10^e, e uniform in [−decades, decades].
std::vector<double> powersOfTen(int count, double decades, std::mt19937& gen) {
  std::uniform_real_distribution<double> e(-decades, decades);
  std::vector<double> f(count);
  for (double& x : f) x = std::pow(10.0, e(gen));
  return f;
}

// A random m × n matrix with row and column factors over ±decades, and its scaling.
struct Scaled {
  SparseMatrix A;
  std::vector<double> R, C;
};
Scaled scaledRandom(int m, int n, double decades, double density, unsigned seed) {
  std::mt19937 gen(seed);
  const std::vector<double> r = powersOfTen(m, decades, gen), c = powersOfTen(n, decades, gen);
  Scaled s{randomMatrix(m, n, density, r, c, gen), {}, {}};
  computeScaling(s.A, s.R, s.C);
  return s;
}

bool powerOfTwo(double s) {
  int e;
  return s > 0.0 && std::isfinite(s) && std::frexp(s, &e) == 0.5;
}

// max|a| / min|a| over the non-zero entries of R A C (R, C empty: unscaled).
double spread(const SparseMatrix& A, const std::vector<double>& R, const std::vector<double>& C) {
  double lo = HUGE_VAL, hi = 0.0;
  for (int j = 0; j < A.numCols; ++j)
    for (int p = A.colStart[j]; p < A.colStart[j + 1]; ++p) {
      const double v = std::fabs(A.value[p]) * (R.empty() ? 1.0 : R[A.rowIndex[p]]) *
                       (C.empty() ? 1.0 : C[j]);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  return hi / lo;
}

TEST(Scaling, FactorsArePowersOfTwoAndUnscalingIsExact) {
  const int m = 40, n = 60;
  const auto [A, R, C] = scaledRandom(m, n, 8.0, 0.2, 11);
  ASSERT_EQ(static_cast<int>(R.size()), m);
  ASSERT_EQ(static_cast<int>(C.size()), n);
  for (double s : R) EXPECT_TRUE(powerOfTwo(s)) << s;
  for (double s : C) EXPECT_TRUE(powerOfTwo(s)) << s;
  // a' = a·R·C and back: bit for bit (no entry here leaves the normal range).
  for (int j = 0; j < n; ++j)
    for (int p = A.colStart[j]; p < A.colStart[j + 1]; ++p) {
      const double a = A.value[p], scaled = a * R[A.rowIndex[p]] * C[j];
      EXPECT_EQ(scaled / C[j] / R[A.rowIndex[p]], a);
    }
  // A bound in model units is the same bound after x' = x / C and back (as lp::Simplex uses it).
  for (double x : {1.0, -3.7, 1e-300, 123456.789, 1e300}) {
    for (double s : C) {
      if (!std::isfinite(x / s)) continue;
      EXPECT_EQ((x / s) * s, x);
    }
  }
}

TEST(Scaling, EmptyRowsAndColumnsKeepFactorOne) {
  SparseMatrix A;
  A.numRows = 3;
  A.numCols = 3;
  A.colStart = {0, 1, 1, 2};  // column 1 empty; row 1 empty
  A.rowIndex = {0, 2};
  A.value = {1e6, -1e-6};
  std::vector<double> R, C;
  computeScaling(A, R, C);
  EXPECT_EQ(R[1], 1.0);
  EXPECT_EQ(C[1], 1.0);
  EXPECT_NE(R[0] * C[0], 1.0) << "the non-empty entries are scaled";
}

TEST(Scaling, ColumnsAreEquilibratedToALargestMagnitudeNearOne) {
  const int n = 30;
  const auto [A, R, C] = scaledRandom(30, n, 5.0, 0.3, 3);
  for (int j = 0; j < n; ++j) {
    if (A.colStart[j + 1] == A.colStart[j]) continue;
    double hi = 0.0;
    for (int p = A.colStart[j]; p < A.colStart[j + 1]; ++p)
      hi = std::max(hi, std::fabs(A.value[p]) * R[A.rowIndex[p]] * C[j]);
    EXPECT_GE(hi, 1.0 / std::sqrt(2.0)) << "column " << j;
    EXPECT_LE(hi, std::sqrt(2.0)) << "column " << j;
  }
}

// A matrix of ±1 with rows and columns multiplied by powers of two 2^−20..2^20 (spread up to
// 2^80): every scaled |a'| is a power of two, each column's largest exactly 1, and the spread at
// most 2 (a geometric mean that falls halfway between two powers of two is rounded to one of
// them, so rows can end one binade apart).
TEST(Scaling, PowerOfTwoRowAndColumnScalingsAreUndoneToOneBinade) {
  std::mt19937 gen(17);
  std::uniform_int_distribution<int> exponent(-20, 20);
  const int m = 12, n = 9;
  std::vector<double> r(m), c(n);
  for (double& x : r) x = std::ldexp(1.0, exponent(gen));
  for (double& x : c) x = std::ldexp(1.0, exponent(gen));
  SparseMatrix A;
  A.numRows = m;
  A.numCols = n;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < m; ++i) {
      A.rowIndex.push_back(i);
      A.value.push_back(((i + j) % 3 == 0 ? -1.0 : 1.0) * r[i] * c[j]);
    }
    A.colStart.push_back(static_cast<int>(A.rowIndex.size()));
  }
  ASSERT_GT(spread(A, {}, {}), 1e9);
  std::vector<double> R, C;
  computeScaling(A, R, C);
  for (int j = 0; j < n; ++j) {
    double hi = 0.0;
    for (int p = A.colStart[j]; p < A.colStart[j + 1]; ++p) {
      const double a = std::fabs(A.value[p] * R[A.rowIndex[p]] * C[j]);
      EXPECT_TRUE(powerOfTwo(a)) << a;
      hi = std::max(hi, a);
    }
    EXPECT_EQ(hi, 1.0) << "column " << j;
  }
  EXPECT_LE(spread(A, R, C), 2.0);
}

// Entries over about 23 decades (random row and column factors 10^−6..10^6 around a core in
// [0.5, 2] of spread 4.0): unscaled spread 7.7e22, scaled 11.6 (measured). Required: the scaled
// spread within a factor 10 of the core's, i.e. the row and column factors are recovered to
// within one decade overall.
TEST(Scaling, BadlyScaledMatrixGetsASpreadNearItsCore) {
  std::mt19937 gen(2026);
  const int m = 50, n = 80;
  const std::vector<double> r = powersOfTen(m, 6.0, gen), c = powersOfTen(n, 6.0, gen);
  std::mt19937 same = gen;  // the core: the same entries without the factors
  const SparseMatrix A = randomMatrix(m, n, 0.15, r, c, gen);
  const SparseMatrix core = randomMatrix(m, n, 0.15, std::vector<double>(m, 1.0),
                                         std::vector<double>(n, 1.0), same);
  const double before = spread(A, {}, {});
  const double coreSpread = spread(core, {}, {});
  ASSERT_GT(before, 1e15) << "the test matrix is badly scaled";
  std::vector<double> R, C;
  computeScaling(A, R, C);
  const double after = spread(A, R, C);
  EXPECT_LT(after, 10.0 * coreSpread) << "before " << before << ", core " << coreSpread;
}

// Negligible entries (kScalingNegligibleGap): one below a 1e6 gap in both its row and its column
// takes no part; graded magnitudes (ratios 1e3 down to 1e-18, as Δt^k/k! in a chain's Φ) and an
// entry far below its row's largest but alone in its column (a big-M row) do. The factors of a
// matrix with the noise entry equal those without it.
TEST(Scaling, EntriesBelowAGapInRowAndColumnAreIgnored) {
  auto matrix = [](bool withNoise) {
    SparseMatrix A;
    A.numRows = 3;
    A.numCols = 4;
    // Column 0: 1 (row 0), 1e-2 (row 1), [6.7e-17 (row 2)]; column 1: 1 (row 2), 0.5 (row 1);
    // column 2: 1e6 (row 0, a big-M entry: row 0 is {1, 1e6, 1}, its 1s lie below a 1e6 gap
    // in the row but are their columns' largest); column 3: 1 (row 0), 3e-3 (row 2).
    A.colStart = {0};
    auto push = [&](int i, double v) {
      A.rowIndex.push_back(i);
      A.value.push_back(v);
    };
    push(0, 1.0), push(1, 1e-2);
    if (withNoise) push(2, 6.7e-17);
    A.colStart.push_back(static_cast<int>(A.rowIndex.size()));
    push(2, 1.0), push(1, 0.5);
    A.colStart.push_back(static_cast<int>(A.rowIndex.size()));
    push(0, 1e6);
    A.colStart.push_back(static_cast<int>(A.rowIndex.size()));
    push(0, 1.0), push(2, 3e-3);
    A.colStart.push_back(static_cast<int>(A.rowIndex.size()));
    return A;
  };
  const SparseMatrix noisy = matrix(true), clean = matrix(false);
  const std::vector<char> counts = lp::detail::scalingEntries(noisy);
  ASSERT_EQ(counts.size(), 8u);
  EXPECT_EQ(counts[2], 0) << "6.7e-17: below a 1e16 gap in row 2 and column 0";
  for (int p : {0, 1, 3, 4, 5, 6, 7}) EXPECT_EQ(counts[p], 1) << p;
  std::vector<double> R, C, cleanR, cleanC;
  computeScaling(noisy, R, C);
  computeScaling(clean, cleanR, cleanC);
  EXPECT_EQ(R, cleanR);
  EXPECT_EQ(C, cleanC);

  SparseMatrix graded;  // one column 1, 1e-3, ..., 1e-18 over 7 rows: no gap of 1e6
  graded.numRows = 7;
  graded.numCols = 1;
  for (int i = 0; i < 7; ++i) {
    graded.rowIndex.push_back(i);
    graded.value.push_back(std::pow(10.0, -3.0 * i));
  }
  graded.colStart = {0, 7};
  for (char c : lp::detail::scalingEntries(graded)) EXPECT_EQ(c, 1);
}

}  // namespace
