// Regression tests from the random-LP property test (tests/lp/TestRandomLp.cpp): instances on
// which lp::Simplex disagreed with the construction and with GLPK and CLP, shrunk greedily
// (dropping rows, fixing columns at the known feasible point x0, which keeps x0 feasible) to the
// smallest LP that still shows the disagreement. Numbers are printed with 17 significant digits,
// so these are the exact doubles of the failing runs.
//
// What they share: the feasible point sits on a column bound and its row activity on a row bound at
// the same time (rows were built from the computed activity A·x0, so the tie holds to rounding,
// ~1e-16); in the shrunk instances the feasible set is that single vertex. A solver with a 1e-9
// feasibility tolerance must call them feasible. lp::Simplex reports "infeasible" on every one
// (first seen 2026-12-13 on simplex commit 64dcdee); GLPK and CLP report the optimum.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "lp/model/KktCheck.h"
#include "lp/model/Model.h"
#include "lp/model/MpsReader.h"
#include "lp/simplex/Simplex.h"
#include "lp/reference/ClpSolver.h"
#include "lp/reference/GlpkSolver.h"
#include "tests/lp/RandomLp.h"

namespace {

using lp::kInf;
using lp::Model;
using lp::Status;

// The simplex must find the optimum GLPK and CLP agree on, with a KKT-clean answer.
void expectSimplexSolves(const Model& model, double expectedObjective) {
  lp::GlpkSolver glpk;
  glpk.load(model);
  const lp::Result g = glpk.solve();
  lp::ClpSolver clp;
  clp.load(model);
  const lp::Result c = clp.solve();
  ASSERT_EQ(g.status, Status::kOptimal);
  ASSERT_EQ(c.status, Status::kOptimal);
  EXPECT_NEAR(g.objective, expectedObjective, 1e-9 * (1 + std::fabs(expectedObjective)));
  EXPECT_NEAR(c.objective, expectedObjective, 1e-9 * (1 + std::fabs(expectedObjective)));

  lp::Simplex simplex;
  simplex.load(model);
  const lp::Result r = simplex.solve();
  ASSERT_EQ(r.status, Status::kOptimal) << "simplex says " << lp::toString(r.status) << " ("
                                        << r.message << ") after " << r.iterations << " iterations";
  EXPECT_NEAR(r.objective, expectedObjective, 1e-6 * (1 + std::fabs(expectedObjective)));
  EXPECT_LT(lp::checkKkt(model, r).maxViolation(), 1e-9) << lp::checkKkt(model, r).summary();
}

// Random LP index 508 (seed 20261721, "unbounded" kind, 9x8). One equality, one boxed column:
// the only feasible point is x = b / a = 0.71339605659727212, which is the column's lower bound.
TEST(SimplexFindings, EqualityWhoseSolutionIsTheColumnLowerBound_RandomLp508) {
  Model m;
  m.objectiveOffset = 1.2796969515395205;
  m.addRow(6.6965392662111647, 6.6965392662111647);
  m.addColumn(-59.907293060231041, 0.71339605659727212, 6.4675859063384875, {0},
              {9.3868464848993547});
  const double x = 6.6965392662111647 / 9.3868464848993547;
  expectSimplexSolves(m, -59.907293060231041 * x + 1.2796969515395205);
}

// Random LP index 8 (seed 20261221, 25x19). The same with the column's upper bound.
TEST(SimplexFindings, EqualityWhoseSolutionIsTheColumnUpperBound_RandomLp8) {
  Model m;
  m.objectiveOffset = -2.1665719436896702;
  m.addRow(-23.681238983842867, -23.681238983842867);
  m.addColumn(1.7362674122048627, -10.493390088286692, -2.5760301104331829, {0},
              {9.1929201013340069});
  const double x = -23.681238983842867 / 9.1929201013340069;
  expectSimplexSolves(m, 1.7362674122048627 * x - 2.1665719436896702);
}

// Random LP index 101 (seed 20261314, badly scaled 17x10). Row a·x <= u with the column's lower
// bound giving exactly a·l = u: the feasible set is the single point x = l; cost < 0 wants x up.
TEST(SimplexFindings, RowUpperBoundMeetsColumnLowerBound_RandomLp101) {
  Model m;
  m.objectiveOffset = -0.33056125277477522;
  m.addRow(-kInf, 0.056672046535862199);
  m.addColumn(-0.85270965293708634, 16.072023468835752, 33.628673796755265, {0},
              {0.0035261301506777534});
  // GLPK and CLP agree on the objective at x = l (the tie a·l = u holds within rounding).
  expectSimplexSolves(m, -0.85270965293708634 * 16.072023468835752 - 0.33056125277477522);
}

// Random LP index 682 (seed 20261895, 16x12): one >= row, two boxed columns; reported infeasible
// after 0 iterations. The row's largest activity over the box (col 0 at upper, col 1 at lower)
// equals its lower bound, so the feasible set is that single vertex; GLPK and CLP: -64.465837677.
TEST(SimplexFindings, OneRowTwoBoxedColumns_RandomLp682) {
  Model m;
  m.objectiveOffset = 0.42527596799185119;
  m.addRow(-37.340188831667597, kInf);
  m.addColumn(0.89717209378219032, -7.077400385328831, 1.9007118571388943, {0},
              {3.2080938381634709});
  m.addColumn(-15.137760804218873, 4.3993547092514067, 6.0763376205162185, {0},
              {-9.8736868698797213});
  expectSimplexSolves(m, -64.465837677023885);
}

// Random LP index 687 (seed 20261900, 6x6): an inequality and a range row over two boxed columns.
TEST(SimplexFindings, TwoRowsTwoBoxedColumns_RandomLp687) {
  Model m;
  m.objectiveOffset = 1.2338051770211367;
  m.addRow(-kInf, -10.492996697738997);
  m.addRow(-0.8355786065385562, 1.6627005081712056);
  m.addColumn(4.8163633110551807, 0.24913320653489457, 9.9934505665569446, {0, 1},
              {-5.7899996509600449, -3.3539431301042644});
  m.addColumn(-15.203440735328819, -2.9098710377532822, 4.6991735035283915, {0},
              {3.1102806280539923});
  expectSimplexSolves(m, 46.673773082473126);
}

}  // namespace

