// Property test of BasisFactor's Forrest–Tomlin update (lp/factor/ForrestTomlin.h): thousands of
// random column replacements on random sparse non-singular bases, as the simplex does them
// (alpha = B⁻¹a_q through the factor, update(A, q, alpha, r) at a position with a large |alpha_r|,
// refactorisation when needsRefactor() asks), with sign records (twin exchanges) and exact
// logical-row changes interleaved. After every change, every solve of the updated factor (ftran,
// btran, and the sparse variants with an unknown and with a given pattern) equals the same solve
// of a fresh factorisation of the same basis to 1e-9 relative, and the sparse results' patterns
// are exact.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "lp/factor/BasisFactor.h"
#include "lp/factor/SparseVector.h"

namespace {

using lp::detail::BasisFactor;
using lp::detail::ColumnView;
using lp::detail::SparseVector;

// The structural part A (m × n, compressed columns) of [A −I]: column j has its home row j mod m
// with |a| in [2, 4] and up to perColumn − 1 others with |a| in [0.05, 0.8]; column j + 1 is the
// negative of column j for even j < twins (split twins, for the sign records).
struct Columns {
  int m = 0, n = 0;
  std::vector<int> start{0}, index;
  std::vector<double> value;
  ColumnView view() const { return ColumnView{m, n, start.data(), index.data(), value.data()}; }
  Eigen::VectorXd column(int j) const {
    Eigen::VectorXd c = Eigen::VectorXd::Zero(m);
    if (j < n) {
      for (int p = start[j]; p < start[j + 1]; ++p) c[index[p]] = value[p];
    } else {
      c[j - n] = -1.0;
    }
    return c;
  }
  Eigen::MatrixXd basis(const std::vector<int>& basicVar) const {
    Eigen::MatrixXd B(m, m);
    for (int k = 0; k < m; ++k) B.col(k) = column(basicVar[k]);
    return B;
  }
};

Columns randomColumns(int m, int n, int perColumn, int twins, std::mt19937& gen) {
  Columns A;
  A.m = m;
  std::uniform_int_distribution<int> row(0, m - 1), count(0, perColumn - 1);
  std::uniform_real_distribution<double> big(2.0, 4.0), small(0.05, 0.8);
  std::bernoulli_distribution negative(0.5);
  for (int j = 0; j < n; ++j) {
    if (j % 2 == 1 && j < twins) {  // the twin of column j − 1
      for (int p = A.start[j - 1]; p < A.start[j]; ++p) {
        A.index.push_back(A.index[p]);
        A.value.push_back(-A.value[p]);
      }
    } else {
      std::vector<int> rows{j % m};
      const int others = std::min(count(gen), m - 1);
      while (static_cast<int>(rows.size()) < 1 + others) {
        const int i = row(gen);
        if (std::find(rows.begin(), rows.end(), i) == rows.end()) rows.push_back(i);
      }
      std::sort(rows.begin(), rows.end());
      for (int i : rows) {
        const double a = i == j % m ? big(gen) : small(gen);
        A.index.push_back(i);
        A.value.push_back(negative(gen) ? -a : a);
      }
    }
    A.start.push_back(static_cast<int>(A.index.size()));
  }
  A.n = n;
  return A;
}

// ‖got − want‖∞ ≤ tol · ‖want‖∞ (relative; an exactly zero want must be matched exactly).
::testing::AssertionResult relativelyEqual(const double* got, const double* want, int m, double tol) {
  double err = 0.0, norm = 0.0;
  for (int i = 0; i < m; ++i) {
    err = std::max(err, std::fabs(got[i] - want[i]));
    norm = std::max(norm, std::fabs(want[i]));
  }
  if (err <= tol * norm) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "max error " << err << " against norm " << norm;
}

::testing::AssertionResult exactPattern(const SparseVector& v) {
  if (v.count < 0) return ::testing::AssertionFailure() << "pattern unknown";
  std::vector<int> listed(v.size(), 0);
  for (int t = 0; t < v.count; ++t) ++listed[v.index[t]];
  for (int i = 0; i < v.size(); ++i) {
    if (listed[i] > 1) return ::testing::AssertionFailure() << i << " listed twice";
    if (!listed[i] && v.value[i] != 0.0)
      return ::testing::AssertionFailure() << "unlisted non-zero at " << i;
  }
  return ::testing::AssertionSuccess();
}

// Every solve of `updated` against the same solve of `fresh`, a new factorisation of the basis
// the updated factor represents (a sign record exchanges a column for its twin, so both hold the
// same columns).
void expectSolvesEqual(BasisFactor& updated, BasisFactor& fresh, int m, std::mt19937& gen,
                       double tol) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> rhs(m);
  for (double& x : rhs) x = u(gen);

