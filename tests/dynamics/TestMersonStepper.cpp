// The project's Runge–Kutta–Merson stepper (IntegratorMethod::kRungeKuttaMerson, the default)
// against (a) exact zero-order-hold solutions with many internal steps per sample, so its step
// control and its landing on the sample boundary are exercised, (b) Simbody's own
// RungeKuttaMersonIntegrator on the same plants (same method and error control: same steps, same
// results to rounding), and (c) a heap-allocation count per sample.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

#include "dynamics/InputDisturbance.h"
#include "dynamics/IntegratorChain.h"
#include "dynamics/MultibodyPlant.h"
#include "dynamics/PointMass.h"
#include "dynamics/TwoLinkArm.h"
#include "DynamicsTestSupport.h"
#include "RobotModels.h"

// ---- Counting malloc hook (whole process; operator new, Eigen and SimTK all end in malloc) ---
#include "tests/support/CountingMalloc.h"

namespace {

using dynamics::ForwardDynamics;
using dynamics::IntegratorChain;
using dynamics::IntegratorMethod;
using dynamics::IntegratorSettings;
using dynamics::LinearModel;
using dynamics::Plant;
using dynamics::PointMass;
using dynamics::TwoLinkArm;

using lpctl_support::allocations;

Eigen::VectorXd scalar(double u) { return Eigen::VectorXd::Constant(1, u); }

using dyntest::maxRelErr;
const auto& exactChain = dyntest::exactChainHold;

IntegratorSettings withMethod(IntegratorSettings s, IntegratorMethod m) {
  s.method = m;
  return s;
}

TEST(MersonStepper, CoarseSamplesTakeSeveralStepsAndLandExactlyOnTheBoundary) {
  // dt = 0.25 s is far beyond one Merson step at accuracy 1e-12 (Simbody's first step is the
  // time scale / 10 = 0.01 s): many internal steps per sample, the last one cut to the boundary.
  // (The accuracy bounds each step's local error; over these ~100 steps 1e-12 keeps the global
  // error within the 1e-8 the other chain tests use.)
  const int n = 7;
  const double dt = 0.25, t0 = 0.5;
  IntegratorChain chain(n, IntegratorSettings{dt, 1e-12});
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x[i] = uniform(rng);
  chain.reset(x, t0);
  for (int k = 1; k <= 12; ++k) {
    const double u = uniform(rng);
    chain.step(scalar(u));
    x = exactChain(x, u, dt);
    ASSERT_LE(maxRelErr(chain.state(), x), 1e-8) << "sample " << k;
    ASSERT_EQ(chain.time(), t0 + k * dt);
  }
  const dynamics::IntegratorStats st = chain.integratorStats();
  EXPECT_GE(st.stepsTaken, 12 * 5);  // several internal steps per sample
  EXPECT_GE(st.stepsAttempted, st.stepsTaken);
  EXPECT_GE(st.realizations, 4 * st.stepsAttempted);
}

TEST(MersonStepper, TightAccuracyRejectsStepsAndStillMatchesTheExactSolution) {
  // At accuracy 1e-13 the 0.01 s initial step fails the error test: the rejected attempts are
  // retried with a smaller step from the saved start state.
  const double m = 0.7, dt = 0.02;
  PointMass mass(m, IntegratorSettings{dt, 1e-13});
  // The double integrator is integrated exactly by a 4th-order method, so use the chain of
  // order 6 too, whose solution is a 6th-degree polynomial in t.
  IntegratorChain chain(6, IntegratorSettings{dt, 1e-13});
  Eigen::VectorXd x0(6);
  x0 << 3.0, -2.0, 5.0, 40.0, -60.0, 80.0;
  chain.reset(x0, 0.0);
  double p = 0.1, v = -0.3;
  mass.reset((Eigen::VectorXd(2) << p, v).finished(), 0.0);
  Eigen::VectorXd x = x0;
  for (int k = 1; k <= 50; ++k) {
    const double u = std::sin(0.3 * k);
    chain.step(scalar(u));
    mass.step(scalar(u));
    x = exactChain(x, u, dt);
    p += v * dt + u / m * dt * dt / 2;
    v += u / m * dt;
    ASSERT_LE(maxRelErr(chain.state(), x), 1e-10) << "sample " << k;
    ASSERT_LE(std::abs(mass.state()[0] - p) / std::max(1.0, std::abs(p)), 1e-12) << "sample " << k;
    ASSERT_LE(std::abs(mass.state()[1] - v) / std::max(1.0, std::abs(v)), 1e-12) << "sample " << k;
  }
  EXPECT_EQ(chain.time(), 50 * dt);
  const dynamics::IntegratorStats st = chain.integratorStats();
  EXPECT_GT(st.stepsAttempted, st.stepsTaken) << "no step was rejected";
}

// Runs the same input sequence through a plant built with each method and compares.
template <class MakePlant>
void expectSameAsSimbody(MakePlant make, const Eigen::VectorXd& x0, int samples,
                         double inputScale, double tol) {
  auto ours = make(IntegratorMethod::kRungeKuttaMerson);
  auto simbody = make(IntegratorMethod::kSimbodyRungeKuttaMerson);
  ours->reset(x0, 0.0);
  simbody->reset(x0, 0.0);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> input(-inputScale, inputScale);
  Eigen::VectorXd u(ours->numInputs());
  double worst = 0.0;
  for (int k = 0; k < samples; ++k) {
    for (Eigen::Index i = 0; i < u.size(); ++i) u[i] = input(rng);
    ours->step(u);
    simbody->step(u);
    worst = std::max(worst, maxRelErr(ours->state(), simbody->state()));
    ASSERT_EQ(ours->time(), simbody->time());
  }
  EXPECT_LE(worst, tol) << ours->name();
  // Same method and error control: the same accepted and attempted steps.
  EXPECT_EQ(ours->integratorStats().stepsTaken, simbody->integratorStats().stepsTaken)
      << ours->name();
  EXPECT_EQ(ours->integratorStats().stepsAttempted, simbody->integratorStats().stepsAttempted)
      << ours->name();
}

TEST(MersonStepper, AgreesWithSimbodysIntegratorOnEveryPlant) {
  {
    Eigen::VectorXd x0(50);
    for (int i = 0; i < 50; ++i) x0[i] = std::cos(0.7 * i);
    expectSameAsSimbody(
        [](IntegratorMethod m) {
          return std::make_unique<IntegratorChain>(50, withMethod({}, m));
        },
        x0, 500, 2.0, 1e-15);
  }
  expectSameAsSimbody(
      [](IntegratorMethod m) { return std::make_unique<PointMass>(1.7, withMethod({}, m)); },
      (Eigen::VectorXd(2) << 0.3, -1.0).finished(), 500, 3.0, 1e-15);
  expectSameAsSimbody(
      [](IntegratorMethod m) {
        return std::make_unique<TwoLinkArm>(dynamics::TwoLinkArmParameters{0.7, 1.3, 2.0, 0.45},
                                            withMethod({}, m));
      },
      (Eigen::VectorXd(4) << 0.2, 0.9, 1.5, -2.0).finished(), 2000, 2.0, 1e-15);
  // Coarse samples: several steps, step-size growth and boundary cuts must also coincide.
  expectSameAsSimbody(
      [](IntegratorMethod m) {
        return std::make_unique<TwoLinkArm>(dynamics::TwoLinkArmParameters{},
                                            withMethod(IntegratorSettings{0.1, 1e-8}, m));
      },
      (Eigen::VectorXd(4) << -0.4, 1.9, 1.1, 2.3).finished(), 50, 1.0, 1e-11);
}

TEST(MersonStepper, ChainSampleAllocatesNothing) {
  IntegratorChain chain(1000);
  LinearModel model;
  const Eigen::VectorXd u = scalar(0.4);
  for (int k = 0; k < 5; ++k) {
    chain.model(&model);
    chain.step(u);
  }
  const long a0 = allocations();
  for (int k = 0; k < 100; ++k) {
    chain.model(&model);
    chain.step(u);
  }
  EXPECT_EQ(allocations() - a0, 0);
}

// Heap allocations per derivative evaluation, all inside Simbody 3.7 (measured): its forward
// dynamics in realize(Stage::Acceleration) of a SimbodyMatterSubsystem allocates two temporaries
// per call; SimbodyMatterSubsystem::calcAccelerationIgnoringConstraints (ForwardDynamics::
// kOperator, the default) seven (a Vector and Array_s of its own besides those two).
long perEvaluation(ForwardDynamics how) { return how == ForwardDynamics::kRealize ? 2 : 7; }

IntegratorSettings with(ForwardDynamics how) {
  IntegratorSettings s;
  s.forwardDynamics = how;
  return s;
}

class MultibodyAllocations : public ::testing::TestWithParam<ForwardDynamics> {};

TEST_P(MultibodyAllocations, SamplesAllocateOnlyInsideSimbodysForwardDynamics) {
  // Nothing but Simbody's forward dynamics may allocate in a sample. (Simbody's own
  // integrator: about 148 per arm sample.)
  TwoLinkArm arm({}, with(GetParam()));
  PointMass mass(1.0, with(GetParam()));
  LinearModel model;
  Eigen::VectorXd tau(2);
  tau << 0.3, -0.1;
  const Eigen::VectorXd f = scalar(1.0);
  for (int k = 0; k < 5; ++k) {
    arm.model(&model);
    arm.step(tau);
    mass.step(f);
  }
  const long kPerEvaluation = perEvaluation(GetParam());
  const long r0 = arm.integratorStats().realizations;
  long a0 = allocations();
  for (int k = 0; k < 100; ++k) arm.step(tau);
  const long armStep = allocations() - a0;
  EXPECT_LE(armStep, kPerEvaluation * (arm.integratorStats().realizations - r0));
  EXPECT_LE(armStep, 100 * 5 * kPerEvaluation);  // one 5-stage step per 1 ms sample

  // model() works on the state as realized after a step; Simbody's
  // calcM() and calcResidualForceIgnoringConstraints() allocate 10 temporaries each internally
  // (Simbody 3.7, measured), our code none.
  a0 = allocations();
  for (int k = 0; k < 100; ++k) arm.model(&model);
  EXPECT_LE(allocations() - a0, 100 * 20);

  const long m0 = mass.integratorStats().realizations;
  a0 = allocations();
  for (int k = 0; k < 100; ++k) mass.step(f);
  EXPECT_LE(allocations() - a0, kPerEvaluation * (mass.integratorStats().realizations - m0));
}

TEST(MersonStepper, ChainSampleAllocatesNothingUnderEveryDisturbance) {
  for (const char* spec : {"const:0.5", "step:0.0525:1", "sin:0.5:3", "random:0.5"}) {
    IntegratorChain chain(1000);
    chain.setDisturbance(dynamics::parseInputDisturbance(spec, 1, 4));
    LinearModel model;
    const Eigen::VectorXd u = scalar(0.4);
    for (int k = 0; k < 5; ++k) {
      chain.model(&model);
      chain.currentDisturbance();
      chain.step(u);
    }
    const long a0 = allocations();
    for (int k = 0; k < 100; ++k) {  // crosses the step edge at sample 52
      chain.model(&model);
      chain.currentDisturbance();
      chain.step(u);
    }
    EXPECT_EQ(allocations() - a0, 0) << spec;
  }
}

TEST_P(MultibodyAllocations, DisturbedSamplesAllocateOnlyInsideSimbodysForwardDynamics) {
  for (const char* spec : {"const:0.5", "step:0.0525:1", "sin:0.5:3", "random:0.5"}) {
    TwoLinkArm arm({}, with(GetParam()));
    PointMass mass(1.0, with(GetParam()));
    arm.setDisturbance(dynamics::parseInputDisturbance(spec, 2, 4));
    mass.setDisturbance(dynamics::parseInputDisturbance(spec, 1, 4));
    const Eigen::VectorXd tau = (Eigen::VectorXd(2) << 0.3, -0.1).finished(), f = scalar(1.0);
    for (int k = 0; k < 5; ++k) {
      arm.currentDisturbance();  // sizes its storage once
      arm.step(tau);
      mass.step(f);
    }
    const long kPerEvaluation = perEvaluation(GetParam());
    const long r0 = arm.integratorStats().realizations, m0 = mass.integratorStats().realizations;
    long a0 = allocations();
    for (int k = 0; k < 100; ++k) {
      arm.currentDisturbance();
      arm.step(tau);
    }
    EXPECT_LE(allocations() - a0, kPerEvaluation * (arm.integratorStats().realizations - r0))
        << spec;
    a0 = allocations();
    for (int k = 0; k < 100; ++k) mass.step(f);
    EXPECT_LE(allocations() - a0, kPerEvaluation * (mass.integratorStats().realizations - m0))
        << spec;
  }
}

TEST(MersonStepper, EndEffectorJacobianAllocatesOnlyInsideSimbody) {
  // Simbody 3.7's multiplyByStationJacobian allocates 4 temporaries per call internally
  // (measured), one call per column; the position needs none. Our code adds nothing.
  constexpr long kPerJacobian = 2 * 4;
  TwoLinkArm arm;
  const Eigen::VectorXd tau = (Eigen::VectorXd(2) << 0.3, -0.1).finished();
  Eigen::Matrix2d sum = Eigen::Matrix2d::Zero();
  for (int k = 0; k < 100; ++k) {
    arm.step(tau);
    const long a0 = allocations();
    sum += arm.endEffectorJacobian();
    sum.row(0) += arm.endEffectorPosition().transpose();
    ASSERT_LE(allocations() - a0, kPerJacobian) << "sample " << k;
  }
  EXPECT_TRUE(sum.allFinite());
}

TEST_P(MultibodyAllocations, RobotSamplesAndModelsAllocateOnlyInsideSimbody) {
  // A UR5-like arm (n = 6: the Cholesky path of model()) with gravity, damping on every joint,
  // two passive joints and a disturbance: a sample allocates only Simbody's perEvaluation()
  // per forward-dynamics evaluation; model() only Simbody's own temporaries, measured (Simbody 3.7) as
  // 3n + 4 inside calcM() and 10 inside calcResidualForceIgnoringConstraints() (gravity's body
  // forces are cached by the realize); the tip's position and Jacobian only the 11 inside
  // calcStationJacobian (n > 4; by columns, 2 per multiplyByStationJacobian).
  for (const char* spec : {"none", "sin:0.5:3", "step:0.0525:1"}) {
    dynamics::RobotDescription d = robottest::ur5LikeRobot();
    for (auto& j : d.joints) j.damping = 0.05;
    dynamics::MultibodyPlantOptions o;
    o.actuatedJoints = {0, 1, 2, 3};
    dynamics::MultibodyPlant robot(d, o, with(GetParam()));
    const int n = robot.numJoints();
    ASSERT_EQ(n, 6);
    if (std::string(spec) != "none")
      robot.setDisturbance(dynamics::parseInputDisturbance(spec, 4, 4));
    const Eigen::VectorXd u = (Eigen::VectorXd(4) << 1.0, -2.0, 0.5, 0.1).finished();
    const int tool = robot.description().findFrame("tool0");
    LinearModel model;
    Eigen::Vector3d p;
    Eigen::MatrixXd J;
    for (int k = 0; k < 5; ++k) {
      robot.currentDisturbance();
      robot.model(&model);
      robot.framePositionAndJacobianInto(robot.state(), tool, &p, &J);
      robot.step(u);
    }
    const long r0 = robot.integratorStats().realizations;
    long stepAllocations = 0, modelAllocations = 0, jacobianAllocations = 0;
    for (int k = 0; k < 100; ++k) {  // crosses the step edge at sample 52
      long a0 = allocations();
      robot.model(&model);
      modelAllocations += allocations() - a0;
      a0 = allocations();
      robot.framePositionAndJacobianInto(robot.state(), tool, &p, &J);
      jacobianAllocations += allocations() - a0;
      a0 = allocations();
      robot.currentDisturbance();
      robot.step(u);
      stepAllocations += allocations() - a0;
    }
    const long kPerEvaluation = perEvaluation(GetParam());
    EXPECT_LE(stepAllocations, kPerEvaluation * (robot.integratorStats().realizations - r0))
        << spec;
    EXPECT_LE(modelAllocations, 100 * ((3 * n + 4) + 10)) << spec;
    EXPECT_LE(jacobianAllocations, 100 * 11) << spec;
    EXPECT_TRUE(model.B.allFinite() && J.allFinite());
  }
}

INSTANTIATE_TEST_SUITE_P(ForwardDynamics, MultibodyAllocations,
                         ::testing::Values(ForwardDynamics::kOperator, ForwardDynamics::kRealize),
                         [](const auto& info) {
                           return info.param == ForwardDynamics::kOperator ? "Operator" : "Realize";
                         });

TEST(MersonStepper, FailedSampleLeavesThePlantUnchanged) {
  // Near the largest double the stage combinations overflow (3 f2 = inf, then inf − inf = NaN):
  // every attempt fails the error test until the step size underflows.
  IntegratorChain chain(3);
  const Eigen::VectorXd x0 = Eigen::VectorXd::Constant(3, 1.7e308);
  chain.reset(x0, 2.0);
  EXPECT_THROW(chain.step(scalar(1.7e308)), std::runtime_error);
  EXPECT_EQ(chain.sampleIndex(), 0);
  EXPECT_EQ(chain.time(), 2.0);
  EXPECT_EQ(chain.state(), x0);
  // The plant is still usable.
  chain.reset(Eigen::VectorXd::Zero(3), 0.0);
  chain.step(scalar(6.0));
  EXPECT_LE(maxRelErr(chain.state(), exactChain(Eigen::VectorXd::Zero(3), 6.0, 1e-3)), 1e-12);
}

TEST(MersonStepper, RejectsAnUnknownMethod) {
  IntegratorSettings s;
  s.method = static_cast<IntegratorMethod>(7);
  try {
    IntegratorChain chain(3, s);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("integrator method"), std::string::npos) << e.what();
  }
}

}  // namespace
