// InverseKinematics on independent closed-form arms: round trips (forward kinematics of the
// solution), the two-link closed form, joint limits (respected, or the refusal naming the joint),
// unreachable points, and the redundant planar arm's least motion against a brute-force search of
// the nearest solution.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "ArmModels.h"
#include "trajectories/InverseKinematics.h"
#include "trajectories/TwoLinkKinematics.h"

namespace {

using trajectories::InverseKinematics;
using trajectories::IkResult;
using trajectories::IkStatus;

TEST(ArmModels, JacobiansMatchFiniteDifferences) {
  const arms::TwoLinkTip two;
  const arms::PlanarChainTip four({0.5, 0.4, 0.3, 0.2});
  const arms::Ur5Tip ur5;
  std::mt19937 rng(5u);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (const trajectories::TipKinematics* k :
       std::initializer_list<const trajectories::TipKinematics*>{&two, &four, &ur5}) {
    for (int trial = 0; trial < 5; ++trial) {
      Eigen::VectorXd q(k->numJoints());
      for (int j = 0; j < q.size(); ++j) q[j] = u(rng);
      Eigen::Vector3d p;
      Eigen::MatrixXd J;
      k->evaluate(q, &p, &J);
      EXPECT_LT((J - arms::numericJacobian(*k, q)).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
  // UR5 zero posture: the published DH table puts the flange at (a2 + a3, −(d4 + d6), d1 − d5)
  // = (−0.81725, −0.19145, −0.005491) m.
  const Eigen::Vector3d p0 = arms::tip(ur5, Eigen::VectorXd::Zero(6));
  EXPECT_LT((p0 - Eigen::Vector3d(-0.81725, -0.19145, -0.005491)).norm(), 1e-15);
}

TEST(InverseKinematics, TwoLinkMatchesTheClosedFormOnItsBranch) {
  const arms::TwoLinkTip arm;
  const InverseKinematics ik(arm);
  std::mt19937 rng(17u);
  std::uniform_real_distribution<double> radius(0.3, 1.9), angle(-3.1, 3.1), noise(-0.2, 0.2);
  for (int trial = 0; trial < 200; ++trial) {
    const double r = radius(rng), phi = angle(rng);
    const Eigen::Vector2d p2(r * std::cos(phi), r * std::sin(phi));
    for (auto branch : {trajectories::ElbowBranch::kPositive, trajectories::ElbowBranch::kNegative}) {
      const Eigen::Vector2d exact = trajectories::inverseKinematics({}, p2, branch);
      // A seed near the solution on its branch.
      const Eigen::VectorXd seed = exact + Eigen::Vector2d(noise(rng), noise(rng));
      const IkResult res = ik.solve(Eigen::Vector3d(p2[0], p2[1], 0.0), seed);
      ASSERT_TRUE(res.converged()) << trajectories::toString(res.status) << " at " << p2.transpose();
      EXPECT_LE(res.residual, 1e-12);
      EXPECT_LT((arms::tip(arm, res.q) - Eigen::Vector3d(p2[0], p2[1], 0)).norm(), 1e-12);
      EXPECT_LT((res.q - exact).cwiseAbs().maxCoeff(), 1e-10) << "r=" << r;
      EXPECT_TRUE(res.leastMotion);
      EXPECT_LT(res.iterations, 30);
    }
  }
}

TEST(InverseKinematics, Ur5RoundTripsWithinTheLimits) {
  const arms::Ur5Tip ur5;
  const InverseKinematics ik(ur5);
  std::mt19937 rng(23u);
  std::uniform_real_distribution<double> u(-3.0, 3.0), noise(-0.3, 0.3);
  int converged = 0;
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::VectorXd qTrue(6), seed(6);
    for (int j = 0; j < 6; ++j) qTrue[j] = u(rng), seed[j] = qTrue[j] + noise(rng);
    const Eigen::Vector3d target = arms::tip(ur5, qTrue);
    const IkResult res = ik.solve(target, seed);
    ASSERT_TRUE(res.converged()) << trial << ": " << trajectories::toString(res.status);
    ++converged;
    EXPECT_LT((arms::tip(ur5, res.q) - target).norm(), 1e-12);
    EXPECT_TRUE((res.q.array() >= ur5.lowerLimits().array()).all());
    EXPECT_TRUE((res.q.array() <= ur5.upperLimits().array()).all());
  }
  EXPECT_EQ(converged, 100);
}

TEST(InverseKinematics, StartsFromSingularPostures) {
  // The stretched two-link arm (θ2 = 0: J has rank 1) and the UR5's zero posture (wrist
  // singular): the damping carries the first steps, then Newton converges.
  const arms::TwoLinkTip arm;
  const IkResult two = InverseKinematics(arm).solve(Eigen::Vector3d(1.0, 0.5, 0), Eigen::Vector2d::Zero());
  ASSERT_TRUE(two.converged());
  EXPECT_LT((arms::tip(arm, two.q) - Eigen::Vector3d(1.0, 0.5, 0)).norm(), 1e-12);
  const arms::Ur5Tip ur5;
  std::mt19937 rng(31u);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd qTrue(6);
    for (int j = 0; j < 6; ++j) qTrue[j] = u(rng);
    const Eigen::Vector3d target = arms::tip(ur5, qTrue);
    const IkResult res = InverseKinematics(ur5).solve(target, Eigen::VectorXd::Zero(6));
    ASSERT_TRUE(res.converged()) << trial << ": " << trajectories::toString(res.status);
    EXPECT_LT((arms::tip(ur5, res.q) - target).norm(), 1e-12);
  }
}

TEST(InverseKinematics, LimitsAreRespectedByTheRedundantArm) {
  // The UR5's base joint limited to [0.28, 0.32] rad around q0's 0.3; a sideways move of 5 cm,
  // which the unlimited least-motion solution makes mostly with the base (to 0.199 rad).
  Eigen::VectorXd lower = Eigen::VectorXd::Constant(6, -2 * M_PI), upper = -lower;
  lower[0] = 0.28;
  upper[0] = 0.32;
  const arms::Ur5Tip ur5(lower, upper), free;
  Eigen::VectorXd q0(6);
  q0 << 0.3, -1.2, 1.4, 0.1, -0.1, 0.0;
  const Eigen::Vector3d target =
      arms::tip(free, q0) + 0.05 * Eigen::Vector3d(-std::sin(0.3), std::cos(0.3), 0.0);
  const IkResult unlimited = InverseKinematics(free).solve(target, q0);
  ASSERT_TRUE(unlimited.converged());
  EXPECT_LT(unlimited.q[0], 0.25);
  const IkResult res = InverseKinematics(ur5).solve(target, q0);
  ASSERT_TRUE(res.converged()) << trajectories::toString(res.status);
  EXPECT_TRUE(res.leastMotion);
  EXPECT_LT((arms::tip(ur5, res.q) - target).norm(), 1e-12);
  EXPECT_TRUE((res.q.array() >= lower.array()).all()) << res.q.transpose();
  EXPECT_TRUE((res.q.array() <= upper.array()).all()) << res.q.transpose();
  EXPECT_EQ(res.q[0], 0.28);  // on its bound, exactly
  // KKT over the other joints: (q − q0) restricted to them lies in the row space of their J.
  Eigen::Vector3d p;
  Eigen::MatrixXd J;
  ur5.evaluate(res.q, &p, &J);
  const Eigen::MatrixXd Jf = J.rightCols(5);
  const Eigen::VectorXd d = (res.q - q0).tail(5);
  const Eigen::VectorXd row = Jf.transpose() * (Jf * Jf.transpose()).ldlt().solve(Jf * d);
  EXPECT_LT((d - row).norm(), 1e-10);
  // The bound is really active: with the base free, the least-motion direction from here points
  // out of [0.28, 0.32] (towards the unlimited solution).
  const Eigen::VectorXd dAll = res.q - q0;
  const Eigen::VectorXd step = trajectories::pseudoInverseSolve(J, J * dAll) - dAll;
  EXPECT_LT(step[0], 0.0);
}

TEST(InverseKinematics, RefusesAPointThatNeedsAJointBeyondItsLimit) {
  // Elbow limited to [0.2, 1.0] rad: (1.9, 0) needs θ2 = 2 acos(0.95) ≈ 0.635 (allowed), but
  // (0.6, 0) needs θ2 = 2 acos(0.3) ≈ 2.53 on the positive branch.
  const arms::TwoLinkTip arm({}, Eigen::Vector2d(-M_PI, 0.2), Eigen::Vector2d(M_PI, 1.0));
  const InverseKinematics ik(arm);
  const IkResult ok = ik.solve(Eigen::Vector3d(1.9, 0, 0), Eigen::Vector2d(0.0, 0.5));
  ASSERT_TRUE(ok.converged());
  EXPECT_NEAR(ok.q[1], 2 * std::acos(0.95), 1e-10);
  const IkResult bad = ik.solve(Eigen::Vector3d(0.6, 0, 0), Eigen::Vector2d(0.0, 0.5));
  EXPECT_EQ(bad.status, IkStatus::kJointLimit);
  EXPECT_EQ(bad.limitingJoint, 1);
  EXPECT_NEAR(bad.limitingValue, 2 * std::acos(0.3), 1e-9);
  EXPECT_GT(bad.residual, 1e-3);
  EXPECT_LE(bad.q[1], 1.0);  // the best posture found stays within the limits
  EXPECT_GE(bad.q[1], 0.2);
}

TEST(InverseKinematics, ReportsUnreachablePoints) {
  const arms::TwoLinkTip arm;
  const InverseKinematics ik(arm);
  // Beyond the reach of 2 m: ends stretched towards it, residual the gap 0.5 m.
  const IkResult far = ik.solve(Eigen::Vector3d(2.5, 0, 0), Eigen::Vector2d(0.3, 0.5));
  EXPECT_EQ(far.status, IkStatus::kUnreachable);
  EXPECT_NEAR(far.residual, 0.5, 1e-6);
  // Out of the arm's plane.
  const IkResult off = ik.solve(Eigen::Vector3d(1.0, 0.5, 0.1), Eigen::Vector2d(0.3, 0.5));
  EXPECT_EQ(off.status, IkStatus::kUnreachable);
  EXPECT_NEAR(off.residual, 0.1, 1e-9);
  // The UR5 reaches about 0.95 m from its shoulder: 3 m is out.
  const arms::Ur5Tip ur5;
  const IkResult ur = InverseKinematics(ur5).solve(Eigen::Vector3d(3, 0, 0), Eigen::VectorXd::Constant(6, 0.3));
  EXPECT_EQ(ur.status, IkStatus::kUnreachable);
  EXPECT_GT(ur.residual, 1.0);
  EXPECT_THROW(ik.solve(Eigen::Vector3d(NAN, 0, 0), Eigen::Vector2d(0, 1)), std::invalid_argument);
  EXPECT_THROW(ik.solve(Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)), std::invalid_argument);
}

// The nearest solution to q0 on the planar 4-link arm, by brute force: the solution set is
// parametrised by (q1, q2) (the last two links then solve a two-link problem in closed form, on
// q0's elbow branch); |q − q0|² is minimised over (q1, q2) by a compass search down to 1e-12 rad.
Eigen::VectorXd nearestByBruteForce(const std::vector<double>& l, const Eigen::Vector2d& target,
                                    const Eigen::VectorXd& q0) {
  const trajectories::ArmGeometry tail{l[2], l[3]};
  const auto branch = q0[3] > 0 ? trajectories::ElbowBranch::kPositive
                                : trajectories::ElbowBranch::kNegative;
  auto complete = [&](double q1, double q2, Eigen::VectorXd* q) {
    const double a1 = q1, a2 = q1 + q2;
    const Eigen::Vector2d elbow(l[0] * std::cos(a1) + l[1] * std::cos(a2),
                                l[0] * std::sin(a1) + l[1] * std::sin(a2));
    // Two-link IK of the rest, relative to the second link's direction a2.
    const Eigen::Vector2d rel = Eigen::Rotation2Dd(-a2) * (target - elbow);
    if (rel.norm() >= trajectories::maxReach(tail) || rel.norm() <= trajectories::minReach(tail)) {
      return false;  // the last two links cannot close the chain from here
    }
    const Eigen::Vector2d qt = trajectories::inverseKinematics(tail, rel, branch);
    *q << q1, q2, qt[0], qt[1];
    // Same turn of q3 as q0 (the closed form wraps it to [−π, π]).
    (*q)[2] += 2 * M_PI * std::round((q0[2] - (*q)[2]) / (2 * M_PI));
    return true;
  };
  Eigen::VectorXd q(4), best(4);
  double x = q0[0], y = q0[1];
  if (!complete(x, y, &best)) ADD_FAILURE() << "q0 (q1, q2) cannot reach the target";
  double fBest = (best - q0).squaredNorm();
  for (double step = 0.05; step > 1e-12;) {
    bool improved = false;
    for (const auto& d : {Eigen::Vector2d(1, 0), Eigen::Vector2d(-1, 0), Eigen::Vector2d(0, 1),
                          Eigen::Vector2d(0, -1), Eigen::Vector2d(1, 1), Eigen::Vector2d(-1, -1),
                          Eigen::Vector2d(1, -1), Eigen::Vector2d(-1, 1)}) {
      if (!complete(x + step * d[0], y + step * d[1], &q)) continue;
      const double f = (q - q0).squaredNorm();
      if (f < fBest) {
        fBest = f, best = q, x += step * d[0], y += step * d[1], improved = true;
        break;
      }
    }
    if (!improved) step *= 0.5;
  }
  return best;
}

TEST(InverseKinematics, RedundantArmMovesLeastFromThePreviousPosture) {
  const std::vector<double> l{0.5, 0.4, 0.3, 0.2};
  const arms::PlanarChainTip arm(l);
  const InverseKinematics ik(arm);
  std::mt19937 rng(29u);
  std::uniform_real_distribution<double> u(-1.5, 1.5), elbow(0.4, 2.0), dir(-M_PI, M_PI);
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd q0(4);
    q0 << u(rng), u(rng), u(rng), elbow(rng);
    const double a = dir(rng);
    const Eigen::Vector3d p0 = arms::tip(arm, q0);
    const Eigen::Vector3d target = p0 + 0.02 * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
    const IkResult res = ik.solve(target, q0);
    ASSERT_TRUE(res.converged());
    ASSERT_TRUE(res.leastMotion);
    EXPECT_LT((arms::tip(arm, res.q) - target).norm(), 1e-12);
    // KKT of min |q − q0| s.t. p(q) = target: q − q0 lies in the row space of J(q).
    Eigen::Vector3d p;
    Eigen::MatrixXd J;
    arm.evaluate(res.q, &p, &J);
    const Eigen::MatrixXd J2 = J.topRows(2);
    const Eigen::VectorXd d = res.q - q0;
    const Eigen::VectorXd rowPart = J2.transpose() * (J2 * J2.transpose()).ldlt().solve(J2 * d);
    EXPECT_LT((d - rowPart).norm(), 1e-12 * 100);
    // The brute-force nearest solution agrees.
    const Eigen::VectorXd brute = nearestByBruteForce(l, target.head<2>(), q0);
    EXPECT_LT((res.q - brute).cwiseAbs().maxCoeff(), 1e-6) << res.q.transpose() << " vs "
                                                           << brute.transpose();
    EXPECT_LE(d.norm(), (brute - q0).norm() + 1e-12);
    // The first-order minimum-norm step q0 + J⁺Δp alone misses it by the curvature term
    // (~|Δq|²): the least-motion phase did real work.
    Eigen::MatrixXd J0;
    arm.evaluate(q0, &p, &J0);
    const Eigen::VectorXd linear = q0 + trajectories::pseudoInverseSolve(J0, target - p0);
    EXPECT_GT((linear - brute).norm(), 1e-5);
  }
}

}  // namespace
