// ForwardDynamics::kOperator (issue 20): the multibody plants' derivatives from Simbody's forward-
// dynamics operator after realizing only the matter subsystem (dynamics/detail/
// OperatorDynamics.h), against System::realize(Stage::Acceleration) of the same System:
// (a) ẋ at random times, states, inputs and disturbances of the two-link arm, the UR5
// (models/ur5.urdf, gravity), the cart-pole (models/cartpole.urdf, one actuated joint) and a
// spatial robot with damping on every joint and gravity off the axes; (b) whole trajectories,
// integrator statistics and the models after them, for those plants and the point mass; (c)
// the kinematics-only matter stages (kOperator) against Simbody's own stage realizations
// (kOperatorRealizedStages): derivatives, trajectories and every query bitwise equal.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <ostream>
#include <random>
#include <string>

#include "dynamics/InputDisturbance.h"
#include "dynamics/MultibodyPlant.h"
#include "dynamics/PointMass.h"
#include "dynamics/TwoLinkArm.h"
#include "dynamics/robot/UrdfReader.h"
#include "RobotModels.h"

namespace {

using dynamics::ForwardDynamics;
using dynamics::IntegratorSettings;
using dynamics::LinearModel;
using dynamics::MultibodyPlant;
using dynamics::MultibodyPlantOptions;
using dynamics::Plant;

std::string modelPath(const std::string& file) {
  return std::string(LPCTL_SOURCE_DIR) + "/models/" + file;
}

IntegratorSettings with(ForwardDynamics how) {
  IntegratorSettings s;
  s.forwardDynamics = how;
  return s;
}

struct Robot {
  const char* name;
  std::function<MultibodyPlant(IntegratorSettings)> make;
};

const Robot kRobots[] = {
    {"arm", [](IntegratorSettings s) { return MultibodyPlant(dynamics::TwoLinkArm({}, s)); }},
    {"ur5",
     [](IntegratorSettings s) {
       return MultibodyPlant(dynamics::readUrdfFile(modelPath("ur5.urdf")), {}, s);
     }},
    {"cartpole",
     [](IntegratorSettings s) {
       MultibodyPlantOptions o;
       o.actuatedJoints = {0};
       return MultibodyPlant(dynamics::readUrdfFile(modelPath("cartpole.urdf")), o, s);
     }},
    {"spatial-damped",
     [](IntegratorSettings s) {
       dynamics::RobotDescription d = robottest::spatialRobot();
       for (size_t j = 0; j < d.joints.size(); ++j) d.joints[j].damping = 0.1 + 0.05 * double(j);
       MultibodyPlantOptions o;
       o.gravity = Eigen::Vector3d(1.5, -2.0, -9.0);
       return MultibodyPlant(d, o, s);
     }},
};

void PrintTo(const Robot& r, std::ostream* os) { *os << r.name; }

const char* const kDisturbances[] = {"none", "const:0.5", "sin:0.7:5", "random:0.3",
                                     "step:0.0525:1"};

double maxAbs(const Eigen::VectorXd& v) { return v.cwiseAbs().maxCoeff(); }

class OperatorDynamics : public ::testing::TestWithParam<Robot> {};

TEST_P(OperatorDynamics, DerivativeEqualsRealizeAccelerationToRounding) {
  MultibodyPlant plant = GetParam().make({});
  const int n = plant.numJoints(), r = plant.numInputs();
  std::mt19937 rng(20);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), speed(-3.0, 3.0), torque(-20, 20),
      time(0.0, 2.0);
  int bitwise = 0, trials = 0;
  for (const char* spec : kDisturbances) {
    plant.setDisturbance(dynamics::parseInputDisturbance(spec, r, 7));
    for (int trial = 0; trial < 20; ++trial, ++trials) {
      Eigen::VectorXd x(2 * n), u(r);
      for (int i = 0; i < n; ++i) x[i] = angle(rng);
      for (int i = 0; i < n; ++i) x[n + i] = speed(rng);
      for (int i = 0; i < r; ++i) u[i] = torque(rng);
      const double t = time(rng);
      const long k = static_cast<long>(t / 1e-3);
      const Eigen::VectorXd fast = plant.derivativeAt(t, x, u, k, ForwardDynamics::kOperator);
      const Eigen::VectorXd exact = plant.derivativeAt(t, x, u, k, ForwardDynamics::kRealize);
      ASSERT_TRUE(exact.allFinite());
      // q̇ = u exactly; q̈ to a few ulps of its size (the force sums may associate differently).
      ASSERT_EQ(fast.head(n), x.tail(n)) << spec;
      ASSERT_EQ(exact.head(n), x.tail(n)) << spec;
      ASSERT_LE(maxAbs(fast - exact), 1e-14 * std::max(1.0, maxAbs(exact)))
          << GetParam().name << " " << spec << " x = " << x.transpose() << " u = " << u.transpose();
      if (fast == exact) ++bitwise;
    }
  }
  RecordProperty("bitwise_equal", std::to_string(bitwise) + " of " + std::to_string(trials));
}

