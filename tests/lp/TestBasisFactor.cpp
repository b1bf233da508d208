// lp::detail::BasisFactor (lp/factor/BasisFactor.h) against a dense Eigen LU of the same basis:
// ftran and btran, their sparse variants (with and without the right-hand side's pattern, the
// result's pattern exact), a long sequence of product-form updates and sign records with
// refactorisations where needsRefactor() asks for them, and singular and near-singular bases
// reported with the positions and rows a repair needs; and the flat elimination against the
// reference elimination on vectors, bit for bit, on random bases of six kinds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "lp/factor/BasisFactor.h"
#include "lp/factor/FactorLoops.h"
#include "lp/factor/SparseVector.h"
#include "tests/lp/AllocationCounter.h"

namespace {

using lp::detail::BasisFactor;
using lp::detail::ColumnView;
using lp::detail::SparseVector;

// The structural part A (m × n, compressed columns) of [A −I]; variable n + i is the logical −e_i.
struct Columns {
  int m = 0, n = 0;
  std::vector<int> start{0}, index;
  std::vector<double> value;
  // ColumnView::patternStamp (0: unknown); a test that sets it keeps the pattern.
  std::uint64_t stamp = 0;

  ColumnView view() const {
    return ColumnView{m, n, start.data(), index.data(), value.data(), stamp};
  }
  void add(const std::vector<std::pair<int, double>>& entries) {
    for (const auto& [i, a] : entries) {
      index.push_back(i);
      value.push_back(a);
    }
    start.push_back(static_cast<int>(index.size()));
    ++n;
  }
  Eigen::VectorXd column(int j) const {  // column j of [A −I]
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

// n random sparse columns of m rows: column j has its "home row" j mod m with |a| in [2, 4] and
// up to perColumn − 1 other entries with |a| in [0.05, 0.5], signs random. Columns with distinct
// home rows (and logicals of the remaining rows) form a basis that is column diagonally dominant
// after a permutation, hence non-singular and well conditioned.
Columns randomColumns(int m, int n, int perColumn, std::mt19937& gen) {
  Columns A;
  A.m = m;
  std::uniform_int_distribution<int> row(0, m - 1), count(0, perColumn - 1);
  std::uniform_real_distribution<double> big(2.0, 4.0), small(0.05, 0.5);
  std::bernoulli_distribution negative(0.5);
  for (int j = 0; j < n; ++j) {
    std::vector<int> rows{j % m};
    const int others = std::min(count(gen), m - 1);
    while (static_cast<int>(rows.size()) < 1 + others) {
      const int i = row(gen);
      if (std::find(rows.begin(), rows.end(), i) == rows.end()) rows.push_back(i);
    }
    std::sort(rows.begin(), rows.end());
    std::vector<std::pair<int, double>> entries;
    for (int i : rows) {
      const double a = i == j % m ? big(gen) : small(gen);
      entries.emplace_back(i, negative(gen) ? -a : a);
    }
    A.add(entries);
  }
  return A;
}

// Whether B is non-singular and well conditioned (full-pivoting LU: rank m, reciprocal condition
// estimate above minRcond).
bool wellConditioned(const Eigen::MatrixXd& B, double minRcond) {
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(B);
  return lu.isInvertible() && lu.rcond() > minRcond;
}

// A basis of `structurals` structural columns with distinct home rows and the logicals of the
// other rows, in random positions (see randomColumns: non-singular by construction).
std::vector<int> randomBasis(const Columns& A, int structurals, std::mt19937& gen) {
  const int m = A.m;
  std::vector<int> rows(m);
  for (int i = 0; i < m; ++i) rows[i] = i;
  std::shuffle(rows.begin(), rows.end(), gen);
  std::vector<int> basic;
  std::uniform_int_distribution<int> copy(0, A.n / m - 1);
  for (int t = 0; t < m; ++t) {
    const int i = rows[t];
    basic.push_back(t < structurals ? i + m * copy(gen) : A.n + i);
  }
  std::shuffle(basic.begin(), basic.end(), gen);
  return basic;
}

Eigen::VectorXd randomVector(int m, std::mt19937& gen) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd v(m);
  for (int i = 0; i < m; ++i) v[i] = u(gen);
  return v;
}

// ‖got − want‖∞ ≤ tol · (1 + ‖want‖∞).
void expectClose(const std::vector<double>& got, const Eigen::VectorXd& want, double tol,
                 const char* what) {
  ASSERT_EQ(static_cast<int>(got.size()), want.size()) << what;
  double err = 0.0;
  for (int i = 0; i < want.size(); ++i) err = std::max(err, std::fabs(got[i] - want[i]));
  EXPECT_LE(err, tol * (1.0 + want.lpNorm<Eigen::Infinity>())) << what;
}

// Every non-zero entry of v is listed exactly once and every unlisted entry is exactly zero.
void expectExactPattern(const SparseVector& v, const char* what) {
  ASSERT_GE(v.count, 0) << what;
  std::vector<int> listed(v.size(), 0);
  for (int t = 0; t < v.count; ++t) ++listed[v.index[t]];
  for (int i = 0; i < v.size(); ++i) {
    EXPECT_LE(listed[i], 1) << what << ": position " << i << " listed twice";
    if (!listed[i]) {
      EXPECT_EQ(v.value[i], 0.0) << what << ": unlisted non-zero at " << i;
    }
  }
}

std::vector<double> toStd(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

// Checks every solve of f against the dense basis B on a dense and a sparse right-hand side.
// alpha = B⁻¹ a_q through the factor's sparse solve, as the simplex's ftranColumn does.
SparseVector ftranColumn(BasisFactor& f, const Columns& A, int q, int m) {
  SparseVector alpha;
  alpha.setup(m);
  const Eigen::VectorXd aq = A.column(q);
  for (int i = 0; i < m; ++i)
    if (aq[i] != 0.0) alpha.push(i, aq[i]);
  f.ftranSparse(alpha);
  return alpha;
}

// The last position of alpha with |alpha_r| > 0.5, or −1: a pivot the random-update tests can
// take without making the basis ill-conditioned.
int wellSizedPivotRow(const SparseVector& alpha) {
  int r = -1;
  for (int t = 0; t < alpha.count; ++t)
    if (std::fabs(alpha.value[alpha.index[t]]) > 0.5) r = alpha.index[t];
  return r;
}

void expectSolvesMatch(BasisFactor& f, const Eigen::MatrixXd& B, std::mt19937& gen, double tol) {
  const int m = static_cast<int>(B.rows());
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(B);
  const Eigen::PartialPivLU<Eigen::MatrixXd> luT(B.transpose());
  const Eigen::VectorXd rhs = randomVector(m, gen);

  std::vector<double> v = toStd(rhs);
  f.ftran(v.data());
  expectClose(v, lu.solve(rhs), tol, "ftran");
  v = toStd(rhs);
  f.btran(v.data());
  expectClose(v, luT.solve(rhs), tol, "btran");

  // Sparse variants, pattern unknown (dense right-hand side).
  SparseVector s;
  s.setup(m);
  s.value = toStd(rhs);
  s.count = SparseVector::kUnknownPattern;
  f.ftranSparse(s);
  expectClose(s.value, lu.solve(rhs), tol, "ftranSparse, unknown pattern");
  expectExactPattern(s, "ftranSparse, unknown pattern");
  s.clear();
  for (double x : s.value) ASSERT_EQ(x, 0.0) << "clear() leaves zeros";
  s.value = toStd(rhs);
  s.count = SparseVector::kUnknownPattern;
  f.btranSparse(s);
  expectClose(s.value, luT.solve(rhs), tol, "btranSparse, unknown pattern");
  expectExactPattern(s, "btranSparse, unknown pattern");

  // Sparse variants with the pattern of a one- or two-entry right-hand side (hypersparse path).
  std::uniform_int_distribution<int> pos(0, m - 1);
  const int i0 = pos(gen), i1 = pos(gen);
  Eigen::VectorXd e = Eigen::VectorXd::Zero(m);
  e[i0] = 1.5;
  e[i1] -= 0.5;
  for (bool transposed : {false, true}) {
    s.clear();
    s.push(i0, 1.5);
    if (i1 != i0) s.push(i1, -0.5);
    else s.value[i0] = 1.0;
    if (transposed) f.btranSparse(s);
    else f.ftranSparse(s);
    const char* what = transposed ? "btranSparse, given pattern" : "ftranSparse, given pattern";
    expectClose(s.value, transposed ? luT.solve(e) : lu.solve(e), tol, what);
    expectExactPattern(s, what);
  }
}

TEST(BasisFactor, SolvesOfRandomSparseBasesMatchADenseLu) {
  std::mt19937 gen(20261215);
  for (const int m : {1, 2, 7, 40, 150}) {
    const Columns A = randomColumns(m, 2 * m, 4, gen);
    for (int trial = 0; trial < 3; ++trial) {
      const std::vector<int> basic = randomBasis(A, m - m / 4, gen);
      BasisFactor f;
      f.setup(m, 4, 2 * m);
      ASSERT_EQ(f.factorize(A.view(), basic.data()), m) << "m = " << m;
      EXPECT_TRUE(f.singularPositions().empty());
      EXPECT_EQ(f.numUpdates(), 0);
      EXPECT_FALSE(f.needsRefactor());
      SCOPED_TRACE("m = " + std::to_string(m) + ", trial " + std::to_string(trial));
      expectSolvesMatch(f, A.basis(basic), gen, 1e-10);
    }
  }
}

// Bases with many entries per column: the fill gives U columns of >= 4 entries on average, so
// the dense ftran takes its four-entries-a-round U loop (BasisFactor::ftran); the solves still
// match a dense LU, and the dense and the sparse ftran agree.
TEST(BasisFactor, DenseFtranWithLongUColumnsMatchesADenseLu) {
  std::mt19937 gen(20261224);
  for (const int m : {9, 40, 120}) {
    const Columns A = randomColumns(m, 2 * m, m / 2 + 4, gen);
    for (int trial = 0; trial < 3; ++trial) {
      const std::vector<int> basic = randomBasis(A, m, gen);
      BasisFactor f;
      f.setup(m, m / 2 + 4, 2 * m + 1);
      if (f.factorize(A.view(), basic.data()) != m) continue;  // a singular draw: next one
      SCOPED_TRACE("m = " + std::to_string(m) + ", trial " + std::to_string(trial));
      expectSolvesMatch(f, A.basis(basic), gen, 1e-8);
    }
  }
}

TEST(BasisFactor, SlackBasisIsMinusTheIdentity) {
  std::mt19937 gen(7);
  const Columns A = randomColumns(5, 5, 3, gen);
  std::vector<int> basic{5, 6, 7, 8, 9};
  BasisFactor f;
  f.setup(5);
  ASSERT_EQ(f.factorize(A.view(), basic.data()), 5);
  std::vector<double> v{1, -2, 3, -4, 5};
  f.ftran(v.data());
  EXPECT_EQ(v, (std::vector<double>{-1, 2, -3, 4, -5}));
}

// A long run of basis changes as the simplex does them: alpha = B⁻¹a_q, update at a position with
// a large |alpha_r|, refactorise when needsRefactor() says so; sign records (negated columns) in
// between. Every step's solves match the dense basis, and the updated factor agrees with a fresh
// factorisation of the same basis.
TEST(BasisFactor, LongUpdateSequenceStaysAccurateAndMatchesRefactorisation) {
  std::mt19937 gen(4242);
  const int m = 60;
  Columns A = randomColumns(m, 3 * m, 4, gen);
  std::vector<int> basic = randomBasis(A, m / 2, gen);
  BasisFactor f;
  f.setup(m, 4, 3 * m);
  ASSERT_EQ(f.factorize(A.view(), basic.data()), m);
  // Columns of the basis as the factor sees them (sign records negate them).
  Eigen::MatrixXd B = A.basis(basic);
  std::uniform_int_distribution<int> var(0, A.n + m - 1);
  std::bernoulli_distribution negateNow(0.05), sparseForm(0.5);
  int refactorisations = 0, updatesSinceRefactor = 0, changes = 0;
  for (int step = 0; step < 3000 && changes < 300; ++step) {
    if (f.needsRefactor()) {
      EXPECT_LE(updatesSinceRefactor, BasisFactor::kMaxUpdates);
      ASSERT_EQ(f.factorize(A.view(), basic.data()), m);
      B = A.basis(basic);  // a fresh factor has the plain columns
      ++refactorisations;
      updatesSinceRefactor = 0;
    }
    if (negateNow(gen)) {
      std::vector<int> positions{static_cast<int>(gen() % m), static_cast<int>(gen() % m)};
      if (positions[0] == positions[1]) positions.pop_back();
      f.negateColumns(positions.data(), static_cast<int>(positions.size()));
      for (int k : positions) B.col(k) = -B.col(k);
      continue;
    }
    const int q = var(gen);
    if (std::find(basic.begin(), basic.end(), q) != basic.end()) continue;
    const SparseVector alpha = ftranColumn(f, A, q, m);
    int r = -1;
    double best = 0.0;
    for (int t = 0; t < alpha.count; ++t) {
      const int k = alpha.index[t];
      if (std::fabs(alpha.value[k]) > best) best = std::fabs(alpha.value[k]), r = k;
    }
    if (best < 0.5) continue;  // keep the sequence well conditioned
    Eigen::MatrixXd next = B;
    next.col(r) = A.column(q);
    if (!wellConditioned(next, 1e-5)) continue;
    if (sparseForm(gen)) f.update(alpha, r);
    else f.update(alpha.value.data(), r);
    basic[r] = q;
    B = next;
    ++changes;
    ++updatesSinceRefactor;
    SCOPED_TRACE("after change " + std::to_string(changes));
    expectSolvesMatch(f, B, gen, 1e-8);
    if (HasFatalFailure()) return;
  }
  EXPECT_GE(changes, 250);
  EXPECT_GE(refactorisations, 2) << "needsRefactor() asks for a refactorisation by kMaxUpdates";
  // The updated factor (its eta file, possibly with sign records) against a fresh one of the same
  // basis: same solves.
  BasisFactor fresh;
  fresh.setup(m, 4, 3 * m);
  ASSERT_EQ(fresh.factorize(A.view(), basic.data()), m);
  const Eigen::VectorXd rhs = randomVector(m, gen);
  std::vector<double> a = toStd(rhs), b = toStd(rhs);
  f.ftran(a.data());
  fresh.ftran(b.data());
  // The fresh factor solves with the plain columns; B may hold negated ones (D = sign record).
  const Eigen::MatrixXd plain = A.basis(basic);
  Eigen::VectorXd signs(m);
  for (int k = 0; k < m; ++k) signs[k] = B.col(k).dot(plain.col(k)) < 0.0 ? -1.0 : 1.0;
  for (int k = 0; k < m; ++k) EXPECT_NEAR(a[k], signs[k] * b[k], 1e-8 * (1.0 + std::fabs(b[k])));
}

// Row batches (addLogicalRowChange): a basic structural column at position p gains delta in row
// i whose logical is basic at position q; the factor records B'⁻¹ = (I + delta e_q e_pᵀ) B⁻¹
// instead of refactorising. Batches of such changes (with repeats of the same entry, which merge),
// separated by pivots and sign records, keep every solve equal to the dense changed basis.
TEST(BasisFactor, LogicalRowChangesAreExactUpdates) {
  std::mt19937 gen(1510);
  const int m = 40;
  const Columns A = randomColumns(m, 2 * m, 4, gen);
  std::vector<int> basic = randomBasis(A, m / 2, gen);
  BasisFactor f;
  f.setup(m, 4, 2 * m);
  ASSERT_EQ(f.factorize(A.view(), basic.data()), m);
  Eigen::MatrixXd B = A.basis(basic);
  std::uniform_real_distribution<double> size(-0.3, 0.3);
  int changes = 0;
  for (int batch = 0; batch < 12; ++batch) {
    std::vector<int> structural, logical;
    for (int k = 0; k < m; ++k) (basic[k] < A.n ? structural : logical).push_back(k);
    ASSERT_FALSE(structural.empty());
    ASSERT_FALSE(logical.empty());
    for (int c = 0; c < 6; ++c) {
      const int p = structural[gen() % structural.size()];
      const int q = logical[gen() % logical.size()];
      const int row = basic[q] - A.n;  // the logical −e_row sits at position q
      for (int repeat = 0; repeat < 1 + c % 2; ++repeat) {  // odd c: the same entry twice (merged)
        const double delta = size(gen);
        Eigen::MatrixXd next = B;
        next(row, p) += delta;
        if (!wellConditioned(next, 1e-5)) continue;
        f.addLogicalRowChange(p, q, delta);
        B = next;
        ++changes;
      }
    }
    SCOPED_TRACE("after batch " + std::to_string(batch));
    expectSolvesMatch(f, B, gen, 1e-9);
    if (HasFatalFailure()) return;
    // Between batches: a sign record or a pivot closes the open batch.
    if (batch % 2 == 0) {
      const int k = static_cast<int>(gen() % m);
      f.negateColumns(&k, 1);
      B.col(k) = -B.col(k);
    } else {
      // Replace a structural column by itself plus a small change (a pivot the factor sees).
      const int r = structural[gen() % structural.size()];
      Eigen::VectorXd aq = B.col(r);
      aq[gen() % m] += 0.1;
      SparseVector alpha;
      alpha.setup(m);
      for (int i = 0; i < m; ++i)
        if (aq[i] != 0.0) alpha.push(i, aq[i]);
      f.ftranSparse(alpha);
      if (std::fabs(alpha.value[r]) < 0.5) continue;
      f.update(alpha, r);
      B.col(r) = aq;
    }
    expectSolvesMatch(f, B, gen, 1e-9);
    if (HasFatalFailure()) return;
  }
  EXPECT_GE(changes, 60);
  EXPECT_FALSE(f.needsRefactor()) << "row batches do not count towards kMaxUpdates";
}

// Two identical columns: rank m − 1, one singular position (one of the two) and one unpivoted
// row; putting that row's logical at that position gives a non-singular basis (the repair
// lp::Simplex does).
TEST(BasisFactor, SingularBasisNamesTheDependentPositionAndAFreeRow) {
  std::mt19937 gen(99);
  const int m = 30;
  Columns A = randomColumns(m, m, 4, gen);
  std::vector<int> basic = randomBasis(A, m / 2, gen);
  int k0 = -1;
  for (int k = 0; k < m && k0 < 0; ++k)
    if (basic[k] < A.n) k0 = k;
  ASSERT_GE(k0, 0);
  const int k1 = (k0 + 1) % m;
  // A copy of the structural at k0 as a new column, placed at position k1.
  std::vector<std::pair<int, double>> copy;
  for (int p = A.start[basic[k0]]; p < A.start[basic[k0] + 1]; ++p)
    copy.emplace_back(A.index[p], A.value[p]);
  A.add(copy);
  // Logicals are n + i: re-number the logicals after the column was added.
  for (int& v : basic)
    if (v >= A.n - 1) ++v;
  basic[k1] = A.n - 1;
  BasisFactor f;
  f.setup(m, 4, 2 * m);
  EXPECT_EQ(f.factorize(A.view(), basic.data()), m - 1);
  ASSERT_EQ(f.singularPositions().size(), 1u);
  ASSERT_EQ(f.unpivotedRows().size(), 1u);
  const int bad = f.singularPositions()[0];
  EXPECT_TRUE(bad == k0 || bad == k1) << "the dependent position is one of the two copies";
  basic[bad] = A.n + f.unpivotedRows()[0];
  EXPECT_EQ(f.factorize(A.view(), basic.data()), m) << "the repaired basis is non-singular";
  expectSolvesMatch(f, A.basis(basic), gen, 1e-9);
}

TEST(BasisFactor, EmptyColumnAndTwoColumnsOnOneRowAreSingular) {
  Columns A;
  A.m = 3;
  A.add({});                   // 0: empty column
  A.add({{1, 2.0}});           // 1
  A.add({{1, -3.0}});          // 2: same single row as 1
  BasisFactor f;
  f.setup(3);
  std::vector<int> withEmpty{0, 4, 5};  // column 0, logicals of rows 1 and 2
  EXPECT_EQ(f.factorize(A.view(), withEmpty.data()), 2);
  ASSERT_EQ(f.singularPositions().size(), 1u);
  EXPECT_EQ(f.singularPositions()[0], 0);
  EXPECT_EQ(f.unpivotedRows(), std::vector<int>{0});
  std::vector<int> sameRow{1, 2, 5};  // two columns on row 1, logical of row 2
  EXPECT_EQ(f.factorize(A.view(), sameRow.data()), 2);
  EXPECT_EQ(f.singularPositions().size(), 1u);
  EXPECT_EQ(f.unpivotedRows(), std::vector<int>{0}) << "row 0 has no column";
}

// A column that differs from another by δ on one row: singular for δ below the factor's
// tolerance (kSingularTolerance, absolute on the scaled matrix), regular and accurate above it;
// a column whose entries are all below the tolerance counts as zero.
TEST(BasisFactor, NearSingularBasesAreReportedBelowTheTolerance) {
  std::mt19937 gen(5);
  for (const double delta : {1e-13, 1e-3}) {
    Columns A;
    A.m = 4;
    A.add({{0, 1.0}, {1, 0.5}, {2, -0.75}});
    A.add({{0, 1.0}, {1, 0.5 + delta}, {2, -0.75}});
    A.add({{2, 0.25}, {3, 1.0}});
    std::vector<int> basic{0, 1, 2, 3};  // the three columns and the logical of row 0
    BasisFactor f;
    f.setup(4);
    const int rank = f.factorize(A.view(), basic.data());
    if (delta < BasisFactor::kSingularTolerance) {
      EXPECT_EQ(rank, 3) << "delta " << delta;
      EXPECT_EQ(f.singularPositions().size(), 1u);
    } else {
      EXPECT_EQ(rank, 4) << "delta " << delta;
      expectSolvesMatch(f, A.basis(basic), gen, 1e-6);  // condition ~ 1/delta
    }
  }
  Columns tiny;
  tiny.m = 2;
  tiny.add({{0, 1e-12}, {1, -1e-12}});
  std::vector<int> basic{0, 2};  // the column and the logical of row 1
  BasisFactor f;
  f.setup(2);
  EXPECT_EQ(f.factorize(tiny.view(), basic.data()), 1);
  EXPECT_EQ(f.singularPositions(), std::vector<int>{0});
}

TEST(SparseVector, ClearPushCopyAndPack) {
  SparseVector v;
  v.setup(10);
  v.push(3, 2.0);
  v.push(7, -1.0);
  EXPECT_EQ(v.count, 2);
  EXPECT_DOUBLE_EQ(v.squaredNorm(), 5.0);
  SparseVector w;
  w.setup(10);
  w.push(1, 9.0);
  w.copyFrom(v);
  EXPECT_EQ(w.value, v.value) << "copyFrom clears what w held";
  EXPECT_EQ(w.count, 2);
  v.clear();
  EXPECT_EQ(v.count, 0);
  EXPECT_EQ(v.value, std::vector<double>(10, 0.0));
  // Dense writes, then pack(): the pattern in ascending order; clear() of an unknown pattern.
  w.value[9] = 4.0;
  w.count = SparseVector::kUnknownPattern;
  w.pack();
  ASSERT_EQ(w.count, 3);
  EXPECT_EQ((std::vector<int>{w.index[0], w.index[1], w.index[2]}), (std::vector<int>{3, 7, 9}));
  w.count = SparseVector::kUnknownPattern;
  w.clear();
  EXPECT_EQ(w.value, std::vector<double>(10, 0.0));
}

// Issue 20: a control LP's factor never allocates after setup(), whatever basis comes. A dense
// basis fills every active column and row to m entries and L and U to m(m−1)/2 each, the most any
// basis can; an LP of up to BasisFactor::kWorstCaseRows rows reserves exactly that (a reserve of
// the structure's longest column and row plus slack let chain-long's factor reallocate inside
// control samples). Factorised after a slack basis, as a run's first pivots would.
TEST(BasisFactor, TheWorstFillOfAControlLpAllocatesNothingAfterSetup) {
  for (const int m : {20, 200, BasisFactor::kWorstCaseRows}) {
    std::mt19937 gen(20);
    std::uniform_real_distribution<double> small(-0.5, 0.5);
    Columns A;
    A.m = m;
    for (int j = 0; j < m; ++j) {
      std::vector<std::pair<int, double>> entries;
      for (int i = 0; i < m; ++i) entries.emplace_back(i, i == j ? 2.0 * m : small(gen));
      A.add(entries);
    }
    BasisFactor f;
    f.setup(m, m, m + 1);  // the structure's longest column and row (+ the logical)
    std::vector<int> slack(m), dense(m);
    for (int k = 0; k < m; ++k) {
      slack[k] = m + k;
      dense[k] = k;
    }
    lptest::gAllocations = 0;
    lptest::gCountAllocations = true;
    const int slackRank = f.factorize(A.view(), slack.data());
    const int denseRank = f.factorize(A.view(), dense.data());
    lptest::gCountAllocations = false;
    EXPECT_EQ(slackRank, m);
    EXPECT_EQ(denseRank, m);
    EXPECT_EQ(lptest::gAllocations.load(), 0) << "m = " << m;
  }
}

}  // namespace

// The solves share their kernels (issue 20): the dense ftran (the per-sample x_B solve) and the
// sparse ftran on a right-hand side whose pattern is unknown or at least kHyperDensity·m long
// (the first length that leaves the hypersparse path: the switch point) run the same L sweep and
// eta sweep, and the U sweeps do the same operations in the same order, so the results are equal
// entry by entry (==, not a tolerance), and the listed pattern is exact. The same for btran, and
// just below the switch point the hypersparse solves agree with the dense ones to rounding. On
// random bases through pivots, sign records and row batches.
TEST(BasisFactor, DenseAndSparseSolvesAgreeExactlyOnEitherSideOfTheSwitchPoint) {
  std::mt19937 gen(20261224);
  for (const int m : {10, 37, 120}) {
    const Columns A = randomColumns(m, 3 * m, 4, gen);
    std::vector<int> basic = randomBasis(A, m / 2, gen);
    BasisFactor f;
    f.setup(m, 4, 3 * m);
    ASSERT_EQ(f.factorize(A.view(), basic.data()), m);
    std::uniform_int_distribution<int> var(0, A.n + m - 1);
    const int switchCount = static_cast<int>(std::ceil(BasisFactor::kHyperDensity * m));
    int changes = 0;
    for (int step = 0; step < 400 && changes < 40; ++step) {
      if (f.needsRefactor()) {
        ASSERT_EQ(f.factorize(A.view(), basic.data()), m);
      }
      if (step % 7 == 3) {  // a sign record
        const int k = static_cast<int>(gen() % m);
        f.negateColumns(&k, 1);
      } else if (step % 11 == 5) {  // a row batch: structural position p, basic logical q
        std::vector<int> structural, logical;
        for (int k = 0; k < m; ++k) (basic[k] < A.n ? structural : logical).push_back(k);
        if (!structural.empty() && !logical.empty())
          f.addLogicalRowChange(structural[gen() % structural.size()],
                                logical[gen() % logical.size()], 0.01);
      } else {  // a pivot on a well-sized |alpha_r|
        const int q = var(gen);
        if (std::find(basic.begin(), basic.end(), q) != basic.end()) continue;
        const SparseVector alpha = ftranColumn(f, A, q, m);
        const int r = wellSizedPivotRow(alpha);
        if (r < 0) continue;
        f.update(alpha, r);
        basic[r] = q;
        ++changes;
      }
      SCOPED_TRACE("m = " + std::to_string(m) + ", step " + std::to_string(step));
      // Right-hand sides with patterns of switchCount − 1 (hypersparse), switchCount and m
      // entries, and one with the pattern unknown.
      for (const int count : {switchCount - 1, switchCount, m, -1}) {
        if (count == 0) continue;
        std::vector<int> rows(m);
        for (int i = 0; i < m; ++i) rows[i] = i;
        std::shuffle(rows.begin(), rows.end(), gen);
        const int listed = count < 0 ? m : count;
        std::vector<double> rhs(m, 0.0);
        std::uniform_real_distribution<double> entry(-1.0, 1.0);
        for (int t = 0; t < listed; ++t) rhs[rows[t]] = entry(gen);
        for (const bool forward : {true, false}) {
          std::vector<double> dense = rhs;
          std::vector<int> ignore(m);
          if (forward) f.ftran(dense.data());
          else f.btranSparse(dense.data(), ignore.data(), -1);
          SparseVector v;
          v.setup(m);
          if (count < 0) {
            v.value = rhs;
            v.count = SparseVector::kUnknownPattern;
          } else {
            for (int t = 0; t < listed; ++t) v.push(rows[t], rhs[rows[t]]);
          }
          if (forward) f.ftranSparse(v);
          else f.btranSparse(v);
          expectExactPattern(v, forward ? "ftranSparse" : "btranSparse");
          for (int i = 0; i < m; ++i) {
            if (count >= switchCount || count < 0) {
              EXPECT_EQ(v.value[i], dense[i]) << (forward ? "ftran " : "btran ") << i;
            } else {
              EXPECT_NEAR(v.value[i], dense[i], 1e-9 * (1.0 + std::fabs(dense[i])));
            }
          }
        }
      }
      if (HasFailure()) return;
    }
    EXPECT_GE(changes, 10);
  }
}

// ---- The flat elimination against the reference elimination ----
//
// factorize() eliminates on flat arrays (BasisFactor.h); setFlatElimination(false) runs the same
// elimination on vectors of vectors. Both must choose the same pivots in the same order and
// produce the same bits, also when fill outgrows the flat arrays (the fallback).

namespace {

enum class BasisKind { kRandomSparse, kTriangular, kSmallKernel, kRowSingletons, kMpcLike, kSingular };

// A value of either sign: mostly of order one, from a small set (ties in magnitude) or
// continuous; with `weak`, sometimes small enough to fail the threshold test against order one.
double randomEntry(std::mt19937& gen, bool weak) {
  static constexpr double kSet[] = {1.0, 0.5, 2.0, 0.25};
  std::uniform_int_distribution<int> pick(0, 9);
  std::uniform_real_distribution<double> u(0.1, 3.0);
  const int c = pick(gen);
  double a = c < 4 ? kSet[c] : u(gen);
  if (weak && c == 9) a = 0.01;
  return std::bernoulli_distribution(0.5)(gen) ? -a : a;
}

// A basis of kind `kind` with m positions: the structural columns it uses are the columns of A
// (m rows), basicVar mixes them with logicals (n + i) in random positions.
struct RandomBasis {
  Columns A;
  std::vector<int> basic;
};

RandomBasis makeBasis(BasisKind kind, int m, std::mt19937& gen) {
  RandomBasis r;
  r.A.m = m;
  std::uniform_int_distribution<int> row(0, m - 1);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::vector<int> rowPerm(m), colPerm(m);
  for (int i = 0; i < m; ++i) rowPerm[i] = colPerm[i] = i;
  std::shuffle(rowPerm.begin(), rowPerm.end(), gen);
  auto addColumn = [&](std::vector<std::pair<int, double>> entries) {
    std::sort(entries.begin(), entries.end());
    entries.erase(std::unique(entries.begin(), entries.end(),
                              [](const auto& a, const auto& b) { return a.first == b.first; }),
                  entries.end());
    r.A.add(entries);
  };
  const double logicalShare = u01(gen) * 0.6;
  std::vector<bool> logical(m);
  for (int k = 0; k < m; ++k) logical[k] = u01(gen) < logicalShare;
  switch (kind) {
    case BasisKind::kRandomSparse: {
      const int perColumn = 1 + static_cast<int>(u01(gen) * 5);
      for (int k = 0; k < m; ++k) {
        std::vector<std::pair<int, double>> e{{rowPerm[k], randomEntry(gen, false) * 3.0}};
        const int others = static_cast<int>(u01(gen) * perColumn);
        for (int t = 0; t < others; ++t) e.emplace_back(row(gen), randomEntry(gen, true));
        addColumn(e);
      }
      break;
    }
    case BasisKind::kTriangular:
    case BasisKind::kSmallKernel: {
      // Column k: its diagonal row rowPerm[k] and entries in rows of earlier columns (upper
      // triangular after permutation); a small kernel couples a few columns both ways.
      const int kernel = kind == BasisKind::kSmallKernel ? 2 + static_cast<int>(u01(gen) * 6) : 0;
      const int k0 = kernel > 0 ? static_cast<int>(u01(gen) * std::max(1, m - kernel)) : 0;
      const double density = u01(gen) * 3.0 / m;
      for (int k = 0; k < m; ++k) {
        std::vector<std::pair<int, double>> e{{rowPerm[k], randomEntry(gen, false)}};
        for (int j = 0; j < k; ++j)
          if (u01(gen) < density) e.emplace_back(rowPerm[j], randomEntry(gen, true));
        if (k >= k0 && k < k0 + kernel)
          for (int j = k0; j < std::min(m, k0 + kernel); ++j)
            if (j != k && u01(gen) < 0.6) e.emplace_back(rowPerm[j], randomEntry(gen, true));
        addColumn(e);
      }
      break;
    }
    case BasisKind::kRowSingletons: {
      // Lower triangular after permutation (column k: its diagonal row and rows of later
      // columns), the last columns a dense kernel on the last rows: no column singletons, so
      // row singletons are taken (several at a time when sparse); a weak diagonal fails the
      // threshold test and the next row singleton is tried.
      const int kernel = std::min(m, 2 + static_cast<int>(u01(gen) * 3));
      const double density = u01(gen) * 4.0 / m;
      for (int k = 0; k < m; ++k) {
        std::vector<std::pair<int, double>> e;
        if (k < m - kernel) {
          e.emplace_back(rowPerm[k], randomEntry(gen, false) * (u01(gen) < 0.3 ? 0.01 : 1.0));
          for (int j = k + 1; j < m; ++j)
            if (u01(gen) < density || j == k + 1) e.emplace_back(rowPerm[j], randomEntry(gen, false));
        } else {
          for (int j = m - kernel; j < m; ++j) e.emplace_back(rowPerm[j], randomEntry(gen, true));
        }
        addColumn(e);
      }
      for (int k = 0; k < m; ++k) logical[k] = logical[k] && u01(gen) < 0.2;
      break;
    }
    case BasisKind::kMpcLike: {
      // States x_1..x_H (nx each) and inputs u_0..u_{H−1} (nu each); rows: the dynamics
      // x_{t+1} − A x_t − B u_t = 0 (nx per step) and a few box rows. Column of x_t: +1 on its
      // dynamics row of step t−1, −A entries on the rows of step t, box rows; of u_t: −B on
      // step t. The basis takes m random structurals and logicals.
      const int nx = 1 + static_cast<int>(u01(gen) * 4), nu = 1 + static_cast<int>(u01(gen) * 2);
      const int steps = std::max(1, m / (2 * nx));
      const int dynRows = std::min(m, steps * nx);
      std::vector<std::vector<double>> Ad(nx, std::vector<double>(nx)), Bd(nx, std::vector<double>(nu));
      for (auto& a : Ad) for (double& x : a) x = u01(gen) < 0.5 ? 0.0 : randomEntry(gen, true);
      for (auto& b : Bd) for (double& x : b) x = u01(gen) < 0.3 ? 0.0 : randomEntry(gen, true);
      std::vector<std::vector<std::pair<int, double>>> cols;
      for (int t = 1; t <= steps; ++t)
        for (int s = 0; s < nx; ++s) {
          std::vector<std::pair<int, double>> e;
          const int own = (t - 1) * nx + s;
          if (own < dynRows) e.emplace_back(own, 1.0);
          for (int r2 = 0; r2 < nx && t < steps; ++r2)
            if (Ad[r2][s] != 0.0 && t * nx + r2 < dynRows) e.emplace_back(t * nx + r2, -Ad[r2][s]);
          if (dynRows < m && u01(gen) < 0.5) e.emplace_back(dynRows + row(gen) % (m - dynRows), 1.0);
          cols.push_back(e);
        }
      for (int t = 0; t < steps; ++t)
        for (int c = 0; c < nu; ++c) {
          std::vector<std::pair<int, double>> e;
          for (int r2 = 0; r2 < nx; ++r2)
            if (Bd[r2][c] != 0.0 && t * nx + r2 < dynRows) e.emplace_back(t * nx + r2, -Bd[r2][c]);
          if (dynRows < m && u01(gen) < 0.5) e.emplace_back(dynRows + row(gen) % (m - dynRows), 1.0);
          cols.push_back(e);
        }
      std::shuffle(cols.begin(), cols.end(), gen);
      for (int k = 0; k < m; ++k) addColumn(k < static_cast<int>(cols.size()) ? cols[k] : std::vector<std::pair<int, double>>{{row(gen), 1.0}});
      break;
    }
    case BasisKind::kSingular: {
      // Triangular-ish columns with defects: empty columns, repeated columns, a column or entry
      // below the tolerance, explicit zeros, two singletons on one row.
      for (int k = 0; k < m; ++k) {
        std::vector<std::pair<int, double>> e{{rowPerm[k], randomEntry(gen, false)}};
        if (u01(gen) < 0.3) e.emplace_back(row(gen), randomEntry(gen, true));
        const double d = u01(gen);
        if (d < 0.05) e.clear();
        else if (d < 0.10 && k > 0) e = {{rowPerm[k - 1], 1.0}};
        else if (d < 0.13) for (auto& x : e) x.second *= 1e-12;
        else if (d < 0.16) e.emplace_back(row(gen), 0.0);
        addColumn(e);
      }
      break;
    }
  }
  std::shuffle(colPerm.begin(), colPerm.end(), gen);
  r.basic.resize(m);
  for (int k = 0; k < m; ++k) {
    const int c = colPerm[k];
    r.basic[k] = logical[k] ? r.A.n + rowPerm[c] : c;
  }
  if (kind == BasisKind::kSingular && m > 2) {  // the same structural twice, sometimes
    const int a = row(gen), b = row(gen);
    if (r.basic[a] < r.A.n && u01(gen) < 0.5) r.basic[b] = r.basic[a];
  }
  return r;
}

// Exactly equal arrays (bit for bit: NaN-free results, so == on each entry and the sign of zero).
void expectBitwiseEqual(const std::vector<double>& a, const std::vector<double>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_TRUE(a[i] == b[i] && std::signbit(a[i]) == std::signbit(b[i]))
        << what << ": entry " << i << " differs, " << a[i] << " vs " << b[i];
  }
}

// Every solve of both factors on the same right-hand sides gives the same bits and patterns.
void expectSameSolves(BasisFactor& f, BasisFactor& g, int m, std::mt19937& gen) {
  const std::vector<double> rhs = toStd(randomVector(m, gen));
  std::vector<double> a = rhs, b = rhs;
  f.ftran(a.data());
  g.ftran(b.data());
  expectBitwiseEqual(a, b, "ftran");
  a = b = rhs;
  f.btran(a.data());
  g.btran(b.data());
  expectBitwiseEqual(a, b, "btran");
  std::uniform_int_distribution<int> pos(0, m - 1);
  for (bool transposed : {false, true}) {
    for (int entries : {-1, 1, 3}) {
      SparseVector s, t;
      s.setup(m);
      t.setup(m);
      if (entries < 0) {
        s.value = t.value = rhs;
        s.count = t.count = SparseVector::kUnknownPattern;
      } else {
        for (int e = 0; e < entries; ++e) {
          const int i = pos(gen);
          if (s.value[i] != 0.0) continue;
          s.push(i, rhs[i]);
          t.push(i, rhs[i]);
        }
      }
      if (transposed) {
        f.btranSparse(s);
        g.btranSparse(t);
      } else {
        f.ftranSparse(s);
        g.ftranSparse(t);
      }
      const char* what = transposed ? "btranSparse" : "ftranSparse";
      expectBitwiseEqual(s.value, t.value, what);
      ASSERT_EQ(s.count, t.count) << what;
      for (int e = 0; e < s.count; ++e) ASSERT_EQ(s.index[e], t.index[e]) << what << " pattern";
    }
  }
}

}  // namespace

TEST(BasisFactor, FlatEliminationReproducesTheReferenceBitForBit) {
  std::mt19937 gen(20261224);
  const BasisKind kinds[] = {BasisKind::kRandomSparse, BasisKind::kTriangular,
                             BasisKind::kSmallKernel, BasisKind::kRowSingletons,
                             BasisKind::kMpcLike,      BasisKind::kSingular};
  int bases = 0, rankDeficient = 0, withKernel = 0, fallbacks = 0;
  for (int trial = 0; trial < 3600; ++trial) {
    const BasisKind kind = kinds[trial % 6];
    const int m = 1 + static_cast<int>(std::uniform_int_distribution<int>(0, 3)(gen) == 0
                                           ? std::uniform_int_distribution<int>(0, 300)(gen)
                                           : std::uniform_int_distribution<int>(0, 40)(gen));
    RandomBasis r = makeBasis(kind, m, gen);
    // Odd trials: a pattern stamp (the replay's gather load, only values change here).
    if (trial % 2 == 1) r.A.stamp = lp::detail::nextPatternStamp();
    SCOPED_TRACE("trial " + std::to_string(trial) + ", kind " +
                 std::to_string(static_cast<int>(kind)) + ", m = " + std::to_string(m));
    BasisFactor fast, reference;
    fast.setup(m, 4, 8);  // small reserves: the factor grows what it needs
    reference.setup(m, 4, 8);
    reference.setFlatElimination(false);
    // Factorise twice (the second time over the first factorisation's state).
    for (int round = 0; round < 2; ++round) {
      const int rank = fast.factorize(r.A.view(), r.basic.data());
      ASSERT_EQ(rank, reference.factorize(r.A.view(), r.basic.data()));
      ASSERT_EQ(fast.pivotRows(), reference.pivotRows());
      ASSERT_EQ(fast.pivotPositions(), reference.pivotPositions());
      ASSERT_EQ(fast.singularPositions(), reference.singularPositions());
      ASSERT_EQ(fast.unpivotedRows(), reference.unpivotedRows());
      ASSERT_EQ(fast.factorNonzeros(), reference.factorNonzeros());
      if (rank < m) {
        // Repair as the simplex does, then compare again.
        for (std::size_t t = 0; t < fast.singularPositions().size(); ++t)
          r.basic[fast.singularPositions()[t]] = r.A.n + fast.unpivotedRows()[t];
        ++rankDeficient;
        continue;
      }
      ASSERT_EQ(fast.markowitzSteps(), reference.markowitzSteps());
      if (round == 0) withKernel += fast.markowitzSteps() > 0 ? 1 : 0;
      expectSameSolves(fast, reference, m, gen);
      // An update on top (eta or Forrest–Tomlin): the same state afterwards.
      SparseVector alpha;
      alpha.setup(m);
      const int entering = std::uniform_int_distribution<int>(0, r.A.n - 1)(gen);
      for (int p = r.A.start[entering]; p < r.A.start[entering + 1]; ++p)
        if (r.A.value[p] != 0.0) alpha.push(r.A.index[p], r.A.value[p]);
      fast.ftranSparse(alpha);
      int pivotPos = -1;
      for (int e = 0; e < alpha.count; ++e)
        if (std::fabs(alpha.value[alpha.index[e]]) > 0.1) pivotPos = alpha.index[e];
      if (pivotPos >= 0) {
        fast.update(r.A.view(), entering, alpha, pivotPos);
        reference.update(r.A.view(), entering, alpha, pivotPos);
        expectSameSolves(fast, reference, m, gen);
      }
      ++bases;
    }
    fallbacks += fast.flatFallbacks();
  }
  std::printf("[flat elimination] %d full-rank factorisations compared, %d rank-deficient, "
              "%d with Markowitz steps, %d fell back\n", bases, rankDeficient, withKernel, fallbacks);
  EXPECT_GT(bases, 3000);
  EXPECT_GT(rankDeficient, 100);
  EXPECT_GT(withKernel, 200);
  EXPECT_GT(fallbacks, 10) << "the fallback to the vectors is exercised";
}

// ---- The numeric replay against the full factorize ----
//
// factorize() on the basis it factorised last replays the recorded elimination's arithmetic
// (BasisFactor.h, setReplay). On random bases of the six kinds, each refactorised after many
// random value changes of its structural entries (rescaled, sign flipped, set to an explicit zero
// or to a value that can flip a threshold test, or left alone), the factor must be bit for bit
// the full factorize's (setReplay(false)): rank, pivots, dependent positions, fill, every solve;
// both the replay and its fallback to the full factorize must be exercised, and a factor of full
// rank from the flat path refactorised with unchanged values must replay (not fall back: an early
// version's load overwrote a logical's slot after a trailing explicit zero, which fell back).
TEST(BasisFactor, ReplayReproducesTheFullFactorizeBitForBit) {
  std::mt19937 gen(20261225);
  const BasisKind kinds[] = {BasisKind::kRandomSparse, BasisKind::kTriangular,
                             BasisKind::kSmallKernel, BasisKind::kRowSingletons,
                             BasisKind::kMpcLike,      BasisKind::kSingular};
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  int compared = 0, replays = 0, fallbacks = 0, builds = 0, withKernel = 0;
  for (int trial = 0; trial < 1200; ++trial) {
    const BasisKind kind = kinds[trial % 6];
    const int m = 1 + static_cast<int>(std::uniform_int_distribution<int>(0, 3)(gen) == 0
                                           ? std::uniform_int_distribution<int>(0, 200)(gen)
                                           : std::uniform_int_distribution<int>(0, 40)(gen));
    RandomBasis r = makeBasis(kind, m, gen);
    SCOPED_TRACE("trial " + std::to_string(trial) + ", kind " +
                 std::to_string(static_cast<int>(kind)) + ", m = " + std::to_string(m));
    BasisFactor fast, full;
    fast.setup(m, 4, 8);
    full.setup(m, 4, 8);
    full.setReplay(false);
    // How strongly this trial perturbs: a few entries (the wall rows) or many, small or large.
    const double share = u01(gen) < 0.5 ? 0.05 : 0.5;
    const double spread = u01(gen) < 0.5 ? 0.01 : 1.0;
    for (int round = 0; round < 12; ++round) {
      if (round >= 2) {
        for (double& a : r.A.value) {
          if (u01(gen) >= share) continue;
          const double d = u01(gen);
          if (d < 0.03) a = 0.0;                                // an explicit zero
          else if (d < 0.06) a = randomEntry(gen, true) * 0.01;  // may fail a threshold test
          else if (d < 0.09 && a == 0.0) a = randomEntry(gen, false);
          else a *= std::exp(spread * (2.0 * u01(gen) - 1.0)) * (u01(gen) < 0.1 ? -1.0 : 1.0);
        }
      }
      const int flatFallbacksBefore = fast.flatFallbacks();
      const int rank = fast.factorize(r.A.view(), r.basic.data());
      ASSERT_EQ(rank, full.factorize(r.A.view(), r.basic.data()));
      ASSERT_EQ(fast.pivotRows(), full.pivotRows());
      ASSERT_EQ(fast.pivotPositions(), full.pivotPositions());
      ASSERT_EQ(fast.singularPositions(), full.singularPositions());
      ASSERT_EQ(fast.unpivotedRows(), full.unpivotedRows());
      ASSERT_EQ(fast.factorNonzeros(), full.factorNonzeros());
      ASSERT_EQ(fast.markowitzSteps(), full.markowitzSteps());
      if (rank < m) continue;  // the same basis again (no repair): the replay is not built
      if (fast.markowitzSteps() > 0) ++withKernel;
      expectSameSolves(fast, full, m, gen);
      ++compared;
      if (fast.flatFallbacks() == flatFallbacksBefore) {
        // The same values again: a full-rank factor from the flat path always replays them.
        const int replaysBefore = fast.replays();
        ASSERT_EQ(fast.factorize(r.A.view(), r.basic.data()), m);
        ASSERT_EQ(fast.replays(), replaysBefore + 1) << "an unchanged basis fell back";
        expectSameSolves(fast, full, m, gen);
      }
    }
    replays += fast.replays();
    fallbacks += fast.replayFallbacks();
    builds += fast.replayBuilds();
    EXPECT_EQ(full.replays() + full.replayBuilds(), 0);
  }
  std::printf("[replay] %d full-rank factorisations compared (%d with Markowitz steps), %d "
              "programs built, %d replays, %d fell back\n",
              compared, withKernel, builds, replays, fallbacks);
  EXPECT_GT(compared, 6000);
  EXPECT_GT(replays, 3500);
  EXPECT_GT(fallbacks, 500) << "the checks and the fallback are exercised";
  EXPECT_GT(withKernel, 2000);
}

// Sparse bases of small integers (a diagonal and two more entries per column, so that kernels
// with fill arise and the flat elimination has room): exact cancellations make U entries exactly
// zero (their columns then get no update, a structural choice of the elimination) and make them
// non-zero again after a value change; the replay must notice both and give the full factorize's
// bits.
TEST(BasisFactor, ReplayFollowsExactCancellationsInU) {
  std::mt19937 gen(1224);
  std::uniform_int_distribution<int> pick(0, 3);
  const double kValues[] = {-2.0, -1.0, 1.0, 2.0};
  int compared = 0, replays = 0, fallbacks = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int m = 6 + trial % 12;
    std::uniform_int_distribution<int> row(0, m - 1);
    Columns A;
    A.m = m;
    for (int j = 0; j < m; ++j) {
      std::vector<int> rows{j, row(gen), row(gen)};
      std::sort(rows.begin(), rows.end());
      rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
      std::vector<std::pair<int, double>> e;
      for (int i : rows) e.emplace_back(i, kValues[pick(gen)]);
      A.add(e);
    }
    if (trial % 2 == 1) A.stamp = lp::detail::nextPatternStamp();  // the gather load
    std::vector<int> basic(m);
    for (int k = 0; k < m; ++k) basic[k] = k;
    BasisFactor fast, full;
    fast.setup(m, 3, 8);
    full.setup(m, 3, 8);
    full.setReplay(false);
    for (int round = 0; round < 20; ++round) {
      if (round >= 2) A.value[std::uniform_int_distribution<int>(0, static_cast<int>(A.value.size()) - 1)(gen)] = kValues[pick(gen)];
      const int flatFallbacksBefore = fast.flatFallbacks();
      const int rank = fast.factorize(A.view(), basic.data());
      ASSERT_EQ(rank, full.factorize(A.view(), basic.data()));
      ASSERT_EQ(fast.pivotRows(), full.pivotRows());
      ASSERT_EQ(fast.pivotPositions(), full.pivotPositions());
      ASSERT_EQ(fast.factorNonzeros(), full.factorNonzeros());
      if (rank < m) continue;
      expectSameSolves(fast, full, m, gen);
      ++compared;
      if (fast.flatFallbacks() == flatFallbacksBefore) {  // unchanged values always replay
        const int replaysBefore = fast.replays();
        ASSERT_EQ(fast.factorize(A.view(), basic.data()), m);
        ASSERT_EQ(fast.replays(), replaysBefore + 1);
        expectSameSolves(fast, full, m, gen);
      }
    }
    replays += fast.replays();
    fallbacks += fast.replayFallbacks();
  }
  std::printf("[replay, cancellations] %d compared, %d replays, %d fell back\n", compared, replays,
              fallbacks);
  EXPECT_GT(compared, 2000);
  EXPECT_GT(replays, 500);
  EXPECT_GT(fallbacks, 100);
}

