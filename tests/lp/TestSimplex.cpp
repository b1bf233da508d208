// Hand-made LPs for lp::Simplex: each checks a solution derived by hand (or by brute force), the
// independent KKT check (lp::checkKkt), and the status on infeasible/unbounded/limited runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <numeric>
#include <random>
#include <stdexcept>
#include <vector>

#include "lp/model/KktCheck.h"
#include "lp/simplex/Simplex.h"
#include "tests/lp/RandomLp.h"

namespace {

using lp::kInf;
using lp::Model;
using lp::Result;
using lp::Simplex;
using lp::Status;

constexpr double kKktTol = 1e-9;

// An n x n assignment LP (rows: each i and each j once; cost (a i + 3 j) mod p): degenerate, needs
// several pivots from the slack basis.
Model assignmentLp(int n, int a, int p) {
  Model m;
  for (int i = 0; i < 2 * n; ++i) m.addRow(1.0, 1.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      m.addColumn(static_cast<double>((i * a + j * 3) % p), 0.0, kInf, {i, n + j}, {1.0, 1.0});
  return m;
}

Result solveModel(const Model& model, Simplex* solverOut = nullptr) {
  Simplex local;
  Simplex& s = solverOut ? *solverOut : local;
  s.load(model);
  return s.solve();
}

void expectKkt(const Model& model, const Result& r) {
  ASSERT_EQ(r.status, Status::kOptimal) << r.message;
  const lp::KktReport k = lp::checkKkt(model, r);
  EXPECT_LE(k.maxViolation(), kKktTol) << k.summary();
  EXPECT_LE(k.reducedCostMismatch, kKktTol) << k.summary();
  EXPECT_LE(k.objectiveMismatch, 1e-12) << k.summary();
  EXPECT_LE(k.dualityGap, 1e-9) << k.summary();
}

// min −x − y  s.t.  x + y ≤ 4,  x + 3y ≤ 7,  0 ≤ x ≤ 3, y ≥ 0.  Optimum x = 3, y = 1, obj −4;
// duals: row 1 active with y1 = −1 (∂obj/∂rhs), row 2 inactive (activity 6), d_x = −1 − y1 = 0.
TEST(Simplex, SmallTextbookLp) {
  Model m;
  m.addRow(-kInf, 4.0);
  m.addRow(-kInf, 7.0);
  m.addColumn(-1.0, 0.0, 3.0, {0, 1}, {1.0, 1.0});
  m.addColumn(-1.0, 0.0, kInf, {0, 1}, {1.0, 3.0});
  const Result r = solveModel(m);
  expectKkt(m, r);
  EXPECT_NEAR(r.objective, -4.0, 1e-12);
  EXPECT_NEAR(r.x[0], 3.0, 1e-12);
  EXPECT_NEAR(r.x[1], 1.0, 1e-12);
  EXPECT_NEAR(r.rowDual[0], -1.0, 1e-12);
  EXPECT_NEAR(r.rowDual[1], 0.0, 1e-12);
  EXPECT_NEAR(r.rowActivity[0], 4.0, 1e-12);
  EXPECT_NEAR(r.rowActivity[1], 6.0, 1e-12);
  ASSERT_EQ(r.basis.colStatus.size(), 2u);
  ASSERT_EQ(r.basis.rowStatus.size(), 2u);
  int basics = 0;
  for (auto st : r.basis.colStatus) basics += st == lp::VarStatus::kBasic;
  for (auto st : r.basis.rowStatus) basics += st == lp::VarStatus::kBasic;
  EXPECT_EQ(basics, 2);
  EXPECT_GE(r.iterations, 1);
  EXPECT_GE(r.solveSeconds, 0.0);
}

TEST(Simplex, ObjectiveOffsetIsAdded) {
  Model m;
  m.addRow(1.0, kInf);
  m.addColumn(2.0, 0.0, kInf, {0}, {1.0});
  m.objectiveOffset = -10.0;
  const Result r = solveModel(m);
  expectKkt(m, r);
  EXPECT_NEAR(r.objective, 2.0 - 10.0, 1e-12);
}

// Free variables: min x1 + 2 x2 with x1, x2 free, x1 + x2 ≥ 2, x1 − x2 = 1 → x = (1.5, 0.5).
TEST(Simplex, FreeVariables) {
  Model m;
  m.addRow(2.0, kInf);
  m.addRow(1.0, 1.0);
  m.addColumn(1.0, -kInf, kInf, {0, 1}, {1.0, 1.0});
  m.addColumn(2.0, -kInf, kInf, {0, 1}, {1.0, -1.0});
  const Result r = solveModel(m);
  expectKkt(m, r);
  EXPECT_NEAR(r.x[0], 1.5, 1e-12);
  EXPECT_NEAR(r.x[1], 0.5, 1e-12);
  EXPECT_NEAR(r.objective, 2.5, 1e-12);
}

// A free variable that stays non-basic at zero (it appears in no row and has zero cost) and one
// that is pushed by its cost into an unbounded direction only if it were free of rows.
TEST(Simplex, FreeColumnWithoutEntries) {
  Model m;
  m.addRow(-kInf, 5.0);
  m.addColumn(-1.0, 0.0, kInf, {0}, {1.0});
  m.addColumn(0.0, -kInf, kInf, {}, {});
  const Result r = solveModel(m);
  expectKkt(m, r);
  EXPECT_NEAR(r.x[0], 5.0, 1e-12);
  EXPECT_EQ(r.x[1], 0.0);
}

// Fixed variables and fixed rows: x1 = 2 fixed, x1 + x2 = 5 → x2 = 3, whatever the costs say.
TEST(Simplex, FixedVariablesAndEqualities) {
  Model m;
  m.addRow(5.0, 5.0);
  m.addColumn(-7.0, 2.0, 2.0, {0}, {1.0});
  m.addColumn(1.0, 0.0, 10.0, {0}, {1.0});
  const Result r = solveModel(m);
  expectKkt(m, r);
  EXPECT_EQ(r.x[0], 2.0);
  EXPECT_NEAR(r.x[1], 3.0, 1e-12);
  EXPECT_EQ(r.basis.colStatus[0], lp::VarStatus::kFixed);
}

// Range rows: max x + y with 1 ≤ x + y ≤ 3, 0 ≤ x ≤ 2, 0 ≤ y ≤ 2, −1 ≤ x − y ≤ 1 → obj −3;
// then min x + y → 1 (the other end of the range).
TEST(Simplex, RangeRowsBothEnds) {
  Model m;
  m.addRow(1.0, 3.0);
  m.addRow(-1.0, 1.0);
  m.addColumn(-1.0, 0.0, 2.0, {0, 1}, {1.0, 1.0});
  m.addColumn(-1.0, 0.0, 2.0, {0, 1}, {1.0, -1.0});
  Simplex s;
  s.load(m);
  Result r = s.solve();
  expectKkt(m, r);
  EXPECT_NEAR(r.objective, -3.0, 1e-12);
  EXPECT_NEAR(r.rowActivity[0], 3.0, 1e-12);
  EXPECT_LT(r.rowDual[0], 0.0);  // active at its upper end
  // Reverse the objective in place: warm start from the previous basis.
  s.setCost(0, 1.0);
  s.setCost(1, 1.0);
  m.cost = {1.0, 1.0};
  r = s.solve();
  expectKkt(m, r);
  EXPECT_NEAR(r.objective, 1.0, 1e-12);
  EXPECT_NEAR(r.rowActivity[0], 1.0, 1e-12);
  EXPECT_GT(r.rowDual[0], 0.0);  // active at its lower end
}

TEST(Simplex, InfeasibleRows) {
  // x + y ≤ 1 and x + y ≥ 2, x, y ≥ 0.
  Model m;
  m.addRow(-kInf, 1.0);
  m.addRow(2.0, kInf);
  m.addColumn(1.0, 0.0, kInf, {0, 1}, {1.0, 1.0});
  m.addColumn(1.0, 0.0, kInf, {0, 1}, {1.0, 1.0});
  const Result r = solveModel(m);
  EXPECT_EQ(r.status, Status::kInfeasible) << r.message;
  EXPECT_TRUE(r.x.empty());
  EXPECT_EQ(r.basis.colStatus.size(), 2u);
}

TEST(Simplex, InfeasibleByColumnBounds) {
  // x + 2y = 10 with 0 ≤ x ≤ 2, 0 ≤ y ≤ 3: at most 8.
  Model m;
  m.addRow(10.0, 10.0);
  m.addColumn(-1.0, 0.0, 2.0, {0}, {1.0});
  m.addColumn(3.0, 0.0, 3.0, {0}, {2.0});
  EXPECT_EQ(solveModel(m).status, Status::kInfeasible);
}

TEST(Simplex, InfeasibleEqualitySystem) {
  // x + y = 1, x − y = 1, y ≥ 0.5 (forces x = 1, y = 0).
  Model m;
  m.addRow(1.0, 1.0);
  m.addRow(1.0, 1.0);
  m.addColumn(0.0, -kInf, kInf, {0, 1}, {1.0, 1.0});
  m.addColumn(0.0, 0.5, kInf, {0, 1}, {1.0, -1.0});
  EXPECT_EQ(solveModel(m).status, Status::kInfeasible);
}

TEST(Simplex, Unbounded) {
  // min −x s.t. x − y ≤ 1, x, y ≥ 0: x = 1 + y grows without bound.
  Model m;
  m.addRow(-kInf, 1.0);
  m.addColumn(-1.0, 0.0, kInf, {0}, {1.0});
  m.addColumn(0.0, 0.0, kInf, {0}, {-1.0});
  const Result r = solveModel(m);
  EXPECT_EQ(r.status, Status::kUnbounded) << r.message;
}

TEST(Simplex, UnboundedFreeVariable) {
  Model m;
  m.addRow(0.0, kInf);
  m.addColumn(1.0, -kInf, kInf, {0}, {1.0});
  m.addColumn(-1.0, -kInf, kInf, {0}, {1.0});
  EXPECT_EQ(solveModel(m).status, Status::kUnbounded);
}

TEST(Simplex, NoRows) {
  Model m;
  m.addColumn(1.0, -2.0, 3.0, {}, {});
  m.addColumn(-1.0, -2.0, 3.0, {}, {});
  m.addColumn(0.0, -kInf, kInf, {}, {});
  Result r = solveModel(m);
  expectKkt(m, r);
  EXPECT_EQ(r.x[0], -2.0);
  EXPECT_EQ(r.x[1], 3.0);
  EXPECT_NEAR(r.objective, -5.0, 1e-15);
  Model u;
  u.addColumn(-1.0, 0.0, kInf, {}, {});
  EXPECT_EQ(solveModel(u).status, Status::kUnbounded);
}

// Klee–Minty cube (Chvátal's variant): max Σ 10^{n−j} x_j s.t. 2 Σ_{j<i} 10^{i−j} x_j + x_i ≤
// 100^{i−1}; the optimum is x_n = 100^{n−1}, all others 0. Dantzig's rule visits 2^n vertices.
TEST(Simplex, KleeMintyCube) {
  const int n = 7;
  Model m;
  for (int i = 0; i < n; ++i) m.addRow(-kInf, std::pow(100.0, i));
  for (int j = 0; j < n; ++j) {
    std::vector<int> rows;
    std::vector<double> vals;
    for (int i = j; i < n; ++i) {
      rows.push_back(i);
      vals.push_back(i == j ? 1.0 : 2.0 * std::pow(10.0, i - j));
    }
    m.addColumn(-std::pow(10.0, n - 1 - j), 0.0, kInf, rows, vals);
  }
  const Result r = solveModel(m);
  expectKkt(m, r);
  EXPECT_NEAR(r.objective, -std::pow(100.0, n - 1), 1e-6);
  EXPECT_NEAR(r.x[n - 1], std::pow(100.0, n - 1), 1e-6);
  EXPECT_LT(r.iterations, 1 << n);
}

// Assignment problems are highly degenerate (n basics at one, n − 1 at zero). The LP optimum is
// integral and equals the best permutation, found here by brute force.
TEST(Simplex, DegenerateAssignmentMatchesBruteForce) {
  std::mt19937 gen(12345);
  std::uniform_int_distribution<int> costDist(1, 9);  // many ties: even more degenerate
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 6;
    std::vector<double> c(n * n);
    for (double& v : c) v = costDist(gen);
    Model m;
    for (int i = 0; i < 2 * n; ++i) m.addRow(1.0, 1.0);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) m.addColumn(c[i * n + j], 0.0, kInf, {i, n + j}, {1.0, 1.0});
    std::vector<int> perm(n);
    std::iota(perm.begin(), perm.end(), 0);
    double best = 1e30;
    do {
      double s = 0.0;
      for (int i = 0; i < n; ++i) s += c[i * n + perm[i]];
      best = std::min(best, s);
    } while (std::next_permutation(perm.begin(), perm.end()));
    const Result r = solveModel(m);
    expectKkt(m, r);
    EXPECT_NEAR(r.objective, best, 1e-9) << "trial " << trial;
  }
}

