// Internal (not installed): the sample-and-hold stepping shared by the Simbody plants.
//
// Pattern (shared/simbody-notes.md): the input lives in a discrete state variable; a new input is
// written on the integrator's current state (which invalidates Stage::Dynamics on), and the
// system is advanced to the next sample time without any internal step crossing it.
#pragma once

#include <Simbody.h>

#include <algorithm>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "dynamics/Plant.h"
#include "dynamics/detail/DisturbanceTerms.h"
#include "dynamics/detail/MersonStepper.h"

namespace dynamics::detail {

// Runs one of the two IntegratorMethods behind one interface. Error-controlled explicit
// Runge–Kutta–Merson (4th order, embedded 3rd-order error estimate): at the default accuracy it
// takes one internal step per 1 ms sample on our plants; CPodes restarts its multistep history
// on every input change and is far slower here.
class SampleAndHoldIntegrator {
 public:
  SampleAndHoldIntegrator(const SimTK::System& system, const IntegratorSettings& s,
                          bool useInfinityNorm)
      : maxAttempts_(s.maxStepAttemptsPerSample) {
    if (s.method == IntegratorMethod::kSimbodyRungeKuttaMerson) {
      simbody_ = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
      simbody_->setAccuracy(s.accuracy);
      simbody_->setUseInfinityNorm(useInfinityNorm);
      // No interpolated states: we only look at the sample boundaries, which the integrator
      // reaches exactly (the boundary is given as a scheduled event time).
      simbody_->setAllowInterpolation(false);
      // stepTo() returns after every internal step (each call continues where the last one
      // stopped, so the results are unchanged), so the work bound is checked between steps.
      simbody_->setInternalStepLimit(1);
    } else {
      merson_ = std::make_unique<MersonStepper>(system, s.accuracy, useInfinityNorm,
                                                s.maxStepAttemptsPerSample);
    }
  }

  // Starts at s (realized to Stage::Acceleration by the caller or here); resets the statistics.
  void initialize(const SimTK::State& s) {
    if (simbody_) {
      simbody_->initialize(s);
    } else {
      merson_->initialize(s);
    }
  }

  // The project stepper's derivatives come from `source` (MersonStepper::setDerivativeSource);
  // Simbody's integrator always realizes. nullptr: realize.
  void setDerivativeSource(DerivativeSource* source) {
    if (merson_) merson_->setDerivativeSource(source);
  }

  double getTime() const { return simbody_ ? simbody_->getTime() : merson_->time(); }
  const SimTK::State& getState() const {
    return simbody_ ? simbody_->getState() : merson_->getState();
  }
  // The state whose discrete inputs the caller sets before advanceSample().
  SimTK::State& updInputState() {
    return simbody_ ? simbody_->updAdvancedState() : merson_->updState();
  }

  // Advances sample k from getTime() to exactly tNext, with the inputs written through
  // updInputState() held and the disturbance d applied: the sample is integrated in stretches
  // between d's step edges, and `terms` (the plant's DisturbanceTerms) is rewritten at the start
  // of each. Without a disturbance this is one stepTo(tNext), as before disturbances existed.
  // Throws std::runtime_error("<plant>: sample k (t = a s to b s): <what>") when integration
  // fails, the sample exceeds IntegratorSettings::maxStepAttemptsPerSample attempted steps, or
  // the state at its end is not finite; the project stepper is then back at the sample's start.
  void advanceSample(const Plant& plant, long k, double tNext, const InputDisturbance& d,
                     const DisturbanceTerms& terms) {
    const double tStart = getTime();
    if (merson_) {
      merson_->beginSample();
    } else {
      simbodyAttemptsAtSampleStart_ = simbody_->getNumStepsAttempted();
    }
    try {
      for (double t = tStart;;) {
        const double tEnd = d.nextEdge(t, tNext);
        terms.write(updInputState(), d, k, t);
        advanceTo(tEnd);
        if (tEnd >= tNext) break;
        t = tEnd;
      }
      // Guaranteed by the project stepper's error test (MersonStepper::stepTo); checked here
      // for Simbody's integrator, whose state we do not control.
      if (simbody_ && !allFinite(getState().getY())) {
        throw std::runtime_error("the state at the end of the sample is not finite");
      }
    } catch (const std::exception& e) {
      // MersonStepper has restored itself; Simbody's integrator is left where it failed.
      std::ostringstream msg;
      msg << plant.name() << ": sample " << k << " (t = " << tStart << " s to " << tNext
          << " s): " << e.what();
      throw std::runtime_error(msg.str());
    }
  }

