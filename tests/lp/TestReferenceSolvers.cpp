// Tests of the GLPK and CLP adapters (lp::GlpkSolver, lp::ClpSolver) and of the solver factory:
// Netlib optima and KKT, warm-start sequences checked against cold solves, basis round trips
// (also across the two libraries, which checks the status mapping of rows), statuses of
// infeasible/unbounded/limited runs, silence, and argument errors.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

#include "lp/model/KktCheck.h"
#include "lp/model/Model.h"
#include "lp/model/MpsReader.h"
#include "lp/solver/Solver.h"
#include "lp/reference/ClpSolver.h"
#include "lp/reference/GlpkSolver.h"

namespace {

using lp::kInf;
using lp::Model;
using lp::Result;
using lp::Status;

const std::string kDataDir = LPCTL_TEST_DATA_DIR;

std::unique_ptr<lp::Solver> makeReference(const std::string& name) {
  if (name == "glpk") return std::make_unique<lp::GlpkSolver>();
  return std::make_unique<lp::ClpSolver>();
}

double relDiff(double a, double b) { return std::fabs(a - b) / std::max(1.0, std::fabs(b)); }

// min x + y s.t. x + y >= 2, x - y <= 1, 0 <= x <= 3, y free  (optimum 2 on a whole edge).
Model smallModel() {
  Model m;
  m.addRow(2, kInf);
  m.addRow(-kInf, 1);
  m.addColumn(1, 0, 3, {0, 1}, {1, 1});
  m.addColumn(2, -kInf, kInf, {0, 1}, {1, -1});
  return m;
}

class ReferenceSolver : public ::testing::TestWithParam<std::string> {};

// CLP aborts the process on objective entries from about 1e25 on (a ClpSimplex assertion, seen
// with lpctl mass --weights 1e30,1 --solver clp): the adapter refuses them first.
TEST(ClpSolver, RefusesObjectiveEntriesItWouldAbortOn) {
  lp::ClpSolver clp;
  Model big = smallModel();
  big.cost[1] = 1e30;
  try {
    clp.load(big);
    FAIL() << "CLP took an objective entry of 1e30";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("objective coefficient 1e+30"), std::string::npos) << e.what();
  }
  clp.load(smallModel());
  EXPECT_THROW(clp.setCost(0, -1e21), std::invalid_argument);
  clp.setCost(0, 1e19);  // below the limit: accepted and solved
  EXPECT_EQ(clp.solve().status, Status::kOptimal);
}

struct NetlibCase {
  const char* file;
  double optimum;  // shared/lp-instances/README.md
};
const NetlibCase kNetlib[] = {
    {"smalllp.mps", 54},           {"afiro.mps", -464.7531429},   {"adlittle.mps", 225494.9632},
    {"israel.mps", -896644.8219},  {"standata.mps", 1257.6995},   {"scrs8.mps", 904.2969538},
    {"stair.mps", -251.2669512},   {"etamacro.mps", -755.7152333}, {"25fv47.mps", 5501.845888},
};

TEST_P(ReferenceSolver, NetlibOptimaAndKkt) {
  for (const NetlibCase& c : kNetlib) {
    SCOPED_TRACE(c.file);
    const Model model = lp::readMps(kDataDir + "/" + c.file);
    auto solver = makeReference(GetParam());
    solver->load(model);
    const Result r = solver->solve();
    ASSERT_EQ(r.status, Status::kOptimal) << r.message;
    // README optima have 7-10 significant digits.
    EXPECT_LT(relDiff(r.objective, c.optimum), 1e-6) << r.objective;
    const lp::KktReport kkt = lp::checkKkt(model, r);
    EXPECT_LT(kkt.maxViolation(), 1e-9) << kkt.summary();
    EXPECT_LT(kkt.reducedCostMismatch, 1e-9) << kkt.summary();
    EXPECT_LT(kkt.objectiveMismatch, 1e-9) << kkt.summary();
    if (model.numRows() > 20) {
      EXPECT_GT(r.iterations, 0);  // CLP's crash alone can solve smalllp
    }
    EXPECT_GE(r.solveSeconds, 0.0);
  }
}

