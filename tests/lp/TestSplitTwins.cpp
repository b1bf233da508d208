// Split-variable twins (lp/simplex/SplitTwins.cpp): columns that are exact negatives of each other, as in
// the error split e = e⁺ − e⁻ of a weighted L1 cost. When many errors change sign in one warm
// solve, the simplex exchanges each basic e⁺_i for its twin e⁻_i in one step instead of one dual
// pivot each, but only when the duals stay feasible. These tests pin down that contract: the
// exchange happens where it should, is refused where it would be wrong, and every answer stays
// optimal (independent KKT check, agreement with cold solves).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <random>
#include <vector>

#include "lp/factor/BasisFactor.h"
#include "lp/model/KktCheck.h"
#include "lp/simplex/Simplex.h"

namespace {

using lp::kInf;
using lp::Model;
using lp::Result;
using lp::Simplex;
using lp::Status;

constexpr double kKktTol = 1e-9;

// min Σ w_i (e⁺_i + e⁻_i)  s.t.  e⁺_i − e⁻_i − Δ_i u = b_i,  e± ≥ 0,  u ∈ [−1, 1]: one input
// touching only the last row (like the integrator chain's one-step prediction), so the errors of
// the other rows are fixed by b and their signs follow b.
Model splitErrorModel(int n, const std::vector<double>& b) {
  Model m;
  for (int i = 0; i < n; ++i) m.addRow(b[i], b[i]);
  for (int i = 0; i < n; ++i) m.addColumn(1.0 + 0.1 * i, 0.0, kInf, {i}, {1.0});   // e⁺
  for (int i = 0; i < n; ++i) m.addColumn(1.0 + 0.1 * i, 0.0, kInf, {i}, {-1.0});  // e⁻
  m.addColumn(0.0, -1.0, 1.0, {n - 1}, {-1e-3});                                 // u
  return m;
}

void setRhs(Simplex& s, Model& m, const std::vector<double>& b) {
  for (int i = 0; i < static_cast<int>(b.size()); ++i) {
    m.rowLower[i] = m.rowUpper[i] = b[i];
    s.setRowBounds(i, b[i], b[i]);
  }
}

double coldObjective(const Model& m) {
  Simplex cold;
  cold.load(m);
  const Result r = cold.solve();
  EXPECT_EQ(r.status, Status::kOptimal);
  return r.objective;
}

TEST(SplitTwins, ManyErrorsChangingSignNeedNoPivots) {
  const int n = 200;
  std::vector<double> b(n);
  for (int i = 0; i < n; ++i) b[i] = (i % 2 ? 1.0 : -1.0) * (0.5 + 0.001 * i);
  Model m = splitErrorModel(n, b);
  Simplex s;
  s.load(m);
  ASSERT_EQ(s.solve().status, Status::kOptimal);
  // Every error changes sign: each basic e⁺_i goes negative and each basic e⁻_i too.
  for (int round = 0; round < 4; ++round) {
    for (double& v : b) v = -v;
    setRhs(s, m, b);
    const Result r = s.solve();
    ASSERT_EQ(r.status, Status::kOptimal) << r.message;
    EXPECT_LE(lp::checkKkt(m, r).maxViolation(), kKktTol) << lp::checkKkt(m, r).summary();
    EXPECT_NEAR(r.objective, coldObjective(m), 1e-9 * (1.0 + std::fabs(r.objective)));
    // Rows 0..n−2 are decoupled from u; the last one may need a pivot on u instead.
    EXPECT_GE(s.stats().twinExchanges, n - 2) << "round " << round;
    EXPECT_LE(r.iterations, 2) << "round " << round;
    for (int i = 0; i < n - 1; ++i)
      EXPECT_NEAR(r.x[i] - r.x[n + i], b[i], 1e-12) << "error split of row " << i;
  }
}

// Row e⁺ − e⁻ − z = b with z ∈ [0, 10] cheaper than the error (c_z < w). For b < 0 the optimum is
// z = −b, not e⁻ = −b: exchanging e⁺ for e⁻ would leave d_z = c_z − w < 0, so it must be refused.
TEST(SplitTwins, ExchangeIsRefusedWhenItWouldLoseDualFeasibility) {
  Model m;
  m.addRow(1.0, 1.0);
  m.addColumn(1.0, 0.0, kInf, {0}, {1.0});    // e⁺, w = 1
  m.addColumn(1.0, 0.0, kInf, {0}, {-1.0});   // e⁻
  m.addColumn(0.25, 0.0, 10.0, {0}, {-1.0});  // z, c_z = 0.25
  Simplex s;
  s.load(m);
  Result r = s.solve();
  ASSERT_EQ(r.status, Status::kOptimal);
  EXPECT_NEAR(r.x[0], 1.0, 1e-12);
  m.rowLower[0] = m.rowUpper[0] = -2.0;
  s.setRowBounds(0, -2.0, -2.0);
  r = s.solve();
  ASSERT_EQ(r.status, Status::kOptimal) << r.message;
  EXPECT_EQ(s.stats().twinExchanges, 0);
  EXPECT_NEAR(r.x[2], 2.0, 1e-12);
  EXPECT_NEAR(r.objective, 0.5, 1e-12);
  EXPECT_LE(lp::checkKkt(m, r).maxViolation(), kKktTol);
}

TEST(SplitTwins, ChangedCoefficientEndsThePair) {
  const int n = 20;
  std::vector<double> b(n, 1.0);
  Model m = splitErrorModel(n, b);
  Simplex s;
  s.load(m);
  ASSERT_EQ(s.solve().status, Status::kOptimal);
  // e⁻_0 becomes −2·e_0: no longer the negation of e⁺_0.
  m.A.value[m.A.find(0, n)] = -2.0;
  s.setCoefficient(0, n, -2.0);
  for (double& v : b) v = -v;
  setRhs(s, m, b);
  const Result r = s.solve();
  ASSERT_EQ(r.status, Status::kOptimal) << r.message;
  EXPECT_LE(lp::checkKkt(m, r).maxViolation(), kKktTol);
  EXPECT_NEAR(r.objective, coldObjective(m), 1e-9 * (1.0 + std::fabs(r.objective)));
  // Rows 1..n−2 still have twins and are decoupled (row n−1 carries the input).
  EXPECT_GE(s.stats().twinExchanges, n - 2);
  EXPECT_LE(s.stats().twinExchanges, n - 1) << "row 0 has no twins any more";
  EXPECT_NEAR(r.x[n], 0.5, 1e-12) << "row 0: e⁻_0 = 1/2 with its new coefficient";
}

// General LPs with split pairs mixed in: random sparse rows, `pairs` split columns (e⁺, e⁻) with
// random entries and costs, 8 boxed columns, and a cheap split pair per row (so the LP is always
// feasible and those pairs are often basic). Rows are equalities at 0 (the caller sets b).
Model randomSplitModel(std::mt19937& gen, int rows, int pairs) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::bernoulli_distribution present(0.2);
  const int boxed = 8;
  Model m;
  for (int i = 0; i < rows; ++i) m.addRow(0.0, 0.0);
  auto randomColumn = [&](std::vector<int>& ri, std::vector<double>& rv) {
    ri.clear();
    rv.clear();
    for (int i = 0; i < rows; ++i)
      if (present(gen)) {
        ri.push_back(i);
        rv.push_back(u(gen));
      }
    if (ri.empty()) {
      ri.push_back(static_cast<int>(gen() % rows));
      rv.push_back(1.0);
    }
  };
  std::vector<int> ri;
  std::vector<double> rv, neg;
  for (int p = 0; p < pairs; ++p) {
    randomColumn(ri, rv);
    const double w = 0.5 + std::fabs(u(gen));
    neg.assign(rv.size(), 0.0);
    for (std::size_t t = 0; t < rv.size(); ++t) neg[t] = -rv[t];
    m.addColumn(w, 0.0, kInf, ri, rv);
    m.addColumn(w * (0.5 + 0.5 * std::fabs(u(gen))), 0.0, kInf, ri, neg);
  }
  for (int q = 0; q < boxed; ++q) {
    randomColumn(ri, rv);
    m.addColumn(u(gen), -1.0, 1.0, ri, rv);
  }
  for (int i = 0; i < rows; ++i) {
    m.addColumn(0.5, 0.0, kInf, {i}, {1.0});
    m.addColumn(0.5, 0.0, kInf, {i}, {-1.0});
  }
  return m;
}

