// ForwardDynamics::kOperator (issue 20): the multibody plants' derivatives from Simbody's forward-
// dynamics operator after realizing only the matter subsystem (dynamics/detail/
// OperatorDynamics.h), against System::realize(Stage::Acceleration) of the same System:
// (a) ẋ at random times, states, inputs and disturbances of the two-link arm, the UR5
// (models/ur5.urdf, gravity), the cart-pole (models/cartpole.urdf, one actuated joint) and a
// spatial robot with damping on every joint and gravity off the axes; (b) whole trajectories,
// integrator statistics and the models after them, for those plants and the point mass.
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

TEST_P(OperatorDynamics, TrajectoryAndModelsMatchTheRealizePath) {
  for (const char* spec : {"none", "sin:0.7:5", "step:0.0525:1"}) {
    MultibodyPlant fast = GetParam().make(with(ForwardDynamics::kOperator));
    MultibodyPlant slow = GetParam().make(with(ForwardDynamics::kRealize));
    const int n = fast.numJoints();
    const auto d = dynamics::parseInputDisturbance(spec, fast.numInputs(), 3);
    fast.setDisturbance(d);
    slow.setDisturbance(d);
    Eigen::VectorXd x0 = Eigen::VectorXd::Zero(2 * n);
    for (int i = 0; i < n; ++i) x0[i] = 0.3 - 0.2 * i, x0[n + i] = 0.5 - 0.3 * i;
    fast.reset(x0, 0.0);
    slow.reset(x0, 0.0);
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