  IntegratorStats stats() const {
    if (!simbody_) return merson_->stats();
    IntegratorStats st;
    st.stepsTaken = simbody_->getNumStepsTaken();
    st.stepsAttempted = simbody_->getNumStepsAttempted();
    st.realizations = simbody_->getNumRealizations();
    return st;
  }

  // True when every entry of y is finite (one pass, no branch per entry).
  static bool allFinite(const SimTK::Vector& y) {
    double acc = 0.0;
    for (int i = 0; i < y.size(); ++i) acc += y[i] - y[i];  // NaN as soon as one is inf or NaN
    return acc == 0.0;
  }

 private:
  // Advances to exactly tNext, with the inputs written through updInputState() held.
  void advanceTo(double tNext) {
    if (simbody_) {
      // Tell Simbody everything from Stage::Dynamics changed. The first stepTo() after a
      // (re)initialisation only reports the start of the continuous interval, hence the loop.
      simbody_->reinitialize(SimTK::Stage::Dynamics, false);
      while (simbody_->getTime() < tNext) {
        if (simbody_->getNumStepsAttempted() - simbodyAttemptsAtSampleStart_ >= maxAttempts_) {
          throw std::runtime_error(
              "integrator work limit exceeded: " + std::to_string(maxAttempts_) +
              " attempted steps in this sample reached only t = " +
              std::to_string(simbody_->getTime()) +
              " s (limit: IntegratorSettings::maxStepAttemptsPerSample)");
        }
        simbody_->stepTo(tNext, tNext);
      }
    } else {
      merson_->stepTo(tNext);
    }
  }

  long maxAttempts_;
  long simbodyAttemptsAtSampleStart_ = 0;
  std::unique_ptr<SimTK::RungeKuttaMersonIntegrator> simbody_;  // set for the Simbody method
  std::unique_ptr<MersonStepper> merson_;                        // set otherwise
};

// Throws std::invalid_argument when tNext does not lie after the integrator's time, i.e. when
// t0 + (k+1)·dt rounds to t0 + k·dt (dt below the resolution of double at this time). Called
// before the input is touched, so a rejected step leaves the plant unchanged.
inline void requireProgress(const SampleAndHoldIntegrator& integ, double tNext) {
  if (!(tNext > integ.getTime())) {
    throw std::invalid_argument("sample time dt is too small to advance time past t = " +
                                std::to_string(integ.getTime()) + " s");
  }
}

// Replaces a LinearModel's A by `A` only when its sparsity pattern differs; otherwise copies the
// values in place (no allocation in the per-sample path).
inline void assignSparse(const Eigen::SparseMatrix<double>& A, Eigen::SparseMatrix<double>* out) {
  const bool samePattern =
      out->rows() == A.rows() && out->cols() == A.cols() && out->isCompressed() &&
      out->nonZeros() == A.nonZeros() &&
      std::equal(A.outerIndexPtr(), A.outerIndexPtr() + A.outerSize() + 1, out->outerIndexPtr()) &&
      std::equal(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros(), out->innerIndexPtr());
  if (!samePattern) {
    *out = A;
    return;
  }
  std::copy(A.valuePtr(), A.valuePtr() + A.nonZeros(), out->valuePtr());
}

// Resizes m to rows × cols only when needed, then zeroes it.
inline void zeroed(Eigen::MatrixXd* m, Eigen::Index rows, Eigen::Index cols) {
  if (m->rows() != rows || m->cols() != cols) m->resize(rows, cols);
  m->setZero();
}
inline void zeroed(Eigen::VectorXd* v, Eigen::Index size) {
  if (v->size() != size) v->resize(size);
  v->setZero();
}

}  // namespace dynamics::detail