TEST(Simplex, IterationLimitHasItsOwnStatus) {
  const Model m = assignmentLp(6, 7, 11);
  Simplex s;
  s.load(m);
  lp::SolverOptions opt;
  opt.iterationLimit = 2;
  s.setOptions(opt);
  const Result r = s.solve();
  EXPECT_EQ(r.status, Status::kIterationLimit);
  EXPECT_LE(r.iterations, 2);
  // The solver continues from where it stopped once the limit is lifted.
  opt.iterationLimit = 1000000;
  s.setOptions(opt);
  const Result full = s.solve();
  expectKkt(m, full);
}

// The time limit's clock starts when a solve leaves the zero-pivot path (SimplexCore::startClock;
// solveInPlace reads no clock on that path): an in-place solve that has to refactorise and pivot
// still stops at a limit already over, a zero-pivot one ends optimal (it checks no limit), and
// solve() measures its own time.
TEST(Simplex, TimeLimitClockStartsWhenTheSolveLeavesTheZeroPivotPath) {
  const Model m = assignmentLp(6, 5, 7);
  Simplex s;
  s.load(m);
  const Result first = s.solve();
  expectKkt(m, first);
  EXPECT_GT(first.solveSeconds, 0.0);
  lp::SolverOptions opt;
  opt.timeLimitSeconds = 1e-12;
  s.setOptions(opt);
  double objective = 0.0;
  int iterations = -1;
  EXPECT_EQ(s.solveInPlace(&objective, &iterations), Status::kOptimal);  // the held optimum
  EXPECT_EQ(iterations, 0);
  EXPECT_TRUE(s.stats().zeroPivotPath);
  EXPECT_EQ(objective, first.objective);
  s.setBasis(lp::Basis{});  // slack basis: refactorise, then pivot
  EXPECT_EQ(s.solveInPlace(&objective, &iterations), Status::kTimeLimit);
  opt.timeLimitSeconds = 1e30;
  s.setOptions(opt);
  EXPECT_EQ(s.solveInPlace(&objective, &iterations), Status::kOptimal);
  EXPECT_NEAR(objective, first.objective, 1e-9 * (1.0 + std::abs(first.objective)));
}

