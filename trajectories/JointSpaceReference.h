// trajectories::JointSpaceReference — a Reference whose state is x_d = [q_d; q̇_d] (n joint
// positions, then their rates, the robot's state order) and which also knows q̈_d: what the
// inverse-dynamics torque check needs (τ = M(q_d) q̈_d + c(q_d, q̇_d) + g(q_d)). Implemented by
// JointReference (from a file, or a posture held) and PathReference (a task-space path).
#pragma once

#include <Eigen/Dense>

#include "trajectories/Reference.h"

namespace trajectories {

class JointSpaceReference : public Reference {
 public:
  virtual int numJoints() const = 0;  // n; size() is 2n
  int size() const override { return 2 * numJoints(); }
  // q̈_d(t) (rad/s² or m/s²); qdd resized to n if needed (no allocation otherwise).
  virtual void jointAcceleration(double t, Eigen::VectorXd* qdd) const = 0;
};

}  // namespace trajectories