// The pattern stamp (ColumnView::patternStamp) lets the replay skip its row check; a pattern
// change comes with a new stamp (ScaledLp::load), and the replay must then check and fall back:
// a row index moved within a column (same column lengths, same values), refactorised under a
// fresh stamp, gives the full factorize's factor.
TEST(BasisFactor, ReplayCatchesAPatternChangeUnderANewStamp) {
  std::mt19937 gen(2412);
  const BasisKind kinds[] = {BasisKind::kRandomSparse, BasisKind::kTriangular,
                             BasisKind::kSmallKernel, BasisKind::kRowSingletons,
                             BasisKind::kMpcLike};
  int caught = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const int m = 4 + trial % 30;
    RandomBasis r = makeBasis(kinds[trial % 5], m, gen);
    r.A.stamp = lp::detail::nextPatternStamp();
    BasisFactor fast, full;
    fast.setup(m, 4, 8);
    full.setup(m, 4, 8);
    full.setReplay(false);
    const int rank = fast.factorize(r.A.view(), r.basic.data());
    ASSERT_EQ(rank, full.factorize(r.A.view(), r.basic.data()));
    if (rank < m) continue;
    ASSERT_EQ(fast.factorize(r.A.view(), r.basic.data()), m);  // builds the program and replays
    if (fast.replays() != 1) continue;
    // Move one entry of a basic structural column to a row the column does not hold.
    bool moved = false;
    for (int k = 0; k < m && !moved; ++k) {
      const int var = r.basic[k];
      if (var < 0 || var >= r.A.n) continue;
      const int b = r.A.start[var], e = r.A.start[var + 1];
      for (int i = 0; i < m && !moved; ++i) {
        if (std::find(r.A.index.begin() + b, r.A.index.begin() + e, i) != r.A.index.begin() + e)
          continue;
        r.A.index[b] = i;
        std::sort(r.A.index.begin() + b, r.A.index.begin() + e);  // (values stay: any order)
        moved = true;
      }
    }
    if (!moved) continue;
    r.A.stamp = lp::detail::nextPatternStamp();
    const int fallbacksBefore = fast.replayFallbacks();
    const int rank2 = fast.factorize(r.A.view(), r.basic.data());
    ASSERT_EQ(fast.replayFallbacks(), fallbacksBefore + 1) << "trial " << trial;
    ASSERT_EQ(rank2, full.factorize(r.A.view(), r.basic.data()));
    ASSERT_EQ(fast.pivotRows(), full.pivotRows());
    ASSERT_EQ(fast.pivotPositions(), full.pivotPositions());
    ASSERT_EQ(fast.factorNonzeros(), full.factorNonzeros());
    if (rank2 == m) expectSameSolves(fast, full, m, gen);
    ++caught;
  }
  std::printf("[replay, pattern stamp] %d pattern changes caught\n", caught);
  EXPECT_GT(caught, 150);
}