// Issue 14: stair with one entry set to -1e9. The CLP adapter's cold start (primal() from the
// slack basis, then chosen for models with free columns) called it infeasible; standalone clp,
// lp::Simplex and GLPK find the optimum -250.8578281 (all three agree to 1e-13).
TEST_P(ReferenceSolver, StairWithA1e9EntryIsSolvedAsStandaloneClpSolvesIt) {
  const Model model = lp::readMps(kDataDir + "/regression/stair-entry36-1e9.mps");
  auto solver = makeReference(GetParam());
  solver->load(model);
  const Result r = solver->solve();
  ASSERT_EQ(r.status, Status::kOptimal) << r.message;
  EXPECT_LT(relDiff(r.objective, -250.8578281), 1e-9) << r.objective;
  const lp::KktReport kkt = lp::checkKkt(model, r);
  EXPECT_LT(kkt.maxViolationByTerms(), 1e-9) << kkt.summary();
  EXPECT_LT(kkt.objectiveMismatch, 1e-9) << kkt.summary();
}

TEST_P(ReferenceSolver, SmallModelAnswerAndSigns) {
  auto solver = makeReference(GetParam());
  const Model model = smallModel();
  solver->load(model);
  const Result r = solver->solve();
  ASSERT_EQ(r.status, Status::kOptimal);
  // Hand solution: min x + 2y with x + y >= 2, x - y <= 1 -> x = 1.5, y = 0.5, objective 2.5;
  // both rows active: y = (1.5, -0.5) solves [1 1; 1 -1]ᵀ y = (1, 2).
  EXPECT_NEAR(r.objective, 2.5, 1e-12);
  EXPECT_NEAR(r.x[0], 1.5, 1e-12);
  EXPECT_NEAR(r.x[1], 0.5, 1e-12);
  EXPECT_NEAR(r.rowDual[0], 1.5, 1e-12);
  EXPECT_NEAR(r.rowDual[1], -0.5, 1e-12);
  EXPECT_NEAR(r.reducedCost[0], 0.0, 1e-12);
  EXPECT_NEAR(r.rowActivity[0], 2.0, 1e-12);
  EXPECT_EQ(r.basis.colStatus[0], lp::VarStatus::kBasic);
  EXPECT_EQ(r.basis.colStatus[1], lp::VarStatus::kBasic);
  EXPECT_EQ(r.basis.rowStatus[0], lp::VarStatus::kAtLower);  // activity 2 = rowLower
  EXPECT_EQ(r.basis.rowStatus[1], lp::VarStatus::kAtUpper);  // activity 1 = rowUpper
  double obj = 0;
  int its = -1;
  EXPECT_EQ(solver->solveInPlace(&obj, &its), Status::kOptimal);
  EXPECT_EQ(its, 0);
  EXPECT_NEAR(obj, 2.5, 1e-12);
  EXPECT_NEAR(solver->primalValue(0), 1.5, 1e-12);
}

TEST_P(ReferenceSolver, ObjectiveOffsetIsAdded) {
  auto solver = makeReference(GetParam());
  Model model = smallModel();
  model.objectiveOffset = -10;
  solver->load(model);
  EXPECT_NEAR(solver->solve().objective, -7.5, 1e-12);
}

TEST_P(ReferenceSolver, InfeasibleAndUnbounded) {
  {
    Model m;  // x + y <= 1, x + y >= 3
    m.addRow(-kInf, 1);
    m.addRow(3, kInf);
    m.addColumn(1, 0, kInf, {0, 1}, {1, 1});
    m.addColumn(1, 0, kInf, {0, 1}, {1, 1});
    auto s = makeReference(GetParam());
    s->load(m);
    EXPECT_EQ(s->solve().status, Status::kInfeasible);
  }
  {
    Model m;  // min -x - y, x - y <= 1, x, y >= 0 : unbounded along (1, 1)
    m.addRow(-kInf, 1);
    m.addColumn(-1, 0, kInf, {0}, {1});
    m.addColumn(-1, 0, kInf, {0}, {-1});
    auto s = makeReference(GetParam());
    s->load(m);
    EXPECT_EQ(s->solve().status, Status::kUnbounded);
  }
}