// General LPs with split pairs mixed in: random sparse rows, some split columns (e⁺, e⁻) with
// random entries and costs, some boxed columns; the right-hand side walks so that split values
// change sign. Every warm answer must satisfy KKT and match a cold solve, and the exchange must
// actually have been exercised.
TEST(SplitTwins, RandomSplitLpsStayOptimalUnderSignChanges) {
  std::mt19937 gen(2026);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  long exchanges = 0, solves = 0;
  for (int instance = 0; instance < 20; ++instance) {
    const int rows = 15 + instance % 10;
    Model m = randomSplitModel(gen, rows, 10 + instance % 7);
    std::vector<double> b(rows);
    for (double& v : b) v = u(gen);
    for (int i = 0; i < rows; ++i) m.rowLower[i] = m.rowUpper[i] = b[i];
    Simplex s;
    s.load(m);
    ASSERT_EQ(s.solve().status, Status::kOptimal);
    for (int k = 0; k < 30; ++k) {
      for (double& v : b) v = (k % 3 == 0) ? -v : v + 0.3 * u(gen);
      for (int i = 0; i < rows; ++i) {
        m.rowLower[i] = m.rowUpper[i] = b[i];
        s.setRowBounds(i, b[i], b[i]);
      }
      const Result r = s.solve();
      ASSERT_EQ(r.status, Status::kOptimal) << "instance " << instance << " sample " << k;
      const lp::KktReport kkt = lp::checkKkt(m, r);
      ASSERT_LE(kkt.maxViolation(), kKktTol)
          << "instance " << instance << " sample " << k << ": " << kkt.summary();
      ASSERT_NEAR(r.objective, coldObjective(m), 1e-9 * (1.0 + std::fabs(r.objective)))
          << "instance " << instance << " sample " << k;
      exchanges += s.stats().twinExchanges;
      ++solves;
    }
  }
  // The point of the walk is to exercise the exchange (and its refusals) under the checks above.
  EXPECT_GE(exchanges, 50) << "over " << solves << " solves";
}

