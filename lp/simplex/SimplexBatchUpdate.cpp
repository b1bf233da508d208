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

#include <emmintrin.h>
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

}  // namespace

// Both setters: one pass that validates, writes the scaled bounds and places the non-basic
// variables whose status still fits (placeNonbasic's fast path), stopping at the first bad pair.
// Rows: without calls, the unscaled model copy written by one block copy, and a second pass, only
// when needed, sends the logicals whose status no longer fits through placeNonbasic. Columns: the
// model copy and the slow placements inside the pass (see setColBoundsRange). This leaves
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
  // Two rows at a time in SSE2 lanes while both pairs are good: solverBound (|v| >= 1e20, false
  // for NaN, selects copysign(inf, v)), the pair test, the products and stores, each lane the
  // scalar loop's; then the two placements in row order. A pair with a bad bound pair leaves
  // the rest to the scalar loop below, which stops at the first bad pair.
  {
    const __m128d signMask = _mm_set1_pd(-0.0);
    const __m128d infBound = _mm_set1_pd(kInfiniteBound);
    const __m128d inf = _mm_set1_pd(kInf);
    const __m128d zero = _mm_setzero_pd();
    auto bound = [&](__m128d v) {  // solverBound in both lanes
      const __m128d big = _mm_cmpge_pd(_mm_andnot_pd(signMask, v), infBound);
      return _mm_or_pd(_mm_and_pd(big, _mm_or_pd(_mm_and_pd(v, signMask), inf)),
                       _mm_andnot_pd(big, v));
    };
    for (; good + 2 <= end; good += 2) {
      const int i = good;
      const __m128d lv = bound(_mm_loadu_pd(l + i)), hv = bound(_mm_loadu_pd(h + i));
      if (_mm_movemask_pd(_mm_cmple_pd(_mm_sub_pd(lv, hv), zero)) != 3) break;
      const __m128d scale = _mm_loadu_pd(rowScale + i);
      const __m128d slv = _mm_mul_pd(lv, scale), suv = _mm_mul_pd(hv, scale);
      _mm_storeu_pd(lower + i, slv);
      _mm_storeu_pd(upper + i, suv);
      if (basisPos[i] < 0) {
        const VarStatus st = status[i];
        const double sl = _mm_cvtsd_f64(slv), su = _mm_cvtsd_f64(suv);
        if (statusFitsBounds(st, sl, su)) x[i] = nonbasicValue(st, sl, su);
        else slowPlacement = true;
      }
      if (basisPos[i + 1] < 0) {
        const VarStatus st = status[i + 1];
        const double sl = _mm_cvtsd_f64(_mm_unpackhi_pd(slv, slv));
        const double su = _mm_cvtsd_f64(_mm_unpackhi_pd(suv, suv));
        if (statusFitsBounds(st, sl, su)) x[i + 1] = nonbasicValue(st, sl, su);
        else slowPlacement = true;
      }
    }
  }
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

