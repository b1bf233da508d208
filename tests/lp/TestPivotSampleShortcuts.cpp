// The pivoting warm solve's fixed-work shortcuts (issue 20: the dual simplex's fresh x_B from the
// primal mark, the nonzero list filtered instead of rebuilt, a failing twin exchange's test cut
// at the deciding violation) against the reference paths (lp::Simplex::setPivotSampleShortcuts
// (false)): warm-started HorizonLps replayed through both simplexes, the mass-offset closed loop
// (stage crossings with 1–5 pivots, bursts during the transient, every twin exchange failing)
// and the arm-like plant with a wall row (refactorisations and row batches between pivots).
// Also the residual test's four-column zero test, the btran's cached Uᵀ reach and a
// one-candidate exchange's Δy = g_k ρ_k for g_k = ±2^e with ρ_k then reused by the dual simplex
// (issue 20, helper pivot4). Every sample's objective, pivot count and column values are bitwise the same, each pivoting
// sample's optimum is a fresh GLPK solve's within 1e-9, and the shortcuts were taken.
#include <gtest/gtest.h>

#include <algorithm>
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

struct Counts {
  int pivoting = 0, markSolves = 0, testsCut = 0, referenceShortcuts = 0;
  long long reachHits = 0;  // cumulative (lp::Simplex::btranReachCacheHits), last sample's
  int unitRowSolves = 0, unitRowsReused = 0;
};

// One sample through both LPs: the same bits, and on a pivoting sample GLPK's optimum.
void compareSample(lp::HorizonLp& fast, lp::HorizonLp& reference, const lp::HorizonSample& sm,
                   const std::string& where, Eigen::VectorXd* u, Counts* counts) {
  Eigen::VectorXd uRef;
  const lp::HorizonSolution a = fast.solve(sm, u);
  const lp::HorizonSolution r = reference.solve(sm, &uRef);
  ASSERT_EQ(a.status, lp::Status::kOptimal) << where;
  ASSERT_EQ(r.status, lp::Status::kOptimal) << where;
  ASSERT_TRUE(sameBits(a.objective, r.objective)) << where << ": " << a.objective << " vs " << r.objective;
  ASSERT_EQ(a.iterations, r.iterations) << where;
  for (int j = 0; j < fast.numCols(); ++j)
    ASSERT_TRUE(sameBits(fast.solver().primalValue(j), reference.solver().primalValue(j)))
        << where << ", column " << j;
  const auto& f = dynamic_cast<const lp::Simplex&>(fast.solver()).stats();
  const auto& ref = dynamic_cast<const lp::Simplex&>(reference.solver()).stats();
  counts->markSolves += f.primalMarkSolves;
  counts->testsCut += f.twinTestsCut;
  counts->referenceShortcuts += ref.primalMarkSolves + ref.twinTestsCut;
  counts->unitRowSolves += f.twinUnitRowSolves;
  counts->unitRowsReused += f.unitRowsReused;
  counts->referenceShortcuts += ref.twinUnitRowSolves + ref.unitRowsReused;
  counts->reachHits = dynamic_cast<const lp::Simplex&>(fast.solver()).btranReachCacheHits();
  counts->referenceShortcuts +=
      static_cast<int>(dynamic_cast<const lp::Simplex&>(reference.solver()).btranReachCacheHits());
  if (a.iterations == 0) return;
  ++counts->pivoting;
  lp::HorizonLp fresh(fast.spec(), lp::makeSolver("glpk"));
  Eigen::VectorXd uFresh;
  const lp::HorizonSolution b = fresh.solve(sm, &uFresh);
  ASSERT_EQ(b.status, lp::Status::kOptimal) << where;
  ASSERT_NEAR(a.objective, b.objective, 1e-9 * std::max(1.0, std::abs(b.objective))) << where;
}

std::unique_ptr<lp::Simplex> referenceSimplex() {
  auto s = std::make_unique<lp::Simplex>();
  s->setPivotSampleShortcuts(false);
  return s;
}