// The factor's sign records: B·D solved through the eta file equals a fresh factorisation of B·D.
TEST(SplitTwins, NegatedColumnsSolveLikeAFreshFactorisation) {
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int m = 30;
  // Structural columns 0..m-1: a random sparse, diagonally dominant matrix; columns m..2m-1 are
  // their negatives.
  std::vector<int> start{0}, index;
  std::vector<double> value;
  auto addColumn = [&](int j, double sign) {
    for (int i = 0; i < m; ++i) {
      double a = 0.0;
      if (i == j) a = 4.0 + u(gen);
      else if ((i * 7 + j * 3) % 5 == 0) a = u(gen);
      if (a != 0.0) {
        index.push_back(i);
        value.push_back(sign * a);
      }
    }
    start.push_back(static_cast<int>(index.size()));
  };
  for (int j = 0; j < m; ++j) addColumn(j, 1.0);
  for (int j = 0; j < m; ++j) {  // exact negatives of columns 0..m-1
    for (int p = start[j]; p < start[j + 1]; ++p) {
      index.push_back(index[p]);
      value.push_back(-value[p]);
    }
    start.push_back(static_cast<int>(index.size()));
  }
  lp::detail::ColumnView view{m, 2 * m, start.data(), index.data(), value.data()};
  std::vector<int> basic(m);
  for (int k = 0; k < m; ++k) basic[k] = k;
  lp::detail::BasisFactor withSigns, fresh;
  withSigns.setup(m, m, m);
  fresh.setup(m, m, m);
  ASSERT_EQ(withSigns.factorize(view, basic.data()), m);
  const std::vector<int> negated{2, 5, 11, 17, 29};
  withSigns.negateColumns(negated.data(), static_cast<int>(negated.size()));
  for (int k : negated) basic[k] = m + k;
  ASSERT_EQ(fresh.factorize(view, basic.data()), m);
  EXPECT_FALSE(withSigns.needsRefactor());
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<double> v(m), w(m), idxBuf(m);
    for (double& x : v) x = u(gen);
    std::vector<double> a = v, c = v, bt = v, bt2 = v;
    withSigns.ftran(a.data());
    fresh.ftran(c.data());
    std::vector<int> pattern(m);
    std::vector<double> sparseF = v;
    withSigns.ftranSparse(sparseF.data(), pattern.data());
    withSigns.btran(bt.data());
    fresh.btran(bt2.data());
    for (int i = 0; i < m; ++i) {
      EXPECT_NEAR(a[i], c[i], 1e-12) << "ftran entry " << i;
      EXPECT_NEAR(sparseF[i], c[i], 1e-12) << "ftranSparse entry " << i;
      EXPECT_NEAR(bt[i], bt2[i], 1e-12) << "btran entry " << i;
    }
  }
}

// Bit for bit: two solves returned the same status, pivots, basis and values.
bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

void expectSameSolve(const Simplex& fast, const Result& a, const Simplex& reference,
                     const Result& b, const std::string& where) {
  EXPECT_EQ(a.status, b.status) << where;
  EXPECT_EQ(a.iterations, b.iterations) << where;
  EXPECT_EQ(fast.stats().twinExchanges, reference.stats().twinExchanges) << where;
  EXPECT_EQ(fast.stats().refactorizations, reference.stats().refactorizations) << where;
  EXPECT_EQ(std::memcmp(&a.objective, &b.objective, sizeof(double)), 0) << where;
  EXPECT_TRUE(sameBits(a.x, b.x)) << where;
  EXPECT_TRUE(sameBits(a.rowDual, b.rowDual)) << where;
  EXPECT_TRUE(sameBits(a.reducedCost, b.reducedCost)) << where;
  EXPECT_TRUE(sameBits(a.rowActivity, b.rowActivity)) << where;
  EXPECT_TRUE(a.basis.colStatus == b.basis.colStatus) << where;
  EXPECT_TRUE(a.basis.rowStatus == b.basis.rowStatus) << where;
}

