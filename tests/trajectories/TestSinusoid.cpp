// Sinusoid derivatives against known closed forms and finite differences; the stack reference.
#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "trajectories/Sinusoid.h"

namespace {

using trajectories::Sinusoid;
using trajectories::SinusoidStack;

const double kPi = std::acos(-1.0);

TEST(Sinusoid, KnownValuesOfTheReportsReference) {
  const Sinusoid s(5.0, 1.0);
  for (double t : {0.0, 0.3, 1.0, 2.5, 6.0}) {
    EXPECT_DOUBLE_EQ(s.value(t), 5.0 * std::sin(t));
    EXPECT_DOUBLE_EQ(s.derivative(0, t), 5.0 * std::sin(t));
    EXPECT_DOUBLE_EQ(s.derivative(1, t), 5.0 * std::cos(t));
    EXPECT_DOUBLE_EQ(s.derivative(2, t), -5.0 * std::sin(t));
    EXPECT_DOUBLE_EQ(s.derivative(3, t), -5.0 * std::cos(t));
    EXPECT_DOUBLE_EQ(s.derivative(4, t), 5.0 * std::sin(t));
    // Order 399 ≡ 3 (mod 4): exactly −5 cos t, no accumulated phase error.
    EXPECT_DOUBLE_EQ(s.derivative(399, t), -5.0 * std::cos(t));
    EXPECT_DOUBLE_EQ(s.derivative(1000, t), 5.0 * std::sin(t));
  }
  EXPECT_DOUBLE_EQ(s.derivative(1, 0.0), 5.0);
  EXPECT_NEAR(s.derivative(2, kPi / 2.0), -5.0, 1e-15);
}

TEST(Sinusoid, PowerOfOmegaAndPhase) {
  const Sinusoid s(5.0, 2.0, 0.3);
  // d^10/dt^10 = 5·2^10 sin(2t + 0.3 + 5π) = −5120 sin(2t + 0.3)
  for (double t : {0.0, 0.7, -1.2}) {
    EXPECT_NEAR(s.derivative(10, t), -5120.0 * std::sin(2.0 * t + 0.3), 1e-12 * 5120.0);
  }
  const Sinusoid neg(1.5, -0.5, 0.0);  // negative ω: derivative 1 = −0.75 cos(−0.5 t)
  EXPECT_NEAR(neg.derivative(1, 0.8), -0.75 * std::cos(-0.4), 1e-15);
}

TEST(Sinusoid, DerivativesMatchCentralDifferences) {
  const Sinusoid s(2.3, 1.7, 0.4);
  const double h = 1e-5;
  for (int k = 0; k <= 8; ++k) {
    for (double t : {-2.0, 0.0, 0.5, 3.1}) {
      const double fd = (s.derivative(k, t + h) - s.derivative(k, t - h)) / (2.0 * h);
      const double scale = 2.3 * std::pow(1.7, k + 1);
      // Truncation error ≈ h² ω³/6 relative, round-off ≈ 1e-16/h relative.
      EXPECT_NEAR(fd, s.derivative(k + 1, t), 1e-9 * scale) << "order " << k << " t " << t;
    }
  }
}

TEST(Sinusoid, RejectsBadInput) {
  const Sinusoid s(1.0, 1.0);
  EXPECT_THROW(s.derivative(-1, 0.0), std::invalid_argument);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(Sinusoid(nan, 1.0), std::invalid_argument);
  EXPECT_THROW(Sinusoid(1.0, inf), std::invalid_argument);
  EXPECT_THROW(Sinusoid(1.0, 1.0, nan), std::invalid_argument);
  try {
    s.derivative(-3, 0.0);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("-3"), std::string::npos) << e.what();
  }
}

TEST(SinusoidStack, MassReferenceIsFiveSinFiveCos) {
  const SinusoidStack ref(Sinusoid(5.0, 1.0), 2);
  ASSERT_EQ(ref.size(), 2);
  Eigen::VectorXd xd;
  for (double t : {0.0, 1.0, 4.0}) {
    ref.evaluate(t, &xd);
    ASSERT_EQ(xd.size(), 2);
    EXPECT_DOUBLE_EQ(xd[0], 5.0 * std::sin(t));
    EXPECT_DOUBLE_EQ(xd[1], 5.0 * std::cos(t));
  }
}

TEST(SinusoidStack, ChainReferenceRowsAreSuccessiveDerivatives) {
  for (const Sinusoid& s : {Sinusoid(5.0, 1.0), Sinusoid(0.8, 1.01, -0.2)}) {
    const int n = 1000;
    const SinusoidStack ref(s, n);
    Eigen::VectorXd xd(3);  // wrong size on purpose: evaluate resizes
    ref.evaluate(0.77, &xd);
    ASSERT_EQ(xd.size(), n);
    for (int i = 0; i < n; ++i) {
      const double expect = s.derivative(i, 0.77);
      EXPECT_NEAR(xd[i], expect, 1e-12 * std::abs(s.amplitude() * std::pow(s.omega(), i)))
          << "row " << i;
    }
  }
}

TEST(SinusoidStack, RejectsNonPositiveSize) {
  EXPECT_THROW(SinusoidStack(Sinusoid(1.0, 1.0), 0), std::invalid_argument);
  EXPECT_THROW(SinusoidStack(Sinusoid(1.0, 1.0), -4), std::invalid_argument);
}

}  // namespace
