// dynamics::Plant — a mechanical system simulated by Simbody, driven by a zero-order-hold input.
//
// Contract
// - The sample time dt (s) is fixed at construction. After reset(x0, t0) and k calls of step(u),
//   time() == t0 + k·dt exactly (computed from the sample counter, never accumulated).
// - step(u) holds u constant over [t_k, t_k + dt] and integrates the Simbody system with an
//   error-controlled Runge–Kutta–Merson stepper that never steps past the sample boundary
//   (IntegratorSettings::method). With the default method a step allocates nothing outside
//   Simbody's own realize() (see IntegratorMethod), with or without a disturbance.
// - setDisturbance(d) adds d(t) (InputDisturbance.h) to every input inside the integration, as a
//   Simbody force (mass, arm) or inside the chain's derivative; model() never contains it.
// - step() never returns a non-finite state and never works without bound: it throws
//   std::runtime_error instead (see step()).
// - state() is the measured state x(t_k) (all states measured).
// - model() is the continuous model at the current state, ẋ ≈ A x + B u + g:
//   for an LTI plant g = 0; for the arm it is the report's relinearisation
//   A = [0 I; 0 0], B = [0; H(q)⁻¹], g = [0; −H(q)⁻¹ c(q, q̇)], so that the controller's
//   forward-Euler prediction is x̂(k+1) = (I + A dt) x + (B dt) u + g dt.
//   A is sparse (the chain's A is an n×n shift); its sparsity pattern never changes for a plant.
#pragma once

#include <string>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include "dynamics/InputDisturbance.h"