// One fused pass (was: a validation pass, a write pass and a placement pass, ~67 instructions a
// column on arm-offset's ~400 error-split columns per sample). Entry j's placement reads only
// j's own bounds and status and the flags (which placements only clear), so placing j before
// j + 1's bounds are written leaves the state of the separate passes and of the single setters;
// the noted non-zero values are still noted in column order. Measured (callgrind, arm-offset
// 0.5 s, ~199.6k columns): 67.0 -> 56.4 instructions a column; restrict pointers and the hoisted
// list flag (issue 20, 2026-12-24, callgrind arm-offset 1 s, ~400 columns a sample): 56.2 -> 55.2
// instructions a column (22.5 k -> 22.1 k per sample). Issue 20, 2026-12-24 (callgrind, 2 s
// closed loops, 400 columns a call, ~300 of them non-basic at their lower bound 0): solverBound
// skipped for a finite pair (its branches laid the common case out of line), kAtLower tested
// first and xj != 0 first among the note tests: 21.2 k -> 18.4 k per sample on arm-wall
// (runClosedLoop 526.3 k -> 523.5 k), 22.1 k -> 19.0 k on arm-offset (356.1 k -> 353.0 k).
// Tried and dropped: a check-only pass, a write pass and a placement pass (meant to vectorise)
// 21.2 k -> 26.8 k; the same finite-pair skip in setRowBoundsRange (branch-free there) +1 %.
// Issue 20, sixth round (callgrind, `lpctl <scenario> --duration 1`, 1,000 samples): two columns
// a time in SSE2 lanes (the finite-and-good test, the model copy, the products and the scaled
// bounds; then each placement in column order, as the one-column path does it): arm-wall (400
// columns a call) 18.56 M -> 13.72 M (46 -> 34 instructions a column), arm-offset 19.01 M ->
// 14.22 M, ur5-circle 9.84 M -> 7.50 M. The same in setRowBoundsRange's first pass (solverBound
// in the lanes; 250 rows a sample on arm-wall): 9.70 M -> 9.20 M, arm-offset 7.71 M -> 7.43 M,
// ur5-circle 4.71 M -> 4.55 M. TestBatchBoundUpdate's paired-entries test puts the bad pair in
// either lane at either parity.
void Simplex::setColBoundsRange(int first, int count, const double* lo, const double* hi) {
  detail::checkBoundsRangeArguments("lp::Simplex::setColBoundsRange", first, count, lo, hi);
  if (count == 0) return;
  Impl& impl = *impl_;
  detail::SimplexCore& s = impl.core;
  const int end = rangeEnd("setColBounds", "column", first, count, s.lp.n);
  // Local restrict pointers, and noteNonbasicValue's flag and list mark hoisted (only the slow
  // placeNonbasic can change the flag: reloaded after it), so that no store reloads the arrays
  // or the bound just read (a store into the model copy could alias h[j] before).
  double* __restrict modelLower = impl.model.colLower.data();
  double* __restrict modelUpper = impl.model.colUpper.data();
  double* __restrict lower = s.lp.lower.data();
  double* __restrict upper = s.lp.upper.data();
  const double* __restrict invColScale = s.lp.invColScale.data();
  double* __restrict x = s.basis.x.data();
  const int* __restrict basisPos = s.basis.basisPos.data();
  const VarStatus* __restrict status = s.basis.status.data();
  char* __restrict listed = s.basis.inNonzeroNonbasic.data();
  const int numCols = s.basis.numCols;
  bool noteValues = s.basis.nonzeroNonbasicValid;
  const double* __restrict l = lo - first;
  const double* __restrict h = hi - first;
  int good = end;  // the first bad pair's column, end when none (set only on the break)
  // placeNonbasic's fast path for non-basic column j on its new scaled bounds; a structural
  // column's new value is noted for computePrimal (BasisState::noteNonbasicValue, spelled out on
  // the hoisted flag). kAtLower tested first (the e± columns at 0: statusFitsBounds and
  // nonbasicValue spelled out for it), and xj != 0 first among the note conditions (pure tests,
  // same outcome).
  auto place = [&](int j, double sl, double su) {
    const VarStatus st = status[j];
    const bool atLower = st == VarStatus::kAtLower;
    if (atLower ? (sl != su && sl != -kInf) : statusFitsBounds(st, sl, su)) {
      const double xj = atLower ? sl : nonbasicValue(st, sl, su);
      x[j] = xj;
      if (xj != 0.0 && noteValues && j < numCols && !listed[j]) {
        listed[j] = 1;
        s.basis.nonzeroNonbasic.push_back(j);
      }
    } else {
      s.placeNonbasic(j);
      noteValues = s.basis.nonzeroNonbasicValid;
    }
  };
  // One column the scalar way; false (good = j) at a bad pair.
  auto column = [&](int j) {
    const double lj0 = l[j], hj0 = h[j];
    // solverBound(v) is v for |v| < kInfiniteBound: the common finite pair skips it (a NaN fails
    // the test and takes solverBound, which returns it).
    double lj = lj0, uj = hj0;
    const bool finite = std::fabs(lj0) < kInfiniteBound && std::fabs(hj0) < kInfiniteBound;
    if (__builtin_expect(!finite, 0)) {
      lj = solverBound(lj0);
      uj = solverBound(hj0);
    }
    if (badBoundPair(lj, uj)) {  // badSolverBoundPair(l[j], h[j])
      good = j;
      return false;
    }
    modelLower[j] = lj0;
    modelUpper[j] = hj0;
    const double sl = lj * invColScale[j], su = uj * invColScale[j];  // exact: powers of two
    lower[j] = sl;
    upper[j] = su;
    if (basisPos[j] < 0) place(j, sl, su);
    return true;
  };
  // Two columns at a time in SSE2 lanes while both pairs are finite and good (the common case:
  // each lane is the scalar path's values, products and stores), then the two placements in
  // column order; any other pair goes through the scalar path, one column at a time (which
  // stops at a bad pair, as the one-column loop does).
  const __m128d absMask = _mm_castsi128_pd(_mm_set1_epi64x(0x7FFFFFFFFFFFFFFFll));
  const __m128d infBound = _mm_set1_pd(kInfiniteBound);
  const __m128d zero = _mm_setzero_pd();
  int j = first;
  for (; j + 2 <= end; j += 2) {
    const __m128d lv = _mm_loadu_pd(l + j), hv = _mm_loadu_pd(h + j);
    // fabs(l) < 1e20 and fabs(h) < 1e20 (false for NaN) and l - h <= 0, in both lanes.
    const __m128d ok = _mm_and_pd(
        _mm_and_pd(_mm_cmplt_pd(_mm_and_pd(lv, absMask), infBound),
                   _mm_cmplt_pd(_mm_and_pd(hv, absMask), infBound)),
        _mm_cmple_pd(_mm_sub_pd(lv, hv), zero));
    if (__builtin_expect(_mm_movemask_pd(ok) != 3, 0)) {
      if (column(j) && column(j + 1)) continue;
      break;
    }
    _mm_storeu_pd(modelLower + j, lv);
    _mm_storeu_pd(modelUpper + j, hv);
    const __m128d scale = _mm_loadu_pd(invColScale + j);
    const __m128d slv = _mm_mul_pd(lv, scale), suv = _mm_mul_pd(hv, scale);
    _mm_storeu_pd(lower + j, slv);
    _mm_storeu_pd(upper + j, suv);
    if (basisPos[j] < 0) place(j, _mm_cvtsd_f64(slv), _mm_cvtsd_f64(suv));
    if (basisPos[j + 1] < 0)
      place(j + 1, _mm_cvtsd_f64(_mm_unpackhi_pd(slv, slv)), _mm_cvtsd_f64(_mm_unpackhi_pd(suv, suv)));
  }
  if (good == end)
    for (; j < end; ++j)
      if (!column(j)) break;
  if (good < end) throwBoundPair("column", impl.model.colName(good), l[good], h[good]);
  if (end - first < count) throwIndex("setColBounds", "column", end, s.lp.n);
}

}  // namespace lp
