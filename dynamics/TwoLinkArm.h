// dynamics::TwoLinkArm — a planar two-link arm simulated by Simbody: two Pin joints about z in the
// horizontal plane (no gravity, no joint friction), links are uniform slender rods.
//
// x = [θ1, θ2, θ̇1, θ̇2] (rad, rad/s; θ1 from ground x, θ2 relative to link 1, counter-clockwise
// positive; angles are continuous, never wrapped), u = [τ1, τ2] joint torques (N·m).
// Dynamics H(q) q̈ + c(q, q̇) = τ + d(t), with H from Simbody's mass matrix, c = C(q, q̇) q̇ from
// Simbody's residual force at zero acceleration and zero applied force, and d the input
// disturbance (Plant::setDisturbance) added to the joint torques as a Simbody force.
// model() is the relinearisation at the current state (MultibodyPlant's, here without gravity
// or damping):
//   A = [0 I; 0 0], B = [0; H⁻¹], g = [0; −H⁻¹ c].
// Cost: step() is one Runge–Kutta–Merson step per sample (5 Simbody realizations), about 380 k
// instructions (≈ 30 µs on the project machine), 10 heap allocations inside Simbody's forward
// dynamics (its own integrator: 490 k, 148 allocations); an input disturbance adds 4.5–5.3 k
// (const, random, sin) and no allocation. model() about 19 k instructions (≈ 2 µs), 20
// allocations inside Simbody's calcM() and residual-force operator.
#pragma once

#include "dynamics/MultibodyPlant.h"

namespace dynamics {

// Uniform slender rods: centre of mass at l/2, inertia m l²/12 about it (about z).
struct TwoLinkArmParameters {
  double l1 = 1.0;  // m, link 1 length
  double l2 = 1.0;  // m, link 2 length
  double m1 = 1.0;  // kg, link 1 mass
  double m2 = 1.0;  // kg, link 2 mass
};

// One model of MultibodyPlant: MultibodyPlant(twoLinkArmDescription(l1, l2, m1, m2), gravity 0,
// both joints actuated, name "arm"); state, stepping, model(), modelAt() and the disturbance are
// MultibodyPlant's. This class adds the planar (x, y) views of the tip frame and the checks of
// the arm's parameters; massMatrix() and coriolis() return fixed-size 2 × 2 / 2 results.
class TwoLinkArm : public MultibodyPlant {
 public:
  // Throws std::invalid_argument, naming the parameter and the range, unless every parameter
  // and the inertia products m1·l1², m2·l2², m2·l1² lie in [kMinPlantParameter,
  // kMaxPlantParameter] (Plant.h) and the settings are valid. Starts at x = 0, t = 0.
  explicit TwoLinkArm(TwoLinkArmParameters p = {}, IntegratorSettings settings = {});
  ~TwoLinkArm() override;
  TwoLinkArm(TwoLinkArm&&) noexcept;
  TwoLinkArm& operator=(TwoLinkArm&&) noexcept;

  // At the current state, all computed by Simbody:
  Eigen::Matrix2d massMatrix() const;           // H(q), kg·m²
  Eigen::Vector2d coriolis() const;             // c(q, q̇) = C(q, q̇) q̇, N·m
  Eigen::Vector2d endEffectorPosition() const;  // tip of link 2 in ground (x, y), m
  // J = ∂p_GE/∂q, the end effector's Jacobian with respect to the joint angles (rows x, y;
  // columns θ1, θ2; m/rad), from Simbody's SimbodyMatterSubsystem::multiplyByStationJacobian
  // (for Pin joints q̇ = u, so the speed Jacobian is the angle Jacobian). With
  // endEffectorPosition() it linearises a task-space limit at the current sample:
  // p(q) ≈ p(q_k) + J(q_k) (q − q_k), e.g. a wall p_y(q) ≤ wall_y as
  // p_y(q_k) + J.row(1) (q − q_k) ≤ wall_y.
  // Cost at the current state (a step leaves it realized): position and Jacobian together about
  // 6.3 k instructions (≈ 0.5 µs), 4 heap allocations, all inside Simbody's
  // multiplyByStationJacobian (2 per column; MultibodyPlant::frameJacobianInto); the *At() form
  // adds a scratch realize (≈ 17 k).
  Eigen::Matrix2d endEffectorJacobian() const;
  Eigen::Vector2d endEffectorVelocity() const;  // m/s, = J q̇
  // kineticEnergy() (J) is MultibodyPlant's.

  // The same at an arbitrary state x (size 4) on a scratch Simbody state: the simulation is not
  // disturbed. Throw std::invalid_argument on a wrong size or non-finite x.
  Eigen::Matrix2d massMatrixAt(const Eigen::VectorXd& x) const;
  Eigen::Vector2d coriolisAt(const Eigen::VectorXd& x) const;
  Eigen::Vector2d endEffectorPositionAt(const Eigen::VectorXd& x) const;
  Eigen::Matrix2d endEffectorJacobianAt(const Eigen::VectorXd& x) const;
  Eigen::Vector2d endEffectorVelocityAt(const Eigen::VectorXd& x) const;
  // kineticEnergyAt(x) is MultibodyPlant's.

  const TwoLinkArmParameters& parameters() const { return p_; }

 private:
  TwoLinkArmParameters p_;
  int tip_;                        // index of the frame "tip" in description().frames
  mutable Eigen::MatrixXd jacobian_;  // 3 × 2, sized once: the Jacobian queries allocate nothing
};

}  // namespace dynamics
