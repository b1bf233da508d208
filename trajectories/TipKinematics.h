// trajectories::TipKinematics — the forward kinematics of one point (the "tip") of a robot with
// n joint coordinates q, as inverse kinematics needs it (issue 19). trajectories/ knows no
// Simbody: app/ adapts dynamics::MultibodyPlant (Simbody's station position and station
// Jacobian on a scratch state) to this interface.
//
// Units: q in rad (revolute) or m (prismatic), positions in m in the ground frame, J = ∂p/∂q.
#pragma once

#include <Eigen/Dense>

namespace trajectories {

class TipKinematics {
 public:
  virtual ~TipKinematics() = default;
  virtual int numJoints() const = 0;
  // The tip's position p(q) (m, ground frame) and its Jacobian J(q) = ∂p/∂q (3 × n). J may be
  // null when only p is wanted. q has numJoints() entries. May be called from one thread at a
  // time (implementations keep scratch state).
  virtual void evaluate(const Eigen::VectorXd& q, Eigen::Vector3d* p, Eigen::MatrixXd* J) const = 0;
  // Joint position limits (numJoints() each; ±infinity where a joint has none).
  virtual Eigen::VectorXd lowerLimits() const = 0;
  virtual Eigen::VectorXd upperLimits() const = 0;
};

}  // namespace trajectories