TEST_P(ReferenceSolver, IterationLimitIsReported) {
  const Model model = lp::readMps(kDataDir + "/25fv47.mps");
  auto s = makeReference(GetParam());
  lp::SolverOptions o;
  o.iterationLimit = 5;
  s->setOptions(o);
  s->load(model);
  const Result r = s->solve();
  EXPECT_EQ(r.status, Status::kIterationLimit) << r.message;
  EXPECT_LE(r.iterations, 6);
  EXPECT_TRUE(r.x.empty());
  EXPECT_EQ(r.basis.rowStatus.size(), static_cast<std::size_t>(model.numRows()));
}

TEST_P(ReferenceSolver, SilentUnlessVerbose) {
  const Model model = lp::readMps(kDataDir + "/afiro.mps");
  auto s = makeReference(GetParam());
  testing::internal::CaptureStdout();
  s->load(model);
  s->solve();
  s->setRowBounds(0, 0.5, 0.5);
  s->solve();
  s->setBasis({});
  s->solve();
  lp::Basis allBasic;  // forces the repair path (GLPK prints from glp_adv_basis unless silenced)
  allBasic.colStatus.assign(model.numCols(), lp::VarStatus::kBasic);
  allBasic.rowStatus.assign(model.numRows(), lp::VarStatus::kBasic);
  s->setBasis(allBasic);
  s->solve();
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_EQ(out, "");
}

// Sequence of RHS/bound changes (the per-sample case), then cost and matrix changes; every warm
// answer must equal a cold solve of the same modified model.
TEST_P(ReferenceSolver, WarmStartSequenceMatchesColdSolves) {
  Model model = lp::readMps(kDataDir + "/adlittle.mps");
  auto warm = makeReference(GetParam());
  warm->load(model);
  ASSERT_EQ(warm->solve().status, Status::kOptimal);
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<double> scale(0.9, 1.1);
  int warmIterations = 0, coldIterations = 0;
  for (int step = 0; step < 40; ++step) {
    SCOPED_TRACE("step " + std::to_string(step));
    if (step < 25) {  // RHS / bound changes: the basis stays dual feasible
      const int i = static_cast<int>(rng() % model.numRows());
      double lo = model.rowLower[i], up = model.rowUpper[i];
      const double f = scale(rng);
      if (std::isfinite(lo)) lo *= f;
      if (std::isfinite(up)) up *= f;
      if (lo > up) std::swap(lo, up);
      model.rowLower[i] = lo;
      model.rowUpper[i] = up;
      warm->setRowBounds(i, lo, up);
      const int j = static_cast<int>(rng() % model.numCols());
      if (std::isfinite(model.colUpper[j])) {
        model.colUpper[j] *= scale(rng);
        model.colUpper[j] = std::max(model.colUpper[j], model.colLower[j]);
        warm->setColBounds(j, model.colLower[j], model.colUpper[j]);
      }
    } else if (step < 33) {  // cost changes
      const int j = static_cast<int>(rng() % model.numCols());
      model.cost[j] = model.cost[j] * scale(rng) + 0.01;
      warm->setCost(j, model.cost[j]);
    } else {  // matrix value changes within the pattern
      const int j = static_cast<int>(rng() % model.numCols());
      const int p = model.A.colStart[j];
      if (p == model.A.colStart[j + 1]) continue;
      model.A.value[p] *= scale(rng);
      warm->setCoefficient(model.A.rowIndex[p], j, model.A.value[p]);
    }
    const Result w = warm->solve();
    auto cold = makeReference(GetParam());
    cold->load(model);
    const Result c = cold->solve();
    ASSERT_EQ(w.status, c.status) << w.message << " / " << c.message;
    if (c.status != Status::kOptimal) continue;
    EXPECT_LT(relDiff(w.objective, c.objective), 1e-9) << w.objective << " vs " << c.objective;
    const lp::KktReport kkt = lp::checkKkt(model, w);
    EXPECT_LT(kkt.maxViolation(), 1e-9) << kkt.summary();
    warmIterations += w.iterations;
    coldIterations += c.iterations;
  }
  // The point of warm starts: far fewer pivots than cold solves.
  EXPECT_LT(warmIterations * 4, coldIterations) << warmIterations << " vs " << coldIterations;
}