namespace dynamics {

struct LinearModel {
  Eigen::SparseMatrix<double> A;  // n × n
  Eigen::MatrixXd B;              // n × r
  Eigen::VectorXd g;              // n, affine term (zero for LTI plants)
};

// How a sample is integrated. Both are the Runge–Kutta–Merson method with Simbody's error norm
// and step-size control, driving the same Simbody System; they agree to rounding.
enum class IntegratorMethod {
  // Project stepper (dynamics/detail/MersonStepper.h) with preallocated work vectors: no heap
  // allocation per sample beyond the derivative evaluations' own (none for the chain; per
  // evaluation inside Simbody's multibody forward dynamics, 7 with ForwardDynamics::kOperator,
  // 2 with kRealize). The default.
  kRungeKuttaMerson,
  // SimTK::RungeKuttaMersonIntegrator, for reference: about 120–150 heap allocations per sample
  // inside Simbody's integrator (expression temporaries, error-norm views, state copies).
  kSimbodyRungeKuttaMerson,
};

// Where the project stepper's derivatives come from on the Simbody multibody plants
// (MultibodyPlant, TwoLinkArm, PointMass; issue 20). All give bitwise the same trajectories.
enum class ForwardDynamics {
  // Simbody's forward-dynamics operator (SimbodyMatterSubsystem::
  // calcAccelerationIgnoringConstraints) on the plant's known forces, after realizing only the
  // matter subsystem (dynamics/detail/OperatorDynamics.h): the arm's step 377 k → 220 k
  // instructions per sample, the whole arm-circle loop 411 k → 256 k. 7 heap allocations per
  // evaluation inside the operator instead of 2. The default. Where the tree has no
  // constraint, Motion, lock or quaternion, the matter's stages are only its kinematics
  // (detail::MatterStages::kKinematicsOnly: Simbody's stage bodies would compute nothing else
  // there; the arm's step 222.0 k → 171.1 k instructions per sample, the UR5's 445.6 k →
  // 386.7 k; dynamics/detail/OperatorDynamics.h).
  kOperator,
  // System::realize(Stage::Acceleration) per evaluation: every subsystem, every stage.
  kRealize,
  // kOperator after the matter subsystem's own Simbody stage realizations (Subsystem::Guts::
  // realizeSubsystemTime..Dynamics) even where the kinematics would do: the reference the
  // kinematics-only stages are tested bitwise against.
  kOperatorRealizedStages,
};

// The tightest integrator accuracy accepted. Below it the stepper's error estimate |y1 − ys|/5 is
// rounding noise of the stage sums (about ε·h·|ẏ|, ε = 2.2e-16), not truncation error: tighter
// settings buy no accuracy and their cost grows without bound. Measured on the arm (zero torque,
// x0 = [0.3, 1.2, 1.5, −2], 2 s at dt = 1 ms), worst relative kinetic-energy error and attempted
// steps per sample: 1e-12: 4.3e-13, 1.3; 1e-14: 1.9e-14, 3.2; 1e-15: 1.4e-14, 5.2 (the floor);
// 1e-16: 1.6e-14, 9.2; 1e-17: 1.0e-13, 44; 1e-20: 5.3e-14, 64. On `lpctl arm-circle`'s first
// sample the work grows as 1/accuracy once the estimate is rounding-bound: 412 steps at 1e-23,
// 4.5 k at 1e-24, 45 k at 1e-25, 448 k at 1e-26 (44 s); 1e-30 does not finish.
inline constexpr double kMinAccuracy = 1e-15;

// Default bound on the integrator's work per sample (attempted steps, rejected ones included).
// Past it step() throws. At the default accuracy every plant takes 1 step per 1 ms sample; the
// most demanding settings measured that still run take ~1.2 k attempts per sample (`arm-circle
// --dt 1 --accuracy 1e-15`) and ~930 (`--period 0.01 --accuracy 1e-15`), so 10 k leaves a margin of
// 8× while bounding a failing sample's cost (measured CPU time: 0.35 s on the arm, 0.08 s on the
// chain at n = 1000; `lpctl arm-circle --period 1e-6 --duration 0.003` now exits 4 after 0.35 s).
// Settings that need more, e.g. `--period 1e-6` (joint speeds ~3e6 rad/s: ~1e6 steps per 1 ms
// sample), fail on their first sample instead of running for minutes.
inline constexpr long kDefaultMaxStepAttemptsPerSample = 10000;

struct IntegratorSettings {
  double sampleTime = 1e-3;  // s
  // Integrator accuracy (relative/absolute per Simbody's error norm), >= kMinAccuracy. 1e-10
  // keeps integration error orders of magnitude below the tracking errors we report
  // (shared/simbody-notes.md).
  double accuracy = 1e-10;
  IntegratorMethod method = IntegratorMethod::kRungeKuttaMerson;
  // Work bound: attempted integrator steps per sample, >= 1 (see kDefaultMaxStepAttemptsPerSample).
  long maxStepAttemptsPerSample = kDefaultMaxStepAttemptsPerSample;
  // For IntegratorMethod::kRungeKuttaMerson on the multibody plants; ignored otherwise.
  ForwardDynamics forwardDynamics = ForwardDynamics::kOperator;
};

// The range every physical plant parameter must lie in (lengths in m, masses in kg, and the
// arm's inertia products m·l² in kg·m²). Measured with Simbody 3.7 on the arm: l = 1e160 or
// 1e-154 makes Simbody's Inertia constructor throw (a NaN from l² overflowing or underflowing),
// l = 1e154 is accepted but gives H = inf silently, m = 1e-321 (subnormal) throws. Within
// [1e-100, 1e100] every quantity the plants form (H, H⁻¹, c, energies, the forces that move them)
// stays more than 100 orders of magnitude inside the double range.
inline constexpr double kMinPlantParameter = 1e-100;
inline constexpr double kMaxPlantParameter = 1e100;

// Integrator work since the last reset() (for reports and benchmarks).
struct IntegratorStats {
  long stepsTaken = 0;      // accepted integrator steps
  long stepsAttempted = 0;  // including rejected ones
  long realizations = 0;    // right-hand-side evaluations
};

class Plant {
 public:
  virtual ~Plant() = default;
  virtual std::string name() const = 0;
  virtual int numStates() const = 0;
  virtual int numInputs() const = 0;
  double sampleTime() const { return settings_.sampleTime; }

