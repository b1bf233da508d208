// lp::Simplex: batched bound changes (Solver::setRowBoundsRange / setColBoundsRange).
//
// Why a separate path: the tracking LP rewrites every row bound of the chain (n = 1000 compact,
// 3n standard) each control sample. Through the single setters that is one virtual call, one
// out-of-line placeNonbasic call and a handful of reloaded vector pointers per row, which made
// the data update cost more than the zero-pivot solve itself. Here the same per-entry work runs
// in one loop over raw arrays.
//
// Exactness: each entry does what Simplex::setRowBounds / setColBounds (lp/simplex/Simplex.cpp) do, in
// the same order: validate, write the unscaled model copy, write the scaled bounds (the same
// product of lp::solverBound(bound) and the scale, so bit-identical), and re-place a non-basic
// variable on its bound. The re-placement takes BasisState::placeNonbasic's own fast path (statusFitsBounds, lp/simplex/BasisState.h)
// inline when the status still fits the new bounds (x_j = the bound, nothing else changes, what is
// known of the duals untouched), and otherwise calls placeNonbasic itself, which normalises the
// status and marks the duals' feasibility unknown when it changes. The validation messages are
// the single setters' (tests compare them).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "lp/simplex/Simplex.h"
#include "lp/simplex/SimplexImpl.h"

namespace lp {

using detail::badBoundPair;
using detail::nonbasicValue;
using detail::statusFitsBounds;
using detail::throwBoundPair;

namespace {

[[noreturn]] void throwIndex(const char* setter, const char* what, long long index, int size) {
  throw std::invalid_argument(std::string("lp::Simplex::") + setter + ": " + what + " " +
                              std::to_string(index) + " outside 0.." + std::to_string(size - 1));
}

// The part of [first, first + count) inside [0, size); indices from `end` on are outside.
// Throws for first outside (the loop of single setters would fail on its first call).
int rangeEnd(const char* setter, const char* what, int first, int count, int size) {
  if (first < 0 || first >= size) throwIndex(setter, what, first, size);
  return static_cast<int>(std::min<long long>(static_cast<long long>(first) + count, size));
}

// First entry k in [0, count) with a bad pair, or count. The common all-good case is one
// branch-free (vectorisable) pass.
int firstBadPair(const double* lo, const double* hi, int count) {
  bool anyBad = false;
  for (int k = 0; k < count; ++k) anyBad |= badSolverBoundPair(lo[k], hi[k]);
  if (!anyBad) return count;
  int k = 0;
  while (!badSolverBoundPair(lo[k], hi[k])) ++k;
  return k;
}

}  // namespace

// Both setters: one pass without calls that validates, writes the scaled bounds and places the
// non-basic variables whose status still fits (placeNonbasic's fast path), stopping at the
// first bad pair; the unscaled model copy is written by one block copy; a second pass, only when
// needed, sends the variables whose status no longer fits through placeNonbasic. This leaves
// the state of the single setters' per-entry sequence: each entry's effect depends only on its
// own data and on flags that are only ever cleared.

void Simplex::setRowBoundsRange(int first, int count, const double* lo, const double* hi) {
  detail::checkBoundsRangeArguments("lp::Simplex::setRowBoundsRange", first, count, lo, hi);
  if (count == 0) return;
  Impl& impl = *impl_;
  detail::SimplexCore& s = impl.core;
  const int end = rangeEnd("setRowBounds", "row", first, count, s.lp.m);
  const int n = s.lp.n;
  // Everything indexed by row i (the logical is variable n + i).
  const double* __restrict rowScale = s.lp.rowScale.data();
  double* __restrict lower = s.lp.lower.data() + n;
  double* __restrict upper = s.lp.upper.data() + n;
  double* __restrict x = s.basis.x.data() + n;
  const int* __restrict basisPos = s.basis.basisPos.data() + n;
  const VarStatus* __restrict status = s.basis.status.data() + n;
  const double* __restrict l = lo - first;
  const double* __restrict h = hi - first;
  // Pass 1, no calls (the work arrays stay in registers): validate, scale, and place the
  // non-basic logicals whose status still fits (placeNonbasic's fast path; noteNonbasicValue
  // does nothing for a logical). Stops at the first bad pair.
  int good = first;
  bool slowPlacement = false;
  for (; good < end; ++good) {
    const int i = good;
    const double li = solverBound(l[i]), ui = solverBound(h[i]);
    if (badBoundPair(li, ui)) break;
    const double sl = li * rowScale[i], su = ui * rowScale[i];
    lower[i] = sl;
    upper[i] = su;
    if (basisPos[i] >= 0) continue;
    const VarStatus st = status[i];
    if (statusFitsBounds(st, sl, su)) x[i] = nonbasicValue(st, sl, su);
    else slowPlacement = true;
  }
  std::copy(lo, lo + (good - first), impl.model.rowLower.begin() + first);
  std::copy(hi, hi + (good - first), impl.model.rowUpper.begin() + first);
  // Pass 2, rarely: the logicals whose status no longer fits (a row that became or stopped being
  // an equality, lost a bound, ...) go through placeNonbasic, which normalises the status.
  // Each placement touches only its own variable and clears flags, so the order is immaterial.
  if (slowPlacement)
    for (int i = first; i < good; ++i) {
      if (basisPos[i] < 0 && !statusFitsBounds(status[i], lower[i], upper[i]))
        s.placeNonbasic(n + i);
    }
  if (good < end) throwBoundPair("row", impl.model.rowName(good), l[good], h[good]);
  if (end - first < count) throwIndex("setRowBounds", "row", end, s.lp.m);
}

void Simplex::setColBoundsRange(int first, int count, const double* lo, const double* hi) {
  detail::checkBoundsRangeArguments("lp::Simplex::setColBoundsRange", first, count, lo, hi);
  if (count == 0) return;
  Impl& impl = *impl_;
  detail::SimplexCore& s = impl.core;
  const int end = rangeEnd("setColBounds", "column", first, count, s.lp.n);
  const int good = first + firstBadPair(lo, hi, end - first);
  {
    double* __restrict modelLower = impl.model.colLower.data();
    double* __restrict modelUpper = impl.model.colUpper.data();
    double* __restrict lower = s.lp.lower.data();
    double* __restrict upper = s.lp.upper.data();
    const double* __restrict invColScale = s.lp.invColScale.data();
    for (int j = first; j < good; ++j) {
      const double l = lo[j - first], h = hi[j - first];
      modelLower[j] = l;
      modelUpper[j] = h;
      lower[j] = solverBound(l) * invColScale[j];  // exact: powers of two
      upper[j] = solverBound(h) * invColScale[j];
    }
  }
  const double* lower = s.lp.lower.data();
  const double* upper = s.lp.upper.data();
  double* x = s.basis.x.data();
  const int* basisPos = s.basis.basisPos.data();
  const VarStatus* status = s.basis.status.data();
  for (int j = first; j < good; ++j) {
    if (basisPos[j] >= 0) continue;
    // placeNonbasic's fast path; a structural column's new value is noted for computePrimal
    // (in column order, as the single setters would note them).
    const VarStatus st = status[j];
    if (statusFitsBounds(st, lower[j], upper[j])) {
      x[j] = nonbasicValue(st, lower[j], upper[j]);
      s.basis.noteNonbasicValue(j);
    } else {
      s.placeNonbasic(j);
    }
  }
  if (good < end)
    throwBoundPair("column", impl.model.colName(good), lo[good - first], hi[good - first]);
  if (end - first < count) throwIndex("setColBounds", "column", end, s.lp.n);
}

}  // namespace lp
