// dynamics::MultibodyPlant — any fixed-base robot (dynamics::RobotDescription) simulated by
// Simbody under a zero-order-hold input (issue 19). The two-link arm (dynamics/TwoLinkArm.h) is
// one model of it.
//
// Model: n movable joints (Pin about the joint axis for revolute/continuous, Slider along it for
// prismatic, built as shared/simbody-notes.md "Robots from URDF" says), gravity g (m/s², ground
// frame; zero adds no gravity element), viscous joint damping D = diag(damping), r actuated
// joints (S: n × r selection, the columns the actuated joints' indices). Dynamics
//   M(q) q̈ + c(q, q̇) + G(q) + D q̇ = S (u + d(t)),
// with M from Simbody's calcM, c = C(q, q̇) q̇ from its residual force at zero acceleration and zero
// applied force, G the generalized gravity force (minus Simbody's gravity mobility forces), d the
// input disturbance (Plant::setDisturbance) added to the actuated joints' forces.
//
// State x = [q; q̇] (n + n: the joints in RobotDescription order), u = the actuated joints' forces
// (r: N·m or N, in the order of `actuatedJoints`).
// model() is the relinearisation at the current state (as the arm's):
//   A = [0 I; 0 −M⁻¹D], B = [0; M⁻¹S], g = [0; −M⁻¹(c + G)],
// or with MultibodyPlantOptions::linearization kTaylor the forward dynamics' Taylor expansion.
// A's sparsity pattern is fixed for a plant (the −M⁻¹D block is dense over the damped columns,
// kTaylor's whole lower half is dense, stored even where a value is zero); A is constant when no
// joint is damped (kRelinearized). M⁻¹ is Eigen's
// fixed-size closed-form inverse for n ≤ 4 (the two-link arm's arithmetic, so its runs are
// bitwise what they were before this class), a preallocated Cholesky (LLT) above.
//
// Simbody system: bodies and mobilizers in the description's order, parents first where a child
// joint is listed before its parent (x keeps the description's order); a body of mass 0 is
// Body::Massless (checked: it and Body::Rigid of mass 0 give the same accelerations while the
// body carries a massive child; as a moving leaf both give NaN accelerations without an error,
// hence the subtree-mass check below); forces in the order
// inputs (Force::MobilityDiscreteForce, input order), disturbance, dampers
// (Force::MobilityLinearDamper), gravity (Force::Gravity, only for g ≠ 0). The arm's system is
// exactly the one TwoLinkArm always built (identity frames where the axis is z).
//
// Queries at the current state, and *At(x) on a scratch Simbody state (the simulation is not
// disturbed); frame queries take an index into description().frames. The *Into forms write
// into caller storage sized once and allocate nothing in lpctl's code.
//
// Cost in instructions (callgrind, Simbody 3.7, -O3; µs estimated at the arm's measured 30 µs
// per 377 k-instruction sample on the idle project machine: wall times taken while 5 helpers
// shared its 2 cores were 2–5× larger) and heap allocations, none of them in lpctl's code:
//   step(): one Runge–Kutta–Merson step of 5 derivative evaluations per 1 ms sample while the
//     motion is moderate at the default accuracy (a free-falling UR5 whose wrists whip round
//     takes ~2.5). With ForwardDynamics::kOperator (the default; issue 20: the matter subsystem
//     alone realized, as its kinematics only where that suffices, then Simbody's
//     forward-dynamics operator on the known forces, detail/OperatorDynamics.h): arm 171 k
//     (was 220 k ≈ 17.5 µs; `lpctl arm-circle`), models/ur5.urdf (`ur5-circle`, gravity) 387 k
//     (was 441 k); 7 allocations per evaluation inside Simbody's
//     calcAccelerationIgnoringConstraints. With kRealize (System::realize(Stage::Acceleration)
//     per evaluation, as before issue 20): arm 377 k (≈ 30 µs), the 4-joint spatial test robot
//     515 k (≈ 41 µs), a UR5-like 6-joint arm 587 k (≈ 47 µs), ur5.urdf 583 k; 2 allocations
//     per realization inside Simbody's forward dynamics. Both give bitwise the same states.
//   model(): arm 20 k (≈ 1.6 µs), 4 joints 33 k, UR5-like 56 k (≈ 4.5 µs, Cholesky included);
//     3n + 4 allocations inside Simbody's calcM() and 10 inside its
//     calcResidualForceIgnoringConstraints() (arm 20, UR5-like 32); gravity's body forces are
//     cached by the realize (0).
//   framePositionAndJacobianInto(): arm 6.3 k (≈ 0.5 µs), 4 allocations (2 per column inside
//     Simbody's multiplyByStationJacobian, n ≤ 4); UR5-like 16.4 k (≈ 1.3 µs), 11 allocations
//     inside Simbody's calcStationJacobian (n > 4, cheaper there).
//   The forms returning Eigen::MatrixXd/VectorXd allocate their result (1) besides.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "dynamics/Plant.h"
#include "dynamics/robot/RobotDescription.h"

