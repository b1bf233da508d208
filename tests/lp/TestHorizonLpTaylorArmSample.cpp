// lp::HorizonLp on a recorded two-link-arm sample with a Taylor prediction model
// (tests/lp/TaylorArmHorizonSample.h): the LP whose rounding-noise entries of Φ (6.7e-17 where
// the true entry is 0) pulled the simplex's geometric row scaling up by ~2^26, after which the
// primal simplex alternated between a huge phase-2 step and its phase-1 repair up to the
// controller's pivot bound, while GLPK and CLP solved it (lp::detail::kScalingNegligibleGap).
//
// The reference is CLP: GLPK ends "optimal" too, but its x violates a dynamics row by 3.2e-6
// (its tolerances are relative to its own scaling; the rows' right-hand sides are ~1e-5 here),
// so its objective (4.3e-7 for the LP's 4.5e-5) and first torques (1.3e-4 N·m off) are not a
// reference at the 1e-9 the in-house simplex keeps.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "lp/model/Model.h"
#include "lp/simplex/Scaling.h"
#include "lp/solver/Solver.h"
#include "lp/tracking/HorizonLp.h"
#include "tests/lp/TaylorArmHorizonSample.h"

namespace {

namespace arm = taylor_arm_horizon_sample;

// The spec app::HorizonController builds for the recorded run (factored inputs, torque box).
lp::HorizonLpSpec armSpec() {
  const int n = arm::kStates, r = arm::kInputs;
  const Eigen::MatrixXd phi = Eigen::Map<const Eigen::MatrixXd>(arm::kPhi, n, n);
  const Eigen::MatrixXd basis = Eigen::Map<const Eigen::MatrixXd>(arm::kInputBasis, n, r);
  lp::HorizonLpSpec s;
  s.horizon = arm::kHorizon;
  s.phi = phi.sparseView(0.0, 0.0);
  s.inputBasis = basis.sparseView(0.0, 0.0);
  s.inputMap = Eigen::Map<const Eigen::MatrixXd>(arm::kInputMap, r, r);
  s.weights = Eigen::Map<const Eigen::VectorXd>(arm::kWeights, n);
  s.terminalWeights = Eigen::VectorXd::Zero(n);
  s.uLower = Eigen::VectorXd::Constant(r, -arm::kEffort);
  s.uUpper = Eigen::VectorXd::Constant(r, arm::kEffort);
  s.xLower = Eigen::VectorXd::Constant(n, -lp::kInf);
  s.xUpper = Eigen::VectorXd::Constant(n, lp::kInf);
  return s;
}

struct SampleResult {
  lp::HorizonSolution solution;
  Eigen::VectorXd u;
  lp::Model model;  // the LP as solved
};

SampleResult solveSample(const std::string& solver) {
  lp::HorizonLp hz(armSpec(), lp::makeSolver(solver));
  // The controller's bound on pivots per sample (app::sampleIterationLimit: 1000 + 20 (M + N),
  // 7440 here), which the in-house simplex reached before the scaling ignored the noise.
  hz.setIterationLimit(1000 + 20 * (hz.numRows() + hz.numCols()));
  const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(arm::kState, arm::kStates);
  const Eigen::MatrixXd targets =
      Eigen::Map<const Eigen::MatrixXd>(arm::kTargets, arm::kStates, arm::kHorizon);
  const Eigen::VectorXd c = Eigen::Map<const Eigen::VectorXd>(arm::kAffine, arm::kStates);
  lp::HorizonSample sm;
  sm.x = &x;
  sm.targets = &targets;
  sm.c = &c;
  SampleResult out;
  out.solution = hz.solve(sm, &out.u);
  out.model = hz.model();
  return out;
}

bool haveSolver(const std::string& name) {
  const std::vector<std::string> s = lp::availableSolvers();
  return std::find(s.begin(), s.end(), name) != s.end();
}

// max over rows of how far A x lies outside [rowLower, rowUpper] (model units).
double maxRowViolation(const lp::Model& m, const std::vector<double>& x) {
  std::vector<double> ax(m.numRows(), 0.0);
  for (int j = 0; j < m.numCols(); ++j)
    for (int p = m.A.colStart[j]; p < m.A.colStart[j + 1]; ++p)
      ax[m.A.rowIndex[p]] += m.A.value[p] * x[j];
  double worst = 0.0;
  for (int i = 0; i < m.numRows(); ++i)
    worst = std::max({worst, m.rowLower[i] - ax[i], ax[i] - m.rowUpper[i]});
  return worst;
}

}  // namespace

