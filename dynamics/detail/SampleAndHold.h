// Internal (not installed): the sample-and-hold stepping shared by the Simbody plants.
//
// Pattern (shared/simbody-notes.md): the input lives in a discrete state variable; a new input is
// written on the integrator's *advanced* state, the integrator is told that everything from
// Stage::Dynamics on changed, and it is stepped to the next sample time with that time also
// given as a scheduled event, so no internal step crosses the hold boundary.
#pragma once

#include <Simbody.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "dynamics/Plant.h"

namespace dynamics::detail {

// Error-controlled explicit Runge–Kutta (4th order, embedded 3rd-order error estimate). At the
// default accuracy it takes one internal step per 1 ms sample on our plants; CPodes restarts
// its multistep history on every input change and is far slower here.
inline void configureIntegrator(SimTK::Integrator& integ, const IntegratorSettings& s,
                                bool useInfinityNorm) {
  integ.setAccuracy(s.accuracy);
  integ.setUseInfinityNorm(useInfinityNorm);
  // No interpolated states: we only ever look at the state at the sample boundaries, which the
  // integrator reaches exactly (the boundary is a scheduled event).
  integ.setAllowInterpolation(false);
}

// Throws std::invalid_argument when tNext does not lie after the integrator's time, i.e. when
// t0 + (k+1)·dt rounds to t0 + k·dt (dt below the resolution of double at this time). Called
// before the input is touched, so a rejected step leaves the plant unchanged.
inline void requireProgress(const SimTK::Integrator& integ, double tNext) {
  if (!(tNext > integ.getTime())) {
    throw std::invalid_argument("sample time dt is too small to advance time past t = " +
                                std::to_string(integ.getTime()) + " s");
  }
}

// Advances integ from its current time to exactly tNext. The first stepTo() after
// (re)initialisation only reports the start of the continuous interval, hence the loop.
inline void advanceTo(SimTK::Integrator& integ, double tNext) {
  while (integ.getTime() < tNext) integ.stepTo(tNext, tNext);
}

inline IntegratorStats statsOf(const SimTK::Integrator& integ) {
  IntegratorStats st;
  st.stepsTaken = integ.getNumStepsTaken();
  st.stepsAttempted = integ.getNumStepsAttempted();
  st.realizations = integ.getNumRealizations();
  return st;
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
