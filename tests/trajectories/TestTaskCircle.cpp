// Task circle and the arm's joint reference: geometry of the circle, q and q̇ against forward
// kinematics and finite differences, continuity over full turns, rejection of bad circles.
#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "trajectories/TaskCircle.h"

namespace {

using trajectories::ArmCircleReference;
using trajectories::ArmGeometry;
using trajectories::CircleSpec;
using trajectories::ElbowBranch;
using trajectories::TaskCircle;

const double kPi = std::acos(-1.0);

CircleSpec circle(double cx, double cy, double r, double period = 2.0 * kPi, double phase = 0.0) {
  CircleSpec s;
  s.center = {cx, cy};
  s.radius = r;
  s.period = period;
  s.phase = phase;
  return s;
}

TEST(TaskCircle, DefaultsAreTheReportsCircleCounterClockwise) {
  const TaskCircle c;
  EXPECT_LT((c.position(0.0) - Eigen::Vector2d(1.5, 0.0)).norm(), 1e-15);
  EXPECT_LT((c.position(kPi / 2) - Eigen::Vector2d(1.0, 0.5)).norm(), 1e-15);  // +y first: CCW
  EXPECT_LT((c.position(2 * kPi) - c.position(0.0)).norm(), 1e-14);
  EXPECT_DOUBLE_EQ(c.angularRate(), 1.0);
}

TEST(TaskCircle, VelocityAndAccelerationMatchFiniteDifferencesAtConstantSpeed) {
  const TaskCircle c(circle(0.3, -0.2, 0.7, 1.9, 0.4));
  const double h = 1e-6, speed = 2 * kPi * 0.7 / 1.9;
  for (double t = -1.0; t < 3.0; t += 0.173) {
    const Eigen::Vector2d fdv = (c.position(t + h) - c.position(t - h)) / (2 * h);
    const Eigen::Vector2d fda = (c.velocity(t + h) - c.velocity(t - h)) / (2 * h);
    EXPECT_LT((fdv - c.velocity(t)).norm(), 1e-8);
    EXPECT_LT((fda - c.acceleration(t)).norm(), 1e-7);
    EXPECT_NEAR(c.velocity(t).norm(), speed, 1e-13);
    EXPECT_NEAR((c.position(t) - c.spec().center).norm(), 0.7, 1e-15);
  }
}

TEST(TaskCircle, RejectsNonPositiveRadiusOrPeriod) {
  EXPECT_THROW(TaskCircle(circle(1, 0, 0.0)), std::invalid_argument);
  EXPECT_THROW(TaskCircle(circle(1, 0, -0.5)), std::invalid_argument);
  EXPECT_THROW(TaskCircle(circle(1, 0, 0.5, 0.0)), std::invalid_argument);
  EXPECT_THROW(TaskCircle(circle(1, 0, 0.5, -1.0)), std::invalid_argument);
  EXPECT_THROW(TaskCircle(circle(1, 0, std::nan(""))), std::invalid_argument);
  EXPECT_THROW(ArmCircleReference(circle(1, 0, 0.0), {}, ElbowBranch::kPositive, 1.0),
               std::invalid_argument);
}

// Checks one reference over [0, duration]: FK(q) = p, q̇ = J⁻¹ṗ against finite differences of q,
// and no jumps in q between samples 1 ms apart. Returns q(duration) − q(0).
Eigen::Vector2d checkReference(const ArmCircleReference& ref, double duration) {
  const ArmGeometry& g = ref.geometry();
  Eigen::VectorXd x, prev, xp, xm;
  const double dt = 1e-3, h = 1e-6;
  ref.evaluate(0.0, &prev);
  EXPECT_EQ(prev.size(), 4);
  const Eigen::Vector2d q0 = prev.head<2>();
  // x_d(0) is exactly the principal inverse-kinematics solution.
  const Eigen::Vector2d ik0 = trajectories::inverseKinematics(g, ref.endEffector(0.0), ref.branch());
  EXPECT_EQ(q0, ik0);
  double maxJump = 0.0, maxFkError = 0.0, maxRateError = 0.0;
  const int steps = static_cast<int>(std::round(duration / dt));
  for (int k = 1; k <= steps; ++k) {
    const double t = k * dt;
    ref.evaluate(t, &x);
    maxJump = std::max(maxJump, (x.head<2>() - prev.head<2>()).cwiseAbs().maxCoeff());
    maxFkError = std::max(maxFkError,
                          (trajectories::forwardKinematics(g, x.head<2>()) - ref.endEffector(t)).norm());
    if (k % 37 == 0) {
      ref.evaluate(t + h, &xp);
      ref.evaluate(t - h, &xm);
      const Eigen::Vector2d fd = (xp.head<2>() - xm.head<2>()) / (2 * h);
      maxRateError = std::max(maxRateError, (fd - x.tail<2>()).norm() / (1.0 + x.tail<2>().norm()));
      if (ref.branch() == ElbowBranch::kPositive) EXPECT_GT(x[1], 0.0);
      else EXPECT_LT(x[1], 0.0);
    }
    prev = x;
  }
  ref.evaluate(duration, &x);  // the loop's last sample need not land exactly on duration
  maxJump = std::max(maxJump, (x.head<2>() - prev.head<2>()).cwiseAbs().maxCoeff());
  // Joint rates here are below ~3 rad/s, so 1 ms moves q by a few mrad; a 2π wrap would be ~6.
  EXPECT_LT(maxJump, 0.01);
  EXPECT_LT(maxFkError, 1e-12);
  EXPECT_LT(maxRateError, 1e-7);
  return x.head<2>() - q0;
}

TEST(ArmCircleReference, DefaultCircleBothBranches) {
  for (ElbowBranch b : {ElbowBranch::kPositive, ElbowBranch::kNegative}) {
    const ArmCircleReference ref(CircleSpec{}, ArmGeometry{}, b, 2 * kPi);
    const Eigen::Vector2d turn = checkReference(ref, 2 * kPi);
    EXPECT_LT(turn.norm(), 1e-9);  // base outside the circle: q returns to its start
  }
}

TEST(ArmCircleReference, CircleAcrossTheNegativeXAxisStaysContinuous) {
  // Centred at (−1, 0): the polar angle crosses ±π, where atan2 jumps by 2π.
  for (ElbowBranch b : {ElbowBranch::kPositive, ElbowBranch::kNegative}) {
    const ArmCircleReference ref(circle(-1.0, 0.0, 0.5), ArmGeometry{}, b, 2 * kPi);
    const Eigen::Vector2d turn = checkReference(ref, 2 * kPi);
    EXPECT_LT(turn.norm(), 1e-9);
  }
}

TEST(ArmCircleReference, CircleAroundTheBaseWindsTheShoulderOnceATurn) {
  // Base inside the circle: θ1 gains exactly 2π per turn, θ2 returns to its start.
  for (const CircleSpec& s : {circle(0.0, 0.0, 0.5), circle(0.3, 0.2, 1.2, 3.0, 2.0)}) {
    for (ElbowBranch b : {ElbowBranch::kPositive, ElbowBranch::kNegative}) {
      const double T = s.period;
      const ArmCircleReference ref(s, ArmGeometry{}, b, 2 * T);
      const Eigen::Vector2d twoTurns = checkReference(ref, 2 * T);
      EXPECT_NEAR(twoTurns[0], 4 * kPi, 1e-9);
      EXPECT_NEAR(twoTurns[1], 0.0, 1e-9);
    }
  }
}

TEST(ArmCircleReference, UnequalLinks) {
  const ArmGeometry g{1.2, 0.5};  // annulus 0.7 < |p| < 1.7
  const ArmCircleReference ref(circle(0.2, 1.1, 0.3, 4.0), g, ElbowBranch::kNegative, 4.0);
  EXPECT_LT(checkReference(ref, 4.0).norm(), 1e-9);
}

std::string rejectionMessage(const CircleSpec& s, const ArmGeometry& g, double duration) {
  try {
    ArmCircleReference ref(s, g, ElbowBranch::kPositive, duration);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ArmCircleReference, RejectsCirclesLeavingTheWorkspace) {
  const ArmGeometry g{};
  // Reaches |p| = 2.2 at t = 0.
  std::string m = rejectionMessage(circle(1.0, 0.0, 1.2), g, 2 * kPi);
  EXPECT_NE(m.find("leaves the workspace"), std::string::npos) << m;
  EXPECT_NE(m.find("t=0 s"), std::string::npos) << m;
  // Touches the outer boundary |p| = 2 (stretched arm, singular) exactly at t = π/2 s.
  m = rejectionMessage(circle(0.0, 1.5, 0.5), g, 2 * kPi);
  EXPECT_NE(m.find("leaves the workspace"), std::string::npos) << m;
  EXPECT_NE(m.find("t=1.5707963"), std::string::npos) << m;
  EXPECT_NE(m.find("1.999998"), std::string::npos) << m;  // the accepted maximum reach
  // A centre far out: the distance is finite in the message (|p|² overflowed to inf).
  m = rejectionMessage(circle(1e300, 0.0, 0.5), g, 2 * kPi);
  EXPECT_NE(m.find("is 1e+300 m from the base"), std::string::npos) << m;
}

TEST(ArmCircleReference, RejectsCirclesThroughTheInnerSingularity) {
  // Through the base, where l1 = l2 folds the arm onto itself (θ2 = π, θ1 undefined).
  std::string m = rejectionMessage(circle(0.5, 0.0, 0.5), ArmGeometry{}, 2 * kPi);
  EXPECT_NE(m.find("too close to the base"), std::string::npos) << m;
  EXPECT_NE(m.find("t=3.14159"), std::string::npos) << m;
  // Tangent to the inner boundary |p| = 0.5 of l1 = 1, l2 = 0.5 at t = π s.
  m = rejectionMessage(circle(0.9, 0.0, 0.4), ArmGeometry{1.0, 0.5}, 2 * kPi);
  EXPECT_NE(m.find("too close to the base"), std::string::npos) << m;
  EXPECT_NE(m.find("t=3.14159"), std::string::npos) << m;
}

TEST(ArmCircleReference, CheckIsExactNotSampled) {
  // Peak distance 2 − 1.9e-6 m exceeds the accepted 2 − 2e-6 m by only 1e-7 m, over an arc of
  // ~1 mrad around ψ = 0.1234567 rad: a 1 ms sampling at 1 rad/s could straddle it.
  const double gamma = 0.1234567;
  const CircleSpec s = circle(1.5 * std::cos(gamma), 1.5 * std::sin(gamma), 0.5 - 1.9e-6);
  EXPECT_NE(rejectionMessage(s, ArmGeometry{}, 2 * kPi).find("t=0.1234567"), std::string::npos);
  // Slightly smaller radius: accepted.
  const CircleSpec ok = circle(1.5 * std::cos(gamma), 1.5 * std::sin(gamma), 0.5 - 2.1e-6);
  EXPECT_NO_THROW(ArmCircleReference(ok, ArmGeometry{}, ElbowBranch::kPositive, 2 * kPi));
}

TEST(ArmCircleReference, OnlyTheArcSweptOverTheDurationIsChecked) {
  // Centre (1, 0), radius 1.1, starting at ψ = π: the far point |p| = 2.1 is reached at t = π s.
  const CircleSpec s = circle(1.0, 0.0, 1.1, 2 * kPi, kPi);
  EXPECT_NO_THROW(ArmCircleReference(s, ArmGeometry{}, ElbowBranch::kPositive, 1.0));
  const std::string m = rejectionMessage(s, ArmGeometry{}, 2 * kPi);
  EXPECT_NE(m.find("t=3.14159"), std::string::npos) << m;
  EXPECT_THROW(ArmCircleReference(CircleSpec{}, ArmGeometry{}, ElbowBranch::kPositive, -1.0),
               std::invalid_argument);
  EXPECT_THROW(ArmCircleReference(CircleSpec{}, ArmGeometry{0.0, 1.0}, ElbowBranch::kPositive, 1.0),
               std::invalid_argument);
}

}  // namespace

namespace {

// ArmCircleReference::evaluate as it was before issue 20 (each transcendental recomputed where
// it is needed: the polar angle and the elbow offset from their own formulas), from the public
// pieces; theta1Offset as the constructor computes it.
double oldPolarAngle(const TaskCircle& circle, double t) {
  const CircleSpec& s = circle.spec();
  const Eigen::Vector2d p = circle.position(t);
  const Eigen::Vector2d& c = s.center;
  if (c.norm() > s.radius) return std::atan2(c[1], c[0]) + std::atan2(c[0] * p[1] - c[1] * p[0], c.dot(p));
  const double psi = circle.angle(t), cs = std::cos(psi), sn = std::sin(psi);
  return psi + std::atan2(c[1] * cs - c[0] * sn, s.radius + c[0] * cs + c[1] * sn);
}

double oldContinuousTheta1(const ArmCircleReference& ref, double t, double theta2, double offset) {
  const ArmGeometry& g = ref.geometry();
  const double beta = std::atan2(g.l2 * std::sin(theta2), g.l1 + g.l2 * std::cos(theta2));
  return oldPolarAngle(ref.circle(), t) + offset - beta;
}

Eigen::Vector4d oldEvaluate(const ArmCircleReference& ref, double t) {
  const double twoPi = 6.283185307179586476925286766559;
  const Eigen::Vector2d q0 = trajectories::inverseKinematics(ref.geometry(), ref.circle().position(0.0), ref.branch());
  const double offset = -twoPi * std::round((oldContinuousTheta1(ref, 0.0, q0[1], 0.0) - q0[0]) / twoPi);
  const Eigen::Vector2d p = ref.circle().position(t);
  Eigen::Vector2d q = trajectories::inverseKinematics(ref.geometry(), p, ref.branch());
  q[0] += twoPi * std::round((oldContinuousTheta1(ref, t, q[1], offset) - q[0]) / twoPi);
  const Eigen::Vector2d qdot = trajectories::jacobian(ref.geometry(), q).inverse() * ref.circle().velocity(t);
  return Eigen::Vector4d(q[0], q[1], qdot[0], qdot[1]);
}

}  // namespace

// Property: evaluate is bit for bit the earlier formula (issue 20 computes each transcendental
// once and the shoulder's turns from the inverse kinematics' own angles) on circles with the
// base outside, inside and near the inner and outer reach, unequal links, both branches, over
// several turns (θ1 winding) and at negative times.
TEST(ArmCircleReference, EvaluateIsBitwiseTheEarlierFormula) {
  struct Case {
    CircleSpec spec;
    ArmGeometry geometry;
  };
  const Case cases[] = {
      {CircleSpec{}, ArmGeometry{}},
      {circle(-1.0, 0.0, 0.5), ArmGeometry{}},
      {circle(0.0, 0.0, 0.5), ArmGeometry{}},
      {circle(0.3, 0.2, 1.2, 3.0, 2.0), ArmGeometry{}},
      {circle(0.2, 1.1, 0.3, 4.0), ArmGeometry{1.2, 0.5}},
      {circle(0.0, 1.0, 0.99, 2.0, 0.3), ArmGeometry{}},  // passes 0.01 m from the base
      {circle(0.0, -0.9, 1.0999, 5.0), ArmGeometry{}},    // reaches within 1e-4 m of l1 + l2
  };
  std::mt19937_64 rng(2026);
  int compared = 0;
  for (const Case& c : cases)
    for (ElbowBranch b : {ElbowBranch::kPositive, ElbowBranch::kNegative}) {
      const double T = c.spec.period;
      const ArmCircleReference ref(c.spec, c.geometry, b, 3 * T);
      std::uniform_real_distribution<double> time(-0.5 * T, 3 * T);
      Eigen::VectorXd x(4);
      for (int k = 0; k < 8000; ++k) {
        const double t = k < 2000 ? k * 1e-3 : time(rng);
        ref.evaluate(t, &x);
        const Eigen::Vector4d old = oldEvaluate(ref, t);
        ASSERT_EQ(std::memcmp(x.data(), old.data(), sizeof(double) * 4), 0)
            << "centre (" << c.spec.center[0] << ", " << c.spec.center[1] << "), radius "
            << c.spec.radius << ", branch " << trajectories::toString(b) << ", t = " << t << ": "
            << x.transpose() << " vs " << old.transpose();
        ++compared;
      }
    }
  EXPECT_EQ(compared, 7 * 2 * 8000);
}
