// The zero-pivot solve's shortcuts (issue 20: the dense ftran's row batches by blocks, computePrimal's
// final pass two basics a round in SSE2 lanes) against the reference paths
// (lp::Simplex::setZeroPivotShortcuts(false)): a warm-started HorizonLp on the arm-like plant with
// a wall row, with Δ given and with factored inputs (the input map and the wall row change
// coefficients of basic columns; where the row's logical is basic, row batches), replayed through
// both simplexes. Every sample's objective, pivot count and column values are bitwise the same,
// and the optimum is a fresh GLPK solve's within 1e-9.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <string>

#include <Eigen/Dense>

#include "lp/simplex/Simplex.h"
#include "lp/solver/Solver.h"
#include "lp/tracking/HorizonLp.h"
#include "tests/lp/HorizonPlants.h"

namespace {

using horizon_test::ArmLike;

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void replayAgainstTheReferencePaths(bool factored) {
  const int H = 10, samples = 400;
  const double dtPred = 5e-3;
  Eigen::VectorXd x = ArmLike::reference(0), c, u, uRef;
  Eigen::MatrixXd phi, delta;
  ArmLike::model(x, dtPred, &phi, &delta, &c);
  Eigen::MatrixXd G;
  const lp::HorizonLpSpec spec = horizon_test::armLikeWallSpec(H, dtPred, x, phi, delta, factored, &G);
  auto referenceSolver = std::make_unique<lp::Simplex>();
  referenceSolver->setZeroPivotShortcuts(false);
  lp::HorizonLp fast(spec, lp::makeSolver("simplex"));
  lp::HorizonLp reference(spec, std::move(referenceSolver));
  fast.setWarmStart(true);
  reference.setWarmStart(true);
  Eigen::MatrixXd targets(4, H);
  Eigen::VectorXd h(1);
  int zeroPivot = 0, wallActive = 0;
  for (int k = 0; k < samples; ++k) {
    const std::string where = std::string(factored ? "factored" : "delta") + " sample " + std::to_string(k);
    const double t = k * horizon_test::kDt;
    Eigen::MatrixXd p1, d1;
    Eigen::VectorXd c1;
    const lp::HorizonSample sm = horizon_test::updateArmLikeWall(
        {&fast, &reference}, x, t, dtPred, factored, &delta, &c, &G, &targets, &h);
    const lp::HorizonSolution a = fast.solve(sm, &u);
    const lp::HorizonSolution r = reference.solve(sm, &uRef);
    ASSERT_EQ(a.status, lp::Status::kOptimal) << where;
    ASSERT_EQ(r.status, lp::Status::kOptimal) << where;
    ASSERT_TRUE(sameBits(a.objective, r.objective)) << where << ": " << a.objective << " vs " << r.objective;
    ASSERT_EQ(a.iterations, r.iterations) << where;
    for (int j = 0; j < fast.numCols(); ++j)
      ASSERT_TRUE(sameBits(fast.solver().primalValue(j), reference.solver().primalValue(j)))
          << where << ", column " << j;
    const auto& simplex = dynamic_cast<const lp::Simplex&>(fast.solver());
    zeroPivot += simplex.stats().zeroPivotPath;
    // The optimum itself: a fresh GLPK solve of the same data.
    lp::HorizonLp fresh(fast.spec(), lp::makeSolver("glpk"));
    Eigen::VectorXd uFresh;
    const lp::HorizonSolution b = fresh.solve(sm, &uFresh);
    ASSERT_EQ(b.status, lp::Status::kOptimal) << where;
    ASSERT_NEAR(a.objective, b.objective, 1e-9 * std::max(1.0, std::abs(b.objective))) << where;
    Eigen::MatrixXd states, inputs;
    fast.plan(&states, &inputs);
    if ((G * states).maxCoeff() > h[0] - 1e-9) ++wallActive;
    ArmLike::model(x, horizon_test::kDt, &p1, &d1, &c1);
    x = p1 * x + d1 * u + c1;
  }
  // With Δ given its changes hit basic u columns in the dynamics rows (non-basic logicals): the
  // factor is refactorised at nearly every sample, so x_B's solve runs after a refactorisation
  // there; the factored input map's changes go into row batches, and a fifth of the samples
  // then take the zero-pivot path.
  if (factored) {
    EXPECT_GT(zeroPivot, samples / 5) << "the zero-pivot path with row batches";
  }
  EXPECT_GT(wallActive, samples / 4) << "the wall binds on a good part of the run";
}

}  // namespace

TEST(ZeroPivotShortcuts, ArmWithAWallAndDeltaGivenReproducesTheReferencePathsBitForBit) {
  replayAgainstTheReferencePaths(false);
}

TEST(ZeroPivotShortcuts, ArmWithAWallAndFactoredInputsReproducesTheReferencePathsBitForBit) {
  replayAgainstTheReferencePaths(true);
}
