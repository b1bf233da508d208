// lp::discretize against closed forms: forward Euler by definition; the zero-order hold of the
// double integrator, of the n-th order integrator chain (Φ_ij = Δt^(j−i)/(j−i)!, Δ_i =
// Δt^(n−i)/(n−i)! with 0-based i), of an affine term, and of a stable first-order lag (not
// nilpotent: e^{aΔt}); and the input checks.
#include <algorithm>
#include <cmath>
#include <iterator>
#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "lp/tracking/Discretization.h"
#include "tests/lp/HorizonPlants.h"

namespace {

using horizon_test::chainA;
using horizon_test::chainB;
using lp::Discretization;

double factorial(int k) { return std::tgamma(k + 1.0); }

TEST(Discretization, ParsesNames) {
  EXPECT_EQ(lp::parseDiscretization("euler"), Discretization::kEuler);
  EXPECT_EQ(lp::parseDiscretization("zoh"), Discretization::kZeroOrderHold);
  EXPECT_STREQ(lp::toString(Discretization::kZeroOrderHold), "zoh");
  EXPECT_STREQ(lp::toString(Discretization::kEuler), "euler");
  try {
    lp::parseDiscretization("ZOH");
    FAIL() << "accepted a bad name";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'ZOH'"), std::string::npos) << e.what();
  }
}

TEST(Discretization, EulerIsIPlusADt) {
  lp::DiscreteModel m;
  const double dt = 0.01;
  Eigen::VectorXd g(3);
  g << 1.0, -2.0, 0.5;
  lp::discretize(Discretization::kEuler, chainA(3), chainB(3), g, dt, &m);
  Eigen::MatrixXd phi = Eigen::MatrixXd::Identity(3, 3) + Eigen::MatrixXd(chainA(3)) * dt;
  EXPECT_EQ(m.phi, phi);
  EXPECT_EQ(m.delta, chainB(3) * dt);
  EXPECT_EQ(m.c, g * dt);
}

TEST(Discretization, ZohOfTheDoubleIntegratorIsExact) {
  for (double dt : {1e-3, 5e-3, 0.1, 1.0}) {
    lp::DiscreteModel m;
    Eigen::VectorXd g(2);
    g << 0.0, -9.81;  // a constant force per unit mass
    lp::discretize(Discretization::kZeroOrderHold, chainA(2), chainB(2), g, dt, &m);
    const double tol = 1e-15 * (1 + dt * dt);
    EXPECT_NEAR(m.phi(0, 0), 1.0, tol);
    EXPECT_NEAR(m.phi(0, 1), dt, tol);
    EXPECT_NEAR(m.phi(1, 0), 0.0, tol);
    EXPECT_NEAR(m.phi(1, 1), 1.0, tol);
    EXPECT_NEAR(m.delta(0, 0), dt * dt / 2, tol);
    EXPECT_NEAR(m.delta(1, 0), dt, tol);
    EXPECT_NEAR(m.c[0], -9.81 * dt * dt / 2, 10 * tol);
    EXPECT_NEAR(m.c[1], -9.81 * dt, 10 * tol);
  }
}

// The chain's generator is nilpotent, so the exponential is the finite series: every entry to a
// relative 1e-14, the tiny high-order ones (Δt^k/k!, e.g. 1e-37) too. (Eigen's exp(), accurate
// in norm, had them only to an absolute 3e-20.)
TEST(Discretization, ZohOfTheIntegratorChainIsTheTaylorSeries) {
  constexpr double kRelative = 1e-14, kAbsolute = 0.0;
  for (int n : {3, 10, 20, 50})
    for (double dt : {1e-3, 0.05, 0.5}) {
      lp::DiscreteModel m;
      lp::discretize(Discretization::kZeroOrderHold, chainA(n), chainB(n), Eigen::VectorXd(), dt,
                     &m);
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          const double exact = j >= i ? std::pow(dt, j - i) / factorial(j - i) : 0.0;
          EXPECT_NEAR(m.phi(i, j), exact, kRelative * std::abs(exact) + kAbsolute)
              << "n " << n << " dt " << dt << " Phi(" << i << ", " << j << ")";
        }
        const double exact = std::pow(dt, n - i) / factorial(n - i);
        EXPECT_NEAR(m.delta(i, 0), exact, kRelative * exact + kAbsolute)
            << "n " << n << " dt " << dt << " Delta(" << i << ")";
      }
      EXPECT_TRUE(m.c.isZero(0.0));
    }
}

TEST(Discretization, ZohOfAFirstOrderLagIsTheExponential) {
  // ẋ = a x + b u + g: Φ = e^{aΔt}, Δ = (e^{aΔt} − 1) b / a, c = (e^{aΔt} − 1) g / a.
  Eigen::SparseMatrix<double> A(1, 1);
  A.insert(0, 0) = -3.0;
  Eigen::MatrixXd B(1, 1);
  B << 2.0;
  Eigen::VectorXd g(1);
  g << 0.7;
  for (double dt : {1e-3, 0.1, 2.0}) {
    lp::DiscreteModel m;
    lp::discretize(Discretization::kZeroOrderHold, A, B, g, dt, &m);
    const double e = std::exp(-3.0 * dt);
    EXPECT_NEAR(m.phi(0, 0), e, 1e-15);
    EXPECT_NEAR(m.delta(0, 0), (e - 1.0) * 2.0 / -3.0, 1e-15);
    EXPECT_NEAR(m.c[0], (e - 1.0) * 0.7 / -3.0, 1e-15);
  }
}