// The dense ftran's row batches by blocks (BasisFactor.h, applyRowBatchBlocks: a run of entries
// with one pos and consecutive logical positions, v[pos] loaded once, two entries a round)
// against the entry-by-entry loop (setRowBlocks(false)): two factors given the same calls give
// the same bits in every dense ftran. The batches hold long blocks (one structural position
// against up to 7 consecutive logical positions, as ur5-circle's input-map changes) and short
// ones (pairs and singles, as arm-wall's), grow by appends between solves (the open batch is
// extended and must be re-blocked), merge repeats, and are closed by pivots and sign records;
// refactorisations clear them. Right-hand sides hold exact zeros (+0 and −0) at some positions,
// so whole blocks are skipped as the entry loop skips each entry.
TEST(BasisFactor, RowBlocksReproduceTheEntryLoopBitForBit) {
  std::mt19937 gen(2026);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const int m : {30, 90}) {
    const Columns A = randomColumns(m, 2 * m, 4, gen);
    // Logicals at consecutive positions (the horizon LPs' stages): the upper half of B.
    std::vector<int> basic = randomBasis(A, m / 2, gen);
    std::stable_partition(basic.begin(), basic.end(), [&](int v) { return v < A.n; });
    BasisFactor f, g;
    f.setup(m, 4, 2 * m);
    g.setup(m, 4, 2 * m);
    g.setRowBlocks(false);
    ASSERT_EQ(f.factorize(A.view(), basic.data()), m);
    ASSERT_EQ(g.factorize(A.view(), basic.data()), m);
    std::uniform_int_distribution<int> var(0, A.n + m - 1);
    int solves = 0, longBlocks = 0;
    for (int round = 0; round < 60; ++round) {
      std::vector<int> structural, logical;
      for (int k = 0; k < m; ++k) (basic[k] < A.n ? structural : logical).push_back(k);
      ASSERT_FALSE(structural.empty());
      ASSERT_GE(logical.size(), 8u);
      // A few "samples" of changes into the open batch: blocks of 1..7 consecutive logical
      // positions; later samples repeat earlier entries (merges) and append new ones.
      const bool longRound = round % 3 != 2;
      for (int sample = 0; sample < 3; ++sample) {
        for (int b = 0; b < 6; ++b) {
          const int p = structural[(round * 5 + b * (sample == 2 ? 3 : 1)) % structural.size()];
          const int length = longRound ? 3 + (b + round) % 5 : 1 + b % 2;
          const int start = static_cast<int>(gen() % (logical.size() - length + 1));
          for (int k = 0; k < length; ++k) {
            if (logical[start + k] != logical[start] + k) break;  // positions must be consecutive
            const double delta = (k == 2 && b == 1) ? 0.0 : 1e-3 * u(gen);  // 0: no entry
            f.addLogicalRowChange(p, logical[start + k], delta);
            g.addLogicalRowChange(p, logical[start + k], delta);
          }
          longBlocks += longRound;
        }
        // A dense ftran after every sample (the zero-pivot solve), with exact zeros.
        std::vector<double> rhs(m);
        for (int i = 0; i < m; ++i) {
          const int kind = static_cast<int>(gen() % 8);
          rhs[i] = kind == 0 ? 0.0 : kind == 1 ? -0.0 : u(gen);
        }
        std::vector<double> a = rhs, r = rhs;
        f.ftran(a.data());
        g.ftran(r.data());
        expectBitwiseEqual(a, r, ("m = " + std::to_string(m) + ", round " + std::to_string(round) +
                                  ", sample " + std::to_string(sample)).c_str());
        ++solves;
        if (HasFailure()) return;
      }
      // Close the batch: a sign record, a pivot or a refactorisation.
      if (round % 4 == 1) {
        const int k = static_cast<int>(gen() % m);
        f.negateColumns(&k, 1);
        g.negateColumns(&k, 1);
      } else if (round % 4 == 3 || f.needsRefactor() || g.needsRefactor()) {
        ASSERT_EQ(f.factorize(A.view(), basic.data()), m);
        ASSERT_EQ(g.factorize(A.view(), basic.data()), m);
      } else {
        const int q = var(gen);
        if (std::find(basic.begin(), basic.end(), q) != basic.end()) continue;
        const SparseVector alpha = ftranColumn(f, A, q, m);
        const int r = wellSizedPivotRow(alpha);
        if (r < 0) continue;
        f.update(alpha, r);
        g.update(alpha, r);
        basic[r] = q;
      }
    }
    EXPECT_GE(solves, 150);
    EXPECT_GT(longBlocks, 100);
  }
}