// kOperator realizes the matter's stages as kinematics only (detail::MatterStages::
// kKinematicsOnly) on these trees; kOperatorRealizedStages through Simbody's own stage bodies.
// Same Simbody arithmetic, so the derivatives must be bitwise equal on random states.
TEST_P(OperatorDynamics, KinematicsOnlyStagesGiveBitwiseTheRealizedStagesDerivative) {
  MultibodyPlant plant = GetParam().make({});
  const int n = plant.numJoints(), r = plant.numInputs();
  std::mt19937 rng(2020);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), speed(-3.0, 3.0), torque(-20, 20),
      time(0.0, 2.0);
  for (const char* spec : kDisturbances) {
    plant.setDisturbance(dynamics::parseInputDisturbance(spec, r, 7));
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::VectorXd x(2 * n), u(r);
      for (int i = 0; i < n; ++i) x[i] = angle(rng);
      for (int i = 0; i < n; ++i) x[n + i] = speed(rng);
      for (int i = 0; i < r; ++i) u[i] = torque(rng);
      const double t = time(rng);
      const long k = static_cast<long>(t / 1e-3);
      // Alternate the order so that neither path starts from the other's realizations.
      const bool kinematicsFirst = trial % 2 == 0;
      const ForwardDynamics a = kinematicsFirst ? ForwardDynamics::kOperator
                                                : ForwardDynamics::kOperatorRealizedStages;
      const ForwardDynamics b = kinematicsFirst ? ForwardDynamics::kOperatorRealizedStages
                                                : ForwardDynamics::kOperator;
      const Eigen::VectorXd first = plant.derivativeAt(t, x, u, k, a);
      const Eigen::VectorXd second = plant.derivativeAt(t, x, u, k, b);
      ASSERT_TRUE(first.allFinite());
      ASSERT_EQ(first, second) << GetParam().name << " " << spec << " x = " << x.transpose();
    }
  }
}