TEST_P(ReferenceSolver, BasisRoundTripNeedsNoPivots) {
  const Model model = lp::readMps(kDataDir + "/israel.mps");
  auto first = makeReference(GetParam());
  first->load(model);
  const Result r1 = first->solve();
  ASSERT_EQ(r1.status, Status::kOptimal);
  for (const std::string other : {"glpk", "clp"}) {
    SCOPED_TRACE("into " + other);
    auto second = makeReference(other);
    second->load(model);
    second->setBasis(r1.basis);
    const Result r2 = second->solve();
    ASSERT_EQ(r2.status, Status::kOptimal) << r2.message;
    EXPECT_EQ(r2.iterations, 0) << r2.message;
    EXPECT_LT(relDiff(r2.objective, r1.objective), 1e-9);
    EXPECT_EQ(r2.basis.colStatus, r1.basis.colStatus);
    EXPECT_EQ(r2.basis.rowStatus, r1.basis.rowStatus);
  }
  // An empty basis is a cold start again.
  first->setBasis({});
  const Result r3 = first->solve();
  EXPECT_EQ(r3.status, Status::kOptimal);
  EXPECT_GT(r3.iterations, 0);
}

TEST_P(ReferenceSolver, BadBasisIsRepairedNotTrusted) {
  const Model model = lp::readMps(kDataDir + "/afiro.mps");
  auto s = makeReference(GetParam());
  s->load(model);
  lp::Basis b;
  b.colStatus.assign(model.numCols(), lp::VarStatus::kBasic);  // far too many basics
  b.rowStatus.assign(model.numRows(), lp::VarStatus::kBasic);
  s->setBasis(b);
  const Result r = s->solve();
  ASSERT_EQ(r.status, Status::kOptimal) << r.message;
  EXPECT_LT(relDiff(r.objective, -464.7531429), 1e-6);
}

TEST_P(ReferenceSolver, ArgumentErrorsThrow) {
  auto s = makeReference(GetParam());
  EXPECT_THROW(s->solve(), std::invalid_argument);  // nothing loaded
  EXPECT_THROW(s->setRowBounds(0, 0, 1), std::invalid_argument);
  s->load(smallModel());
  EXPECT_THROW(s->setRowBounds(2, 0, 1), std::invalid_argument);
  EXPECT_THROW(s->setRowBounds(0, 2, 1), std::invalid_argument);
  EXPECT_THROW(s->setColBounds(0, NAN, 1), std::invalid_argument);
  EXPECT_THROW(s->setColBounds(-1, 0, 1), std::invalid_argument);
  EXPECT_THROW(s->setCost(0, kInf), std::invalid_argument);
  EXPECT_THROW(s->primalValue(5), std::invalid_argument);
  lp::Basis wrong;
  wrong.colStatus.assign(1, lp::VarStatus::kBasic);
  EXPECT_THROW(s->setBasis(wrong), std::invalid_argument);
  Model noEntry = smallModel();
  noEntry.addRow(0, 1);  // row 2 has no entries
  s->load(noEntry);
  try {
    s->setCoefficient(2, 0, 1.0);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sparsity pattern"), std::string::npos) << e.what();
  }
  Model dup = smallModel();
  dup.A.rowIndex[1] = 0;  // column 0 now has row 0 twice
  EXPECT_THROW(s->load(dup), std::invalid_argument);
  lp::SolverOptions bad;
  bad.primalFeasibilityTolerance = 0;
  EXPECT_THROW(s->setOptions(bad), std::invalid_argument);
  // The solver still works after rejected calls.
  s->load(smallModel());
  EXPECT_EQ(s->solve().status, Status::kOptimal);
}

INSTANTIATE_TEST_SUITE_P(GlpkAndClp, ReferenceSolver, ::testing::Values("glpk", "clp"));

TEST(SolverFactory, NamesAndErrors) {
  EXPECT_EQ(lp::availableSolvers(), (std::vector<std::string>{"simplex", "glpk", "clp"}));
  EXPECT_EQ(lp::makeSolver("glpk")->name(), "glpk");
  EXPECT_EQ(lp::makeSolver("clp")->name(), "clp");
  EXPECT_EQ(lp::makeSolver("simplex")->name(), "simplex");
  for (const std::string bad : {"x", "", "GLPK", "simplex "}) {
    try {
      lp::makeSolver(bad);
      ADD_FAILURE() << "no exception for '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()),
                "unknown solver '" + bad + "' (expected one of: simplex, glpk, clp)");
    }
  }
}

}  // namespace