// ftranValues (the DSE vector's solve, issue 20) against ftranSparse on the same factor: the same
// values bit for bit (a zero may differ in sign only, BasisFactor.h), over product-form and
// Forrest–Tomlin updates, sign records and row batches, on right-hand sides either side of the
// hypersparse switch, with exact zeros among the entries.
TEST(BasisFactor, FtranValuesMatchFtranSparseBitForBit) {
  std::mt19937 gen(20261225);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int denseSolves = 0, ftUpdates = 0, zerosCompared = 0;
  for (const int m : {12, 50, 130}) {
    const Columns A = randomColumns(m, 3 * m, 4, gen);
    std::vector<int> basic = randomBasis(A, m / 2, gen);
    BasisFactor f;
    f.setup(m, 4, 3 * m);
    ASSERT_EQ(f.factorize(A.view(), basic.data()), m);
    std::uniform_int_distribution<int> var(0, A.n + m - 1);
    const int switchCount = static_cast<int>(std::ceil(BasisFactor::kHyperDensity * m));
    for (int step = 0; step < 300; ++step) {
      if (f.needsRefactor()) {
        ASSERT_EQ(f.factorize(A.view(), basic.data()), m);
      }
      if (step % 7 == 3) {
        const int k = static_cast<int>(gen() % m);
        f.negateColumns(&k, 1);
      } else if (step % 13 == 5) {
        std::vector<int> structural, logical;
        for (int k = 0; k < m; ++k) (basic[k] < A.n ? structural : logical).push_back(k);
        if (!structural.empty() && !logical.empty())
          f.addLogicalRowChange(structural[gen() % structural.size()],
                                logical[gen() % logical.size()], 0.01 * u(gen));
      } else {
        const int q = var(gen);
        if (std::find(basic.begin(), basic.end(), q) != basic.end()) continue;
        const SparseVector alpha = ftranColumn(f, A, q, m);
        const int r = wellSizedPivotRow(alpha);
        if (r < 0) continue;
        const int before = f.forrestTomlinUpdates();
        if (step % 5 != 0) f.update(A.view(), q, alpha, r);  // FT where possible
        else f.update(alpha, r);
        ftUpdates += f.forrestTomlinUpdates() - before;
        basic[r] = q;
      }
      SCOPED_TRACE("m = " + std::to_string(m) + ", step " + std::to_string(step));
      for (const int count : {switchCount - 1, switchCount, m / 2, m, -1}) {
        if (count <= 0 && count != -1) continue;
        std::vector<int> rows(m);
        for (int i = 0; i < m; ++i) rows[i] = i;
        std::shuffle(rows.begin(), rows.end(), gen);
        const int listed = count < 0 ? m : count;
        SparseVector a, b;
        a.setup(m);
        b.setup(m);
        for (int t = 0; t < listed; ++t) {
          const int kind = static_cast<int>(gen() % 10);
          const double x = kind == 0 ? 0.0 : kind == 1 ? -0.0 : u(gen);  // listed exact zeros
          a.push(rows[t], x);
          b.push(rows[t], x);
        }
        if (count < 0) a.count = b.count = SparseVector::kUnknownPattern;
        // Alternate which solve runs first (ftranSparse relists a folded sign record).
        if (step % 2 == 0) {
          f.ftranValues(b);
          f.ftranSparse(a);
        } else {
          f.ftranSparse(a);
          f.ftranValues(b);
        }
        const bool dense = count < 0 || count >= switchCount;
        if (dense) {
          EXPECT_EQ(b.count, SparseVector::kUnknownPattern);
          ++denseSolves;
        }
        for (int i = 0; i < m; ++i) {
          ASSERT_EQ(a.value[i], b.value[i]) << "count " << count << ", entry " << i;
          if (a.value[i] == 0.0) {
            ++zerosCompared;
            if (!dense) {
              ASSERT_EQ(std::signbit(a.value[i]), std::signbit(b.value[i]));
            }
          } else {
            ASSERT_EQ(std::signbit(a.value[i]), std::signbit(b.value[i]));
          }
        }
        if (!dense) {  // the same solve: the same pattern
          ASSERT_EQ(a.count, b.count);
          for (int t = 0; t < a.count; ++t) ASSERT_EQ(a.index[t], b.index[t]);
        }
      }
      if (HasFailure()) return;
    }
  }
  EXPECT_GT(denseSolves, 1000);
  EXPECT_GT(ftUpdates, 40);
  EXPECT_GT(zerosCompared, 0);
}

