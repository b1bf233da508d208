// SolverOptions::prepareWarmStart: after an optimum reached from the slack basis, the in-house
// simplex pivots basic fixed variables (equality-row logicals) out of the basis, so that the first
// warm solve after a cold start is as cheap as the later ones. The tracking LP is the case that
// needs it: an error that is exactly zero at the cold solve leaves its row's logical basic, and
// when the error moves in the next sample every such row costs one dual pivot.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include "lp/model/KktCheck.h"
#include "lp/simplex/Simplex.h"
#include "lp/tracking/TrackingLp.h"

namespace {

using lp::kInf;
using lp::Model;
using lp::Result;
using lp::Simplex;
using lp::Status;
using lp::VarStatus;

// Rows e⁺_i − e⁻_i = b_i (n equalities), cost Σ (e⁺ + e⁻). Half the rows have b_i = 0 at first.
Model errorRows(const std::vector<double>& b) {
  Model m;
  const int n = static_cast<int>(b.size());
  for (int i = 0; i < n; ++i) m.addRow(b[i], b[i]);
  for (int i = 0; i < n; ++i) m.addColumn(1.0, 0.0, kInf, {i}, {1.0});
  for (int i = 0; i < n; ++i) m.addColumn(1.0, 0.0, kInf, {i}, {-1.0});
  return m;
}

int basicLogicals(const Result& r) {
  int count = 0;
  for (VarStatus s : r.basis.rowStatus) count += s == VarStatus::kBasic;
  return count;
}

struct WarmAfterCold {
  int basicLogicalsAfterCold = 0;
  int drivenOut = 0;
  int firstWarmIterations = 0;
};

WarmAfterCold runWarmAfterCold(bool prepare) {
  const int n = 100;
  std::vector<double> b(n);
  for (int i = 0; i < n; ++i) b[i] = (i % 2) ? 0.0 : 1.0 + 0.01 * i;
  Model m = errorRows(b);
  Simplex s;
  lp::SolverOptions o;
  o.prepareWarmStart = prepare;
  s.setOptions(o);
  s.load(m);
  WarmAfterCold out;
  const Result cold = s.solve();
  EXPECT_EQ(cold.status, Status::kOptimal);
  EXPECT_LE(lp::checkKkt(m, cold).maxViolation(), 1e-9);
  out.basicLogicalsAfterCold = basicLogicals(cold);
  out.drivenOut = s.stats().fixedBasicsDrivenOut;
  // Every error moves, those that were zero included.
  for (int i = 0; i < n; ++i) {
    b[i] = (i % 2) ? -0.5 : -(1.0 + 0.01 * i);
    m.rowLower[i] = m.rowUpper[i] = b[i];
    s.setRowBounds(i, b[i], b[i]);
  }
  const Result warm = s.solve();
  EXPECT_EQ(warm.status, Status::kOptimal) << warm.message;
  EXPECT_LE(lp::checkKkt(m, warm).maxViolation(), 1e-9);
  out.firstWarmIterations = warm.iterations;
  return out;
}

TEST(WarmStartPreparation, ColdOptimumHandsOverABasisWithoutFixedLogicals) {
  const WarmAfterCold prepared = runWarmAfterCold(true);
  EXPECT_EQ(prepared.basicLogicalsAfterCold, 0);
  EXPECT_EQ(prepared.drivenOut, 50) << "one clean-up pivot per zero-error row";
  // The sign changes are then split-twin exchanges, not pivots.
  EXPECT_LE(prepared.firstWarmIterations, 1);
}

TEST(WarmStartPreparation, WithoutItTheFirstWarmSolvePaysOnePivotPerZeroErrorRow) {
  const WarmAfterCold plain = runWarmAfterCold(false);
  EXPECT_EQ(plain.drivenOut, 0);
  EXPECT_EQ(plain.basicLogicalsAfterCold, 50);
  EXPECT_GE(plain.firstWarmIterations, 50);
}

// TrackingLp turns the clean-up off in cold mode (every sample reloads and solves from the slack
// basis, so no warm solve would profit) and leaves it on in warm mode.
TEST(WarmStartPreparation, TrackingLpUsesItOnlyWhenWarmStarting) {
  const int n = 40;
  lp::TrackingLpSpec spec;
  spec.formulation = lp::TrackingFormulation::kCompact;
  spec.delta.resize(n, 1);
  spec.delta.insert(n - 1, 0) = 1e-3;
  spec.delta.makeCompressed();
  spec.weights = Eigen::VectorXd::Ones(n);
  spec.uLower = Eigen::VectorXd::Constant(1, -10.0);
  spec.uUpper = Eigen::VectorXd::Constant(1, 10.0);
  spec.xLower = Eigen::VectorXd::Constant(n, -1e6);
  spec.xUpper = Eigen::VectorXd::Constant(n, 1e6);
  Eigen::VectorXd p = Eigen::VectorXd::Zero(n), target = Eigen::VectorXd::Zero(n), u(1);
  for (int i = 0; i < n; i += 2) p[i] = 1.0;  // errors: 1 on even states, 0 on odd ones
  for (bool warm : {true, false}) {
    lp::TrackingLp t(spec, std::make_unique<Simplex>());
    t.setWarmStart(warm);
    const lp::TrackingSolution s = t.solve(p, target, &u);
    ASSERT_EQ(s.status, Status::kOptimal);
    const int drivenOut = dynamic_cast<Simplex&>(t.solver()).stats().fixedBasicsDrivenOut;
    if (warm) EXPECT_GT(drivenOut, 0);
    else EXPECT_EQ(drivenOut, 0);
  }
}

}  // namespace