  std::vector<double> a = rhs, b = rhs;
  updated.ftran(a.data());
  fresh.ftran(b.data());
  EXPECT_TRUE(relativelyEqual(a.data(), b.data(), m, tol)) << "ftran";
  a = rhs;
  b = rhs;
  updated.btran(a.data());
  fresh.btran(b.data());
  EXPECT_TRUE(relativelyEqual(a.data(), b.data(), m, tol)) << "btran";

  SparseVector s, t;
  s.setup(m);
  t.setup(m);
  // Unknown pattern (dense right-hand side).
  s.value = rhs;
  s.count = SparseVector::kUnknownPattern;
  updated.ftranSparse(s);
  t.value = rhs;
  t.count = SparseVector::kUnknownPattern;
  fresh.ftranSparse(t);
  EXPECT_TRUE(relativelyEqual(s.value.data(), t.value.data(), m, tol)) << "ftranSparse, dense";
  EXPECT_TRUE(exactPattern(s)) << "ftranSparse, dense";
  // Given one- or two-entry patterns (the hypersparse paths), both directions.
  std::uniform_int_distribution<int> pos(0, m - 1);
  for (const bool transposed : {false, true}) {
    const int i0 = pos(gen), i1 = pos(gen);
    s.clear();
    t.clear();
    s.push(i0, 1.5);
    if (i1 != i0) s.push(i1, -0.5);
    for (int q = 0; q < s.count; ++q) t.push(s.index[q], s.value[s.index[q]]);
    if (transposed) {
      updated.btranSparse(s);
      fresh.btranSparse(t);
    } else {
      updated.ftranSparse(s);
      fresh.ftranSparse(t);
    }
    const char* what = transposed ? "btranSparse, given pattern" : "ftranSparse, given pattern";
    EXPECT_TRUE(relativelyEqual(s.value.data(), t.value.data(), m, tol)) << what;
    EXPECT_TRUE(exactPattern(s)) << what;
  }
}

struct RunCounts {
  int changes = 0, forrestTomlin = 0, refactorisations = 0, signRecords = 0, rowChanges = 0;
};

// `steps` attempted basis changes on one random problem of m rows.
RunCounts runRandomReplacements(int m, int steps, unsigned seed, bool withSignsAndRows) {
  std::mt19937 gen(seed);
  Columns A = randomColumns(m, 4 * m, 4, withSignsAndRows ? 2 * m : 0, gen);
  const int n = A.n;
  // Start from the slack basis with a third of the rows replaced by home-row structurals.
  std::vector<int> basic(m);
  for (int i = 0; i < m; ++i) basic[i] = (i % 3 == 0) ? i + m * 2 : n + i;
  BasisFactor f, fresh;
  f.setup(m, 4, 4 * m);
  fresh.setup(m, 4, 4 * m);
  EXPECT_EQ(f.factorize(A.view(), basic.data()), m);
  RunCounts counts;
  std::uniform_int_distribution<int> var(0, n + m - 1), posDist(0, m - 1);
  std::uniform_real_distribution<double> action(0.0, 1.0), deltaDist(-0.3, 0.3);
  std::vector<int> basisPos(n + m, -1);
  auto syncPositions = [&] {
    std::fill(basisPos.begin(), basisPos.end(), -1);
    for (int k = 0; k < m; ++k) basisPos[basic[k]] = k;
  };
  syncPositions();
  for (int step = 0; step < steps; ++step) {
    if (f.needsRefactor()) {
      EXPECT_LE(f.numUpdates(), 2 * BasisFactor::kMaxUpdates + 2);
      EXPECT_EQ(f.factorize(A.view(), basic.data()), m);
      ++counts.refactorisations;
    }
    const double what = action(gen);
    if (withSignsAndRows && what < 0.04) {
      // Sign record: the basic column at a random position exchanged for its twin.
      const int k = posDist(gen);
      const int j = basic[k];
      if (j >= 2 * m) continue;  // no twin
      const int twin = (j % 2 == 0) ? j + 1 : j - 1;
      if (basisPos[twin] >= 0) continue;
      f.negateColumns(&k, 1);
      basic[k] = twin;  // B·D: the factor holds the twin's column exactly
      syncPositions();
      ++counts.signRecords;
    } else if (withSignsAndRows && what < 0.16) {
      // Exact logical-row change: a basic structural gains delta in a row whose logical is basic.
      const int k = posDist(gen);
      const int j = basic[k];
      if (j >= n || j < 2 * m) continue;  // a twin's coefficient would break its pair
      int p = -1;  // an entry of column j in a row whose logical is basic
      for (int t = A.start[j]; t < A.start[j + 1]; ++t)
        if (basisPos[n + A.index[t]] >= 0 && (p < 0 || gen() % 2 == 0)) p = t;
      if (p < 0) continue;
      const int i = A.index[p];
      const double delta = deltaDist(gen);
      Eigen::MatrixXd next = A.basis(basic);
      next(i, k) += delta;
      if (Eigen::FullPivLU<Eigen::MatrixXd>(next).rcond() < 1e-4) continue;
      A.value[p] += delta;
      f.addLogicalRowChange(k, basisPos[n + i], delta);
      ++counts.rowChanges;
    } else {
      const int q = var(gen);
      if (basisPos[q] >= 0) continue;
      SparseVector alpha;
      alpha.setup(m);
      const Eigen::VectorXd aq = A.column(q);
      for (int i = 0; i < m; ++i)
        if (aq[i] != 0.0) alpha.push(i, aq[i]);
      f.ftranSparse(alpha);
      int r = -1;
      double largest = 0.0;
      for (int t = 0; t < alpha.count; ++t) largest = std::max(largest, std::fabs(alpha.value[alpha.index[t]]));
      // A random acceptable pivot (not only the largest), as a ratio test picks one.
      for (int t = 0; t < alpha.count; ++t) {
        const int k = alpha.index[t];
        const double a = std::fabs(alpha.value[k]);
        if (a >= 0.2 * largest && a > 0.2 && (r < 0 || gen() % 2 == 0)) r = k;
      }
      if (r < 0) continue;
      Eigen::MatrixXd next = A.basis(basic);
      next.col(r) = aq;
      if (Eigen::FullPivLU<Eigen::MatrixXd>(next).rcond() < 1e-4) continue;
      const int before = f.forrestTomlinUpdates();
      f.update(A.view(), q, alpha, r);
      counts.forrestTomlin += f.forrestTomlinUpdates() - before;
      basic[r] = q;
      syncPositions();
      ++counts.changes;
    }
    EXPECT_EQ(fresh.factorize(A.view(), basic.data()), m);
    SCOPED_TRACE("m = " + std::to_string(m) + ", seed " + std::to_string(seed) + ", step " +
                 std::to_string(step));
    expectSolvesEqual(f, fresh, m, gen, 1e-9);
    if (::testing::Test::HasFailure()) return counts;
  }
  return counts;
}

