// The references' evaluate() runs at every control sample and must not allocate: counted by the
// project's counting malloc hook (tests/support/CountingMalloc.h: operator new and Eigen's
// allocations included; under ASan the sanitizer's allocation hook).
#include <cstddef>
#include <functional>
#include <memory>
#include <sstream>

#include <gtest/gtest.h>

#include "ArmModels.h"
#include "trajectories/CubicSpline.h"
#include "trajectories/JointReference.h"
#include "trajectories/PathReference.h"
#include "trajectories/TaskPath.h"

// The one counting malloc hook of trajectories_tests (it defines malloc: one TU only).
#include "tests/support/CountingMalloc.h"

namespace {

long mallocsDuring(const std::function<void()>& f) {
  const long before = lpctl_support::allocations();
  f();
  return lpctl_support::allocations() - before;
}

TEST(NoAllocation, TheCounterSeesEigenAndNew) {
  // The interposition works: a dynamic Eigen vector and a new'd object are counted.
  EXPECT_GE(mallocsDuring([] {
              Eigen::VectorXd v(100);
              v.setZero();
              EXPECT_EQ(v.sum(), 0.0);
            }),
            1);
  EXPECT_GE(mallocsDuring([] { auto p = std::make_unique<double>(1.0); EXPECT_EQ(*p, 1.0); }), 1);
}

TEST(NoAllocation, EvaluatingReferencesAndPaths) {
  std::istringstream file("t,q1,q2\n0,0,0\n0.5,1,2\n1.2,0.5,1\n2,0,0\n");
  const trajectories::JointReference joint = trajectories::JointReference::fromStream(file, "r.csv", 2);
  const trajectories::CubicSpline spline({0.0, 1.0, 2.0, 4.0}, Eigen::MatrixXd::Random(4, 3));
  const auto circle = trajectories::parseTaskPath("circle:1,0,0,0.5");
  const auto line = trajectories::parseTaskPath("line:0,0,0,1,1,1,2");
  const arms::TwoLinkTip arm;
  trajectories::PathGrid grid;
  grid.dt = 1e-3;
  grid.samplesPerPoint = 3;
  grid.endTime = 1.0;
  const trajectories::PathReference path(trajectories::parseTaskPath("circle:1,0,0,0.5"), arm,
                                         {"a", "b"}, Eigen::Vector2d(-0.5, 1.8), grid);
  Eigen::VectorXd x(4), qdd(2), y(3), dy(3), ddy(3);
  Eigen::Vector3d p, v, a;
  const long n = mallocsDuring([&] {
    for (int k = -5; k < 1100; ++k) {
      const double t = k * 1e-3;
      joint.evaluate(t, &x);
      joint.jointAcceleration(t, &qdd);
      spline.evaluate(t, &y, &dy, &ddy);
      circle->evaluate(t, &p, &v, &a);
      line->evaluate(t, &p, &v, &a);
      path.evaluate(t, &x);
      path.jointAcceleration(t, &qdd);
    }
  });
  EXPECT_EQ(n, 0);
}

}  // namespace