// The chain's compact shape with q inputs: e⁺_i − e⁻_i + Σ_p Γ_ip u_p = b_i, each input u_p
// ∈ [−1, 1] on a block of rows with a cost that holds it at a bound (non-basic: every basic
// column is then a unit column and the factor a signed permutation). Sign flips of b exchange
// many twins per solve; where a block's flips push d_up across zero the exchange is refused and
// retried without that block (SplitTwins::exchangeFoldedRows' undo).
// touched: rows of a block the input enters (all when ≥ the block's size; a few rows give
// exchangeFoldedRows' gather over the rows with other entries, a whole block its gather over
// Δy's rows).
Model blockInputModel(std::mt19937& gen, int n, int q, int touched) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Model m;
  for (int i = 0; i < n; ++i) m.addRow(0.0, 0.0);
  for (int i = 0; i < n; ++i) {
    const double w = 1.0 + 0.5 * std::fabs(u(gen));
    m.addColumn(w, 0.0, kInf, {i}, {1.0});   // e⁺
    m.addColumn(w, 0.0, kInf, {i}, {-1.0});  // e⁻
  }
  for (int p = 0; p < q; ++p) {
    std::vector<int> ri;
    std::vector<double> rv;
    for (int i = p * n / q; i < std::min((p + 1) * n / q, p * n / q + touched); ++i) {
      ri.push_back(i);
      rv.push_back(0.05 * u(gen));
    }
    const double c = (p % 2 ? 1.0 : -1.0) * (0.02 + 0.1 * std::fabs(u(gen)));
    m.addColumn(c, -1.0, 1.0, ri, rv);
  }
  return m;
}

// The exchange's shortcuts (issue 20: Δy priced and tested column-wise in one pass when dense,
// no dual simplex after an exchange that left every basic feasible, sign records merged in the
// factor) against the reference paths (Simplex::setTwinExchangeShortcuts(false)): the same
// bits in every warm solve, on the chain-like error LP (hundreds of twins per exchange, the
// input row coupling them), on the block-input LPs (the one-pass test on a folded factor,
// accepted and refused-and-undone) and on the random split LPs (multi-entry twins, boxed columns,
// refused and retried exchanges). The shortcuts must actually have been taken.
TEST(SplitTwins, ShortcutsReproduceTheReferencePathsBitForBit) {
  std::mt19937 gen(4713);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int shortcutSolves = 0, denseExchanges = 0, solves = 0, foldedAttempts = 0, foldedRefusals = 0;
  int singleFolded = 0;  // one-candidate exchanges through exchangeFoldedRows
  auto run = [&](Model m, std::vector<double> b, int samples, double flipFraction,
                 const std::string& name) {
    const int rows = static_cast<int>(b.size());
    for (int i = 0; i < rows; ++i) m.rowLower[i] = m.rowUpper[i] = b[i];
    Simplex fast, reference;
    reference.setTwinExchangeShortcuts(false);
    fast.load(m);
    reference.load(m);
    const Result first = fast.solve();
    ASSERT_EQ(first.status, Status::kOptimal) << name;
    expectSameSolve(fast, first, reference, reference.solve(), name + " cold");
    std::bernoulli_distribution flip(flipFraction);
    for (int k = 0; k < samples; ++k) {
      // Flip the signs of a random subset (many twins at once), else a small walk.
      for (double& v : b) v = k % 2 == 0 ? (flip(gen) ? -v : v) : v + 0.05 * u(gen);
      for (int i = 0; i < rows; ++i) {
        m.rowLower[i] = m.rowUpper[i] = b[i];
        fast.setRowBounds(i, b[i], b[i]);
        reference.setRowBounds(i, b[i], b[i]);
      }
      const Result a = fast.solve();
      const Result r = reference.solve();
      const std::string where = name + " sample " + std::to_string(k);
      ASSERT_EQ(a.status, Status::kOptimal) << where;
      expectSameSolve(fast, a, reference, r, where);
      EXPECT_FALSE(reference.stats().twinExchangeOptimal) << where;
      EXPECT_EQ(reference.stats().twinFoldedAttempts, 0) << where;
      foldedAttempts += fast.stats().twinFoldedAttempts;
      singleFolded += fast.stats().twinExchanges == 1 && fast.stats().twinFoldedAttempts == 1;
      foldedRefusals += fast.stats().twinFoldedRefusals;
      shortcutSolves += fast.stats().twinExchangeOptimal;
      denseExchanges += fast.stats().twinExchanges >= rows / 10 + 1;
      ++solves;
    }
  };
  for (int n : {40, 200}) {
    std::vector<double> b(n);
    for (int i = 0; i < n; ++i) b[i] = (i % 2 ? 1.0 : -1.0) * (0.5 + 0.001 * i);
    run(splitErrorModel(n, b), b, 40, 0.5, "error LP n = " + std::to_string(n));
  }
  for (int instance = 0; instance < 6; ++instance) {
    const int n = 60 + 20 * instance;
    std::vector<double> b(n);
    for (double& v : b) v = u(gen);
    run(blockInputModel(gen, n, 2 + instance, instance % 2 ? 3 : n), b, 40, 0.5,
        "block-input LP " + std::to_string(instance));
  }
  for (int instance = 0; instance < 12; ++instance) {
    const int rows = 15 + instance % 10;
    Model m = randomSplitModel(gen, rows, 10 + instance % 7);
    std::vector<double> b(rows);
    for (double& v : b) v = u(gen);
    run(m, b, 30, 0.7, "random LP " + std::to_string(instance));
  }
  EXPECT_GE(shortcutSolves, 20) << "of " << solves << " warm solves";
  EXPECT_GE(denseExchanges, 40) << "of " << solves << " warm solves";
  // The one-pass test on folded factors (the block-input LPs), accepted and refused (undone).
  EXPECT_GE(foldedAttempts, 20) << "of " << solves << " warm solves";
  EXPECT_GE(foldedRefusals, 5) << "of " << foldedAttempts << " folded attempts";
  EXPECT_GE(foldedAttempts - foldedRefusals, 10) << "of " << foldedAttempts << " folded attempts";
  // The one-candidate exchange on a folded factor (in place of solveOneCandidate, the row-wise
  // pricing and negateColumns).
  EXPECT_GE(singleFolded, 5) << "of " << solves << " warm solves";
}