TEST(ForrestTomlin, RandomColumnReplacementsMatchAFreshFactorisation) {
  RunCounts total;
  for (const int m : {3, 12, 40, 90}) {
    for (const unsigned seed : {1u, 2u, 3u}) {
      const RunCounts c = runRandomReplacements(m, 700, seed * 7919u + m, false);
      if (HasFailure()) return;
      total.changes += c.changes;
      total.forrestTomlin += c.forrestTomlin;
      total.refactorisations += c.refactorisations;
    }
  }
  // Without sign records and row changes every replacement is a Forrest–Tomlin update.
  EXPECT_GE(total.changes, 3000);
  EXPECT_EQ(total.forrestTomlin, total.changes);
  EXPECT_GE(total.refactorisations, 20) << "the update limit and the density limit are reached";
  std::printf("changes %d (Forrest-Tomlin %d), refactorisations %d\n", total.changes,
              total.forrestTomlin, total.refactorisations);
}

TEST(ForrestTomlin, MixedWithSignRecordsAndLogicalRowChanges) {
  RunCounts total;
  for (const int m : {8, 30, 70}) {
    for (const unsigned seed : {11u, 12u}) {
      const RunCounts c = runRandomReplacements(m, 800, seed * 104729u + m, true);
      if (HasFailure()) return;
      total.changes += c.changes;
      total.forrestTomlin += c.forrestTomlin;
      total.refactorisations += c.refactorisations;
      total.signRecords += c.signRecords;
      total.rowChanges += c.rowChanges;
    }
  }
  EXPECT_GE(total.changes, 2000);
  EXPECT_GE(total.signRecords, 50);
  EXPECT_GE(total.rowChanges, 50);
  // Sign records are folded into the updated U; a row change sends the rest of its cycle to
  // product-form etas, so both kinds of update occur.
  EXPECT_GT(total.forrestTomlin, total.changes / 4);
  EXPECT_LT(total.forrestTomlin, total.changes);
  EXPECT_GE(total.refactorisations, 10);
  std::printf("changes %d (Forrest-Tomlin %d), sign records %d, row changes %d, refactorisations %d\n",
              total.changes, total.forrestTomlin, total.signRecords, total.rowChanges,
              total.refactorisations);
}

}  // namespace