// lp::Discretizer (held storage, for a model discretised every sample) gives lp::discretize's
// results bit for bit: on nilpotent generators (the series), on dense ones whose l1 norm falls in
// each of Eigen's Padé branches (3, 5, 7, 9, 13 with 0..7 squarings), and with Euler; one
// Discretizer reused across sizes and methods, as a controller reuses it across samples. (That
// it then allocates nothing is counted in tests/app/TestHorizonControllerAllocations.cpp, whose
// hook sees Eigen's malloc.)
TEST(Discretization, DiscretizerIsDiscretizeBitForBit) {
  std::mt19937 rng(20);
  std::uniform_real_distribution<double> entry(-1.0, 1.0);
  lp::Discretizer held;
  // Eigen's branch limits on the l1 norm of the generator (MatrixExponential.h, double).
  const double limits[] = {1.495585217958292e-002, 2.539398330063230e-001, 9.504178996162932e-001,
                           2.097847961257068e+000};
  int branches[5] = {0, 0, 0, 0, 0};
  int compared = 0;
  for (int n : {1, 2, 4, 6, 9})
    for (int r : {1, 2, n})
      for (double dt : {1e-4, 2e-3, 3e-2, 0.12, 0.3, 0.7, 2.0, 9.0}) {
        Eigen::MatrixXd dense(n, n);
        for (int i = 0; i < n * n; ++i) dense.data()[i] = entry(rng);
        const Eigen::SparseMatrix<double> A = dense.sparseView(0.0, 0.0);
        Eigen::MatrixXd B(n, r);
        for (int i = 0; i < n * r; ++i) B.data()[i] = entry(rng);
        Eigen::VectorXd g(n);
        for (int i = 0; i < n; ++i) g[i] = entry(rng);
        // The generator [A B g; 0 0 0] dt and the branch its l1 norm selects.
        Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + r + 1, n + r + 1);
        M.topLeftCorner(n, n) = dense * dt;
        M.block(0, n, n, r) = B * dt;
        M.block(0, n + r, n, 1) = g * dt;
        const double l1 = M.cwiseAbs().colwise().sum().maxCoeff();
        ++branches[std::upper_bound(std::begin(limits), std::end(limits), l1) - std::begin(limits)];
        for (const Discretization method : {Discretization::kZeroOrderHold, Discretization::kEuler}) {
          lp::DiscreteModel expected, got;
          lp::discretize(method, A, B, g, dt, &expected);
          held.discretize(method, A, B, g, dt, &got);
          const std::string where = "n " + std::to_string(n) + " r " + std::to_string(r) + " dt " +
                                    std::to_string(dt) + " " + lp::toString(method);
          EXPECT_TRUE(got.phi == expected.phi) << where;
          EXPECT_TRUE(got.delta == expected.delta) << where;
          EXPECT_TRUE(got.c == expected.c) << where;
          ++compared;
        }
        // The unit form (B = I, no g) against lp::discretize's.
        lp::DiscreteModel expected, got;
        lp::discretize(Discretization::kZeroOrderHold, A, Eigen::MatrixXd::Identity(n, n),
                       Eigen::VectorXd(), dt, &expected);
        held.discretizeUnit(Discretization::kZeroOrderHold, A, dt, &got);
        EXPECT_TRUE(got.phi == expected.phi && got.delta == expected.delta) << "unit, n " << n << " dt " << dt;
      }
  for (int b = 0; b < 5; ++b) EXPECT_GT(branches[b], 0) << "no generator in Padé branch " << b;
  // Nilpotent generators: the chain (the series, every entry exact to rounding).
  for (int n : {2, 5, 10}) {
    lp::DiscreteModel expected, got;
    lp::discretize(Discretization::kZeroOrderHold, chainA(n), chainB(n), Eigen::VectorXd(), 0.01, &expected);
    held.discretize(Discretization::kZeroOrderHold, chainA(n), chainB(n), Eigen::VectorXd(), 0.01, &got);
    EXPECT_TRUE(got.phi == expected.phi && got.delta == expected.delta && got.c == expected.c) << "chain " << n;
  }
  EXPECT_GT(compared, 200);
}

TEST(Discretization, RejectsBadInputNamingIt) {
  lp::DiscreteModel m;
  auto expectMessage = [&](auto call, const std::string& part) {
    try {
      call();
      FAIL() << "accepted bad input (" << part << ")";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  expectMessage([&] { lp::discretize(Discretization::kEuler, chainA(2), chainB(3), {}, 0.1, &m); },
                "B");
  expectMessage([&] { lp::discretize(Discretization::kEuler, chainA(2), chainB(2), {}, 0.0, &m); },
                "dt");
  expectMessage(
      [&] {
        lp::discretize(Discretization::kZeroOrderHold, chainA(2), chainB(2),
                       Eigen::Vector2d(0.0, NAN), 0.1, &m);
      },
      "g");
}

}  // namespace
