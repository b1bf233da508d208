// trajectories::JointReference — the joint-space reference of `lpctl robot --joint-reference
// FILE.csv`: x_d(t) = [q_d(t); q̇_d(t)] (size 2n, state order) from a table of joint positions.
//
// File (see TimeSeriesCsv.h for the exact CSV rules): header `t,q1,…,qn` or
// `t,q1,…,qn,qd1,…,qdn` (n given by the caller: the robot's joint count), then rows at strictly
// increasing times t (s), any spacing; q in rad (revolute) or m (prismatic), qd in rad/s or m/s.
//
// Meaning, for N rows at times t_1 < … < t_N:
//   - On [t_1, t_N]: q_d is the C² not-a-knot cubic spline through the rows (CubicSpline.h: with
//     2 rows the line, with 3 the parabola). Without qd columns, q̇_d and q̈_d are the spline's
//     first and second derivatives. With qd columns, q̇_d is a second spline through the given
//     velocities and q̈_d its derivative (the file's q and qd are taken as given, not checked
//     against each other).
//   - Before t_1 (the run starts at t = 0; a file may start later, or earlier): the first row's
//     position held at rest (q̇_d = q̈_d = 0).
//   - After t_N: the last row's position held at rest.
//   So q_d is continuous everywhere; q̇_d jumps at t_1 and t_N unless the file starts and ends at
//   rest (e.g. a repeated row at each end, or qd columns that are 0 there).
//   - A single row is accepted: that posture held at rest for all t (its qd cells, if present,
//     must be 0).
// Bad input throws std::invalid_argument "FILE:LINE: what was wrong, expected …".
#pragma once

#include <istream>
#include <optional>
#include <string>

#include <Eigen/Dense>

#include "trajectories/CubicSpline.h"
#include "trajectories/JointSpaceReference.h"
#include "trajectories/TimeSeriesCsv.h"

namespace trajectories {

class JointReference : public JointSpaceReference {
 public:
  // Reads FILE for a robot with numJoints ≥ 1 joints.
  static JointReference fromFile(const std::string& path, int numJoints);
  // The same from a stream; sourceName names it in messages.
  static JointReference fromStream(std::istream& in, const std::string& sourceName, int numJoints);
  // The posture q (finite, n ≥ 1 entries) held at rest for all t: the default reference
  // (regulation to x(0)) when given the initial posture. Throws std::invalid_argument otherwise.
  static JointReference hold(const Eigen::VectorXd& q);

  int numJoints() const override { return n_; }
  // x_d(t) = [q_d(t); q̇_d(t)]; xd resized to 2n if needed (no allocation otherwise).
  void evaluate(double t, Eigen::VectorXd* xd) const override;
  // q̈_d(t) (rad/s² or m/s²), e.g. for the inverse-dynamics torque check; resized to n if needed.
  void jointAcceleration(double t, Eigen::VectorXd* qdd) const override;

  double startTime() const { return t0_; }  // t_1 (s)
  double endTime() const { return t1_; }    // t_N (s)
  bool hasVelocities() const { return velocities_.has_value(); }

 private:
  static JointReference fromTable(const TimeSeriesTable& table, const std::string& sourceName,
                                  int n);
  JointReference(int n, double t0, double t1, Eigen::VectorXd qFirst, Eigen::VectorXd qLast,
                 std::optional<CubicSpline> positions, std::optional<CubicSpline> velocities);

  int n_;
  double t0_, t1_;
  Eigen::VectorXd qFirst_, qLast_;
  std::optional<CubicSpline> positions_;   // absent for a single row
  std::optional<CubicSpline> velocities_;  // present with qd columns (and ≥ 2 rows)
};

}  // namespace trajectories