// FactorLoops.h's four-a-round dot product against the plain loop, bit for bit, on every length
// remainder, with index repeats and values spanning magnitudes (rounding visible).
TEST(FactorLoops, SubtractDotFourARoundMatchesThePlainLoopBitForBit) {
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> expo(-30, 30);
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = 40;
    std::vector<double> v(n), val(n);
    std::vector<int> idx(n);
    for (int i = 0; i < n; ++i) {
      v[i] = std::ldexp(u(gen), expo(gen));
      val[i] = std::ldexp(u(gen), expo(gen));
      idx[i] = static_cast<int>(gen() % n);
    }
    const int begin = static_cast<int>(gen() % 8), end = begin + static_cast<int>(gen() % 30);
    const double s0 = std::ldexp(u(gen), expo(gen));
    double plain = s0;
    for (int t = begin; t < end; ++t) plain -= val[t] * v[idx[t]];
    const double fast =
        lp::detail::subtractDotFourARound(s0, v.data(), idx.data(), val.data(), begin, end);
    ASSERT_TRUE(plain == fast && std::signbit(plain) == std::signbit(fast)) << trial;
  }
}

// reach() (the hypersparse solves' depth-first search, issue 20's register version) against the
// stack-only loop it replaced: the same postorder, so every sparse solve gives the same bits and
// the same pattern in the same order, over pivots (product form and Forrest–Tomlin), sign
// records and refactorisations.
TEST(BasisFactor, ReachReproducesTheReferenceSearchBitForBit) {
  std::mt19937 gen(424242);
  int compared = 0;
  for (const int m : {40, 120, 250}) {
    const Columns A = randomColumns(m, 3 * m, 5, gen);
    std::vector<int> basic = randomBasis(A, (3 * m) / 4, gen);
    BasisFactor f, g;
    f.setup(m, 5, 3 * m);
    g.setup(m, 5, 3 * m);
    g.setReachReference(true);
    ASSERT_EQ(f.factorize(A.view(), basic.data()), m);
    ASSERT_EQ(g.factorize(A.view(), basic.data()), m);
    std::uniform_int_distribution<int> var(0, A.n + m - 1);
    for (int step = 0; step < 120; ++step) {
      if (f.needsRefactor()) {
        ASSERT_EQ(f.factorize(A.view(), basic.data()), m);
        ASSERT_EQ(g.factorize(A.view(), basic.data()), m);
      }
      if (step % 9 == 4) {
        const int k = static_cast<int>(gen() % m);
        f.negateColumns(&k, 1);
        g.negateColumns(&k, 1);
      } else {
        const int q = var(gen);
        if (std::find(basic.begin(), basic.end(), q) != basic.end()) continue;
        const SparseVector alpha = ftranColumn(f, A, q, m);
        const int r = wellSizedPivotRow(alpha);
        if (r < 0) continue;
        if (step % 3 == 0) {
          f.update(A.view(), q, alpha, r);
          g.update(A.view(), q, alpha, r);
        } else {
          f.update(alpha, r);
          g.update(alpha, r);
        }
        basic[r] = q;
      }
      SCOPED_TRACE("m = " + std::to_string(m) + ", step " + std::to_string(step));
      expectSameSolves(f, g, m, gen);
      ++compared;
      if (HasFailure()) return;
    }
  }
  EXPECT_GT(compared, 200);
}