TEST(Simplex, TimeLimitHasItsOwnStatusAndOptionsAreChecked) {
  const Model m = assignmentLp(6, 5, 7);
  Simplex s;
  s.load(m);
  lp::SolverOptions opt;
  opt.timeLimitSeconds = 1e-12;  // already over when the first iteration checks the clock
  s.setOptions(opt);
  EXPECT_EQ(s.solve().status, Status::kTimeLimit);
  opt.timeLimitSeconds = 1e30;
  s.setOptions(opt);
  expectKkt(m, s.solve());
  lp::SolverOptions bad;
  bad.primalFeasibilityTolerance = -1.0;
  EXPECT_THROW(s.setOptions(bad), std::invalid_argument);
  bad = lp::SolverOptions{};
  bad.iterationLimit = -5;
  EXPECT_THROW(s.setOptions(bad), std::invalid_argument);
}

TEST(Simplex, AnInterruptFlagEndsTheSolveAndIsOnlyRead) {
  const Model m = assignmentLp(6, 5, 7);
  Simplex s;
  s.load(m);
  volatile std::sig_atomic_t flag = 0;
  lp::SolverOptions opt;
  opt.interrupt = &flag;
  s.setOptions(opt);
  const Result clean = s.solve();  // flag 0: an ordinary solve
  expectKkt(m, clean);
  ASSERT_GT(clean.iterations, 0);
  s.load(m);  // from the slack basis again
  flag = SIGTERM;
  const Result cut = s.solve();
  EXPECT_EQ(cut.status, Status::kInterrupted);
  EXPECT_EQ(cut.iterations, 0);  // checked before the first pivot (then every 64)
  EXPECT_EQ(flag, SIGTERM);      // read, not reset
  EXPECT_STREQ(lp::toString(Status::kInterrupted), "interrupted");
  flag = 0;
  expectKkt(m, s.solve());  // goes on from where it stopped
}

