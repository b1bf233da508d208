// PathReference: the two-link arm's circle reproduces ArmCircleReference (the `arm-circle`
// reference) at every sample time; interpolation between grid points; the UR5 on a circle and a
// line; minimum-norm rates on the redundant arm; refusals naming the time, point and joint.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "ArmModels.h"
#include "trajectories/PathReference.h"
#include "trajectories/TaskCircle.h"

namespace {

using trajectories::PathGrid;
using trajectories::PathReference;

const double kPi = std::acos(-1.0);

PathGrid grid(double dt, int m, double end) {
  PathGrid g;
  g.dt = dt;
  g.samplesPerPoint = m;
  g.endTime = end;
  return g;
}

TEST(PathReference, TwoLinkCircleReproducesArmCircleReference) {
  const double dt = 1e-3, duration = 2 * kPi + 0.05;  // one turn plus a horizon
  const trajectories::ArmCircleReference arm(trajectories::CircleSpec{}, trajectories::ArmGeometry{},
                                             trajectories::ElbowBranch::kPositive, duration);
  Eigen::VectorXd x0;
  arm.evaluate(0.0, &x0);
  const arms::TwoLinkTip tip;
  const PathReference ref(trajectories::parseTaskPath("circle:1,0,0,0.5"), tip, {"shoulder", "elbow"},
                          x0.head(2), grid(dt, 1, duration));
  EXPECT_EQ(ref.size(), 4);
  EXPECT_EQ(ref.numGridPoints(), static_cast<int>(std::ceil(duration / dt)) + 1);
  EXPECT_LE(ref.maxResidual(), 1e-12);
  Eigen::VectorXd x, xa, qdd;
  double maxQ = 0, maxRate = 0, maxAcc = 0, maxIk = 0;
  const int samples = static_cast<int>(duration / dt);
  for (int k = 0; k <= samples; ++k) {
    const double t = static_cast<double>(k) * dt;  // as ClosedLoop forms sample times
    ref.evaluate(t, &x);
    arm.evaluate(t, &xa);
    maxQ = std::max(maxQ, (x.head(2) - xa.head(2)).cwiseAbs().maxCoeff());
    maxRate = std::max(maxRate, (x.tail(2) - xa.tail(2)).cwiseAbs().maxCoeff());
    ref.jointAcceleration(t, &qdd);
    maxAcc = std::max(maxAcc, (qdd - arm.jointAcceleration(t)).cwiseAbs().maxCoeff());
    // The IK of the circle point equals the closed form on the positive branch.
    const Eigen::Vector2d closed = trajectories::inverseKinematics({}, arm.endEffector(t));
    maxIk = std::max(maxIk, std::abs(std::remainder(x[0] - closed[0], 2 * kPi)) +
                                std::abs(x[1] - closed[1]));
    EXPECT_LT((ref.taskPoint(t).head(2) - arm.endEffector(t)).norm(), 1e-15);
  }
  RecordProperty("max_q_error_rad", std::to_string(maxQ));
  RecordProperty("max_rate_error_rad_per_s", std::to_string(maxRate));
  std::printf("arm-circle reference: max |q - q_arm| %.3g rad, |qd - qd_arm| %.3g rad/s, "
              "|qdd - qdd_arm| %.3g rad/s^2\n", maxQ, maxRate, maxAcc);
  EXPECT_LT(maxQ, 1e-12);
  EXPECT_LT(maxRate, 1e-12);
  EXPECT_LT(maxIk, 1e-10);
  EXPECT_LT(maxAcc, 1e-8);  // J̇q̇ by central differences: ~1e-10 expected
}

TEST(PathReference, HermiteBetweenGridPointsIsExactAtThemAndSmooth) {
  const double dt = 1e-3;
  const trajectories::ArmCircleReference arm(trajectories::CircleSpec{}, trajectories::ArmGeometry{},
                                             trajectories::ElbowBranch::kPositive, 3.0);
  Eigen::VectorXd x0, x, xa, xp, xm;
  arm.evaluate(0.0, &x0);
  const arms::TwoLinkTip tip;
  const PathReference ref(trajectories::parseTaskPath("circle:1,0,0,0.5"), tip, {"a", "b"},
                          x0.head(2), grid(dt, 10, 3.0));
  EXPECT_EQ(ref.numGridPoints(), 301);
  double maxQBetween = 0.0, maxRateBetween = 0.0;
  for (int k = 0; k <= 3000; ++k) {
    const double t = static_cast<double>(k) * dt;
    ref.evaluate(t, &x);
    if (k % 10 == 0) {
      EXPECT_EQ(x.head(2), ref.gridPositions().col(k / 10)) << t;  // exactly the grid values
      EXPECT_EQ(x.tail(2), ref.gridVelocities().col(k / 10)) << t;
    }
    arm.evaluate(t, &xa);
    maxQBetween = std::max(maxQBetween, (x - xa).head(2).cwiseAbs().maxCoeff());
    maxRateBetween = std::max(maxRateBetween, (x - xa).tail(2).cwiseAbs().maxCoeff());
  }
  // Cubic Hermite error bounds: |q − H| ≤ h⁴/384 · max|q⁗| and |q̇ − H'| ≤ √3/216 · h³ · max|q⁗|,
  // with q⁗ of the exact reference estimated by second differences of its q̈.
  double m4 = 0.0;
  for (double t = 1e-3; t < 3.0; t += 1e-3) {
    const Eigen::Vector2d d4 = (arm.jointAcceleration(t + 1e-3) - 2 * arm.jointAcceleration(t) +
                                arm.jointAcceleration(t - 1e-3)) / 1e-6;
    m4 = std::max(m4, d4.cwiseAbs().maxCoeff());
  }
  const double hg = 10 * dt;
  EXPECT_LT(maxQBetween, 1.1 * std::pow(hg, 4) / 384 * m4 + 1e-14);
  EXPECT_LT(maxRateBetween, 1.1 * std::sqrt(3.0) / 216 * std::pow(hg, 3) * m4 + 1e-14);
  EXPECT_GT(maxRateBetween, 1e-3 * std::sqrt(3.0) / 216 * std::pow(hg, 3) * m4);  // not exact: interpolated
  // q̇_d is the time derivative of q_d, also off the grid.
  const double h = 1e-7;
  for (double t : {0.0123, 1.0051, 2.5557}) {
    ref.evaluate(t, &x);
    ref.evaluate(t + h, &xp);
    ref.evaluate(t - h, &xm);
    EXPECT_LT(((xp.head(2) - xm.head(2)) / (2 * h) - x.tail(2)).norm(), 1e-7);
  }
  // Held at rest beyond the grid.
  ref.evaluate(3.5, &x);
  EXPECT_EQ(x.head(2), ref.gridPositions().rightCols(1));
  EXPECT_EQ(x.tail(2), Eigen::Vector2d::Zero());
}

TEST(PathReference, Ur5FollowsACircleAndALine) {
  const arms::Ur5Tip ur5;
  const std::vector<std::string> names{"j1", "j2", "j3", "j4", "j5", "j6"};
  Eigen::VectorXd seed(6);
  seed << 0.0, -1.2, 1.6, -1.9, -1.57, 0.0;
  const Eigen::Vector3d p0 = arms::tip(ur5, seed);
  const std::string circle = "circle:" + std::to_string(p0[0] - 0.15) + "," +
                             std::to_string(p0[1]) + "," + std::to_string(p0[2]) + ",0.15,0,0,1,4";
  for (const std::string& spec :
       {circle, std::string("line:") + std::to_string(p0[0]) + "," + std::to_string(p0[1]) + "," +
                    std::to_string(p0[2]) + ",-0.3,-0.4,0.2,2"}) {
    const PathReference ref(trajectories::parseTaskPath(spec), ur5, names, seed,
                            grid(1e-3, 1, 4.2));
    EXPECT_LE(ref.maxResidual(), 1e-12) << spec;
    Eigen::Vector3d p, v;
    Eigen::MatrixXd J;
    double maxJump = 0.0;
    for (int k = 0; k < ref.numGridPoints(); ++k) {
      const double t = ref.gridTime(k);
      const Eigen::VectorXd q = ref.gridPositions().col(k);
      ur5.evaluate(q, &p, &J);
      EXPECT_LT((p - ref.taskPoint(t)).norm(), 1e-12);
      ref.path().evaluate(t, &p, &v);
      EXPECT_LT((J * ref.gridVelocities().col(k) - v).norm(), 1e-12);  // J q̇ = ṗ
      if (k > 0) {
        maxJump = std::max(maxJump, (q - ref.gridPositions().col(k - 1)).cwiseAbs().maxCoeff());
      }
    }
    EXPECT_LT(maxJump, 0.01) << spec;  // a continuous posture, no branch switch
  }
}

// The UR5 is redundant for a tip position: the least-motion postures q_k follow the minimum-norm
// rates q̇ = J⁺ṗ to first order in the grid step only (documented in PathReference.h): their
// differences differ from the rates by O(step), in J's null space.
TEST(PathReference, RedundantPosturesFollowTheRatesToFirstOrderInTheStep) {
  const arms::Ur5Tip ur5;
  Eigen::VectorXd seed(6);
  seed << 0.0, -1.2, 1.6, -1.9, -1.57, 0.0;
  const Eigen::Vector3d p0 = arms::tip(ur5, seed);
  double mismatch[2];
  for (int i = 0; i < 2; ++i) {
    const double dt = i == 0 ? 1e-3 : 5e-4;
    const PathReference ref(std::make_unique<trajectories::CirclePath>(
                                Eigen::Vector3d(p0[0] - 0.15, p0[1], p0[2]), 0.15,
                                Eigen::Vector3d(0, 0, 1), 4.0),
                            ur5, {"j1", "j2", "j3", "j4", "j5", "j6"}, seed, grid(dt, 1, 4.0));
    const Eigen::MatrixXd& Q = ref.gridPositions();
    const Eigen::MatrixXd& V = ref.gridVelocities();
    mismatch[i] = 0.0;
    Eigen::Vector3d p;
    Eigen::MatrixXd J;
    for (int k = 0; k + 1 < Q.cols(); ++k) {
      const Eigen::VectorXd diff = (Q.col(k + 1) - Q.col(k)) / dt - 0.5 * (V.col(k) + V.col(k + 1));
      mismatch[i] = std::max(mismatch[i], diff.cwiseAbs().maxCoeff());
      // In task space the two agree to second order: J (q_{k+1} − q_k)/dt ≈ ṗ at mid-step.
      ur5.evaluate(0.5 * (Q.col(k) + Q.col(k + 1)), &p, &J);
      Eigen::Vector3d pm, vm;
      ref.path().evaluate(ref.gridTime(k) + 0.5 * dt, &pm, &vm);
      EXPECT_LT((J * (Q.col(k + 1) - Q.col(k)) / dt - vm).norm(), 1e-5 * (dt / 1e-3) * (dt / 1e-3));
    }
  }
  std::printf("UR5 circle: max |(q_k+1 - q_k)/dt - mean qd| = %.3g rad/s at 1 ms, %.3g at 0.5 ms\n",
              mismatch[0], mismatch[1]);
  EXPECT_LT(mismatch[0], 1e-4);  // small against |q̇| ≈ 0.84 rad/s
  EXPECT_NEAR(mismatch[0] / mismatch[1], 2.0, 0.2);  // first order in the step
}

TEST(PathReference, RedundantArmRatesAreMinimumNorm) {
  const arms::PlanarChainTip arm({0.5, 0.4, 0.3, 0.2});
  Eigen::VectorXd seed(4);
  seed << 0.2, 0.5, 0.6, 0.8;
  const Eigen::Vector3d p0 = arms::tip(arm, seed);
  const std::string spec = "circle:" + std::to_string(p0[0] - 0.1) + "," + std::to_string(p0[1]) +
                           ",0,0.1";
  const PathReference ref(trajectories::parseTaskPath(spec), arm, {"a", "b", "c", "d"}, seed,
                          grid(1e-3, 5, 1.0));
  Eigen::Vector3d p, v;
  Eigen::MatrixXd J;
  for (int k = 0; k < ref.numGridPoints(); k += 7) {
    arm.evaluate(ref.gridPositions().col(k), &p, &J);
    ref.path().evaluate(ref.gridTime(k), &p, &v);
    const Eigen::VectorXd qd = ref.gridVelocities().col(k);
    EXPECT_LT((J * qd - v).norm(), 1e-12);
    // Minimum norm: q̇ lies in the row space of J (orthogonal to its null space).
    const Eigen::MatrixXd J2 = J.topRows(2);
    const Eigen::VectorXd row = J2.transpose() * (J2 * J2.transpose()).ldlt().solve(J2 * qd);
    EXPECT_LT((qd - row).norm(), 1e-12);
  }
}

TEST(PathReference, FromAPathFileAndOnAOnePointGrid) {
  // A straight segment in a file, sampled unevenly: the tip follows the spline through it.
  const std::string file = std::string(LPCTL_BINARY_DIR) + "/path-reference-test.csv";
  {
    std::ofstream f(file);
    f << "t,x,y,z\n0,1.5,0,0\n0.3,1.4,0.1,0\n1.0,1.1,0.4,0\n1.2,1.0,0.5,0\n";
  }
  const arms::TwoLinkTip arm;
  const Eigen::Vector2d start = trajectories::inverseKinematics({}, Eigen::Vector2d(1.5, 0));
  const PathReference ref(trajectories::parseTaskPath(file), arm, {"a", "b"}, start,
                          grid(1e-3, 1, 1.5));
  std::remove(file.c_str());
  Eigen::Vector3d p;
  for (int k = 0; k < ref.numGridPoints(); ++k) {
    arm.evaluate(ref.gridPositions().col(k), &p, nullptr);
    EXPECT_LT((p - ref.taskPoint(ref.gridTime(k))).norm(), 1e-12);
    if (ref.gridTime(k) <= 1.2) {
      EXPECT_NEAR(p[0] + p[1], 1.5, 1e-12);  // on the line x + y = 1.5
    }
  }
  // After the file's last row the point is held: the joints come to rest there.
  EXPECT_LT(ref.gridVelocities().rightCols(1).norm(), 1e-15);
  EXPECT_LT((ref.taskPoint(1.5) - Eigen::Vector3d(1.0, 0.5, 0)).norm(), 1e-15);
  // endTime 0: a single grid point, x_d(0) with its rates, at rest elsewhere.
  const PathReference one(trajectories::parseTaskPath("circle:1,0,0,0.5"), arm, {"a", "b"}, start,
                          grid(1e-3, 1, 0.0));
  EXPECT_EQ(one.numGridPoints(), 1);
  Eigen::VectorXd x;
  one.evaluate(0.0, &x);
  EXPECT_LT((x.head(2) - start).norm(), 1e-12);
  EXPECT_GT(x.tail(2).norm(), 0.1);
  one.evaluate(0.5, &x);
  EXPECT_EQ(x.tail(2), Eigen::Vector2d::Zero());
}

TEST(PathReference, AJointOnItsLimitIsHeldAndTheOthersCarryThePath) {
  // The UR5 with its base limited to [−0.05, 0.05] rad, the tip on a sideways line: the base
  // reaches its bound on the way and stays there at rest while the others move the tip on.
  Eigen::VectorXd lower = Eigen::VectorXd::Constant(6, -2 * M_PI), upper = -lower;
  lower[0] = -0.05;
  upper[0] = 0.05;
  const arms::Ur5Tip ur5(lower, upper), free;
  Eigen::VectorXd seed(6);
  seed << 0.0, -1.2, 1.6, -1.9, -1.57, 0.0;
  const Eigen::Vector3d p0 = arms::tip(free, seed);
  // 8 cm: the base reaches its bound after ~4 cm; much farther (~11 cm) the wrist joint 5
  // would pass 0, where the arm with its base locked loses the sideways direction.
  const Eigen::Vector3d p1 = p0 + Eigen::Vector3d(0.0, -0.08, 0.0);
  std::ostringstream spec;
  spec.precision(17);
  spec << "line:" << p0[0] << "," << p0[1] << "," << p0[2] << "," << p1[0] << "," << p1[1] << ","
       << p1[2] << ",2";
  const PathReference ref(trajectories::parseTaskPath(spec.str()), ur5,
                          {"j1", "j2", "j3", "j4", "j5", "j6"}, seed, grid(1e-3, 1, 2.0));
  int onBound = 0;
  Eigen::Vector3d p, v;
  Eigen::MatrixXd J;
  for (int k = 0; k < ref.numGridPoints(); ++k) {
    const Eigen::VectorXd q = ref.gridPositions().col(k), qd = ref.gridVelocities().col(k);
    EXPECT_GE(q[0], -0.05);
    EXPECT_LE(q[0], 0.05);
    ur5.evaluate(q, &p, &J);
    ref.path().evaluate(ref.gridTime(k), &p, &v);
    EXPECT_LT((J * qd - v).norm(), 1e-12);  // the other joints still produce ṗ
    if (std::abs(q[0]) == 0.05) {
      ++onBound;
      EXPECT_EQ(qd[0], 0.0) << "t=" << ref.gridTime(k);  // held on its bound
      EXPECT_EQ(ref.gridAccelerations()(0, k), 0.0);
    }
  }
  EXPECT_GT(onBound, 100);  // the bound was really reached, for a good part of the line
}

std::string errorOf(const std::string& spec, const trajectories::TipKinematics& k,
                    const std::vector<std::string>& names, const Eigen::VectorXd& seed) {
  try {
    PathReference(trajectories::parseTaskPath(spec), k, names, seed, grid(1e-3, 1, 2 * kPi));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(PathReference, RefusesPathsOutOfReachOrBeyondLimits) {
  const arms::TwoLinkTip arm;
  // Centre (1.2, 0), radius 1: out of the 2 m reach at t = 0 (point 2.2, 0, 0).
  std::string m = errorOf("circle:1.2,0,0,1", arm, {"shoulder", "elbow"}, Eigen::Vector2d(0, 1));
  EXPECT_EQ(m.rfind("--path circle:1.2,0,0,1: the path leaves the reachable set at t = 0 s "
                    "(point 2.2, 0, 0 m: residual 0.2",
                    0),
            0u)
      << m;
  // Starting inside and leaving later: centre (1, 0), radius 1.2, reach exceeded around t = 0
  // only, so start the circle at the far side with a normal −z (clockwise) — use a line instead.
  m = errorOf("line:1,0,0,2.5,0,0,2", arm, {"shoulder", "elbow"}, Eigen::Vector2d(0.5, 1.0));
  EXPECT_NE(m.find("the path leaves the reachable set at t = "), std::string::npos) << m;
  const double tLeave = std::stod(m.substr(m.find("at t = ") + 7));
  EXPECT_GT(tLeave, 0.5);
  EXPECT_LT(tLeave, 2.0);
  // Elbow limited to [0.2, 1.2]: the circle around (1, 0) of radius 0.5 needs θ2 up to
  // 2 acos(0.25) ≈ 2.64 rad at its near point (0.5, 0) at t = π s.
  const arms::TwoLinkTip limited({}, Eigen::Vector2d(-10, 0.2), Eigen::Vector2d(10, 1.2));
  const Eigen::Vector2d start = trajectories::inverseKinematics({}, Eigen::Vector2d(1.5, 0));
  m = errorOf("circle:1,0,0,0.5", limited, {"shoulder", "elbow"}, start);
  EXPECT_EQ(m.rfind("--path circle:1,0,0,0.5: the path needs joint 'elbow' beyond its limit at t = ", 0),
            0u)
      << m;
  EXPECT_NE(m.find("limits [0.2, 1.2]"), std::string::npos) << m;
  // Bad arguments.
  EXPECT_THROW(PathReference(trajectories::parseTaskPath("circle:1,0,0,0.5"), arm, {"a"},
                             Eigen::Vector2d(0, 1), grid(1e-3, 1, 1.0)),
               std::invalid_argument);
  EXPECT_THROW(PathReference(trajectories::parseTaskPath("circle:1,0,0,0.5"), arm, {"a", "b"},
                             Eigen::Vector2d(0, 1), grid(0.0, 1, 1.0)),
               std::invalid_argument);
  EXPECT_THROW(PathReference(trajectories::parseTaskPath("circle:1,0,0,0.5"), arm, {"a", "b"},
                             Eigen::Vector2d(0, 1), grid(1e-3, 0, 1.0)),
               std::invalid_argument);
}

}  // namespace
