// Task-space circle at constant speed, and the arm's joint-space reference that follows it.
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "trajectories/Reference.h"
#include "trajectories/TwoLinkKinematics.h"

namespace trajectories {

// Circle traversed counter-clockwise at constant speed:
//   p(t) = center + radius·[cos ψ(t), sin ψ(t)],  ψ(t) = 2π t / period + phase.
// Defaults are the report's: centre (1, 0) m, radius 0.5 m, one turn in 2π s.
struct CircleSpec {
  Eigen::Vector2d center{1.0, 0.0};  // m
  double radius = 0.5;               // m, > 0
  double period = 6.283185307179586; // s per turn, > 0
  double phase = 0.0;                // rad, ψ(0)
};

class TaskCircle {
 public:
  // Throws std::invalid_argument on non-positive or non-finite radius/period, non-finite centre
  // or phase.
  explicit TaskCircle(CircleSpec spec = {});
  const CircleSpec& spec() const { return spec_; }
  double angularRate() const { return omega_; }  // dψ/dt = 2π/period, rad/s
  double angle(double t) const;                  // ψ(t), rad (not wrapped)
  Eigen::Vector2d position(double t) const;      // m
  Eigen::Vector2d velocity(double t) const;      // m/s
  Eigen::Vector2d acceleration(double t) const;  // m/s²

 private:
  CircleSpec spec_;
  double omega_;
};

// Joint-space reference x_d(t) = [q1, q2, q̇1, q̇2] (rad, rad/s) for the two-link arm whose end
// effector follows the circle: q = inverse kinematics of p(t) on the chosen branch, q̇ = J(q)⁻¹ ṗ.
// q is continuous in t for all t (no 2π jumps where atan2 would wrap): θ1 keeps winding when the
// circle encloses the base, and the angles of x_d(0) are exactly inverseKinematics(p(0)).
class ArmCircleReference : public Reference {
 public:
  // Checks analytically (exact min/max of |p(t)| over the arc swept on [0, duration]) that the
  // circle stays strictly inside [minReach, maxReach]; otherwise throws std::invalid_argument
  // naming the worst time, point, its distance from the base and the limits. Also throws on an
  // invalid spec or geometry, or a negative / non-finite duration (s).
  // evaluate() at t outside [0, duration] is allowed and uses the same formulas; it is only
  // guaranteed non-singular inside the checked interval (it throws std::invalid_argument if the
  // point is outside the accepted reach).
  ArmCircleReference(CircleSpec spec, ArmGeometry geometry, ElbowBranch branch, double duration);

  int size() const override { return 4; }
  void evaluate(double t, Eigen::VectorXd* xd) const override;

  // Desired joint accelerations q̈_d(t) = J⁻¹ (p̈ − J̇ q̇) (rad/s²): what the joint reference's
  // rates q̇_d of evaluate() need, e.g. for the torque H(q) q̈ + c(q, q̇) the arm must produce.
  Eigen::Vector2d jointAcceleration(double t) const;

  // Circle point p(t) (m), the end effector's desired position.
  Eigen::Vector2d endEffector(double t) const { return circle_.position(t); }
  // Desired end-effector velocity ṗ(t) (m/s).
  Eigen::Vector2d endEffectorVelocity(double t) const { return circle_.velocity(t); }

  const TaskCircle& circle() const { return circle_; }
  const ArmGeometry& geometry() const { return geometry_; }
  ElbowBranch branch() const { return branch_; }
  double duration() const { return duration_; }
  // The times in [0, duration] (s) where |p(t)| is extreme over the swept arc (the ends and the
  // nearest/farthest points from the base): where the reach check looked, and where a check of
  // the reference's rates should look too (they peak next to the workspace boundary).
  const std::vector<double>& extremeTimes() const { return extremeTimes_; }

 private:
  // Continuous (unwrapped) polar angle of p(t), rad.
  double polarAngle(double t) const;
  // Continuous θ1 at t given the elbow angle θ2 there (includes theta1Offset_), rad.
  double continuousTheta1(double t, double theta2) const;

  TaskCircle circle_;
  bool baseOutside_ = false;  // |centre| > radius: polarAngle's first case
  double centerAngle_ = 0.0;  // arg centre, rad
  ArmGeometry geometry_;
  ElbowBranch branch_;
  double duration_;
  std::vector<double> extremeTimes_;
  double theta1Offset_ = 0.0;  // multiple of 2π aligning θ1(0) with the principal IK value
};

}  // namespace trajectories