  // Puts the plant at state x0 (size numStates()) at time t0. Throws std::invalid_argument on a
  // wrong size or non-finite entries.
  virtual void reset(const Eigen::VectorXd& x0, double t0) = 0;
  // Holds u (size numInputs()) for one sample, applies the disturbance, and advances to the next
  // sample time. Throws std::invalid_argument on a wrong size or non-finite u (nothing changes).
  // Throws std::runtime_error("<name>: sample k (t = a s to b s): <what>") when the sample cannot
  // be integrated: the step size underflows (e.g. the state overflows), the sample needs more
  // than IntegratorSettings::maxStepAttemptsPerSample attempted steps, or the state at its end is
  // not finite. sampleIndex(), time() and state() then still describe the start of the sample;
  // with the default method the integrator is back there too and the plant can step on (with
  // kSimbodyRungeKuttaMerson call reset() first).
  virtual void step(const Eigen::VectorXd& u) = 0;
  virtual const Eigen::VectorXd& state() const = 0;
  // t0 + k·dt, computed from the sample counter k (never accumulated), so it is exact for k·dt.
  virtual double time() const { return t0_ + static_cast<double>(k_) * settings_.sampleTime; }
  long sampleIndex() const { return k_; }
  virtual IntegratorStats integratorStats() const { return {}; }

  // Continuous model at the current state (see the contract above). Fills *out, reusing its
  // storage where the sizes already match. It does not contain the disturbance.
  virtual void model(LinearModel* out) const = 0;
  // The same model at an arbitrary state x (size numStates()), e.g. a state estimate x̂: the
  // simulation is not disturbed. The LTI plants' model does not depend on the state (this is
  // model()); the arm evaluates H and c on a scratch Simbody state. Throws std::invalid_argument
  // on a wrong size or non-finite x.
  virtual void modelAt(const Eigen::VectorXd& x, LinearModel* out) const;

  // Input disturbance (InputDisturbance.h), applied by Simbody from the next step() on and kept
  // across reset() (`random` restarts with the sample counter). InputDisturbance() removes it.
  // Throws std::invalid_argument unless d is none or has numInputs() channels.
  void setDisturbance(const InputDisturbance& d);
  const InputDisturbance& disturbance() const { return disturbance_; }
  // The disturbance over the sample that starts at time() (the one the next step() applies),
  // size numInputs(): d.valueAt(i, sampleIndex(), time()), i.e. the value held over the sample
  // for const and random, the value at t_k for step and for sin (A sin(OMEGA t_k)); zeros without
  // a disturbance. For the CSV's d1..dr, recorded with u(k). No allocation after the first call.
  const Eigen::VectorXd& currentDisturbance() const;

  // Throws std::invalid_argument("<what> must be finite and in [1e-100, 1e+100] <unit>, got v")
  // unless value lies in [kMinPlantParameter, kMaxPlantParameter]: the one check of every
  // physical plant parameter and parameter product (constructors call it before Simbody sees
  // the values).
  static void requirePlantParameter(double value, const std::string& what, const char* unit);

 protected:
  // Throws std::invalid_argument unless sampleTime is finite and > 0, accuracy is finite and
  // >= kMinAccuracy, maxStepAttemptsPerSample >= 1 and the method is a known IntegratorMethod.
  explicit Plant(IntegratorSettings s) : settings_(checkedSettings(s)) {}
  static IntegratorSettings checkedSettings(IntegratorSettings s);
  // Throws std::invalid_argument naming `what` unless v has `size` entries, all finite.
  static void requireFiniteVector(const Eigen::VectorXd& v, Eigen::Index size, const char* what);
  // Throws std::invalid_argument naming `what` unless value is finite and > 0.
  static void requirePositive(double value, const char* what);
  IntegratorSettings settings_;
  double t0_ = 0.0;  // s, time of sample 0 (set by reset)
  long k_ = 0;       // samples stepped since reset
  InputDisturbance disturbance_;                   // none unless set
  mutable Eigen::VectorXd currentDisturbance_;     // currentDisturbance()'s storage
};

}  // namespace dynamics
