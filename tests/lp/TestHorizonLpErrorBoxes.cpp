// lp::HorizonLp's hard state bounds as the error split's column bounds (issue 20): writeSample
// forms two steps of a state at once in SSE2 lanes (errorBoxPair, markColPair), in place of the
// scalar setCol per column it replaced (still used for an odd H's last step).
// Property: after every solve each bounded state's e⁺(j) column holds, bit for bit,
// [max(0, θ − t), max(0, λ − t)] and e⁻(j) [max(0, t − λ), max(0, t − θ)] (std::max(0.0, ·), the
// scalar path's values), and the solver has been sent exactly the model's bounds (a column whose
// new pair compares equal to the held one keeps it and is not sent; a changed one is sent).
// Data: two-sided, one-sided and wide boxes; targets on a bound, beyond it, ±0.0, and repeated
// from the last sample in one lane of a pair but not the other; an odd and an even H.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "lp/simplex/Simplex.h"
#include "lp/tracking/HorizonLayout.h"
#include "lp/tracking/HorizonLp.h"
#include "tests/lp/HorizonPlants.h"

namespace {

using horizon_test::ArmLike;
using horizon_test::kDt;

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Forwards to lp::Simplex and keeps the column bounds it was sent (load and the setters).
class ShadowSolver final : public lp::Solver {
 public:
  ShadowSolver() : inner_(std::make_unique<lp::Simplex>()) {}
  std::string name() const override { return "shadow-" + inner_->name(); }
  void load(const lp::Model& model) override {
    lower = model.colLower;
    upper = model.colUpper;
    inner_->load(model);
  }
  void setOptions(const lp::SolverOptions& o) override { inner_->setOptions(o); }
  void setRowBounds(int row, double lo, double up) override { inner_->setRowBounds(row, lo, up); }
  void setColBounds(int col, double lo, double up) override {
    lower[static_cast<std::size_t>(col)] = lo;
    upper[static_cast<std::size_t>(col)] = up;
    inner_->setColBounds(col, lo, up);
  }
  void setRowBoundsRange(int first, int count, const double* lo, const double* up) override {
    inner_->setRowBoundsRange(first, count, lo, up);
  }
  void setColBoundsRange(int first, int count, const double* lo, const double* up) override {
    std::copy(lo, lo + count, lower.begin() + first);
    std::copy(up, up + count, upper.begin() + first);
    inner_->setColBoundsRange(first, count, lo, up);
  }
  void setCost(int col, double c) override { inner_->setCost(col, c); }
  void setCoefficient(int row, int col, double v) override { inner_->setCoefficient(row, col, v); }
  void setBasis(const lp::Basis& b) override { inner_->setBasis(b); }
  lp::Result solve() override { return inner_->solve(); }
  lp::Status solveInPlace(double* objective, int* iterations) override {
    return inner_->solveInPlace(objective, iterations);
  }
  double primalValue(int col) const override { return inner_->primalValue(col); }

  std::vector<double> lower, upper;

 private:
  std::unique_ptr<lp::Solver> inner_;
};

void runErrorBoxes(int H, unsigned seed) {
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::VectorXd x = ArmLike::reference(0.0), c;
  Eigen::MatrixXd phi, delta, G;
  ArmLike::model(x, 5 * kDt, &phi, &delta, &c);
  lp::HorizonLpSpec spec = horizon_test::armLikeWallSpec(H, 5 * kDt, x, phi, delta, true, &G);
  spec.xLower = Eigen::Vector4d(-1.0, -inf, 0.2, -1e3);
  spec.xUpper = Eigen::Vector4d(1.0, 0.5, inf, 1e3);
  auto shadowOwned = std::make_unique<ShadowSolver>();
  ShadowSolver& shadow = *shadowOwned;
  lp::HorizonLp lpH(spec, std::move(shadowOwned));
  lp::detail::HorizonLayout L;
  L.setUp(4, 2, H, 1, {0, 1, 2, 3}, /*split=*/false, /*rate=*/false, /*soft=*/false, /*factored=*/true);
  ASSERT_EQ(L.numCols, lpH.numCols());
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.5, 1.5);
  Eigen::MatrixXd targets(4, H), last = Eigen::MatrixXd::Zero(4, H);
  Eigen::VectorXd h(1), u;
  int keptLanes = 0, changedLanes = 0;
  for (int k = 0; k < 120; ++k) {
    horizon_test::updateArmLikeWall({&lpH}, x, k * kDt, 5 * kDt, true, &delta, &c, &G, &targets, &h);
    // updateArmLikeWall sets the targets to the reference: this test's targets instead.
    for (int j = 0; j < H; ++j)
      for (int i = 0; i < 4; ++i) {
        double t = unit(rng);
        const int pick = static_cast<int>((k * 7 + j * 3 + i) % 9);
        if (pick == 0) t = spec.xLower[i];
        if (pick == 1) t = spec.xUpper[i];
        if (pick == 2) t = (k % 2) ? -0.0 : 0.0;
        if (pick == 3 || pick == 4) t = last(i, j);
        if (!std::isfinite(t)) t = unit(rng);
        targets(i, j) = t;
      }
    lp::HorizonSample sample;
    sample.x = &x;
    sample.targets = &targets;
    sample.c = &c;
    sample.h = &h;
    lpH.solve(sample, &u);
    const lp::Model& model = lpH.model();
    for (int i = 0; i < 4; ++i) {
      const double th = spec.xLower[i], la = spec.xUpper[i];
      for (int j = 0; j < H; ++j) {
        const double t = targets(i, j);
        const int plus = L.ePlusCol(j, i), minus = L.eMinusCol(j, i);
        const double want[4] = {std::max(0.0, th - t), std::max(0.0, la - t), std::max(0.0, t - la),
                                std::max(0.0, t - th)};
        const double got[4] = {model.colLower[plus], model.colUpper[plus], model.colLower[minus],
                               model.colUpper[minus]};
        for (int q = 0; q < 4; ++q)
          ASSERT_TRUE(sameBits(got[q], want[q]))
              << "sample " << k << " state " << i << " step " << j << " bound " << q << ": "
              << got[q] << " vs " << want[q];
        const bool kept = sameBits(t, last(i, j));
        keptLanes += kept;
        changedLanes += !kept;
      }
    }
    for (int col = 0; col < L.numCols; ++col) {
      ASSERT_TRUE(sameBits(shadow.lower[static_cast<std::size_t>(col)], model.colLower[col]))
          << "sample " << k << " column " << col << " lower not sent";
      ASSERT_TRUE(sameBits(shadow.upper[static_cast<std::size_t>(col)], model.colUpper[col]))
          << "sample " << k << " column " << col << " upper not sent";
    }
    last = targets;
  }
  EXPECT_GT(keptLanes, 100);  // both kinds of lane occur
  EXPECT_GT(changedLanes, 100);
}

TEST(HorizonLpErrorBoxes, PairedStepsGiveTheScalarBoundsAtAnOddHorizon) { runErrorBoxes(7, 31); }
TEST(HorizonLpErrorBoxes, PairedStepsGiveTheScalarBoundsAtAnEvenHorizon) { runErrorBoxes(8, 32); }

}  // namespace
