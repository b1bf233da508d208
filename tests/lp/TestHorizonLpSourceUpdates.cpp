// lp::HorizonLp's in-place coefficient updates (issue 20): a sample that changes one model source
// of a column range (Φ or G in the e columns, Δ or K in the u columns) sends only that source's
// entries (HorizonLp::Impl::refreshSource), two sources the range's regeneration. Property, over
// random sequences of changed subsets on the arm-like plant with a wall row, with Δ given and
// with factored inputs: after every solve the held model is, bit for bit, the model a fresh
// HorizonLp builds from the same data (spec() with its current values), and the warm in-house
// simplex's optimum is the fresh model's (GLPK) within 1e-9.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <cstring>
#include <memory>
#include <random>

#include <Eigen/Dense>

#include "lp/solver/Solver.h"
#include "lp/tracking/HorizonLp.h"
#include "tests/lp/HorizonPlants.h"

namespace {

using horizon_test::ArmLike;
using horizon_test::sparse;

bool sameValues(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

void runRandomSourceChanges(bool factored, unsigned seed) {
  const int H = 8, samples = 300;
  const double dtPred = 5e-3;
  Eigen::VectorXd x = ArmLike::reference(0), c, u;
  Eigen::MatrixXd phi, delta;
  ArmLike::model(x, dtPred, &phi, &delta, &c);
  phi(0, 1) = 1e-4;  // a stored Φ entry that the samples change (the arm's Φ is fixed)
  Eigen::MatrixXd G;
  const lp::HorizonLpSpec spec =
      horizon_test::armLikeWallSpec(H, dtPred, x, phi, delta, factored, &G);
  lp::HorizonLp warm(spec, lp::makeSolver("simplex"));
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> subset(0, 3);  // bit 0: Φ, bit 1: the inputs' source
  std::bernoulli_distribution changeG(0.5);
  Eigen::MatrixXd targets(4, H);
  Eigen::VectorXd h(1);
  int counts[2][2][2] = {};
  int wallActive = 0;
  for (int k = 0; k < samples; ++k) {
    const double t = k * horizon_test::kDt;
    Eigen::MatrixXd p1, d1;
    Eigen::VectorXd c1;
    ArmLike::model(x, dtPred, &p1, &delta, &c);
    const int which = subset(rng);
    const bool g = changeG(rng);
    ++counts[which & 1][(which >> 1) & 1][g];
    if (which & 1) {
      phi(0, 1) = 1e-4 * (1.0 + 0.5 * std::sin(0.37 * k));
      warm.setPhi(phi);
    }
    if (which & 2) {
      if (factored) warm.setInputMap(ArmLike::massMatrix(x[1]));
      else warm.setDelta(delta);
    }
    if (g) {
      G.leftCols(2) = ArmLike::endEffectorYGradient(x);
      warm.setConstraintMatrix(G);
    }
    const lp::HorizonSample sm = horizon_test::armLikeWallSample(x, G, t, dtPred, c, &targets, &h);
    const lp::HorizonSolution a = warm.solve(sm, &u);
    ASSERT_EQ(a.status, lp::Status::kOptimal) << "sample " << k;
    // The same data built afresh: every coefficient bitwise the held model's.
    lp::HorizonLp fresh(warm.spec(), lp::makeSolver("glpk"));
    Eigen::VectorXd uFresh;
    const lp::HorizonSolution b = fresh.solve(sm, &uFresh);
    ASSERT_EQ(b.status, lp::Status::kOptimal) << "sample " << k;
    ASSERT_TRUE(sameValues(warm.model().A.value, fresh.model().A.value))
        << (factored ? "factored" : "delta") << " sample " << k << " (Φ " << (which & 1)
        << ", inputs " << ((which >> 1) & 1) << ", G " << g << ")";
    ASSERT_NEAR(a.objective, b.objective, 1e-9 * std::max(1.0, std::abs(b.objective))) << "sample " << k;
    Eigen::MatrixXd states, inputs;
    warm.plan(&states, &inputs);
    if ((G * states).maxCoeff() > h[0] - 1e-9) ++wallActive;
    ArmLike::model(x, horizon_test::kDt, &p1, &d1, &c1);
    x = p1 * x + d1 * u + c1;
  }
  EXPECT_GT(wallActive, samples / 4) << "the wall binds on a good part of the run";
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int g = 0; g < 2; ++g) EXPECT_GT(counts[a][b][g], 0) << "every subset occurs";
}

TEST(HorizonLpSourceUpdates, HeldModelIsTheFreshModelWithDeltaGiven) { runRandomSourceChanges(false, 7); }
TEST(HorizonLpSourceUpdates, HeldModelIsTheFreshModelWithFactoredInputs) { runRandomSourceChanges(true, 11); }

}  // namespace