// Random LPs that are feasible and bounded by construction (a known interior point, boxed
// columns), with every kind of bound: the answer must satisfy the KKT conditions.
TEST(Simplex, RandomBoundedLpsSatisfyKkt) {
  std::mt19937 gen(2024);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::bernoulli_distribution sparse(0.3);
  for (int trial = 0; trial < 200; ++trial) {
    const int rows = 5 + trial % 30, cols = 5 + (trial * 7) % 40;
    std::vector<double> x0(cols);
    for (double& v : x0) v = u(gen);
    Model m;
    std::vector<std::vector<std::pair<int, double>>> colEntries(cols);
    std::vector<double> act(rows, 0.0);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j)
        if (sparse(gen)) {
          const double a = std::round(u(gen) * 8.0) / 4.0;
          if (a == 0.0) continue;
          colEntries[j].push_back({i, a});
          act[i] += a * x0[j];
        }
    for (int i = 0; i < rows; ++i) {
      switch (i % 4) {
        case 0: m.addRow(act[i], act[i]); break;                  // equality
        case 1: m.addRow(act[i] - 0.5, act[i] + 0.5); break;      // range
        case 2: m.addRow(-kInf, act[i] + std::fabs(u(gen))); break;
        default: m.addRow(act[i] - std::fabs(u(gen)), kInf); break;
      }
    }
    for (int j = 0; j < cols; ++j) {
      std::vector<int> ri;
      std::vector<double> rv;
      for (auto& e : colEntries[j]) {
        ri.push_back(e.first);
        rv.push_back(e.second);
      }
      double lo = x0[j] - 1.0 - std::fabs(u(gen)), hi = x0[j] + 1.0 + std::fabs(u(gen));
      if (j % 5 == 0) lo = hi = x0[j];  // fixed
      m.addColumn(std::round(u(gen) * 10.0), lo, hi, ri, rv);
    }
    Simplex s;
    s.load(m);
    const Result r = s.solve();
    SCOPED_TRACE("trial " + std::to_string(trial));
    expectKkt(m, r);
  }
}

