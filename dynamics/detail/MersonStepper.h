// Internal (not installed): dynamics::detail::MersonStepper — an error-controlled explicit
// Runge–Kutta–Merson stepper that advances a Simbody System through System::realize() and
// State::getYDot(), with all work storage allocated once in initialize().
//
// Why it exists: SimTK::RungeKuttaMersonIntegrator evaluates its stages with SimTK::Vector
// expression temporaries (`y0 + (h/3)*f0`), builds error-norm views and copies the previous state
// on every step: 118 heap allocations per 1 ms sample on the n = 1000 chain and ~148 on the arm,
// none of them in our code (measured with a malloc hook recording backtraces); no other Simbody
// integrator or setting goes below 82 (RK3 on the chain). This class is the same method with the
// same error control, written with preallocated vectors, so a sample costs no allocation beyond
// what the derivative evaluation does (none for the chain's custom System::Guts; for a
// SimbodyMatterSubsystem, inside Simbody's forward dynamics: 2 per System::realize(Stage::
// Acceleration), 7 per calcAccelerationIgnoringConstraints through a DerivativeSource).
// The plants stay Simbody systems: every derivative comes from Simbody, either
// System::realize(Stage::Acceleration) or a plant's DerivativeSource (below) that calls
// Simbody's forward-dynamics operator after fewer realizations.
//
// Method (Hairer–Nørsett–Wanner I, table 4.1; Simbody 3.7's RungeKuttaMersonIntegratorRep):
//   f1 = f(t0 + h/3, y0 + h/3 f0)            f2 = f(t0 + h/3, y0 + h/6 (f0 + f1))
//   f3 = f(t0 + h/2, y0 + h/8 (f0 + 3 f2))   ys = y0 + h/2 (f0 − 3 f2 + 4 f3),  f4 = f(t0 + h, ys)
//   y1 = y0 + h/6 (f0 + 4 f3 + f4)   (4th order, propagated)
//   error estimate e = |y1 − ys| / 5 (difference to the embedded 3rd-order solution), order 4.
// The arithmetic is evaluated in the same order as Simbody's expressions, so on the same step
// sequence the results agree with Simbody's integrator to rounding (tested: bitwise on 1 ms
// samples of all three plants, with the same accepted and rejected step counts).
// Error control is Simbody's: u and z errors are weighted by min(w, 1/|v|) (relative above 1,
// absolute below) frozen at the start of the step, q errors by the u weights (qdot = u here);
// the norm is RMS (or infinity) per group, and the largest group norm must not exceed `accuracy`
// (a NaN anywhere in the error estimate rejects the step).
// Step sizes follow Simbody's AbstractIntegratorRep::adjustStepSize (safety 0.9, shrink ≥ 0.1×,
// grow ≤ 5×, hysteresis 0.9/1.2; initial step = the System's time scale / 10); no step crosses
// the target time, and the last step of stepTo() ends at exactly that time.
//
// Preconditions, checked in initialize() (std::logic_error otherwise): the System has no
// constraint equations (no projection is needed), no event triggers, no prescribed motion, and
// qdot = u (nq = nu and N(q) = I, true for Pin and Slider mobilizers and for z-only systems).
// Discrete inputs may be changed through updState() between stepTo() calls; the next step
// re-realizes the derivatives. Auto-update discrete variables are not supported (none are used).
#pragma once

#include <Simbody.h>

#include <string>
#include <vector>

#include "dynamics/Plant.h"

namespace dynamics::detail {

// What a plant may give the stepper instead of System::realize(Stage::Acceleration) (issue 20):
// ydot at the state's time and y, computed by Simbody in fewer realizations (e.g.
// MultibodyPlant: the matter subsystem alone realized through Stage::Dynamics, then
// SimbodyMatterSubsystem::calcAccelerationIgnoringConstraints with the plant's known forces).
// It must equal realize(Acceleration)'s ydot (the plants test this to rounding, and bitwise on
// their trajectories) and leave the state valid for a later System::realize().
class DerivativeSource {
 public:
  virtual ~DerivativeSource() = default;
  // ydot = [qdot; udot; zdot] (contiguous, size ny), valid until the state changes.
  virtual const SimTK::Real* calcYDot(SimTK::State& s) = 0;
  // Realizes what the plant needs of a step's end state (at least the kinematics through
  // Stage::Velocity), in place of System::realize(s, Stage::Velocity).
  virtual void realizeVelocity(SimTK::State& s) = 0;
  // False when ydot at s does not depend on the state's time (no time-varying force): the
  // stepper then leaves the time at the step's start for the inner stages (whose times only
  // matter through the derivatives) and sets it at the last stage, saving the Time-stage
  // realizations that setTime() forces. Asked once per attempted step.
  virtual bool dependsOnTime(const SimTK::State& s) const = 0;
};

class MersonStepper {
 public:
  // The System must outlive the stepper and have been realized to Stage::Topology.
  // Throws std::invalid_argument unless accuracy is finite and > 0 and maxAttemptsPerSample >= 1.
  MersonStepper(const SimTK::System& system, double accuracy, bool useInfinityNorm,
                long maxAttemptsPerSample);