// Sign records merged into the open sign batch (BasisFactor::negateColumns) against one record
// per call (setMergeSignRecords(false)): repeated and overlapping negations, interleaved with
// product-form etas, give the same bits in every solve and the same update count and
// refactorisation decision after every call.
TEST(SplitTwins, MergedSignRecordsSolveLikeOneRecordPerExchange) {
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int m = 40;
  std::vector<int> start{0}, index;
  std::vector<double> value;
  for (int j = 0; j < m; ++j) {  // sparse, diagonally dominant
    for (int i = 0; i < m; ++i) {
      const double a = i == j ? 4.0 + u(gen) : ((i * 7 + j * 3) % 6 == 0 ? u(gen) : 0.0);
      if (a != 0.0) {
        index.push_back(i);
        value.push_back(a);
      }
    }
    start.push_back(static_cast<int>(index.size()));
  }
  lp::detail::ColumnView view{m, m, start.data(), index.data(), value.data()};
  std::vector<int> basic(m);
  for (int k = 0; k < m; ++k) basic[k] = k;
  lp::detail::BasisFactor merged, separate;
  separate.setMergeSignRecords(false);
  merged.setup(m, m, m);
  separate.setup(m, m, m);
  ASSERT_EQ(merged.factorize(view, basic.data()), m);
  ASSERT_EQ(separate.factorize(view, basic.data()), m);
  std::bernoulli_distribution pick(0.3);
  int refactorAt = -1;
  for (int call = 0; call < 120; ++call) {
    if (call % 17 == 16) {  // a product-form eta: a dense column into a random position
      std::vector<double> alpha(m);
      for (double& a : alpha) a = 0.1 * u(gen);
      const int r = static_cast<int>(gen() % m);
      alpha[r] = 1.0 + std::fabs(u(gen));
      merged.update(alpha.data(), r);
      separate.update(alpha.data(), r);
    } else {
      std::vector<int> positions;
      for (int k = 0; k < m; ++k)
        if (pick(gen)) positions.push_back(k);
      merged.negateColumns(positions.data(), static_cast<int>(positions.size()));
      separate.negateColumns(positions.data(), static_cast<int>(positions.size()));
    }
    ASSERT_EQ(merged.numUpdates(), separate.numUpdates()) << "call " << call;
    ASSERT_EQ(merged.needsRefactor(), separate.needsRefactor()) << "call " << call;
    if (refactorAt < 0 && merged.needsRefactor()) refactorAt = call;
    std::vector<double> v(m);
    for (double& x : v) x = u(gen);
    std::vector<int> pa(m), pb(m);
    std::vector<double> a = v, b = v;
    merged.ftran(a.data());
    separate.ftran(b.data());
    ASSERT_TRUE(sameBits(a, b)) << "ftran, call " << call;
    a = v, b = v;
    merged.btran(a.data());
    separate.btran(b.data());
    ASSERT_TRUE(sameBits(a, b)) << "btran, call " << call;
    // Sparse right-hand sides with their pattern (the hypersparse paths).
    std::fill(a.begin(), a.end(), 0.0);
    const int i0 = static_cast<int>(gen() % m);
    a[i0] = u(gen);
    b = a;
    pa[0] = pb[0] = i0;
    ASSERT_EQ(merged.ftranSparse(a.data(), pa.data(), 1), separate.ftranSparse(b.data(), pb.data(), 1));
    ASSERT_TRUE(sameBits(a, b)) << "ftranSparse, call " << call;
    std::fill(a.begin(), a.end(), 0.0);
    a[i0] = u(gen);
    b = a;
    pa[0] = pb[0] = i0;
    ASSERT_EQ(merged.btranSparse(a.data(), pa.data(), 1), separate.btranSparse(b.data(), pb.data(), 1));
    ASSERT_TRUE(sameBits(a, b)) << "btranSparse, call " << call;
  }
  // 100 records reach the update limit: both refactorise at the same call.
  EXPECT_GE(refactorAt, 0);
}

