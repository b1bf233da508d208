// lp::SimplexStats' account of a solve (lp/simplex/Simplex.h): the driver's phases
// (SimplexPhase) and the rebuilds and LU factorisations by RebuildReason. The counts agree with
// each other and with the older totals, and each phase appears where the algorithm choice says it
// must: kZeroPivot for an unchanged re-solve, kWarmDual after a bound change, kInvalidFactor
// after a basic column changed, kCleanBasis after a cold start with prepareWarmStart.
#include <gtest/gtest.h>

#include <numeric>
#include <string>
#include <vector>

#include "lp/model/Model.h"
#include "lp/model/MpsReader.h"
#include "lp/simplex/Simplex.h"

namespace {

using lp::RebuildReason;
using lp::Simplex;
using lp::SimplexPhase;
using lp::SimplexStats;
using lp::Status;

int sum(const std::array<int, lp::kNumRebuildReasons>& a) {
  return std::accumulate(a.begin(), a.end(), 0);
}

// What every solve's statistics must satisfy.
void expectConsistent(const SimplexStats& st) {
  EXPECT_EQ(sum(st.refactorizationsBy), st.refactorizations);
  EXPECT_EQ(st.updateLimitRefactorizations, st.rebuildsFor(RebuildReason::kUpdateLimit));
  EXPECT_EQ(st.accuracyRefactorizations, st.rebuildsFor(RebuildReason::kAccuracy));
  EXPECT_EQ(st.refactorizationsFor(RebuildReason::kPossiblyOptimal), 0)
      << "confirming an optimum recomputes from the factors it has";
  for (int r = 0; r < lp::kNumRebuildReasons; ++r) {
    if (r == static_cast<int>(RebuildReason::kPossiblyOptimal)) continue;
    EXPECT_GE(st.refactorizationsBy[r], st.rebuilds[r]) << lp::toString(RebuildReason(r));
  }
  EXPECT_LE(st.runsOf(SimplexPhase::kDualPhase1), 1);
  EXPECT_EQ(st.runsOf(SimplexPhase::kDualPhase1) > 0, st.dualPhase1);
  EXPECT_EQ(st.runsOf(SimplexPhase::kZeroPivot) + st.runsOf(SimplexPhase::kWarmDual) <= 1, true);
}

lp::Model netlib(const std::string& name) {
  return lp::readMps(std::string(LPCTL_TEST_DATA_DIR) + "/" + name + ".mps");
}

TEST(SimplexPhases, ColdNetlibSolveStartsWithOneFactorisationAndAccountsForEveryLu) {
  for (const char* name : {"afiro", "adlittle", "israel", "stair"}) {
    SCOPED_TRACE(name);
    Simplex s;
    s.load(netlib(name));
    ASSERT_EQ(s.solve().status, Status::kOptimal);
    const SimplexStats& st = s.stats();
    expectConsistent(st);
    EXPECT_EQ(st.rebuildsFor(RebuildReason::kInvalidFactor), 1) << "a loaded model has no LU";
    EXPECT_EQ(st.refactorizationsFor(RebuildReason::kInvalidFactor), 1) << "slack basis: no repair";
    EXPECT_EQ(st.runsOf(SimplexPhase::kZeroPivot), 0);
    EXPECT_GE(st.runsOf(SimplexPhase::kDual) + st.runsOf(SimplexPhase::kPrimal), 1);
    if (st.costPerturbed) {
      EXPECT_GE(st.runsOf(SimplexPhase::kRemoveShifts), 1) << "a perturbation is always removed";
    }
  }
}

// Rows e⁺_i − e⁻_i = b_i, cost Σ (e⁺ + e⁻): the optimum has e⁺_i = b_i or e⁻_i = −b_i basic.
lp::Model errorRows(const std::vector<double>& b) {
  lp::Model m;
  const int n = static_cast<int>(b.size());
  for (int i = 0; i < n; ++i) m.addRow(b[i], b[i]);
  for (int i = 0; i < n; ++i) m.addColumn(1.0, 0.0, lp::kInf, {i}, {1.0});
  for (int i = 0; i < n; ++i) m.addColumn(1.0, 0.0, lp::kInf, {i}, {-1.0});
  return m;
}

TEST(SimplexPhases, ReSolveIsZeroPivotAndASignChangeIsAWarmDual) {
  Simplex s;
  s.load(errorRows({1.0, 2.0, -3.0, 4.0}));
  ASSERT_EQ(s.solve().status, Status::kOptimal);
  ASSERT_EQ(s.solve().status, Status::kOptimal);
  {
    const SimplexStats& st = s.stats();
    expectConsistent(st);
    EXPECT_EQ(st.runsOf(SimplexPhase::kZeroPivot), 1);
    EXPECT_TRUE(st.zeroPivotPath);
    EXPECT_EQ(sum(st.rebuilds), 0);
    EXPECT_EQ(st.refactorizations, 0);
  }
  // b_0 and b_2 change sign: their basic e⁺_0 / e⁻_2 go negative, the basis stays dual feasible.
  s.setRowBounds(0, -1.0, -1.0);
  s.setRowBounds(2, 3.0, 3.0);
  const lp::Result r = s.solve();
  ASSERT_EQ(r.status, Status::kOptimal);
  EXPECT_DOUBLE_EQ(r.objective, 10.0);
  const SimplexStats& st = s.stats();
  expectConsistent(st);
  EXPECT_EQ(st.runsOf(SimplexPhase::kWarmDual), 1);
  EXPECT_EQ(st.runsOf(SimplexPhase::kZeroPivot), 0);
  EXPECT_EQ(st.twinExchanges + st.dualIterations, 2) << "one exchange or pivot per changed row";
  EXPECT_EQ(st.runsOf(SimplexPhase::kDual) + st.runsOf(SimplexPhase::kPrimal), 0)
      << "the warm dual's optimum is final";
}

TEST(SimplexPhases, ChangingABasicColumnInvalidatesTheFactor) {
  const lp::Model m = netlib("afiro");
  Simplex s;
  s.load(m);
  const lp::Result r = s.solve();
  ASSERT_EQ(r.status, Status::kOptimal);
  int j = 0;
  while (j < m.numCols() && (r.basis.colStatus[j] != lp::VarStatus::kBasic ||
                             m.A.colStart[j + 1] == m.A.colStart[j]))
    ++j;
  ASSERT_LT(j, m.numCols());
  const int p = m.A.colStart[j];
  s.setCoefficient(m.A.rowIndex[p], j, m.A.value[p] * 1.001);
  ASSERT_EQ(s.solve().status, Status::kOptimal);
  expectConsistent(s.stats());
  EXPECT_EQ(s.stats().rebuildsFor(RebuildReason::kInvalidFactor), 1);
}

// Equality rows e⁺ − e⁻ = b with half the b zero: the cold optimum keeps those rows' logicals
// basic, and prepareWarmStart pivots them out in one kCleanBasis phase.
TEST(SimplexPhases, ColdStartWithPrepareWarmStartRunsTheCleanBasisPhaseOnce) {
  for (const bool prepare : {false, true}) {
    lp::Model m;
    const int n = 20;
    for (int i = 0; i < n; ++i) m.addRow(i % 2 ? 0.0 : 1.0, i % 2 ? 0.0 : 1.0);
    for (int i = 0; i < n; ++i) m.addColumn(1.0, 0.0, lp::kInf, {i}, {1.0});
    for (int i = 0; i < n; ++i) m.addColumn(1.0, 0.0, lp::kInf, {i}, {-1.0});
    Simplex s;
    lp::SolverOptions o;
    o.prepareWarmStart = prepare;
    s.setOptions(o);
    s.load(m);
    ASSERT_EQ(s.solve().status, Status::kOptimal);
    const SimplexStats& st = s.stats();
    expectConsistent(st);
    EXPECT_EQ(st.runsOf(SimplexPhase::kCleanBasis), prepare ? 1 : 0);
    EXPECT_EQ(st.fixedBasicsDrivenOut > 0, prepare);
  }
}

TEST(SimplexPhases, NamesOfPhasesAndReasons) {
  EXPECT_STREQ(lp::toString(SimplexPhase::kWarmDual), "warm_dual");
  EXPECT_STREQ(lp::toString(SimplexPhase::kCleanBasis), "clean_basis");
  EXPECT_STREQ(lp::toString(RebuildReason::kUpdateLimit), "update_limit");
  EXPECT_STREQ(lp::toString(RebuildReason::kPivotBurst), "pivot_burst");
  for (int p = 0; p < lp::kNumSimplexPhases; ++p)
    EXPECT_STRNE(lp::toString(static_cast<SimplexPhase>(p)), "unknown");
  for (int r = 0; r < lp::kNumRebuildReasons; ++r)
    EXPECT_STRNE(lp::toString(static_cast<RebuildReason>(r)), "unknown");
}

}  // namespace