  // Takes a copy of s (time, continuous and discrete state), realizes it to Stage::Acceleration,
  // checks the preconditions above, sizes the work vectors (the only allocations), and resets the
  // step size and the statistics. Throws std::logic_error on an unsupported System.
  void initialize(const SimTK::State& s);

  // The current state at time(), realized at least to Stage::Velocity after a step (with a
  // DerivativeSource: as far as its realizeVelocity() goes).
  const SimTK::State& getState() const { return state_; }
  // Writable current state, for changing discrete inputs between steps (not y or t).
  SimTK::State& updState() { return state_; }
  double time() const { return state_.getTime(); }

  // Marks the start of a sample: saves (t, y) for restoreSampleStart() and starts counting the
  // sample's attempted steps. initialize() marks too.
  void beginSample();
  // Puts (t, y) back where beginSample() saved them and resets the step size.
  void restoreSampleStart();

  // Advances from time() to exactly tNext with as many error-controlled steps as needed (a
  // sample may take several stepTo() calls, e.g. split at a disturbance's step edge).
  // Throws std::invalid_argument unless tNext > time(); std::runtime_error when the step size
  // underflows (e.g. the derivatives are not finite) or when the sample's attempted steps since
  // beginSample() would exceed maxAttemptsPerSample; the state is then restoreSampleStart()ed.
  // No heap allocation.
  //
  // An accepted step never leaves a non-finite y: a non-finite y1 makes its error estimate
  // |y1 − ys|/5 inf or NaN (inf − inf), every weight is >= 0 and finite for finite y0, so the
  // weighted norm is inf or NaN and the step is rejected. By induction from a finite initial
  // state, every state stepTo() returns is finite.
  void stepTo(double tNext);

  // Evaluations that find the state below Stage::Acceleration call source->calcYDot() instead of
  // realizing; nullptr (the default) realizes. The source must outlive its use here.
  void setDerivativeSource(DerivativeSource* source) { source_ = source; }

  IntegratorStats stats() const { return stats_; }
  // Step size (s) the next step will try (before limiting to the target time).
  double predictedStepSize() const { return h_; }

 private:
  // Realizes the derivatives at the state's (t, y); returns f = ydot (contiguous, size ny).
  const SimTK::Real* derivatives();
  // One attempt from (t0_, y0_, f0_) to t1. Leaves y1 in the state (realized to Velocity) and
  // returns the weighted error norm of the embedded error estimate.
  double attempt(double t1);
  // Simbody's adjustStepSize: updates h_ from the error norm; true when the step is accepted.
  bool adjustStepSize(double errNorm, bool hWasArtificiallyLimited);
  // restoreSampleStart(), then throws std::runtime_error(what).
  [[noreturn]] void fail(const std::string& what);
  double groupNorm(const double* weights, const double* err, int n) const;

  const SimTK::System& system_;
  DerivativeSource* source_ = nullptr;
  double accuracy_;
  bool useInfinityNorm_;
  SimTK::State state_;
  int nq_ = 0, nu_ = 0, nz_ = 0, ny_ = 0;
  long maxAttempts_;  // attempted steps allowed per sample
  long attemptsAtSampleStart_ = 0;
  double h_ = 0.0;   // s, current step size
  double t0_ = 0.0;  // s, start of the step being attempted
  double tStart_ = 0.0;  // s, start of the sample (beginSample), with y in ystart_
  // Work storage, size ny_ (scale: nu_ + nz_; weighted errors: ny_), allocated in initialize().
  std::vector<double> y0_, f0_, fa_, fb_, ysave_, scale_, werr_, ystart_;
  std::vector<double> uWeights_, zWeights_;  // the State's unit weights (Instance stage)
  IntegratorStats stats_;
};

}  // namespace dynamics::detail