// Every query the controllers use, on two plants stepped the same way, one per stage path.
void expectQueriesBitwiseEqual(const MultibodyPlant& a, const MultibodyPlant& b,
                               const Eigen::VectorXd& elsewhere) {
  EXPECT_EQ(a.state(), b.state());
  EXPECT_EQ(a.massMatrix(), b.massMatrix());
  EXPECT_EQ(a.coriolis(), b.coriolis());
  EXPECT_EQ(a.gravityForces(), b.gravityForces());
  EXPECT_EQ(a.kineticEnergy(), b.kineticEnergy());
  EXPECT_EQ(a.potentialEnergy(), b.potentialEnergy());
  EXPECT_EQ(a.massMatrixAt(elsewhere), b.massMatrixAt(elsewhere));
  EXPECT_EQ(a.coriolisAt(elsewhere), b.coriolisAt(elsewhere));
  EXPECT_EQ(a.kineticEnergyAt(elsewhere), b.kineticEnergyAt(elsewhere));
  for (int f = 0; f < static_cast<int>(a.description().frames.size()); ++f) {
    EXPECT_EQ(a.framePosition(f), b.framePosition(f)) << f;
    EXPECT_EQ(a.frameJacobian(f), b.frameJacobian(f)) << f;
    EXPECT_EQ(a.frameVelocity(f), b.frameVelocity(f)) << f;
    EXPECT_EQ(a.framePositionAt(elsewhere, f), b.framePositionAt(elsewhere, f)) << f;
    EXPECT_EQ(a.frameJacobianAt(elsewhere, f), b.frameJacobianAt(elsewhere, f)) << f;
    EXPECT_EQ(a.frameVelocityAt(elsewhere, f), b.frameVelocityAt(elsewhere, f)) << f;
  }
  LinearModel ma, mb;
  a.model(&ma);
  b.model(&mb);
  EXPECT_EQ(Eigen::MatrixXd(ma.A), Eigen::MatrixXd(mb.A));
  EXPECT_EQ(ma.B, mb.B);
  EXPECT_EQ(ma.g, mb.g);
  a.modelAt(elsewhere, &ma);
  b.modelAt(elsewhere, &mb);
  EXPECT_EQ(ma.B, mb.B);
  EXPECT_EQ(ma.g, mb.g);
}

// Steps both plants `samples` times with the same inputs; returns the largest state difference.
double trajectoryDifference(Plant& a, Plant& b, int samples, std::mt19937& rng, double uMax) {
  std::uniform_real_distribution<double> input(-uMax, uMax);
  double worst = 0.0;
  for (int k = 0; k < samples; ++k) {
    Eigen::VectorXd u(a.numInputs());
    for (int i = 0; i < u.size(); ++i) u[i] = input(rng);
    a.step(u);
    b.step(u);
    worst = std::max(worst, maxAbs(a.state() - b.state()));
  }
  EXPECT_EQ(a.integratorStats().stepsTaken, b.integratorStats().stepsTaken);
  EXPECT_EQ(a.integratorStats().stepsAttempted, b.integratorStats().stepsAttempted);
  EXPECT_EQ(a.integratorStats().realizations, b.integratorStats().realizations);
  return worst;
}

// Both plants with disturbance `spec`, started at x(0): q_i = 0.3 − 0.2 i rad, u_i = 0.5 − 0.3 i rad/s.
void startBoth(const char* spec, MultibodyPlant& a, MultibodyPlant& b) {
  const int n = a.numJoints();
  const auto d = dynamics::parseInputDisturbance(spec, a.numInputs(), 3);
  a.setDisturbance(d);
  b.setDisturbance(d);
  Eigen::VectorXd x0(2 * n);
  for (int i = 0; i < n; ++i) x0[i] = 0.3 - 0.2 * i, x0[n + i] = 0.5 - 0.3 * i;
  a.reset(x0, 0.0);
  b.reset(x0, 0.0);
}

TEST_P(OperatorDynamics, KinematicsOnlyStagesGiveBitwiseTheRealizedStagesTrajectory) {
  for (const char* spec : {"none", "sin:0.7:5", "step:0.0525:1"}) {
    MultibodyPlant fast = GetParam().make(with(ForwardDynamics::kOperator));
    MultibodyPlant ref = GetParam().make(with(ForwardDynamics::kOperatorRealizedStages));
    const int n = fast.numJoints();
    startBoth(spec, fast, ref);
    Eigen::VectorXd elsewhere(2 * n);
    for (int i = 0; i < n; ++i) elsewhere[i] = -0.7 + 0.4 * i, elsewhere[n + i] = 1.1 - 0.5 * i;
    std::mt19937 rng(5);
    for (int chunk = 0; chunk < 4; ++chunk) {  // 200 samples, the queries every 50
      expectQueriesBitwiseEqual(fast, ref, elsewhere);
      ASSERT_EQ(trajectoryDifference(fast, ref, 50, rng, 5.0), 0.0)
          << GetParam().name << " " << spec << " samples " << 50 * chunk << "..";
      ASSERT_EQ(fast.state(), ref.state());  // also where a NaN would hide from the maximum
    }
    expectQueriesBitwiseEqual(fast, ref, elsewhere);
  }
}