// The signed-permutation paths of the factor (issue 20; the chain's compact bases are permuted
// diagonals): the open sign record folded into signed reciprocals for the dense ftran, and
// btranSignedPermutation, against the record applied after the sweep (setFoldSignRecords(false))
// and btranSparse. Repeated and overlapping negations, right-hand sides with exact zeros and
// negative zeros (the fold must negate a zero as the record does), g with zeros; a product-form
// eta then ends the fold and the signed-permutation form, and both factors still solve alike.
TEST(SplitTwins, FoldedSignRecordsSolveLikeTheRecord) {
  std::mt19937 gen(1571);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int m = 60;
  std::vector<int> rowOf(m);
  for (int j = 0; j < m; ++j) rowOf[j] = j;
  std::shuffle(rowOf.begin(), rowOf.end(), gen);
  std::vector<int> start{0}, index;
  std::vector<double> value;
  for (int j = 0; j < m; ++j) {  // one entry per column: ±(0.5 .. 1.5) in row rowOf[j]
    index.push_back(rowOf[j]);
    value.push_back((j % 3 == 0 ? -1.0 : 1.0) * (1.0 + 0.5 * u(gen)));
    start.push_back(static_cast<int>(index.size()));
  }
  lp::detail::ColumnView view{m, m, start.data(), index.data(), value.data()};
  std::vector<int> basic(m);
  for (int k = 0; k < m; ++k) basic[k] = (k * 7) % m;  // positions hold a permutation of columns
  lp::detail::BasisFactor folded, record;
  record.setFoldSignRecords(false);
  folded.setup(m, 1, 1);
  record.setup(m, 1, 1);
  ASSERT_EQ(folded.factorize(view, basic.data()), m);
  ASSERT_EQ(record.factorize(view, basic.data()), m);
  ASSERT_TRUE(folded.isSignedPermutation());
  std::bernoulli_distribution pick(0.4), zero(0.15);
  int signedPermutationCalls = 0;
  for (int call = 0; call < 80; ++call) {
    if (call == 60) {  // a product-form eta closes the sign batch
      std::vector<double> alpha(m);
      for (double& a : alpha) a = 0.1 * u(gen);
      alpha[5] = 1.0 + std::fabs(u(gen));
      folded.update(alpha.data(), 5);
      record.update(alpha.data(), 5);
      EXPECT_FALSE(folded.isSignedPermutation());
    } else {
      std::vector<int> positions;
      for (int k = 0; k < m; ++k)
        if (pick(gen)) positions.push_back(k);
      folded.negateColumns(positions.data(), static_cast<int>(positions.size()));
      record.negateColumns(positions.data(), static_cast<int>(positions.size()));
    }
    ASSERT_EQ(folded.numUpdates(), record.numUpdates()) << "call " << call;
    ASSERT_EQ(folded.needsRefactor(), record.needsRefactor()) << "call " << call;
    std::vector<double> v(m);
    for (double& x : v) x = zero(gen) ? (pick(gen) ? -0.0 : 0.0) : u(gen);
    std::vector<double> a = v, b = v;
    folded.ftran(a.data());
    record.ftran(b.data());
    ASSERT_TRUE(sameBits(a, b)) << "ftran, call " << call;
    if (call % 5 == 4) {  // the sparse solves read the record: the folded factor relists it
      std::vector<int> pa(m), pb(m);
      a = v, b = v;
      ASSERT_EQ(folded.ftranSparse(a.data(), pa.data()), record.ftranSparse(b.data(), pb.data()));
      ASSERT_TRUE(sameBits(a, b)) << "ftranSparse, call " << call;
      a = v, b = v;
      folded.btran(a.data());
      record.btran(b.data());
      ASSERT_TRUE(sameBits(a, b)) << "btran, call " << call;
    }
    if (!folded.isSignedPermutation()) continue;
    ++signedPermutationCalls;
    // g at random positions (some exactly 0): the entry-by-entry btran of both factors against
    // btranSparse of the record factor, value for value at the rows listed (as a set: the
    // pattern order is the documented difference).
    std::vector<int> positions;
    std::vector<double> g;
    std::vector<double> dense(m, 0.0);
    std::vector<int> pattern(m);
    for (int k = 0; k < m; ++k) {
      if (!pick(gen)) continue;
      positions.push_back(k);
      g.push_back(zero(gen) ? 0.0 : u(gen));
      dense[k] = g.back();
      pattern[positions.size() - 1] = k;
    }
    const int count = static_cast<int>(positions.size());
    const int listedSparse = record.btranSparse(dense.data(), pattern.data(), count);
    std::vector<int> rowsSparse(pattern.begin(), pattern.begin() + listedSparse);
    std::sort(rowsSparse.begin(), rowsSparse.end());
    for (lp::detail::BasisFactor* f : {&folded, &record}) {
      std::vector<double> y(m, 0.0);
      std::vector<int> rows(m);
      const int listed = f->btranSignedPermutation(positions.data(), g.data(), count, y.data(),
                                                   rows.data());
      rows.resize(listed);
      std::sort(rows.begin(), rows.end());
      ASSERT_EQ(rows, rowsSparse) << "btran pattern, call " << call;
      for (const int r : rows)
        ASSERT_TRUE(sameBits({y[r]}, {dense[r]})) << "btran row " << r << ", call " << call;
    }
  }
  EXPECT_GE(signedPermutationCalls, 50);
}

