// IntegratorChain: exact zero-order-hold solution for orders 1, 2, 7, 50 and 1000, exact sample
// times, the shift model, order and input validation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "dynamics/IntegratorChain.h"
#include "DynamicsTestSupport.h"

namespace {

using dynamics::IntegratorChain;
using dynamics::IntegratorSettings;
using dynamics::LinearModel;

using dyntest::maxRelErr;
using dyntest::thrownMessage;
const auto& exactZeroOrderHold = dyntest::exactChainHold;

Eigen::VectorXd scalar(double u) { return Eigen::VectorXd::Constant(1, u); }

class ChainZeroOrderHold : public ::testing::TestWithParam<int> {};

TEST_P(ChainZeroOrderHold, ConstantInputMatchesExactSolutionOverOneSecond) {
  const int n = GetParam();
  std::mt19937 rng(1234 + n);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::VectorXd x0(n);
  for (int i = 0; i < n; ++i) x0[i] = uniform(rng);
  const double u = 0.75;

  IntegratorChain chain(n);
  chain.reset(x0, 0.0);
  for (int k = 0; k < 1000; ++k) {
    chain.step(scalar(u));
    if ((k + 1) % 250 == 0) {
      const double t = (k + 1) * 1e-3;
      ASSERT_LE(maxRelErr(chain.state(), exactZeroOrderHold(x0, u, t)), 1e-8)
          << "order " << n << " at t = " << t;
    }
  }
  EXPECT_EQ(chain.time(), 1000 * 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Orders, ChainZeroOrderHold, ::testing::Values(1, 2, 7, 50));

TEST(IntegratorChain, Order1000StaysAccurateOnTheReportsReference) {
  // The chain's reference states are derivatives of 5 sin t: start on them and hold u = x^(n)
  // of that reference at t = 0 (constant), then compare with the exact polynomial solution.
  const int n = 1000;
  Eigen::VectorXd x0(n);
  for (int i = 0; i < n; ++i) {
    const int r = i % 4;
    x0[i] = r == 0 ? 0.0 : r == 1 ? 5.0 : r == 2 ? 0.0 : -5.0;
  }
  const double u = (n % 4 == 0) ? 0.0 : (n % 4 == 1) ? 5.0 : (n % 4 == 2) ? 0.0 : -5.0;
  IntegratorChain chain(n);
  chain.reset(x0, 0.0);
  for (int k = 0; k < 1000; ++k) chain.step(scalar(u + 1.0));
  EXPECT_LE(maxRelErr(chain.state(), exactZeroOrderHold(x0, u + 1.0, 1.0)), 1e-8);
  EXPECT_EQ(chain.time(), 1000 * 1e-3);
}

TEST(IntegratorChain, HoldsEachInputForExactlyOneSample) {
  // Order 3 with a new input every sample, against the exact discrete-time recursion.
  const double dt = 1e-3;
  IntegratorChain chain(3, IntegratorSettings{dt, 1e-10});
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> input(-2.0, 2.0);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(3);
  for (int k = 0; k < 300; ++k) {
    const double u = input(rng);
    chain.step(scalar(u));
    x = exactZeroOrderHold(x, u, dt);
    ASSERT_LE(maxRelErr(chain.state(), x), 1e-10) << "sample " << k;
  }
}

TEST(IntegratorChain, TimeIsExactlyKTimesDt) {
  const double dt = 1e-3;
  IntegratorChain chain(5, IntegratorSettings{dt, 1e-10});
  for (int k = 0; k < 1000; ++k) chain.step(scalar(0.1));
  EXPECT_EQ(chain.time(), 0.0 + 1000 * dt);
  EXPECT_EQ(chain.sampleIndex(), 1000);
  EXPECT_GE(chain.integratorStats().stepsTaken, 1000);

  const double dt2 = 0.01, t0 = -3.0;
  IntegratorChain coarse(2, IntegratorSettings{dt2, 1e-10});
  coarse.reset(Eigen::VectorXd::Zero(2), t0);
  for (int k = 0; k < 333; ++k) coarse.step(scalar(1.0));
  EXPECT_EQ(coarse.time(), t0 + 333 * dt2);
}

TEST(IntegratorChain, ModelIsTheShiftChain) {
  for (int n : {1, 2, 7, 1000}) {
    IntegratorChain chain(n);
    EXPECT_EQ(chain.order(), n);
    EXPECT_EQ(chain.numStates(), n);
    EXPECT_EQ(chain.numInputs(), 1);
    LinearModel model;
    chain.model(&model);
    ASSERT_EQ(model.A.rows(), n);
    ASSERT_EQ(model.A.cols(), n);
    EXPECT_EQ(model.A.nonZeros(), n - 1);
    for (int k = 0; k < model.A.outerSize(); ++k) {
      for (Eigen::SparseMatrix<double>::InnerIterator it(model.A, k); it; ++it) {
        EXPECT_EQ(it.col(), it.row() + 1);
        EXPECT_EQ(it.value(), 1.0);
      }
    }
    ASSERT_EQ(model.B.rows(), n);
    ASSERT_EQ(model.B.cols(), 1);
    EXPECT_EQ(model.B(n - 1, 0), 1.0);
    EXPECT_EQ(model.B.norm(), 1.0);
    ASSERT_EQ(model.g.size(), n);
    EXPECT_EQ(model.g.norm(), 0.0);
  }
}

TEST(IntegratorChain, ModelReusesStorage) {
  IntegratorChain chain(400);
  LinearModel model;
  chain.model(&model);
  const double* aValues = model.A.valuePtr();
  const double* bData = model.B.data();
  const double* gData = model.g.data();
  chain.step(scalar(1.0));
  chain.model(&model);
  EXPECT_EQ(model.A.valuePtr(), aValues);
  EXPECT_EQ(model.B.data(), bData);
  EXPECT_EQ(model.g.data(), gData);

  // A model of a different plant in the same object is replaced, not reused wrongly.
  IntegratorChain other(3);
  other.model(&model);
  EXPECT_EQ(model.A.rows(), 3);
  EXPECT_EQ(model.A.nonZeros(), 2);
}

TEST(IntegratorChain, RejectsBadOrder) {
  EXPECT_EQ(thrownMessage([] { IntegratorChain(0); }), "order must be in 1..1000, got 0");
  EXPECT_EQ(thrownMessage([] { IntegratorChain(1001); }), "order must be in 1..1000, got 1001");
  EXPECT_EQ(thrownMessage([] { IntegratorChain(-4); }), "order must be in 1..1000, got -4");
  EXPECT_NO_THROW(IntegratorChain(1));
  EXPECT_NO_THROW(IntegratorChain(1000));
}

TEST(IntegratorChain, RejectsBadSettingsAndInput) {
  EXPECT_NE(thrownMessage([] {
              IntegratorChain(3, IntegratorSettings{0.0, 1e-10});
            }).find("dt"),
            std::string::npos);
  EXPECT_NE(thrownMessage([] {
              IntegratorChain(3, IntegratorSettings{1e-3, 0.0});
            }).find("accuracy"),
            std::string::npos);
  EXPECT_NE(thrownMessage([] {
              IntegratorChain(3, IntegratorSettings{std::nan(""), 1e-10});
            }).find("dt"),
            std::string::npos);

  IntegratorChain chain(3);
  EXPECT_NE(thrownMessage([&] {
              chain.reset(Eigen::VectorXd::Zero(4), 0.0);
            }).find("must have size 3, got size 4"),
            std::string::npos);
  Eigen::VectorXd bad = Eigen::VectorXd::Zero(3);
  bad[2] = INFINITY;
  EXPECT_NE(thrownMessage([&] { chain.reset(bad, 0.0); }).find("finite"), std::string::npos);
  EXPECT_NE(thrownMessage([&] { chain.step(Eigen::VectorXd::Zero(2)); }).find("size 1"),
            std::string::npos);
  EXPECT_NE(thrownMessage([&] { chain.step(scalar(std::nan(""))); }).find("finite"),
            std::string::npos);
  EXPECT_EQ(chain.sampleIndex(), 0);
}

}  // namespace
