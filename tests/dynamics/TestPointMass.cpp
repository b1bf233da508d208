// PointMass: exact zero-order-hold solution, exact sample times, model, input validation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "dynamics/PointMass.h"
#include "DynamicsTestSupport.h"

namespace {

using dynamics::IntegratorSettings;
using dynamics::LinearModel;
using dynamics::PointMass;

using dyntest::relErr;
using dyntest::thrownMessage;
using dyntest::vec;

TEST(PointMass, ConstantForceMatchesExactSolutionOverOneSecond) {
  const double m = 2.5, u = -1.7;
  PointMass mass(m);
  const Eigen::VectorXd x0 = vec({0.4, -0.9});
  mass.reset(x0, 0.0);
  for (int k = 0; k < 1000; ++k) mass.step(vec({u}));
  const double t = 1.0;
  EXPECT_LE(relErr(mass.state()[0], x0[0] + x0[1] * t + u / m * t * t / 2), 1e-8);
  EXPECT_LE(relErr(mass.state()[1], x0[1] + u / m * t), 1e-8);
}

TEST(PointMass, HoldsEachInputForExactlyOneSample) {
  // A different force every sample: the exact discrete-time double integrator must be matched,
  // which fails if the hold boundaries drift or the input is interpolated across samples.
  const double m = 0.8, dt = 1e-3;
  PointMass mass(m, IntegratorSettings{dt, 1e-10});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> force(-3.0, 3.0);
  double p = 0.0, v = 0.0;
  for (int k = 0; k < 500; ++k) {
    const double u = force(rng);
    mass.step(vec({u}));
    p += v * dt + u / m * dt * dt / 2;
    v += u / m * dt;
    ASSERT_LE(relErr(mass.state()[0], p), 1e-10) << "sample " << k;
    ASSERT_LE(relErr(mass.state()[1], v), 1e-10) << "sample " << k;
  }
}

TEST(PointMass, TimeIsExactlyKTimesDt) {
  const double dt = 1e-3;
  PointMass mass(1.0, IntegratorSettings{dt, 1e-10});
  for (int k = 0; k < 1000; ++k) mass.step(vec({0.3}));
  EXPECT_EQ(mass.sampleIndex(), 1000);
  EXPECT_EQ(mass.time(), 0.0 + 1000 * dt);
  EXPECT_GE(mass.integratorStats().stepsTaken, 1000);  // at least one internal step per sample

  const double t0 = 2.5;
  mass.reset(vec({0.0, 0.0}), t0);
  EXPECT_EQ(mass.sampleIndex(), 0);
  EXPECT_EQ(mass.time(), t0);
  for (int k = 0; k < 777; ++k) mass.step(vec({0.3}));
  EXPECT_EQ(mass.time(), t0 + 777 * dt);
}

TEST(PointMass, ResetPutsTheStateExactlyAndRunsAreRepeatable) {
  PointMass a(1.3), b(1.3);
  for (int k = 0; k < 50; ++k) a.step(vec({1.0}));
  a.reset(vec({0.25, -0.5}), 0.0);
  b.reset(vec({0.25, -0.5}), 0.0);
  EXPECT_EQ(a.state()[0], 0.25);
  EXPECT_EQ(a.state()[1], -0.5);
  for (int k = 0; k < 200; ++k) {
    const double u = std::sin(0.01 * k);
    a.step(vec({u}));
    b.step(vec({u}));
  }
  EXPECT_EQ(a.state()[0], b.state()[0]);
  EXPECT_EQ(a.state()[1], b.state()[1]);
}

TEST(PointMass, ModelIsTheDoubleIntegrator) {
  const double m = 4.0;
  PointMass mass(m);
  LinearModel model;
  mass.model(&model);
  const Eigen::MatrixXd A = Eigen::MatrixXd(model.A);
  ASSERT_EQ(A.rows(), 2);
  ASSERT_EQ(A.cols(), 2);
  EXPECT_EQ(A(0, 0), 0.0);
  EXPECT_EQ(A(0, 1), 1.0);
  EXPECT_EQ(A(1, 0), 0.0);
  EXPECT_EQ(A(1, 1), 0.0);
  ASSERT_EQ(model.B.rows(), 2);
  ASSERT_EQ(model.B.cols(), 1);
  EXPECT_EQ(model.B(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(model.B(1, 0), 1.0 / m);
  ASSERT_EQ(model.g.size(), 2);
  EXPECT_EQ(model.g.norm(), 0.0);
  EXPECT_EQ(mass.numStates(), 2);
  EXPECT_EQ(mass.numInputs(), 1);
  EXPECT_EQ(mass.mass(), m);

  // A second call reuses the storage (no reallocation in the control loop).
  const double* aValues = model.A.valuePtr();
  const double* bData = model.B.data();
  mass.step(vec({1.0}));
  mass.model(&model);
  EXPECT_EQ(model.A.valuePtr(), aValues);
  EXPECT_EQ(model.B.data(), bData);
}

TEST(PointMass, MovedPlantKeepsSimulating) {
  PointMass a(1.0);
  a.step(vec({1.0}));
  PointMass b(std::move(a));
  b.step(vec({1.0}));
  EXPECT_EQ(b.sampleIndex(), 2);
  EXPECT_NEAR(b.state()[1], 2e-3, 1e-14);
}

TEST(PointMass, RejectsBadInput) {
  EXPECT_NE(thrownMessage([] { PointMass(0.0); }).find("mass"), std::string::npos);
  EXPECT_NE(thrownMessage([] { PointMass(-1.0); }).find("mass"), std::string::npos);
  EXPECT_NE(thrownMessage([] { PointMass(std::nan("")); }).find("mass"), std::string::npos);
  EXPECT_NE(thrownMessage([] {
              PointMass(1.0, IntegratorSettings{0.0, 1e-10});
            }).find("dt"),
            std::string::npos);
  EXPECT_NE(thrownMessage([] {
              PointMass(1.0, IntegratorSettings{-1e-3, 1e-10});
            }).find("dt"),
            std::string::npos);
  EXPECT_NE(thrownMessage([] {
              PointMass(1.0, IntegratorSettings{1e-3, 0.0});
            }).find("accuracy"),
            std::string::npos);
  EXPECT_NE(thrownMessage([] {
              PointMass(1.0, IntegratorSettings{1e-3, -1.0});
            }).find("accuracy"),
            std::string::npos);

  PointMass mass;
  EXPECT_NE(
      thrownMessage([&] { mass.reset(vec({1.0}), 0.0); }).find("must have size 2, got size 1"),
      std::string::npos);
  EXPECT_NE(thrownMessage([&] {
              mass.reset(vec({1.0, std::nan("")}), 0.0);
            }).find("finite"),
            std::string::npos);
  EXPECT_NE(thrownMessage([&] {
              mass.reset(vec({1.0, 0.0}), INFINITY);
            }).find("t0"),
            std::string::npos);
  EXPECT_NE(thrownMessage([&] {
              mass.step(vec({1.0, 2.0}));
            }).find("input u must have size 1, got size 2"),
            std::string::npos);
  EXPECT_NE(thrownMessage([&] { mass.step(vec({std::nan("")})); }).find("finite"),
            std::string::npos);
  EXPECT_EQ(mass.sampleIndex(), 0);  // rejected steps do not advance time

  // At t0 = 1e14 s the spacing of doubles (about 0.016 s) exceeds dt = 1 ms: time cannot advance.
  mass.reset(vec({0.5, 0.0}), 1e14);
  EXPECT_NE(thrownMessage([&] { mass.step(vec({1.0})); }).find("dt is too small"),
            std::string::npos);
  EXPECT_EQ(mass.sampleIndex(), 0);
  EXPECT_EQ(mass.state()[0], 0.5);
}

}  // namespace
