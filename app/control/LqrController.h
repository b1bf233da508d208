// app::LqrController — the report's LQR baseline: u = −K (x − x_d), optionally clipped to the input
// bounds. It solves no LP (ControlStats.hasLp = false). K comes from solveContinuousLqr (app/control/Lqr.h).
#pragma once

#include <Eigen/Dense>

#include "app/control/Controller.h"

namespace app {

class LqrController : public Controller {
 public:
  // K: r×n gain; uLower, uUpper: size r input bounds (units of u) with uLower ≤ uUpper entrywise
  // (−inf/+inf allowed). clip = true applies u ← min(max(u, uLower), uUpper); false leaves u
  // unbounded (the bounds are then only validated). Throws std::invalid_argument on size mismatch,
  // lower > upper, NaN bounds or non-finite K.
  LqrController(Eigen::MatrixXd K, Eigen::VectorXd uLower, Eigen::VectorXd uUpper, bool clip = true);

  std::string name() const override { return "lqr"; }

  // Uses in.x and in.xd (the reference at sample k, as in the report); ignores the model and
  // xdNext. With in.disturbance (an estimate d̂, issue 11) u = −K (x − x_d) − d̂ before clipping. Throws std::invalid_argument if in.x/in.xd are missing or not of size n.
  ControlStats control(const ControlInput& in, Eigen::VectorXd* u) override;

  const Eigen::MatrixXd& gain() const { return K_; }
  bool clips() const { return clip_; }

 private:
  Eigen::MatrixXd K_;
  Eigen::VectorXd uLower_, uUpper_;
  bool clip_;
  Eigen::VectorXd error_;  // x − x_d, kept to avoid allocating per sample
};

}  // namespace app
