// dynamics::Plant — a mechanical system simulated by Simbody, driven by a zero-order-hold input.
//
// Contract
// - The sample time dt (s) is fixed at construction. After reset(x0, t0) and k calls of step(u),
//   time() == t0 + k·dt exactly (computed from the sample counter, never accumulated).
// - step(u) holds u constant over [t_k, t_k + dt] and integrates the Simbody system with an
//   error-controlled Runge–Kutta–Merson stepper that never steps past the sample boundary
//   (IntegratorSettings::method). With the default method a step allocates nothing outside
//   Simbody's own realize() (see IntegratorMethod).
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
  // allocation per sample beyond the System's own realize() (none for the chain, 2 per
  // derivative evaluation inside Simbody's multibody forward dynamics). The default.
  kRungeKuttaMerson,
  // SimTK::RungeKuttaMersonIntegrator, for reference: about 120–150 heap allocations per sample
  // inside Simbody's integrator (expression temporaries, error-norm views, state copies).
  kSimbodyRungeKuttaMerson,
};

struct IntegratorSettings {
  double sampleTime = 1e-3;  // s
  // Integrator accuracy (relative/absolute per Simbody's error norm). 1e-10 keeps integration
  // error orders of magnitude below the tracking errors we report (shared/simbody-notes.md).
  double accuracy = 1e-10;
  IntegratorMethod method = IntegratorMethod::kRungeKuttaMerson;
};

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
  // Holds u (size numInputs()) for one sample and advances to the next sample time.
  // Throws std::invalid_argument on a wrong size or non-finite u; std::runtime_error (Simbody's
  // method: a SimTK exception) when integration fails, e.g. the step size underflows because the
  // state overflows; with the default method the plant is then left unchanged.
  virtual void step(const Eigen::VectorXd& u) = 0;
  virtual const Eigen::VectorXd& state() const = 0;
  // t0 + k·dt, computed from the sample counter k (never accumulated), so it is exact for k·dt.
  virtual double time() const { return t0_ + static_cast<double>(k_) * settings_.sampleTime; }
  long sampleIndex() const { return k_; }
  virtual IntegratorStats integratorStats() const { return {}; }

  // Continuous model at the current state (see the contract above). Fills *out, reusing its
  // storage where the sizes already match.
  virtual void model(LinearModel* out) const = 0;

 protected:
  // Throws std::invalid_argument unless sampleTime and accuracy are finite and positive and the
  // method is a known IntegratorMethod.
  explicit Plant(IntegratorSettings s) : settings_(checkedSettings(s)) {}
  static IntegratorSettings checkedSettings(IntegratorSettings s);
  // Throws std::invalid_argument naming `what` unless v has `size` entries, all finite.
  static void requireFiniteVector(const Eigen::VectorXd& v, Eigen::Index size, const char* what);
  // Throws std::invalid_argument naming `what` unless value is finite and > 0.
  static void requirePositive(double value, const char* what);
  IntegratorSettings settings_;
  double t0_ = 0.0;  // s, time of sample 0 (set by reset)
  long k_ = 0;       // samples stepped since reset
};

}  // namespace dynamics