// BasisFactor::foldedSigns / commitFoldedNegation (the negation SplitTwins::exchangeFoldedRows
// does inside its own loop) against negateColumns: the same counts, refactorisation decision
// and solves after every call, including calls undone before the commit (a refused exchange
// negates the positions twice and commits nothing). Refactorised every 12 calls: the first
// call after each factorisation opens the folded record through commitFoldedNegation (the
// eta file is empty) where negateColumns appends it as a new record; some of those openings
// are undone first (the record stays unopened, the next call opens it).
TEST(SplitTwins, SplitFoldedNegationMatchesNegateColumns) {
  std::mt19937 gen(4714);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int m = 50;
  std::vector<int> rowOf(m);
  for (int j = 0; j < m; ++j) rowOf[j] = j;
  std::shuffle(rowOf.begin(), rowOf.end(), gen);
  std::vector<int> start{0}, index;
  std::vector<double> value;
  for (int j = 0; j < m; ++j) {
    index.push_back(rowOf[j]);
    value.push_back((j % 2 ? -1.0 : 1.0) * (1.0 + 0.5 * u(gen)));
    start.push_back(static_cast<int>(index.size()));
  }
  lp::detail::ColumnView view{m, m, start.data(), index.data(), value.data()};
  std::vector<int> basic(m);
  for (int k = 0; k < m; ++k) basic[k] = (k * 11) % m;
  lp::detail::BasisFactor split, whole;
  split.setup(m, 1, 1);
  whole.setup(m, 1, 1);
  ASSERT_EQ(split.factorize(view, basic.data()), m);
  ASSERT_EQ(whole.factorize(view, basic.data()), m);
  std::bernoulli_distribution pick(0.4), undo(0.25);
  int splitCalls = 0, undone = 0, openings = 0, openingsUndone = 0;
  for (int call = 0; call < 60; ++call) {
    if (call > 0 && call < 40 && call % 12 == 0) {  // the same basis: the numeric replay
      ASSERT_EQ(split.factorize(view, basic.data()), m);
      ASSERT_EQ(whole.factorize(view, basic.data()), m);
    }
    std::vector<int> positions;
    for (int k = 0; k < m; ++k)
      if (pick(gen)) positions.push_back(k);
    const int count = static_cast<int>(positions.size());
    const bool opening = split.numRecords() == 0;
    if (opening) {
      ASSERT_TRUE(split.foldedNegationApplies()) << "call " << call;
    }
    if (split.foldedNegationApplies()) {
      ++splitCalls;
      openings += opening;
      lp::detail::BasisFactor::FoldedSigns f = split.foldedSigns();
      int held = f.held;
      for (const int k : positions) {  // exchangeFoldedRows' operations
        f.signedInv[k] = -f.signedInv[k];
        held += f.negated[k] ? -1 : 1;
        f.negated[k] ^= 1;
      }
      if (undo(gen)) {  // refused: negated back, nothing committed, nothing for `whole`
        for (const int k : positions) {
          f.signedInv[k] = -f.signedInv[k];
          f.negated[k] ^= 1;
        }
        ++undone;
        openingsUndone += opening;
      } else {
        split.commitFoldedNegation(count, held);
        whole.negateColumns(positions.data(), count);
      }
    } else {  // the first record (it folds), or after the record closed
      split.negateColumns(positions.data(), count);
      whole.negateColumns(positions.data(), count);
    }
    if (call == 40) {  // a product-form eta closes the batch: negateColumns from here on
      std::vector<double> alpha(m);
      for (double& a : alpha) a = 0.1 * u(gen);
      alpha[3] = 1.0 + std::fabs(u(gen));
      split.update(alpha.data(), 3);
      whole.update(alpha.data(), 3);
      EXPECT_FALSE(split.foldedNegationApplies());
    }
    ASSERT_EQ(split.numUpdates(), whole.numUpdates()) << "call " << call;
    ASSERT_EQ(split.updateEntries(), whole.updateEntries()) << "call " << call;
    ASSERT_EQ(split.needsRefactor(), whole.needsRefactor()) << "call " << call;
    std::vector<double> v(m);
    for (double& x : v) x = u(gen);
    std::vector<double> a = v, b = v;
    split.ftran(a.data());
    whole.ftran(b.data());
    ASSERT_TRUE(sameBits(a, b)) << "ftran, call " << call;
    a = v, b = v;
    split.btran(a.data());
    whole.btran(b.data());
    ASSERT_TRUE(sameBits(a, b)) << "btran, call " << call;
  }
  EXPECT_GE(splitCalls, 20);
  EXPECT_GE(undone, 3);
  EXPECT_GE(openings - openingsUndone, 4);  // the factorisation and its three replays
  EXPECT_GE(openingsUndone, 1);
}

