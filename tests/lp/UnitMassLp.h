// The unit mass's tracking LP for the tests (x = [position m, velocity m/s], u = force N):
// Δ = B dt = [0; dt], weights 1, 1, input bounds ±umax, the given state bounds.
#pragma once

#include <Eigen/Dense>

#include "lp/tracking/TrackingLp.h"

namespace lp::testlp {

inline TrackingLpSpec unitMassSpec(TrackingFormulation f, double dt, double umax,
                                   const Eigen::Vector2d& xLower, const Eigen::Vector2d& xUpper) {
  TrackingLpSpec s;
  s.formulation = f;
  s.delta.resize(2, 1);
  s.delta.insert(1, 0) = dt;
  s.delta.makeCompressed();
  s.weights = Eigen::Vector2d(1.0, 1.0);
  s.uLower = Eigen::VectorXd::Constant(1, -umax);
  s.uUpper = Eigen::VectorXd::Constant(1, umax);
  s.xLower = xLower;
  s.xUpper = xUpper;
  return s;
}

}  // namespace lp::testlp