// The mass-offset set-up (u_max = 10, |position| <= 6, weights [10, 1], a 1 m offset to
// correct while tracking 5 sin t) at horizon H and prediction step dtPred.
void massOffsetReplay(int H, double dtPred, int samples) {
  const lp::DiscreteModel m = horizon_test::chainModel(2, dtPred, lp::Discretization::kZeroOrderHold);
  const lp::DiscreteModel plant =
      horizon_test::chainModel(2, horizon_test::kDt, lp::Discretization::kZeroOrderHold);
  lp::HorizonLpSpec spec;
  spec.horizon = H;
  spec.phi = horizon_test::sparse(m.phi);
  spec.delta = horizon_test::sparse(m.delta);
  spec.weights = Eigen::Vector2d(10, 1);
  spec.uLower = Eigen::VectorXd::Constant(1, -10.0);
  spec.uUpper = Eigen::VectorXd::Constant(1, 10.0);
  spec.xUpper = Eigen::Vector2d(6.0, lp::kInf);
  spec.xLower = -spec.xUpper;
  lp::HorizonLp fast(spec, lp::makeSolver("simplex"));
  lp::HorizonLp reference(spec, referenceSimplex());
  fast.setWarmStart(true);
  reference.setWarmStart(true);
  Eigen::VectorXd x = horizon_test::sineStack(2, 0) + Eigen::Vector2d(1, 0), u;
  Eigen::MatrixXd targets(2, H);
  lp::HorizonSample sm;
  sm.x = &x;
  sm.targets = &targets;
  Counts counts;
  for (int k = 0; k < samples; ++k) {
    const double t = k * horizon_test::kDt;
    for (int j = 0; j < H; ++j) targets.col(j) = horizon_test::sineStack(2, t + (j + 1) * dtPred);
    compareSample(fast, reference, sm, "H = " + std::to_string(H) + " sample " + std::to_string(k),
                  &u, &counts);
    if (::testing::Test::HasFatalFailure()) return;
    x = plant.phi * x + plant.delta * u;
  }
  EXPECT_GT(counts.pivoting, samples / 50) << "samples with pivots";
  EXPECT_GT(counts.markSolves, 0) << "fresh x_B from the primal mark";
  EXPECT_GT(counts.testsCut, 0) << "failing exchanges' tests cut";
  EXPECT_GT(counts.reachHits, 0) << "btran reaches from the cache";
  EXPECT_GT(counts.unitRowSolves, 0) << "exchange tests on g_k rho_k";
  EXPECT_GT(counts.unitRowsReused, 0) << "rho_k reused by the dual simplex";
  EXPECT_EQ(counts.referenceShortcuts, 0) << "the reference took no shortcut";
}

}  // namespace

TEST(PivotSampleShortcuts, MassOffsetReproducesTheReferencePathsBitForBit) {
  massOffsetReplay(50, 5e-3, 1200);  // 131 pivoting samples, 11 marked solves, 37 tests cut
  massOffsetReplay(30, 1e-2, 1200);  // 123, 33, 82
}

// The arm-like plant with a wall row (tests/lp/HorizonPlants.h, as TestZeroPivotShortcuts): Δ
// and G change coefficients of basic columns every sample, so pivots meet refactorisations and
// row batches, where the primal mark must fall back.
TEST(PivotSampleShortcuts, ArmWithAWallReproducesTheReferencePathsBitForBit) {
  for (const bool factored : {false, true}) {
    const int H = 10, samples = 400;
    const double dtPred = 5e-3;
    Eigen::VectorXd x = ArmLike::reference(0), c, u;
    Eigen::MatrixXd phi, delta;
    ArmLike::model(x, dtPred, &phi, &delta, &c);
    Eigen::MatrixXd G;
    const lp::HorizonLpSpec spec =
        horizon_test::armLikeWallSpec(H, dtPred, x, phi, delta, factored, &G);
    lp::HorizonLp fast(spec, lp::makeSolver("simplex"));
    lp::HorizonLp reference(spec, referenceSimplex());
    fast.setWarmStart(true);
    reference.setWarmStart(true);
    Eigen::MatrixXd targets(4, H);
    Eigen::VectorXd h(1);
    Counts counts;
    for (int k = 0; k < samples; ++k) {
      const double t = k * horizon_test::kDt;
      Eigen::MatrixXd p1, d1;
      Eigen::VectorXd c1;
      const lp::HorizonSample sm = horizon_test::updateArmLikeWall(
          {&fast, &reference}, x, t, dtPred, factored, &delta, &c, &G, &targets, &h);
      compareSample(fast, reference, sm,
                    std::string(factored ? "factored" : "delta") + " sample " + std::to_string(k),
                    &u, &counts);
      if (::testing::Test::HasFatalFailure()) return;
      ArmLike::model(x, horizon_test::kDt, &p1, &d1, &c1);
      x = p1 * x + d1 * u + c1;
    }
    EXPECT_GT(counts.pivoting, 0);
    EXPECT_EQ(counts.referenceShortcuts, 0);
  }
}
