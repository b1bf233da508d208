// Two-link kinematics: round trips both ways on both branches, Jacobian against finite
// differences, reach and singularity rejection, branch parsing.
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "trajectories/TwoLinkKinematics.h"

namespace {

using trajectories::ArmGeometry;
using trajectories::ElbowBranch;
using trajectories::forwardKinematics;
using trajectories::inverseKinematics;
using trajectories::jacobian;

const double kPi = std::acos(-1.0);

double wrapToPi(double a) { return std::remainder(a, 2.0 * kPi); }

const ArmGeometry kGeometries[] = {{1.0, 1.0}, {1.0, 0.6}, {0.7, 1.3}};

TEST(TwoLinkKinematics, ForwardKinematicsKnownConfigurations) {
  const ArmGeometry g{1.0, 0.6};
  // Stretched along +x, folded back, and the elbow at a right angle (counter-clockwise positive).
  EXPECT_LT((forwardKinematics(g, {0.0, 0.0}) - Eigen::Vector2d(1.6, 0.0)).norm(), 1e-15);
  EXPECT_LT((forwardKinematics(g, {0.0, kPi}) - Eigen::Vector2d(0.4, 0.0)).norm(), 1e-15);
  EXPECT_LT((forwardKinematics(g, {kPi / 2, -kPi / 2}) - Eigen::Vector2d(0.6, 1.0)).norm(), 1e-15);
  EXPECT_LT((forwardKinematics(g, {0.0, kPi / 2}) - Eigen::Vector2d(1.0, 0.6)).norm(), 1e-15);
}

TEST(TwoLinkKinematics, ForwardOfInverseRoundTripOnRandomReachablePoints) {
  std::mt19937_64 rng(20261213);
  for (const ArmGeometry& g : kGeometries) {
    std::uniform_real_distribution<double> radius(trajectories::minReach(g),
                                                  trajectories::maxReach(g));
    std::uniform_real_distribution<double> angle(-kPi, kPi);
    for (int i = 0; i < 2000; ++i) {
      const double d = radius(rng), a = angle(rng);
      const Eigen::Vector2d p(d * std::cos(a), d * std::sin(a));
      for (ElbowBranch b : {ElbowBranch::kPositive, ElbowBranch::kNegative}) {
        const Eigen::Vector2d q = inverseKinematics(g, p, b);
        EXPECT_LT((forwardKinematics(g, q) - p).norm(), 1e-12) << "p " << p.transpose();
        EXPECT_LE(std::abs(q[0]), kPi);  // principal θ1
        if (b == ElbowBranch::kPositive) {
          EXPECT_GT(q[1], 0.0);
          EXPECT_LT(q[1], kPi);
        } else {
          EXPECT_LT(q[1], 0.0);
          EXPECT_GT(q[1], -kPi);
        }
      }
    }
  }
}

TEST(TwoLinkKinematics, InverseOfForwardRecoversJointAngles) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> theta1(-kPi, kPi);
  // Away from the singular elbow angles 0 and ±π, where q is ill-conditioned in p.
  std::uniform_real_distribution<double> theta2(0.05, kPi - 0.05);
  for (const ArmGeometry& g : kGeometries) {
    for (int i = 0; i < 2000; ++i) {
      for (double sign : {1.0, -1.0}) {
        const Eigen::Vector2d q(theta1(rng), sign * theta2(rng));
        const ElbowBranch b = sign > 0 ? ElbowBranch::kPositive : ElbowBranch::kNegative;
        const Eigen::Vector2d back = inverseKinematics(g, forwardKinematics(g, q), b);
        EXPECT_NEAR(wrapToPi(back[0] - q[0]), 0.0, 1e-12) << q.transpose();
        EXPECT_NEAR(back[1], q[1], 1e-12) << q.transpose();
      }
    }
  }
}

TEST(TwoLinkKinematics, JacobianTimesJointRateMatchesFiniteDifferences) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(-kPi, kPi), rate(-3.0, 3.0);
  const double h = 1e-6;
  for (const ArmGeometry& g : kGeometries) {
    for (int i = 0; i < 500; ++i) {
      const Eigen::Vector2d q(angle(rng), angle(rng)), qdot(rate(rng), rate(rng));
      const Eigen::Vector2d fd =
          (forwardKinematics(g, q + h * qdot) - forwardKinematics(g, q - h * qdot)) / (2.0 * h);
      const Eigen::Vector2d pdot = jacobian(g, q) * qdot;
      EXPECT_LT((fd - pdot).norm(), 1e-8 * (1.0 + qdot.norm())) << q.transpose();
      // Independent check of the determinant: det J = l1 l2 sin θ2.
      EXPECT_NEAR(jacobian(g, q).determinant(), g.l1 * g.l2 * std::sin(q[1]), 1e-14);
    }
  }
}

TEST(TwoLinkKinematics, RejectsPointsOutOfReachOrSingular) {
  const ArmGeometry g{1.0, 1.0};
  for (const Eigen::Vector2d& p :
       {Eigen::Vector2d(2.1, 0.0), Eigen::Vector2d(2.0, 0.0), Eigen::Vector2d(0.0, -2.0),
        Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(1e-7, 0.0),
        Eigen::Vector2d(2.0 - 1e-7, 0.0)}) {
    EXPECT_THROW(inverseKinematics(g, p, ElbowBranch::kPositive), std::invalid_argument)
        << p.transpose();
  }
  const ArmGeometry unequal{1.0, 0.6};  // inner boundary circle |p| = 0.4
  EXPECT_THROW(inverseKinematics(unequal, {0.4, 0.0}), std::invalid_argument);
  EXPECT_THROW(inverseKinematics(unequal, {0.0, 0.2}), std::invalid_argument);
  EXPECT_NO_THROW(inverseKinematics(unequal, {0.41, 0.0}));
  // The margin edges themselves are accepted.
  EXPECT_NO_THROW(inverseKinematics(g, {trajectories::maxReach(g), 0.0}));
  EXPECT_NO_THROW(inverseKinematics(g, {0.0, trajectories::minReach(g)}));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(inverseKinematics(g, {nan, 0.5}), std::invalid_argument);
  EXPECT_THROW(inverseKinematics(ArmGeometry{0.0, 1.0}, {0.5, 0.0}), std::invalid_argument);
  EXPECT_THROW(inverseKinematics(ArmGeometry{1.0, -1.0}, {0.5, 0.0}), std::invalid_argument);
  try {
    inverseKinematics(g, {2.5, 0.0});
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("2.5"), std::string::npos) << what;
    EXPECT_NE(what.find("outside"), std::string::npos) << what;
  }
}

TEST(TwoLinkKinematics, ParseElbowBranch) {
  EXPECT_EQ(trajectories::parseElbowBranch("positive"), ElbowBranch::kPositive);
  EXPECT_EQ(trajectories::parseElbowBranch("negative"), ElbowBranch::kNegative);
  EXPECT_STREQ(trajectories::toString(ElbowBranch::kNegative), "negative");
  for (const char* bad : {"up", "Positive", "", "negative "}) {
    try {
      trajectories::parseElbowBranch(bad);
      FAIL() << "accepted " << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("\"") + bad + "\""), std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
