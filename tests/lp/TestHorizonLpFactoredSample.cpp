// lp::HorizonLp with factored inputs on a recorded UR5 sample (tests/lp/Ur5HorizonSample.h): the
// LP whose rounding-noise entries of K (3e-20 where the mass matrix has exact zeros) made the
// in-house simplex cycle to its iteration bound while GLPK and CLP solved it (lp::kInputMapNoise).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "lp/solver/Solver.h"
#include "lp/tracking/HorizonLp.h"
#include "tests/lp/Ur5HorizonSample.h"

namespace {

namespace ur5 = ur5_horizon_sample;

constexpr int kInputs = ur5::kJoints;
constexpr int kStates = 2 * ur5::kJoints;

Eigen::MatrixXd recordedInputMap() {
  return Eigen::Map<const Eigen::MatrixXd>(ur5::kInputMap, kInputs, kInputs);
}

// The spec app::HorizonController builds for ur5-circle --horizon 2 (zoh of the double
// integrator at Δt_pred, factored inputs u = K a, the URDF's limits as bounds).
lp::HorizonLpSpec ur5Spec() {
  const int r = kInputs, n = kStates;
  const double dt = ur5::kDtPred;
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(r, r);
  Eigen::MatrixXd phi = Eigen::MatrixXd::Identity(n, n);
  phi.topRightCorner(r, r) = dt * I;
  Eigen::MatrixXd basis(n, r);
  basis << (dt * dt / 2) * I, dt * I;
  lp::HorizonLpSpec s;
  s.horizon = ur5::kHorizon;
  s.phi = phi.sparseView(0.0, 0.0);
  s.inputBasis = basis.sparseView(0.0, 0.0);
  s.inputMap = recordedInputMap();
  s.weights.resize(n);
  s.xLower.resize(n);
  s.xUpper.resize(n);
  s.uLower.resize(r);
  s.uUpper.resize(r);
  for (int i = 0; i < r; ++i) {
    s.weights[i] = ur5::kPositionWeight;
    s.weights[r + i] = ur5::kSpeedWeight;
    s.xLower[i] = -ur5::kPositionBound;
    s.xUpper[i] = ur5::kPositionBound;
    s.xLower[r + i] = -ur5::kSpeedBound;
    s.xUpper[r + i] = ur5::kSpeedBound;
    s.uLower[i] = -ur5::kEffort[i];
    s.uUpper[i] = ur5::kEffort[i];
  }
  return s;
}

struct SampleResult {
  lp::HorizonSolution solution;
  Eigen::VectorXd u;
};

SampleResult solveSample(const std::string& solver) {
  lp::HorizonLp hz(ur5Spec(), lp::makeSolver(solver));
  // The controller's bound on pivots per sample (app::sampleIterationLimit: 1000 + 20 (M + N),
  // 3040 here), which the unfixed in-house simplex reached.
  hz.setIterationLimit(1000 + 20 * (hz.numRows() + hz.numCols()));
  const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(ur5::kState, kStates);
  const Eigen::MatrixXd targets =
      Eigen::Map<const Eigen::MatrixXd>(ur5::kTargets, kStates, ur5::kHorizon);
  const Eigen::VectorXd c = Eigen::Map<const Eigen::VectorXd>(ur5::kAffine, kStates);
  lp::HorizonSample sm;
  sm.x = &x;
  sm.targets = &targets;
  sm.c = &c;
  SampleResult out;
  out.solution = hz.solve(sm, &out.u);
  return out;
}

}  // namespace

// Every solver ends the recorded LP optimal under the controller's pivot bound, and the in-house
// simplex (and CLP) return GLPK's objective and first torques.
TEST(HorizonLpFactoredSample, Ur5FirstLpIsOptimalForEverySolverAndMatchesGlpk) {
  const std::vector<std::string> solvers = lp::availableSolvers();
  ASSERT_NE(std::find(solvers.begin(), solvers.end(), "glpk"), solvers.end());
  const SampleResult glpk = solveSample("glpk");
  ASSERT_EQ(glpk.solution.status, lp::Status::kOptimal);
  ASSERT_GT(glpk.solution.objective, 0.0);  // the targets are off the prediction: J > 0
  for (const std::string& name : solvers) {
    const SampleResult r = solveSample(name);
    ASSERT_EQ(r.solution.status, lp::Status::kOptimal) << name << ": " << r.solution.iterations
                                                       << " pivots";
    EXPECT_NEAR(r.solution.objective, glpk.solution.objective, 1e-9 * glpk.solution.objective)
        << name;
    ASSERT_EQ(r.u.size(), kInputs);
    for (int l = 0; l < kInputs; ++l) {
      EXPECT_NEAR(r.u[l], glpk.u[l], 1e-6) << name << " torque " << l + 1 << " (N·m)";
      EXPECT_LE(std::abs(r.u[l]), ur5::kEffort[l]) << name;
    }
    EXPECT_LE(r.solution.inputBoundViolation, 1e-9) << name;
  }
}

// K's entries at rounding-noise level (|K_lm| <= kInputMapNoise · max|K|) are taken as exact
// zeros, at construction and in setInputMap; every other entry, the smallest genuine ones of
// 5e-6 kg·m² included, is kept bit for bit.
TEST(HorizonLpFactoredSample, InputMapNoiseEntriesAreZeroAndTheOthersKept) {
  const Eigen::MatrixXd K = recordedInputMap();
  const double noise = lp::kInputMapNoise * K.cwiseAbs().maxCoeff();
  int noiseEntries = 0;
  for (Eigen::Index k = 0; k < K.size(); ++k) noiseEntries += std::abs(K.data()[k]) <= noise;
  ASSERT_EQ(noiseEntries, 2);  // K(5,6) and K(6,5): 3e-20
  lp::HorizonLp hz(ur5Spec(), lp::makeSolver("simplex"));
  auto expectCleaned = [&](const Eigen::MatrixXd& given) {
    const Eigen::MatrixXd& held = hz.spec().inputMap;
    for (int l = 0; l < kInputs; ++l)
      for (int m = 0; m < kInputs; ++m) {
        if (std::abs(given(l, m)) <= noise) EXPECT_EQ(held(l, m), 0.0) << l << "," << m;
        else EXPECT_EQ(held(l, m), given(l, m)) << l << "," << m;
      }
  };
  expectCleaned(K);
  EXPECT_EQ(hz.spec().inputMap(4, 5), 0.0);
  Eigen::MatrixXd next = K;
  next(4, 5) = -2 * K(4, 5);      // other noise: the same LP
  next(0, 0) = 1.01 * K(0, 0);    // a real change
  hz.setInputMap(next);
  expectCleaned(next);
  EXPECT_EQ(hz.spec().inputMap(0, 0), next(0, 0));
}