// The dense ftran's pair kernel (FactorLoops.h, subtractScaledPairs<4>) on the pivot etas, and its
// four-a-round loop on long U columns, against the sparse solve's plain loops: ftranSparse without
// a pattern (the dense sweep: L, U by descending step, the eta file in order, entry by entry) does
// each entry's product and subtraction in the same order as ftran, so the two agree bit for bit
// wherever the result is non-zero (ftranSparse lists only non-zero steps: a −0 it does not move
// back is +0). The bases are dense enough that U's columns average >= 4 entries (the unrolled
// path), with a growing eta file of dense pivot etas.
TEST(BasisFactor, DenseFtranPairKernelMatchesTheSparseSweepBitForBit) {
  std::mt19937 gen(4711);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int longFactors = 0, solves = 0, etaSolves = 0;
  for (const int m : {24, 41, 60}) {
    for (int trial = 0; trial < 6; ++trial) {
      const Columns A = randomColumns(m, 3 * m, m / 2, gen);
      std::vector<int> basic = randomBasis(A, m - m / 8, gen);
      BasisFactor f;
      f.setup(m, m, 3 * m);
      ASSERT_EQ(f.factorize(A.view(), basic.data()), m);
      longFactors += f.factorNonzeros() >= 5 * m;
      std::uniform_int_distribution<int> var(0, A.n + m - 1);
      for (int step = 0; step < 30; ++step) {
        std::vector<double> rhs(m);
        for (int i = 0; i < m; ++i) {
          const int kind = static_cast<int>(gen() % 10);
          rhs[i] = kind == 0 ? 0.0 : kind == 1 ? -0.0 : u(gen);
        }
        std::vector<double> dense = rhs;
        f.ftran(dense.data());
        SparseVector s;
        s.setup(m);
        s.value = rhs;
        s.count = SparseVector::kUnknownPattern;
        f.ftranSparse(s);
        for (int i = 0; i < m; ++i) {
          if (dense[i] == 0.0 && s.value[i] == 0.0) continue;
          ASSERT_TRUE(dense[i] == s.value[i])
              << "m " << m << " trial " << trial << " step " << step << " entry " << i << ": "
              << dense[i] << " vs " << s.value[i];
        }
        ++solves;
        etaSolves += f.numUpdates() > 0;
        if (f.needsRefactor()) {
          ASSERT_EQ(f.factorize(A.view(), basic.data()), m);
          continue;
        }
        const int q = var(gen);
        if (std::find(basic.begin(), basic.end(), q) != basic.end()) continue;
        const SparseVector alpha = ftranColumn(f, A, q, m);
        const int r = wellSizedPivotRow(alpha);
        if (r < 0) continue;
        f.update(alpha, r);
        basic[r] = q;
      }
    }
  }
  EXPECT_GE(longFactors, 6);
  EXPECT_GE(solves, 500);
  EXPECT_GE(etaSolves, 300);
}