// The folded record's per-position arrays (BasisFactor: posRow_, posScale_, built at every
// factorisation with U diagonal) must follow every refactorisation: bases that permute the same
// single-entry columns differently, refactorised in turn (the same basis again takes the
// numeric replay), each followed by overlapping negations; the dense ftran (also before the
// first record, by position on the plain reciprocals) and btranSignedPermutation of the folded
// factor against the unfolded record, bit for bit. Fails if a refactorisation kept the arrays
// of the factor before it.
TEST(SplitTwins, FoldedPositionArraysFollowEachRefactorisation) {
  std::mt19937 gen(4713);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int m = 40, columns = 2 * m;
  std::vector<int> start{0}, index;
  std::vector<double> value;
  for (int j = 0; j < columns; ++j) {  // columns j and j + m share row j % m, different values
    index.push_back(j % m);
    value.push_back((j % 3 == 0 ? -1.0 : 1.0) * (1.0 + 0.5 * u(gen)));
    start.push_back(static_cast<int>(index.size()));
  }
  lp::detail::ColumnView view{m, columns, start.data(), index.data(), value.data()};
  lp::detail::BasisFactor folded, record;
  record.setFoldSignRecords(false);
  folded.setup(m, 1, 1);
  record.setup(m, 1, 1);
  std::bernoulli_distribution pick(0.4), second(0.5);
  std::vector<int> basic(m);
  for (int round = 0; round < 12; ++round) {
    if (round % 3 != 2) {  // a new basis (every third round the same one again: a replay)
      std::vector<int> rows(m);
      for (int i = 0; i < m; ++i) rows[i] = i;
      std::shuffle(rows.begin(), rows.end(), gen);
      for (int k = 0; k < m; ++k) basic[k] = rows[k] + (second(gen) ? m : 0);
    }
    ASSERT_EQ(folded.factorize(view, basic.data()), m);
    ASSERT_EQ(record.factorize(view, basic.data()), m);
    {  // no record yet: the folded factor's dense ftran by position against the step order
      std::vector<double> v(m);
      for (int i = 0; i < m; ++i) v[i] = i % 7 == 0 ? (i % 2 ? -0.0 : 0.0) : u(gen);
      std::vector<double> a = v, b = v;
      folded.ftran(a.data());
      record.ftran(b.data());
      ASSERT_TRUE(sameBits(a, b)) << "ftran before the first record, round " << round;
    }
    for (int call = 0; call < 4; ++call) {
      std::vector<int> positions;
      for (int k = 0; k < m; ++k)
        if (pick(gen)) positions.push_back(k);
      folded.negateColumns(positions.data(), static_cast<int>(positions.size()));
      record.negateColumns(positions.data(), static_cast<int>(positions.size()));
      ASSERT_TRUE(folded.isSignedPermutation());
      std::vector<double> v(m);
      for (double& x : v) x = u(gen);
      std::vector<double> a = v, b = v;
      folded.ftran(a.data());
      record.ftran(b.data());
      ASSERT_TRUE(sameBits(a, b)) << "ftran, round " << round << ", call " << call;
      std::vector<double> g(positions.size());
      for (double& x : g) x = u(gen);
      std::vector<double> ya(m, 0.0), yb(m, 0.0);
      std::vector<int> ra(m), rb(m);
      const int count = static_cast<int>(positions.size());
      const int la = folded.btranSignedPermutation(positions.data(), g.data(), count, ya.data(),
                                                   ra.data());
      const int lb = record.btranSignedPermutation(positions.data(), g.data(), count, yb.data(),
                                                   rb.data());
      ASSERT_EQ(la, lb);
      ra.resize(la);
      rb.resize(lb);
      ASSERT_EQ(ra, rb) << "btran rows, round " << round << ", call " << call;
      ASSERT_TRUE(sameBits(ya, yb)) << "btran, round " << round << ", call " << call;
    }
  }
}

}  // namespace