namespace {

// Random LP with base seed 1, index 399 (seed 400; "optimal" kind, 291 x 500, 2,010 entries), found
// in an exploratory run (LPCTL_RANDOM_LP_SEED=1) of the property test after the fixes above:
// status and objective are right, but the reported reduced costs differ from c − Aᵀy (with the
// reported y) by 2.0e-9 relative to 1 + |c_j| (lp::KktReport::reducedCostMismatch), against the
// 1e-9 the property test asks of every answer. Result's contract is d = c − Aᵀy.
TEST(SimplexFindings, ReducedCostsMatchDuals_RandomLpSeed400) {
  const std::uint64_t seed = 400;
  const lp::testlp::RandomLp inst =
      lp::testlp::makeRandomLp(lp::testlp::specForIndex(399, seed), seed);
  ASSERT_EQ(inst.model.numRows(), 291);
  lp::Simplex simplex;
  simplex.load(inst.model);
  const lp::Result r = simplex.solve();
  ASSERT_EQ(r.status, Status::kOptimal) << r.message;
  EXPECT_NEAR(r.objective, inst.expectedObjective, 1e-6 * (1 + std::fabs(inst.expectedObjective)));
  const lp::KktReport kkt = lp::checkKkt(inst.model, r);
  EXPECT_LT(kkt.maxViolation(), 1e-9) << kkt.summary();
  EXPECT_LT(kkt.reducedCostMismatch, 1e-9) << kkt.summary();
}

}  // namespace

namespace {

// Differential test finding (tests/lp/TestSolverDifferential.cpp, tracking family, seed 22261364):
// a tracking LP with a 1e9 entry in row 1. The simplex scales that row by ~2^-30, and the floor
// of its scaled tolerance (kMinToleranceFactor, then 1e-3) let row 1 end 8.6e-7 (scaled KKT
// figure) off its bound, 860x the user's 1e-9; CLP: 1.5e-15. With the floor at 1e-6 the row
// keeps the user's tolerance (Netlib iterations and scenario CSVs unchanged).
TEST(SimplexFindings, RowWithA1e9EntryKeepsTheUsersTolerance_Differential22261364) {
  const lp::Model model =
      lp::readMps(std::string(LPCTL_TEST_DATA_DIR) + "/regression/tracking-row-1e9.mps");
  lp::GlpkSolver exact;
  exact.load(model);
  const lp::Result e = exact.solveExact();
  ASSERT_EQ(e.status, Status::kOptimal) << e.message;
  lp::Simplex simplex;
  simplex.load(model);
  const lp::Result r = simplex.solve();
  ASSERT_EQ(r.status, Status::kOptimal) << r.message;
  EXPECT_NEAR(r.objective, e.objective, 1e-9 * (1 + std::fabs(e.objective)));
  const lp::KktReport k = lp::checkKkt(model, r);
  EXPECT_LT(k.maxViolation(), 1e-9) << k.summary();
}

}  // namespace
