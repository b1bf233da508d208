// dynamics::TwoLinkArm — a planar two-link arm simulated by Simbody: two Pin joints about z in the
// horizontal plane (no gravity, no joint friction), links are uniform slender rods.
//
// x = [θ1, θ2, θ̇1, θ̇2] (rad, rad/s; θ1 from ground x, θ2 relative to link 1, counter-clockwise
// positive; angles are continuous, never wrapped), u = [τ1, τ2] joint torques (N·m).
// Dynamics H(q) q̈ + c(q, q̇) = τ, with H from Simbody's mass matrix and c = C(q, q̇) q̇ from
// Simbody's residual force at zero acceleration and zero applied force.
// model() is the relinearisation at the current state:
//   A = [0 I; 0 0], B = [0; H⁻¹], g = [0; −H⁻¹ c].
// Cost: step() is one Runge–Kutta–Merson step per sample (5 Simbody realizations), about 390 k
// instructions (≈ 30 µs on the project machine), 10 heap allocations inside Simbody's forward
// dynamics (its own integrator: 490 k, 148 allocations); model() about 19 k instructions
// (≈ 2 µs), 20 allocations inside Simbody's calcM() and residual-force operator.
#pragma once

#include <memory>
#include <string>

#include "dynamics/Plant.h"

namespace dynamics {

// Uniform slender rods: centre of mass at l/2, inertia m l²/12 about it (about z).
struct TwoLinkArmParameters {
  double l1 = 1.0;  // m, link 1 length
  double l2 = 1.0;  // m, link 2 length
  double m1 = 1.0;  // kg, link 1 mass
  double m2 = 1.0;  // kg, link 2 mass
};

class TwoLinkArm : public Plant {
 public:
  // Throws std::invalid_argument unless every parameter is finite and > 0 and the settings are
  // valid. Starts at x = 0, t = 0.
  explicit TwoLinkArm(TwoLinkArmParameters p = {}, IntegratorSettings settings = {});
  ~TwoLinkArm() override;
  TwoLinkArm(TwoLinkArm&&) noexcept;
  TwoLinkArm& operator=(TwoLinkArm&&) noexcept;

  std::string name() const override { return "arm"; }
  int numStates() const override { return 4; }
  int numInputs() const override { return 2; }
  void reset(const Eigen::VectorXd& x0, double t0) override;
  void step(const Eigen::VectorXd& u) override;
  const Eigen::VectorXd& state() const override;
  void model(LinearModel* out) const override;
  IntegratorStats integratorStats() const override;

  // At the current state, all computed by Simbody:
  Eigen::Matrix2d massMatrix() const;           // H(q), kg·m²
  Eigen::Vector2d coriolis() const;             // c(q, q̇) = C(q, q̇) q̇, N·m
  Eigen::Vector2d endEffectorPosition() const;  // tip of link 2 in ground (x, y), m
  Eigen::Vector2d endEffectorVelocity() const;  // m/s
  double kineticEnergy() const;                 // J

  // The same at an arbitrary state x (size 4) on a scratch Simbody state: the simulation is not
  // disturbed. Throw std::invalid_argument on a wrong size or non-finite x.
  Eigen::Matrix2d massMatrixAt(const Eigen::VectorXd& x) const;
  Eigen::Vector2d coriolisAt(const Eigen::VectorXd& x) const;
  Eigen::Vector2d endEffectorPositionAt(const Eigen::VectorXd& x) const;
  Eigen::Vector2d endEffectorVelocityAt(const Eigen::VectorXd& x) const;
  double kineticEnergyAt(const Eigen::VectorXd& x) const;

  const TwoLinkArmParameters& parameters() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dynamics
