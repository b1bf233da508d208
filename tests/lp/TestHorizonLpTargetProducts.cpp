// lp::HorizonLp::setTargetPeriod (issue 20): the products Φ t(j) kept by absolute stage and
// taken again when a later sample's target column is bitwise the one they were formed from,
// against the path it replaces (period 0: every product formed at every sample).
// Property: two LPs on the same data, one with period p, one with none, hold bitwise the same
// row and column bounds and return bitwise the same u and objective after every sample, while
// the kept one forms only a fraction of the products. The data make a wrong reuse visible:
// targets that recur one column down every p samples (the receding horizon at Δt_pred = p·dt),
// columns that do not (a perturbed time), Φ changed while the targets recur (a product formed
// under the old Φ must not be taken), ±0.0 targets, a reference at rest, and a caller whose
// period is not the targets' (nothing recurs where it looks: every product formed again).
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include "lp/solver/Solver.h"
#include "lp/tracking/HorizonLp.h"
#include "tests/lp/HorizonPlants.h"

namespace {

using horizon_test::ArmLike;
using horizon_test::kDt;

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expectSameBits(const std::vector<double>& a, const std::vector<double>& b, const char* what,
                    int k) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    ASSERT_TRUE(sameBits(a[i], b[i])) << what << " " << i << " at sample " << k << ": " << a[i]
                                      << " vs " << b[i];
}

// The target of absolute stage a (time a·dt) and state i: the arm-like reference, a few ±0.0.
double targetAt(long long a, int i, bool atRest) {
  if (atRest) return ArmLike::reference(0.3)[i];
  if ((a + i) % 13 == 0) return (a % 2) ? -0.0 : 0.0;
  return ArmLike::reference(static_cast<double>(a) * kDt)[i];
}

struct Counts {
  long long formed = 0, reused = 0;
};

// samples closed-loop-like samples of the arm-like wall LP (H steps) on two LPs: `kept` with
// setTargetPeriod(keptPeriod), `plain` without; the targets recur every dataPeriod samples.
void runPair(int H, int dataPeriod, int keptPeriod, int samples, bool atRest, bool factored,
             Counts* counts) {
  const double dtPred = dataPeriod * kDt;
  Eigen::VectorXd x = ArmLike::reference(0.0), c;
  Eigen::MatrixXd phi, delta, G;
  ArmLike::model(x, dtPred, &phi, &delta, &c);
  phi(0, 1) = 1e-4;  // stored entries in every column, some changed below
  phi(2, 3) = 1e-4;
  const lp::HorizonLpSpec spec = horizon_test::armLikeWallSpec(H, dtPred, x, phi, delta, factored, &G);
  lp::HorizonLp kept(spec, lp::makeSolver("simplex"));
  lp::HorizonLp plain(spec, lp::makeSolver("simplex"));
  kept.setTargetPeriod(keptPeriod);
  EXPECT_EQ(kept.targetPeriod(), keptPeriod);
  EXPECT_EQ(plain.targetPeriod(), 0);
  Eigen::MatrixXd targets(4, H);
  Eigen::VectorXd h(1), uKept, uPlain;
  for (int k = 0; k < samples; ++k) {
    // The state near the reference (the wall row and Δ / K move with it).
    const Eigen::VectorXd ref = ArmLike::reference(k * kDt);
    for (int i = 0; i < 4; ++i) x[i] = ref[i] + 1e-3 * std::sin(0.37 * k + i);
    horizon_test::updateArmLikeWall({&kept, &plain}, x, k * kDt, dtPred, factored, &delta, &c, &G,
                                    &targets, &h);
    // Column j of sample k is absolute stage k + (j + 1)·dataPeriod (so column j − 1 of sample
    // k + dataPeriod is the same stage): bitwise recurring targets.
    for (int j = 0; j < H; ++j)
      for (int i = 0; i < 4; ++i) targets(i, j) = targetAt(k + (j + 1LL) * dataPeriod, i, atRest);
    // Now and then a column that does not recur (one ulp off), once in a while two.
    if (k % 7 == 3) targets(1, (k / 7) % H) = std::nextafter(targets(1, (k / 7) % H), 1e9);
    if (k % 19 == 5) targets(3, H / 2) += 1e-9;
    // Φ changed while the targets recur: a product formed under the old Φ is stale.
    if (k % 37 == 6) {
      Eigen::MatrixXd phiNow = Eigen::MatrixXd(kept.spec().phi);
      phiNow(0, 1) = 1e-4 * (1.0 + 0.01 * (k % 5));
      phiNow(2, 2) = 1.0 - 1e-6 * (k % 3);
      kept.setPhi(phiNow);
      plain.setPhi(phiNow);
    }
    lp::HorizonSample sample;
    sample.x = &x;
    sample.targets = &targets;
    sample.c = &c;
    sample.h = &h;
    const lp::HorizonSolution a = kept.solve(sample, &uKept);
    const lp::HorizonSolution b = plain.solve(sample, &uPlain);
    EXPECT_EQ(a.status, b.status) << "sample " << k;
    EXPECT_EQ(a.iterations, b.iterations) << "sample " << k;
    ASSERT_TRUE(sameBits(a.objective, b.objective)) << "sample " << k;
    for (int l = 0; l < 2; ++l) ASSERT_TRUE(sameBits(uKept[l], uPlain[l])) << "sample " << k;
    expectSameBits(kept.model().rowLower, plain.model().rowLower, "row lower", k);
    expectSameBits(kept.model().rowUpper, plain.model().rowUpper, "row upper", k);
    expectSameBits(kept.model().colLower, plain.model().colLower, "column lower", k);
    expectSameBits(kept.model().colUpper, plain.model().colUpper, "column upper", k);
    if (::testing::Test::HasFatalFailure()) return;
  }
  EXPECT_EQ(plain.targetProductsFormed() + plain.targetProductsReused(), 0);  // not counted
  EXPECT_EQ(kept.targetProductsFormed() + kept.targetProductsReused(),
            static_cast<long long>(samples) * (H - 1));
  *counts = Counts{kept.targetProductsFormed(), kept.targetProductsReused()};
}