// btranReach's cached Uᵀ postorder (issue 20, the horizon LP's failing twin exchange: Δy =
// B⁻ᵀ(g e_k), then the dual simplex's ρ_k = B⁻ᵀe_k) against a reach every time
// (setReachCache(false)): the same bits and pattern order over pivots (product form and
// Forrest–Tomlin), sign records, refactorisations of a new basis and of the same one (replays),
// with the same start list repeated so that the cache is hit, and other start lists between.
TEST(BasisFactor, BtranReachCacheReproducesTheReferenceBitForBit) {
  std::mt19937 gen(20261224);
  long long compared = 0;
  for (const int m : {40, 120, 250}) {
    const Columns A = randomColumns(m, 3 * m, 5, gen);
    std::vector<int> basic = randomBasis(A, (3 * m) / 4, gen);
    BasisFactor f, g;
    f.setup(m, 5, 3 * m);
    g.setup(m, 5, 3 * m);
    g.setReachCache(false);
    ASSERT_EQ(f.factorize(A.view(), basic.data()), m);
    ASSERT_EQ(g.factorize(A.view(), basic.data()), m);
    std::uniform_int_distribution<int> var(0, A.n + m - 1);
    std::uniform_int_distribution<int> pos(0, m - 1);
    std::uniform_real_distribution<double> scale(-3.0, 3.0);
    for (int step = 0; step < 150; ++step) {
      if (f.needsRefactor() || step % 25 == 24) {  // step % 25: the same basis again (a replay)
        ASSERT_EQ(f.factorize(A.view(), basic.data()), m);
        ASSERT_EQ(g.factorize(A.view(), basic.data()), m);
      }
      if (step % 9 == 4) {
        const int k = pos(gen);
        f.negateColumns(&k, 1);
        g.negateColumns(&k, 1);
      } else if (step % 2 == 0) {
        const int q = var(gen);
        if (std::find(basic.begin(), basic.end(), q) != basic.end()) continue;
        const SparseVector alpha = ftranColumn(f, A, q, m);
        const int r = wellSizedPivotRow(alpha);
        if (r < 0) continue;
        if (step % 3 == 0) {
          f.update(A.view(), q, alpha, r);
          g.update(A.view(), q, alpha, r);
        } else {
          f.update(alpha, r);
          g.update(alpha, r);
        }
        basic[r] = q;
      }
      SCOPED_TRACE("m = " + std::to_string(m) + ", step " + std::to_string(step));
      // g e_k, then e_k (the exchange and the dual pivot), then e_k again and another start.
      const int k = pos(gen);
      int other = pos(gen);
      for (const double gk : {scale(gen), 1.0, 1.0, 0.0}) {
        SparseVector s, t;
        s.setup(m);
        t.setup(m);
        const int i = gk == 0.0 ? other : k;
        const double x = gk == 0.0 ? 1.0 : gk;
        s.push(i, x);
        t.push(i, x);
        f.btranSparse(s);
        g.btranSparse(t);
        expectBitwiseEqual(s.value, t.value, "btranSparse");
        ASSERT_EQ(s.count, t.count);
        for (int e = 0; e < s.count; ++e) ASSERT_EQ(s.index[e], t.index[e]) << "pattern";
        ++compared;
      }
      if (HasFailure()) return;
    }
    EXPECT_GT(f.reachCacheHits(), 50) << "m = " << m;
    EXPECT_EQ(g.reachCacheHits(), 0) << "m = " << m;
  }
  EXPECT_GT(compared, 1000);
}