// Packing LPs max cᵀx, Ax ≤ b, x ≥ 0 with A ≥ 0: the slack basis is primal feasible and dual
// infeasible, so the primal simplex does the work. Half the rows have b = 0 (every vertex on them
// is degenerate: the anti-cycling rule has to get through long runs of zero steps).
TEST(Simplex, PrimalSimplexOnDegeneratePackingLps) {
  std::mt19937 gen(77);
  std::uniform_int_distribution<int> entry(0, 3);
  for (int trial = 0; trial < 30; ++trial) {
    const int rows = 20 + trial, cols = 30 + 2 * trial;
    Model m;
    for (int i = 0; i < rows; ++i) m.addRow(-kInf, i % 2 == 0 ? 0.0 : 1.0 + i % 5);
    for (int j = 0; j < cols; ++j) {
      std::vector<int> ri;
      std::vector<double> rv;
      for (int i = 0; i < rows; ++i) {
        const int a = entry(gen);
        if (a == 0 || (i % 2 == 0 && j % 3 != 0)) continue;
        ri.push_back(i);
        rv.push_back(a);
      }
      if (ri.empty()) {
        ri.push_back(1);
        rv.push_back(1.0);
      }
      m.addColumn(-1.0 - (j % 4), 0.0, kInf, ri, rv);
    }
    Simplex s;
    s.load(m);
    const Result r = s.solve();
    SCOPED_TRACE("trial " + std::to_string(trial));
    expectKkt(m, r);
    EXPECT_GT(s.stats().primalIterations, 0);
    EXPECT_EQ(s.stats().dualIterations, 0);
  }
}

