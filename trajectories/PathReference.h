// trajectories::PathReference — the joint-space reference x_d(t) = [q_d(t); q̇_d(t)] (size 2n) of
// a task-space path: the tip follows TaskPath p(t) by inverse kinematics, solved once before the
// run on a time grid.
//
// Construction (all the work; the kinematics are not kept):
//   - Grid times t_k = (k·m)·dt, k = 0..K, m = samplesPerPoint, K = ⌈endTime / (m·dt)⌉: the very
//     doubles the controller forms as sample times j·dt (ClosedLoop, HorizonController), so at
//     every m-th sample x_d is exactly the grid value.
//   - q_k = InverseKinematics(p(t_k)) seeded from q_{k−1} (least joint motion from it; q_0 from
//     the given seed), within the joint limits.
//   - q̇_k = J(q_k)⁺ ṗ(t_k): the minimum-norm joint rates (the pseudo-inverse drops directions
//     with singular values below 1e-10·σ_max). A joint on one of its limits whose rate would
//     take it beyond is held there (rate 0, its column dropped from J, recomputed until no such
//     joint is left); if the others cannot produce ṗ then, J q̇ ≠ ṗ (the least-squares rates).
//   - q̈_k = J⁺ (p̈(t_k) − J̇ q̇_k) with the same free joints, J̇ q̇ by a central difference of J
//     along q̇ (joint step 6e-6 rad·(1 + |q|∞)/|q̇|∞: error ~1e-10 relative; measured 3e-10
//     rad/s² on the report's circle; for the torque check, not for tracking).
//   - Redundant arms (more joints than 3 position coordinates): the least-motion postures q_k
//     follow the minimum-norm rates to first order in the grid step only, so the differences
//     (q_{k+1} − q_k)/step differ from the mean of q̇_k and q̇_{k+1} by O(step) in J's null
//     space (task space: J·that difference matches ṗ to second order). Measured on the UR5-like
//     arm, 0.15 m circle in 4 s: 4.2e-5 rad/s at a 1 ms grid (|q̇| up to 0.84 rad/s), halving
//     with the step. Non-redundant arms have no null space and no such mismatch.
// Evaluation (no allocation once xd has size 2n; O(1) lookup):
//   - between grid points, cubic Hermite interpolation of q from (q_k, q̇_k), (q_{k+1}, q̇_{k+1})
//     with q̇_d its exact time derivative (so x_d is C¹ and consistent); q̈_d interpolated
//     linearly between the q̈_k. At t = t_k exactly: q_k, q̇_k, q̈_k.
//   - before t = 0: q_0 at rest; after t_K: q_K at rest (choose endTime ≥ the run's duration
//     plus the prediction horizon).
//   - taskPoint(t) is the path itself, p(t) (m), for the CSV's ee_*_ref columns.
// Errors (std::invalid_argument, before the run), prefixed by the path's describe():
//   "the path leaves the reachable set at t = T s (point X, Y, Z m: residual R m)"
//   "the path needs joint 'NAME' beyond its limit at t = T s (point X, Y, Z m: 'NAME' would be
//    at V, limits [LO, HI])"
// and for bad arguments (sizes, non-finite seed, dt ≤ 0, m < 1, endTime < 0).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "trajectories/InverseKinematics.h"
#include "trajectories/JointSpaceReference.h"
#include "trajectories/TaskPath.h"
#include "trajectories/TipKinematics.h"

namespace trajectories {

struct PathGrid {
  double dt = 1e-3;         // s, the controller's sample time
  int samplesPerPoint = 1;  // grid step m·dt; 1: inverse kinematics at every sample time
  double endTime = 0.0;     // s: the grid covers [0, endTime]
};

class PathReference : public JointSpaceReference {
 public:
  // jointNames: numJoints() names for messages; seed: q near the first solution (e.g. the
  // robot's initial posture; its branch is the one followed).
  PathReference(std::unique_ptr<TaskPath> path, const TipKinematics& kinematics,
                std::vector<std::string> jointNames, const Eigen::VectorXd& seed, PathGrid grid,
                IkOptions ik = {});

  void evaluate(double t, Eigen::VectorXd* xd) const override;
  // q̈_d(t) (rad/s² or m/s²); resized to n if needed.
  void jointAcceleration(double t, Eigen::VectorXd* qdd) const override;
  // p_d(t) (m, ground frame).
  Eigen::Vector3d taskPoint(double t) const { return path_->position(t); }

  const TaskPath& path() const { return *path_; }
  int numJoints() const override { return n_; }
  int numGridPoints() const { return static_cast<int>(q_.cols()); }
  double gridTime(int k) const;         // t_k (s)
  double maxResidual() const { return maxResidual_; }  // m, worst |p(q_k) − p(t_k)| on the grid
  // Grid values (n × (K+1)): positions, rates, accelerations.
  const Eigen::MatrixXd& gridPositions() const { return q_; }
  const Eigen::MatrixXd& gridVelocities() const { return qd_; }
  const Eigen::MatrixXd& gridAccelerations() const { return qdd_; }

 private:
  // The grid interval [t_k, t_{k+1}] holding t (0 ≤ k ≤ K − 1), for 0 ≤ t ≤ t_K and K ≥ 1.
  int interval(double t) const;

  std::unique_ptr<TaskPath> path_;
  std::vector<std::string> names_;
  int n_;
  PathGrid grid_;
  Eigen::MatrixXd q_, qd_, qdd_;
  double maxResidual_ = 0.0;
};

}  // namespace trajectories