// Every solver ends the recorded LP optimal under the controller's pivot bound, and the in-house
// simplex returns CLP's objective and first torques.
TEST(HorizonLpTaylorArmSample, FirstLpIsOptimalForEverySolverAndMatchesClp) {
  ASSERT_TRUE(haveSolver("clp"));
  const SampleResult clp = solveSample("clp");
  ASSERT_EQ(clp.solution.status, lp::Status::kOptimal);
  ASSERT_GT(clp.solution.objective, 0.0);  // the targets are off the prediction: J > 0
  for (const std::string& name : lp::availableSolvers()) {
    const SampleResult r = solveSample(name);
    ASSERT_EQ(r.solution.status, lp::Status::kOptimal) << name << ": " << r.solution.iterations
                                                       << " pivots";
    ASSERT_EQ(r.u.size(), arm::kInputs);
    for (int l = 0; l < arm::kInputs; ++l) EXPECT_LE(std::abs(r.u[l]), arm::kEffort) << name;
    EXPECT_LE(r.solution.inputBoundViolation, 1e-9) << name;
    if (name == "glpk") continue;  // feasible only to its own tolerance (file comment)
    EXPECT_NEAR(r.solution.objective, clp.solution.objective, 1e-9 * clp.solution.objective)
        << name;
    for (int l = 0; l < arm::kInputs; ++l)
      EXPECT_NEAR(r.u[l], clp.u[l], 1e-6) << name << " torque " << l + 1 << " (N·m)";
  }
}

// The same LP solved cold as a plain lp::Model: optimal, every row within 1e-9 of its bounds
// (the solver's tolerance), and CLP's objective.
TEST(HorizonLpTaylorArmSample, ColdSolveOfTheModelIsFeasibleAndMatchesClp) {
  ASSERT_TRUE(haveSolver("clp"));
  const lp::Model model = solveSample("simplex").model;
  auto solve = [&](const std::string& name) {
    std::unique_ptr<lp::Solver> s = lp::makeSolver(name);
    lp::SolverOptions o;
    o.iterationLimit = 1000 + 20 * (model.numRows() + model.numCols());
    s->setOptions(o);
    s->load(model);
    return s->solve();
  };
  const lp::Result clp = solve("clp");
  ASSERT_EQ(clp.status, lp::Status::kOptimal);
  const lp::Result own = solve("simplex");
  ASSERT_EQ(own.status, lp::Status::kOptimal) << own.iterations << " pivots: " << own.message;
  EXPECT_LE(maxRowViolation(model, own.x), 1e-9);
  for (int j = 0; j < model.numCols(); ++j) {
    EXPECT_GE(own.x[j], model.colLower[j]) << j;
    EXPECT_LE(own.x[j], model.colUpper[j]) << j;
  }
  EXPECT_NEAR(own.objective, clp.objective, 1e-9 * clp.objective);
}

// The scale factors of the recorded LP ignore Φ's noise entries: they are those of the same
// matrix with every entry below 1e-12 removed (the smallest genuine entry is 4e-8).
TEST(HorizonLpTaylorArmSample, ScalingIgnoresPhiNoise) {
  const lp::Model model = solveSample("simplex").model;
  lp::SparseMatrix clean;
  clean.numRows = model.A.numRows;
  clean.numCols = model.A.numCols;
  int removed = 0;
  for (int j = 0; j < model.A.numCols; ++j) {
    for (int p = model.A.colStart[j]; p < model.A.colStart[j + 1]; ++p) {
      if (std::abs(model.A.value[p]) < 1e-12) {
        ++removed;
        continue;
      }
      clean.rowIndex.push_back(model.A.rowIndex[p]);
      clean.value.push_back(model.A.value[p]);
    }
    clean.colStart.push_back(static_cast<int>(clean.rowIndex.size()));
  }
  ASSERT_GT(removed, 0);
  std::vector<double> R, C, cleanR, cleanC;
  lp::detail::computeScaling(model.A, R, C);
  lp::detail::computeScaling(clean, cleanR, cleanC);
  EXPECT_EQ(R, cleanR);
  EXPECT_EQ(C, cleanC);
}
