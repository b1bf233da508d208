// The receding-horizon controller (app/control/HorizonController.h) allocates nothing per sample
// on the set-ups of mass-offset (the unit mass, H = 50 at 10 ms, zoh, |u| ≤ 10, |x1| ≤ 6, started
// 1 m off) and arm-offset (the two-link arm on its circle, H = 50 at 10 ms, zoh, factored inputs,
// |τ| ≤ 50, started 0.05 rad off; issue 20). Counted: controller.control() only, from sample 200
// on (the first samples, with the offset's correction, size the LP's work storage, as in
// HorizonLp.WarmSamplesDoNotAllocate); the plant's step and model are Simbody's and not counted.
// Found and fixed with it: K = H(q) through lu.inverse() (3 allocations per arm sample), the
// factor's swapped U buffers and row-batch entries (reallocation at a new maximum).
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include <Eigen/Dense>

#include "app/control/HorizonController.h"
#include "dynamics/PointMass.h"
#include "dynamics/TwoLinkArm.h"
#include "tests/app/AppAllocations.h"  // app_tests' one counting hook (CountingMallocHook.cpp)
#include "trajectories/Sinusoid.h"
#include "trajectories/TaskCircle.h"

namespace {

struct LoopCounts {
  long allocations = 0;
  long pivots = 0;
  int samples = 0;
};

LoopCounts countControllerAllocations(dynamics::Plant& plant, const trajectories::Reference& ref,
                                      const app::HorizonControllerSettings& s, int n, int r,
                                      const Eigen::VectorXd& offset, int countFrom, int samples) {
  app::HorizonController controller(s, n, r, ref, nullptr);
  Eigen::VectorXd xd(n), xdNext(n), u = Eigen::VectorXd::Zero(r);
  ref.evaluate(0.0, &xd);
  plant.reset(xd + offset, 0.0);
  dynamics::LinearModel model;
  const double dt = 1e-3;
  LoopCounts counts;
  for (int k = 0; k < samples; ++k) {
    const double t = k * dt;
    ref.evaluate(t, &xd);
    ref.evaluate(t + dt, &xdNext);
    const Eigen::VectorXd x = plant.state();
    plant.model(&model);
    app::ControlInput in;
    in.t = t;
    in.x = &x;
    in.xd = &xd;
    in.xdNext = &xdNext;
    in.model = &model;
    in.dt = dt;
    const long before = lpctl_test::appAllocations();
    controller.control(in, &u);
    const long after = lpctl_test::appAllocations();
    EXPECT_EQ(controller.lastSolution().status, lp::Status::kOptimal) << "sample " << k;
    if (k >= countFrom) {
      if (after != before)
        std::printf("  sample %d: %ld allocations, %d pivots\n", k, after - before,
                    controller.lastSolution().iterations);
      counts.allocations += after - before;
      counts.pivots += controller.lastSolution().iterations;
      ++counts.samples;
    }
    plant.step(u);
  }
  return counts;
}

app::HorizonControllerSettings horizonSettings(const Eigen::VectorXd& weights, double umax,
                                               const Eigen::VectorXd& xmax) {
  app::HorizonControllerSettings s;
  s.base.weights = weights;
  s.base.uLower = Eigen::VectorXd::Constant(1, -umax);
  s.base.uUpper = Eigen::VectorXd::Constant(1, umax);
  s.base.xLower = -xmax;
  s.base.xUpper = xmax;
  s.base.referenceAtNextSample = true;
  s.horizon = 50;
  s.predictionDt = 1e-2;
  s.discretization = lp::Discretization::kZeroOrderHold;
  return s;
}

TEST(HorizonControllerAllocations, MassOffsetAllocatesNothingPerSample) {
  dynamics::PointMass plant;
  const trajectories::SinusoidStack ref(trajectories::Sinusoid(5.0, 1.0), 2);
  const Eigen::VectorXd xmax = Eigen::Vector2d(6.0, 1e3);
  const app::HorizonControllerSettings s =
      horizonSettings(Eigen::Vector2d(10.0, 1.0), 10.0, xmax);
  const LoopCounts c = countControllerAllocations(plant, ref, s, 2, 1, Eigen::Vector2d(1.0, 0.0), 200, 1500);
  std::printf("[no-alloc] horizon controller, mass-offset: %d samples, %ld pivots, %ld allocations\n",
              c.samples, c.pivots, c.allocations);
  EXPECT_GT(c.pivots, 0) << "the offset's correction pivots";
  EXPECT_EQ(c.allocations, 0);
}

TEST(HorizonControllerAllocations, ArmOffsetAllocatesNothingPerSample) {
  dynamics::TwoLinkArm plant;
  const trajectories::ArmCircleReference ref(trajectories::CircleSpec{}, trajectories::ArmGeometry{},
                                             trajectories::ElbowBranch::kPositive, 1.0);
  app::HorizonControllerSettings s =
      horizonSettings(Eigen::Vector4d(10.0, 10.0, 1.0, 1.0), 50.0, Eigen::Vector4d::Constant(1e3));
  s.base.uLower = Eigen::Vector2d::Constant(-50.0);
  s.base.uUpper = Eigen::Vector2d::Constant(50.0);
  s.factoredInputs = true;
  const LoopCounts c =
      countControllerAllocations(plant, ref, s, 4, 2, Eigen::Vector4d(0.05, 0.05, 0.0, 0.0), 200, 1200);
  std::printf("[no-alloc] horizon controller, arm-offset: %d samples, %ld pivots, %ld allocations\n",
              c.samples, c.pivots, c.allocations);
  EXPECT_GT(c.pivots, 0);
  EXPECT_EQ(c.allocations, 0);
}

}  // namespace