TEST_P(OperatorDynamics, TrajectoryAndModelsMatchTheRealizePath) {
  for (const char* spec : {"none", "sin:0.7:5", "step:0.0525:1"}) {
    MultibodyPlant fast = GetParam().make(with(ForwardDynamics::kOperator));
    MultibodyPlant slow = GetParam().make(with(ForwardDynamics::kRealize));
    startBoth(spec, fast, slow);
    std::mt19937 rng(5);
    const double worst = trajectoryDifference(fast, slow, 200, rng, 5.0);
    EXPECT_LE(worst, 1e-13) << GetParam().name << " " << spec;
    LinearModel mf, ms;
    fast.model(&mf);
    slow.model(&ms);
    EXPECT_LE((Eigen::MatrixXd(mf.A) - Eigen::MatrixXd(ms.A)).cwiseAbs().maxCoeff(), 1e-11);
    EXPECT_LE((mf.B - ms.B).cwiseAbs().maxCoeff(), 1e-11);
    EXPECT_LE((mf.g - ms.g).cwiseAbs().maxCoeff(), 1e-11);
    RecordProperty(std::string("max_state_difference_") + spec, std::to_string(worst));
  }
}

INSTANTIATE_TEST_SUITE_P(Plants, OperatorDynamics, ::testing::ValuesIn(kRobots),
                         [](const auto& info) {
                           std::string s = info.param.name;
                           std::replace(s.begin(), s.end(), '-', '_');
                           return s;
                         });

TEST(OperatorDynamics, PointMassTrajectoryMatchesTheRealizePath) {
  for (const char* spec : {"none", "sin:0.7:5", "random:0.3"}) {
    dynamics::PointMass fast(2.0, with(ForwardDynamics::kOperator));
    dynamics::PointMass slow(2.0, with(ForwardDynamics::kRealize));
    const auto d = dynamics::parseInputDisturbance(spec, 1, 3);
    fast.setDisturbance(d);
    slow.setDisturbance(d);
    const Eigen::Vector2d x0(0.2, -0.4);
    fast.reset(x0, 0.0);
    slow.reset(x0, 0.0);
    std::mt19937 rng(9);
    EXPECT_LE(trajectoryDifference(fast, slow, 300, rng, 3.0), 1e-14) << spec;
  }
}

TEST(OperatorDynamics, PointMassKinematicsOnlyStagesAreBitwiseTheRealizedStages) {
  for (const char* spec : {"none", "sin:0.7:5", "random:0.3"}) {
    dynamics::PointMass fast(2.0, with(ForwardDynamics::kOperator));
    dynamics::PointMass ref(2.0, with(ForwardDynamics::kOperatorRealizedStages));
    const auto d = dynamics::parseInputDisturbance(spec, 1, 3);
    fast.setDisturbance(d);
    ref.setDisturbance(d);
    std::mt19937 rng(9);
    EXPECT_EQ(trajectoryDifference(fast, ref, 300, rng, 3.0), 0.0) << spec;
  }
}

TEST(OperatorDynamics, SimbodysIntegratorIgnoresTheSetting) {
  // IntegratorMethod::kSimbodyRungeKuttaMerson always realizes: the two settings run the same.
  IntegratorSettings a = with(ForwardDynamics::kOperator), b = with(ForwardDynamics::kRealize);
  a.method = b.method = dynamics::IntegratorMethod::kSimbodyRungeKuttaMerson;
  dynamics::TwoLinkArm fast({}, a), slow({}, b);
  std::mt19937 rng(1);
  EXPECT_EQ(trajectoryDifference(fast, slow, 50, rng, 2.0), 0.0);
}

TEST(OperatorDynamics, RefusesAnUnknownSetting) {
  IntegratorSettings s;
  s.forwardDynamics = static_cast<ForwardDynamics>(7);
  EXPECT_THROW(dynamics::TwoLinkArm({}, s), std::invalid_argument);
}

}  // namespace