TEST(HorizonLpTargetProducts, KeptProductsGiveTheRowsOfFormedOnesAtPeriodOne) {
  Counts c;
  runPair(/*H=*/8, /*dataPeriod=*/1, /*keptPeriod=*/1, 200, false, false, &c);
  // Formed: the stage entering the horizon (one a sample), the perturbed columns and their
  // successors, every column after a change of Φ; the rest recur.
  EXPECT_GT(c.reused, 3 * c.formed) << c.formed;
  EXPECT_GT(c.formed, 200);
}

TEST(HorizonLpTargetProducts, KeptProductsGiveTheRowsOfFormedOnesAtPeriodFive) {
  Counts c;
  runPair(/*H=*/12, /*dataPeriod=*/5, /*keptPeriod=*/5, 250, false, true, &c);
  EXPECT_GT(c.reused, 2 * c.formed) << c.formed;  // a change of Φ: p samples refill the entries
  EXPECT_GT(c.formed, 250);
}

TEST(HorizonLpTargetProducts, AReferenceAtRestIsTakenFromTheKeptProducts) {
  Counts c;
  runPair(/*H=*/6, /*dataPeriod=*/3, /*keptPeriod=*/3, 120, true, false, &c);
  EXPECT_GT(c.reused, 2 * c.formed) << c.formed;
}

TEST(HorizonLpTargetProducts, APeriodThatIsNotTheTargetsFormsThemAgain) {
  // Kept every 3 samples, the targets recur every 2: the entries looked at hold other stages.
  Counts c;
  runPair(/*H=*/7, /*dataPeriod=*/2, /*keptPeriod=*/3, 90, false, false, &c);
  EXPECT_GT(c.formed, 0);
}

TEST(HorizonLpTargetProducts, PeriodOutsideItsRangeThrows) {
  Eigen::VectorXd x = ArmLike::reference(0.0), c;
  Eigen::MatrixXd phi, delta, G;
  ArmLike::model(x, kDt, &phi, &delta, &c);
  lp::HorizonLp lpH(horizon_test::armLikeWallSpec(4, kDt, x, phi, delta, false, &G),
                    lp::makeSolver("simplex"));
  EXPECT_THROW(lpH.setTargetPeriod(-1), std::invalid_argument);
  EXPECT_THROW(lpH.setTargetPeriod(lp::kMaxTargetPeriod + 1), std::invalid_argument);
  lpH.setTargetPeriod(lp::kMaxTargetPeriod);
  EXPECT_EQ(lpH.targetPeriod(), lp::kMaxTargetPeriod);
}

}  // namespace
