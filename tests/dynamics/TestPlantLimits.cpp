// Hardening (issue 14): accuracies below double precision's reach are rejected, the integrator's
// work per sample is bounded (step() throws naming the sample and leaves the plant at its start),
// parameters outside the documented range are rejected before Simbody sees them, and step() never
// returns a non-finite state.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "dynamics/IntegratorChain.h"
#include "dynamics/PointMass.h"
#include "dynamics/TwoLinkArm.h"
#include "DynamicsTestSupport.h"

namespace {

using dynamics::IntegratorChain;
using dynamics::IntegratorMethod;
using dynamics::IntegratorSettings;
using dynamics::PointMass;
using dynamics::TwoLinkArm;
using dynamics::TwoLinkArmParameters;

template <class E, class F>
std::string thrown(F&& f) {
  return dyntest::thrownMessage<E>(std::forward<F>(f));
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

IntegratorSettings settings(double accuracy, long maxAttempts = dynamics::kDefaultMaxStepAttemptsPerSample,
                            IntegratorMethod method = IntegratorMethod::kRungeKuttaMerson) {
  IntegratorSettings s;
  s.accuracy = accuracy;
  s.maxStepAttemptsPerSample = maxAttempts;
  s.method = method;
  return s;
}

TEST(PlantLimits, RejectsAccuraciesBelowDoublePrecisionsReach) {
  for (double a : {1e-30, 1e-25, 1e-16, 0.99e-15}) {
    const std::string msg = thrown<std::invalid_argument>([&] { TwoLinkArm({}, settings(a)); });
    EXPECT_TRUE(contains(msg, "integrator accuracy must be finite and >= 1e-15")) << msg;
    EXPECT_TRUE(contains(thrown<std::invalid_argument>([&] { PointMass(1.0, settings(a)); }),
                         "accuracy"));
    EXPECT_TRUE(contains(thrown<std::invalid_argument>([&] { IntegratorChain(3, settings(a)); }),
                         "accuracy"));
  }
  EXPECT_TRUE(contains(thrown<std::invalid_argument>([&] { TwoLinkArm({}, settings(NAN)); }),
                       "accuracy"));
  // The limit itself works and costs a few steps per sample (measured in Plant.h).
  TwoLinkArm arm({}, settings(dynamics::kMinAccuracy));
  arm.reset((Eigen::VectorXd(4) << 0.3, 1.2, 1.5, -2.0).finished(), 0.0);
  for (int k = 0; k < 100; ++k) arm.step(Eigen::VectorXd::Zero(2));
  EXPECT_LE(arm.integratorStats().stepsAttempted, 100 * 10);
}

TEST(PlantLimits, RejectsANonPositiveWorkBound) {
  EXPECT_TRUE(contains(thrown<std::invalid_argument>([] { PointMass(1.0, settings(1e-10, 0)); }),
                       "maximum attempted integrator steps per sample must be >= 1, got 0"));
}

// The arm started on a circle of period 1e-6 s (`arm-circle --period 1e-6`): joint speeds of
// ~6e6 rad/s need ~1e6 steps per 1 ms sample.
Eigen::VectorXd spinningArm() { return (Eigen::VectorXd(4) << 0.0, 1.0, 6.3e6, -6.3e6).finished(); }

TEST(PlantLimits, WorkPerSampleIsBoundedAndAFailedSampleLeavesThePlantAtItsStart) {
  for (IntegratorMethod method :
       {IntegratorMethod::kRungeKuttaMerson, IntegratorMethod::kSimbodyRungeKuttaMerson}) {
    TwoLinkArm arm({}, settings(1e-10, 300, method));
    arm.reset(Eigen::VectorXd::Zero(4), 0.0);
    arm.step(Eigen::VectorXd::Zero(2));  // sample 0 is fine
    arm.reset(spinningArm(), 2.0);
    const Eigen::VectorXd x0 = arm.state();
    const long before = arm.integratorStats().stepsAttempted;
    const std::string msg = thrown<std::runtime_error>([&] { arm.step(Eigen::VectorXd::Ones(2)); });
    EXPECT_TRUE(contains(msg, "arm: sample 0 (t = 2 s to 2.001 s): integrator work limit exceeded: "
                              "300 attempted steps"))
        << msg;
    EXPECT_TRUE(contains(msg, "IntegratorSettings::maxStepAttemptsPerSample")) << msg;
    // Exact for the project stepper; Simbody's integrator is checked between its single-step
    // stepTo() calls, so its last step's rejected attempts may come on top.
    EXPECT_LE(arm.integratorStats().stepsAttempted - before,
              method == IntegratorMethod::kRungeKuttaMerson ? 300 : 300 + 10);
    EXPECT_GE(arm.integratorStats().stepsAttempted - before, 300);
    EXPECT_EQ(arm.sampleIndex(), 0);
    EXPECT_EQ(arm.time(), 2.0);
    EXPECT_EQ(arm.state(), x0);
    if (method == IntegratorMethod::kRungeKuttaMerson) {
      // The integrator is back at the start too: trying again fails the same way from t = 2 s,
      // and after reset() the plant works normally.
      EXPECT_EQ(thrown<std::runtime_error>([&] { arm.step(Eigen::VectorXd::Ones(2)); }), msg);
      arm.reset(Eigen::VectorXd::Zero(4), 0.0);
      EXPECT_NO_THROW(arm.step(Eigen::VectorXd::Ones(2)));
      EXPECT_EQ(arm.integratorStats().stepsAttempted, 1);
    }
  }
}

TEST(PlantLimits, TheDefaultWorkBoundStopsAHopelessSample) {
  // Default limit (10 k attempts, about 0.4 s of work on the arm): the arm as `--period 1e-6`
  // starts it fails its first sample instead of grinding for minutes.
  TwoLinkArm arm;
  arm.reset(spinningArm(), 0.0);
  EXPECT_TRUE(contains(thrown<std::runtime_error>([&] { arm.step(Eigen::VectorXd::Zero(2)); }),
                       "10000 attempted steps"));
  EXPECT_EQ(arm.sampleIndex(), 0);
}

TEST(PlantLimits, RejectsParametersOutsideTheDocumentedRangeBeforeSimbodySeesThem) {
  struct Case {
    TwoLinkArmParameters p;
    const char* expected;
  };
  for (const Case& c : {
           Case{{1e308, 1, 1, 1},
                "TwoLinkArm link length l1 must be finite and in [1e-100, 1e+100] m, got 1e+308"},
           Case{{1, 1e-154, 1, 1},
                "TwoLinkArm link length l2 must be finite and in [1e-100, 1e+100] m, got 1e-154"},
           Case{{1, 1, INFINITY, 1},
                "TwoLinkArm link mass m1 must be finite and in [1e-100, 1e+100] kg, got inf"},
           Case{{1, 1, 1, -2}, "TwoLinkArm link mass m2 must be finite and in [1e-100, 1e+100] kg"},
           Case{{1, 1, 1, NAN}, "TwoLinkArm link mass m2 must be finite"},
           Case{{1e60, 1, 1e-10, 1},
                "TwoLinkArm inertia scale m1·l1² (m1 = 1e-10 kg, l1 = 1e+60 m) must be finite and "
                "in [1e-100, 1e+100] kg·m², got 1e+110"},
           Case{{1, 1e-60, 1, 1e-10}, "TwoLinkArm inertia scale m2·l2²"},
           Case{{1e60, 1, 1e-30, 1e-10}, "TwoLinkArm inertia scale m2·l1²"},
       }) {
    const std::string msg = thrown<std::invalid_argument>([&] { TwoLinkArm arm(c.p); });
    EXPECT_TRUE(contains(msg, c.expected)) << msg;
  }
  EXPECT_EQ(thrown<std::invalid_argument>([] { PointMass(1e-101); }),
            "PointMass mass must be finite and in [1e-100, 1e+100] kg, got 1e-101");
  EXPECT_TRUE(contains(thrown<std::invalid_argument>([] { PointMass(1e-321); }),
                       "PointMass mass"));  // subnormal: Simbody's inertia would be NaN
  EXPECT_TRUE(contains(thrown<std::invalid_argument>([] { PointMass(1e101); }), "PointMass mass"));

  // Inside the range, far from 1, Simbody's mass matrix is still the closed form.
  const TwoLinkArmParameters small{1e-40, 2e-40, 3e-10, 1e-10};  // m·l² down to 1e-90
  TwoLinkArm arm(small);
  arm.reset((Eigen::VectorXd(4) << 0.2, 0.9, 0.5, -0.2).finished(), 0.0);
  arm.step(Eigen::Vector2d(1e-92, -1e-92));
  const double a2 = small.l2 / 2, I2 = small.m2 * small.l2 * small.l2 / 12;
  const double h22 = I2 + small.m2 * a2 * a2;
  EXPECT_NEAR(arm.massMatrix()(1, 1) / h22, 1.0, 1e-12);
  EXPECT_TRUE(arm.state().allFinite());
  EXPECT_NO_THROW(PointMass(1e100));
  EXPECT_NO_THROW(PointMass(1e-100));
}

TEST(PlantLimits, StepNeverReturnsANonFiniteState) {
  // Inputs and states near the largest double: a sample either succeeds with a finite state or
  // throws std::runtime_error naming the sample, with the plant still at its (finite) start.
  for (IntegratorMethod method :
       {IntegratorMethod::kRungeKuttaMerson, IntegratorMethod::kSimbodyRungeKuttaMerson}) {
    const IntegratorSettings s = settings(1e-10, dynamics::kDefaultMaxStepAttemptsPerSample, method);
    std::unique_ptr<dynamics::Plant> plants[] = {
        std::make_unique<PointMass>(1.0, s), std::make_unique<TwoLinkArm>(TwoLinkArmParameters{}, s),
        std::make_unique<IntegratorChain>(3, s)};
    for (auto& p : plants) {
      int failures = 0;
      for (double scale : {1e150, 1e300, 1.79e308}) {
        const Eigen::VectorXd x0 = Eigen::VectorXd::Constant(p->numStates(), scale);
        p->reset(x0, 0.0);
        try {
          for (int k = 0; k < 3; ++k) {
            p->step(Eigen::VectorXd::Constant(p->numInputs(), scale));
            ASSERT_TRUE(p->state().allFinite()) << p->name() << " scale " << scale;
          }
        } catch (const std::runtime_error& e) {
          ++failures;
          EXPECT_TRUE(contains(e.what(), p->name() + ": sample ")) << e.what();
          EXPECT_TRUE(p->state().allFinite()) << p->name();
        }
      }
      EXPECT_GE(failures, 1) << p->name();  // 1.79e308 overflows within a sample
    }
  }
}

}  // namespace