// Regression: after the cold dual (with cost perturbation) the primal cleanup stalled for
// 10^6 iterations on Harris micro-steps (1e-13..1e-15, never exactly 0, so the stall counter never
// fired). Steps below kDegenerateStep now count as degenerate, which triggers random pricing and
// then the primal bound perturbation. Instance: tests/lp/RandomLp.h, optimal kind, 295 x 355,
// seed 123435 (first seen on commit 3547544 + hypersparse solves).
TEST(SimplexRegression, PrimalCleanupStalledOnMicroSteps_RandomLp123435) {
  lp::testlp::RandomLpSpec spec;
  spec.kind = lp::testlp::LpKind::kOptimal;
  spec.rows = 295;
  spec.cols = 355;
  spec.entriesPerColumn = 5;
  const lp::testlp::RandomLp lp = lp::testlp::makeRandomLp(spec, 123435);
  ASSERT_EQ(lp.model.A.numNonzeros(), 1812);  // the instance that stalled
  Simplex s;
  s.load(lp.model);
  lp::SolverOptions opt;
  opt.iterationLimit = 20000;
  s.setOptions(opt);
  const Result r = s.solve();
  expectKkt(lp.model, r);
  EXPECT_GT(s.stats().primalIterations, 0);  // the primal cleanup ran (where it used to stall)
  EXPECT_NEAR(r.objective, lp.expectedObjective, 1e-6 * (1.0 + std::fabs(lp.expectedObjective)));
}

// Regression: an unbounded LP (it has a feasible point) was reported infeasible: the dual ratio
// test found no entering variable because the only candidates had pivots below kPivotTolerance.
// Infeasibility is now declared only with a certificate (the pivotal row's reachable range over
// the non-basic box misses the bound); otherwise the primal decides. Instance: RandomLp.h,
// unbounded kind, 143 x 469, seed 555739.
TEST(SimplexRegression, EmptyDualRatioTestIsNotInfeasibility_RandomLp555739) {
  lp::testlp::RandomLpSpec spec;
  spec.kind = lp::testlp::LpKind::kUnbounded;
  spec.rows = 143;
  spec.cols = 467;  // the unbounded construction adds 2 ray columns: 143 x 469
  spec.entriesPerColumn = 3;
  const lp::testlp::RandomLp lp = lp::testlp::makeRandomLp(spec, 555739);
  ASSERT_EQ(lp.model.A.numNonzeros(), 1422);  // the instance that was misreported
  Simplex s;
  s.load(lp.model);
  const Result r = s.solve();
  EXPECT_EQ(r.status, Status::kUnbounded) << r.message;
}