namespace {

// The sample checks (HorizonLp::solve's requireFinite, one pass of Σ v·0 since issue 20): a NaN,
// +∞ or −∞ anywhere in x, the targets, c, h or K throws std::invalid_argument naming the field
// and the entry; the largest and smallest finite values pass.
TEST(HorizonLpSourceUpdates, NonFiniteSampleDataIsRejectedNamingTheEntry) {
  const int H = 5;
  Eigen::VectorXd x = ArmLike::reference(0), c, u;
  Eigen::MatrixXd phi, delta;
  ArmLike::model(x, 5e-3, &phi, &delta, &c);
  Eigen::MatrixXd G;
  const lp::HorizonLpSpec spec =
      horizon_test::armLikeWallSpec(H, 5e-3, x, phi, delta, /*factored=*/true, &G);
  lp::HorizonLp lp(spec, lp::makeSolver("simplex"));
  Eigen::MatrixXd targets(4, H);
  for (int j = 0; j < H; ++j) targets.col(j) = ArmLike::reference((j + 1) * 5e-3);
  Eigen::VectorXd h = Eigen::VectorXd::Constant(1, 10.0);
  auto solveWith = [&](const Eigen::VectorXd& xs, const Eigen::MatrixXd& ts, const Eigen::VectorXd& cs,
                       const Eigen::VectorXd& hs) {
    lp::HorizonSample sm;
    sm.x = &xs;
    sm.targets = &ts;
    sm.c = &cs;
    sm.h = &hs;
    return lp.solve(sm, &u);
  };
  auto message = [&](auto&& call) -> std::string {
    try {
      call();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  ASSERT_EQ(solveWith(x, targets, c, h).status, lp::Status::kOptimal);
  const double bad[] = {std::nan(""), std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
  for (double v : bad) {
    for (int i = 0; i < 4; ++i) {
      Eigen::VectorXd xb = x;
      xb[i] = v;
      EXPECT_NE(message([&] { solveWith(xb, targets, c, h); }).find("x entry (" + std::to_string(i)), std::string::npos);
      Eigen::VectorXd cb = c;
      cb[i] = v;
      EXPECT_NE(message([&] { solveWith(x, targets, cb, h); }).find("c (affine term) entry (" + std::to_string(i)),
                std::string::npos);
    }
    for (int j = 0; j < H; ++j) {
      Eigen::MatrixXd tb = targets;
      tb(j % 4, j) = v;
      EXPECT_NE(message([&] { solveWith(x, tb, c, h); })
                    .find("targets entry (" + std::to_string(j % 4) + ", " + std::to_string(j) + ")"),
                std::string::npos);
    }
    Eigen::VectorXd hb = h;
    hb[0] = v;
    EXPECT_NE(message([&] { solveWith(x, targets, c, hb); }).find("h entry (0"), std::string::npos);
    Eigen::MatrixXd K = ArmLike::massMatrix(x[1]);
    K(1, 0) = v;
    EXPECT_NE(message([&] { lp.setInputMap(K); }).find("inputMap (K) entry (1, 0)"), std::string::npos);
  }
  // Extreme finite values pass the finite check (v·0 = 0 for every finite v; the solver may
  // then reject the bounds they make, in its own words).
  Eigen::MatrixXd extreme = targets;
  extreme(0, 0) = std::numeric_limits<double>::max();
  extreme(1, 0) = -std::numeric_limits<double>::max();
  extreme(2, 0) = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(message([&] { solveWith(x, extreme, c, h); }).find("expected a finite value"), std::string::npos);
  Eigen::MatrixXd tiny = targets;
  tiny(2, 1) = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(message([&] { solveWith(x, tiny, c, h); }), "");
}

}  // namespace