namespace dynamics {

// What model() returns (issue 19).
enum class ModelLinearization {
  // The report's relinearisation: A = [0 I; 0 −M⁻¹D], B = [0; M⁻¹S], g = [0; −M⁻¹(c + G)] — exact
  // for q̈ at the state, but A holds no ∂q̈/∂q: the change of gravity and of M with the posture
  // over a horizon is not predicted (a cart-pole's model is then not even controllable).
  kRelinearized,
  // The first-order Taylor expansion of the forward dynamics f(x, u) = [q̇; M⁻¹(S u − c − G −
  // D q̇)] at the state x and the input u held over the last sample (0 after reset()):
  // A = ∂f/∂x (lower half by central differences, step ε^(1/3)·(1 + |x_j|)), B = [0; M⁻¹S] at x,
  // g = f(x, u) − A x − B u, so ẋ = A x + B u + g equals f at (x, u) and follows it to first order
  // around. Costs 4n more evaluations of M and c + G per model (n joints).
  kTaylor,
};

struct MultibodyPlantOptions {
  Eigen::Vector3d gravity = Eigen::Vector3d(0, 0, -9.81);  // m/s², ground frame (URDF: z up)
  // Indices into description.joints of the actuated joints, in input order. Empty: every joint.
  std::vector<int> actuatedJoints;
  std::string name = "robot";  // Plant::name(), used in step() errors and input checks
  ModelLinearization linearization = ModelLinearization::kRelinearized;
};

class MultibodyPlant : public Plant {
 public:
  // Throws std::invalid_argument("robot 'NAME' (SOURCE): ...") naming the joint, link or frame
  // when the description cannot be simulated: no joint, bodies not one per joint, a parent body
  // out of range or a loop, a zero axis, a non-finite number, a joint or frame rotation that is
  // not a rotation, a negative mass, mass 0 with an inertia, an inertia that is not symmetric or
  // that Simbody refuses (triangle inequality), negative damping, an actuated index out of range
  // or repeated, a movable joint whose subtree is massless (M singular), or a mass matrix that
  // is singular at q = 0 (naming the joint its null direction moves most, e.g. a point mass on
  // its own axis). Starts at x = 0, t = 0.
  MultibodyPlant(RobotDescription description, MultibodyPlantOptions options = {},
                 IntegratorSettings settings = {});
  ~MultibodyPlant() override;
  MultibodyPlant(MultibodyPlant&&) noexcept;
  MultibodyPlant& operator=(MultibodyPlant&&) noexcept;

  std::string name() const override;
  int numStates() const override;   // 2n
  int numInputs() const override;   // r
  int numJoints() const;            // n
  void reset(const Eigen::VectorXd& x0, double t0) override;
  void step(const Eigen::VectorXd& u) override;
  const Eigen::VectorXd& state() const override;
  // For n > 4, throws std::runtime_error when the Cholesky factorisation of M fails at the state
  // (M is positive definite wherever the description passed the checks above, up to rounding).
  void model(LinearModel* out) const override;
  void modelAt(const Eigen::VectorXd& x, LinearModel* out) const override;
  IntegratorStats integratorStats() const override;

  const RobotDescription& description() const;
  const MultibodyPlantOptions& options() const;
  const std::vector<int>& actuatedJoints() const;  // never empty after construction

  // At the current state (the state a step() left), all computed by Simbody:
  Eigen::MatrixXd massMatrix() const;       // M(q), n × n
  Eigen::VectorXd coriolis() const;         // c(q, q̇) = C(q, q̇) q̇, n
  Eigen::VectorXd gravityForces() const;    // G(q), n (M q̈ + c + G + D q̇ = S u)
  Eigen::Vector3d framePosition(int frame) const;             // origin of the frame in ground, m
  Eigen::MatrixXd frameJacobian(int frame) const;             // ∂p/∂q (= ∂v/∂q̇), 3 × n
  Eigen::Vector3d frameVelocity(int frame) const;             // m/s
  double kineticEnergy() const;                               // J
  // J: gravity's, V = −Σ m_b g·p_com,b (zero where every mass centre is at the ground origin's
  // height; always 0 without gravity), so that G = ∂V/∂q.
  double potentialEnergy() const;

  // The same at an arbitrary state x (size 2n) on a scratch state. Throw std::invalid_argument
  // on a wrong size or non-finite x.
  Eigen::MatrixXd massMatrixAt(const Eigen::VectorXd& x) const;
  Eigen::VectorXd coriolisAt(const Eigen::VectorXd& x) const;
  Eigen::VectorXd gravityForcesAt(const Eigen::VectorXd& x) const;
  Eigen::Vector3d framePositionAt(const Eigen::VectorXd& x, int frame) const;
  Eigen::MatrixXd frameJacobianAt(const Eigen::VectorXd& x, int frame) const;
  Eigen::Vector3d frameVelocityAt(const Eigen::VectorXd& x, int frame) const;
  double kineticEnergyAt(const Eigen::VectorXd& x) const;
  double potentialEnergyAt(const Eigen::VectorXd& x) const;

  // Allocation-free forms for the control loop: the frame's position p (m) and Jacobian J
  // (3 × n, resized once) at x — on the plant's current Simbody state when x equals state(),
  // else on the scratch state. Only positions matter (q = x.head(n)).
  void framePositionAndJacobianInto(const Eigen::VectorXd& x, int frame, Eigen::Vector3d* p,
                                    Eigen::MatrixXd* J) const;
  // The Jacobian alone, on the same state as framePositionAndJacobianInto.
  void frameJacobianInto(const Eigen::VectorXd& x, int frame, Eigen::MatrixXd* J) const;

  // ẋ = [q̇; q̈] (2n, joint order) at time t (s), state x, input u held and the disturbance's
  // terms for sample k at t, on a scratch Simbody state, computed `how`: the operator path the
  // stepper uses by default (ForwardDynamics::kOperator) or System::realize(Stage::Acceleration).
  // For tests (issue 20: the two agree to rounding); allocates. Throws std::invalid_argument on a
  // wrong size or non-finite x or u.
  Eigen::VectorXd derivativeAt(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                               long k, ForwardDynamics how) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dynamics