TEST(Simplex, RepairsBasisWithWrongCountAndSingularColumns) {
  // Columns 0 and 1 are identical: a basis holding both is singular.
  Model m;
  m.addRow(-kInf, 4.0);
  m.addRow(-kInf, 6.0);
  m.addRow(-kInf, 8.0);
  m.addColumn(-1.0, 0.0, kInf, {0, 1}, {1.0, 1.0});
  m.addColumn(-1.0, 0.0, kInf, {0, 1}, {1.0, 1.0});
  m.addColumn(-2.0, 0.0, kInf, {1, 2}, {1.0, 1.0});
  const Result reference = solveModel(m);
  expectKkt(m, reference);

  Simplex s;
  s.load(m);
  lp::Basis singular;
  singular.colStatus = {lp::VarStatus::kBasic, lp::VarStatus::kBasic, lp::VarStatus::kAtLower};
  singular.rowStatus = {lp::VarStatus::kAtLower, lp::VarStatus::kAtLower, lp::VarStatus::kBasic};
  s.setBasis(singular);
  Result r = s.solve();
  expectKkt(m, r);
  EXPECT_NEAR(r.objective, reference.objective, 1e-9);
  EXPECT_GE(s.stats().basisRepairs, 1);

  lp::Basis tooMany;
  tooMany.colStatus.assign(3, lp::VarStatus::kBasic);
  tooMany.rowStatus.assign(3, lp::VarStatus::kBasic);
  s.setBasis(tooMany);
  r = s.solve();
  expectKkt(m, r);
  EXPECT_NEAR(r.objective, reference.objective, 1e-9);

  lp::Basis tooFew;
  tooFew.colStatus.assign(3, lp::VarStatus::kAtUpper);  // no upper bound: normalised
  tooFew.rowStatus.assign(3, lp::VarStatus::kAtZero);
  s.setBasis(tooFew);
  r = s.solve();
  expectKkt(m, r);
  EXPECT_NEAR(r.objective, reference.objective, 1e-9);
}

TEST(Simplex, BadInputIsRejectedWithAMessage) {
  Model m;
  m.addRow(0.0, 1.0);
  m.addColumn(1.0, 0.0, 1.0, {0}, {1.0});
  Simplex s;
  s.load(m);
  EXPECT_THROW(s.setRowBounds(0, 2.0, 1.0), std::invalid_argument);
  EXPECT_THROW(s.setRowBounds(0, std::nan(""), 1.0), std::invalid_argument);
  EXPECT_THROW(s.setRowBounds(3, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(s.setColBounds(0, kInf, kInf), std::invalid_argument);
  EXPECT_THROW(s.setCost(0, std::nan("")), std::invalid_argument);
  EXPECT_THROW(s.setCoefficient(0, 0, kInf), std::invalid_argument);
  Model two;
  two.addRow(0.0, 1.0);
  two.addRow(0.0, 1.0);
  two.addColumn(1.0, 0.0, 1.0, {0}, {1.0});
  s.load(two);
  try {
    s.setCoefficient(1, 0, 2.0);
    FAIL() << "expected std::invalid_argument for an entry outside the pattern";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sparsity pattern"), std::string::npos) << e.what();
  }
  lp::Basis wrongSize;
  wrongSize.colStatus.assign(5, lp::VarStatus::kBasic);
  wrongSize.rowStatus.assign(1, lp::VarStatus::kBasic);
  EXPECT_THROW(s.setBasis(wrongSize), std::invalid_argument);
  Model bad;
  bad.addRow(0.0, 1.0);
  bad.addColumn(1.0, 0.0, 1.0, {0}, {1.0});
  bad.cost[0] = std::nan("");
  EXPECT_THROW(s.load(bad), std::invalid_argument);
}

TEST(Simplex, SetCoefficientChangesTheAnswer) {
  // min −x s.t. a·x ≤ 4, x ≥ 0: x = 4/a.
  Model m;
  m.addRow(-kInf, 4.0);
  m.addColumn(-1.0, 0.0, kInf, {0}, {2.0});
  Simplex s;
  s.load(m);
  Result r = s.solve();
  expectKkt(m, r);
  EXPECT_NEAR(r.x[0], 2.0, 1e-12);
  s.setCoefficient(0, 0, 4.0);  // basic column: refactorisation needed
  m.A.value[0] = 4.0;
  r = s.solve();
  expectKkt(m, r);
  EXPECT_NEAR(r.x[0], 1.0, 1e-12);
}

}  // namespace
