// lp::Simplex::Impl: the driver that decides between the zero-pivot path, the dual and the primal
// simplex (lp/simplex/Simplex.h, "Algorithm choice per solve"), and the result in model units.
#include <algorithm>
#include <cmath>

#include "lp/simplex/SimplexImpl.h"

namespace lp {

using detail::DualKnowledge;
using detail::PhaseResult;

namespace {

// What one round of the driver's loop sees: counts of primal infeasible basics and of dual
// infeasible non-basics (all, and those no bound flip can fix).
struct Feasibility {
  int primal = 0;
  int dualUnboxed = 0;
  int dual = 0;
};

// What the driver remembers between rounds of one solve.
struct DriverState {
  // A cold start with SolverOptions::prepareWarmStart: run kCleanBasis once at the optimum.
  bool cleanBasisPending = false;
  // The dual found no entering variable and no infeasibility certificate: the primal decides in
  // the next round.
  bool primalDecides = false;
  int uncertifiedRuns = 0;  // how often that happened in the loop (bounded)
  bool dualPhase1Done = false;  // at most one dual phase 1 per solve
};

// The phase of one round of the loop, into *phase; false when the basis is optimal for the
// original costs and no clean-up is pending (the solve ends). Pure: the rules of "Algorithm
// choice per solve" in lp/simplex/Simplex.h.
bool nextPhase(const Feasibility& f, const DriverState& state, bool costsModified,
               SimplexPhase* phase) {
  if (f.primal == 0 && f.dual == 0) {
    if (costsModified) *phase = SimplexPhase::kRemoveShifts;
    else if (state.cleanBasisPending) *phase = SimplexPhase::kCleanBasis;
    else return false;
    return true;
  }
  if (state.primalDecides) *phase = SimplexPhase::kPrimal;
  else if (f.primal > 0 && f.dualUnboxed > 0 && !state.dualPhase1Done)
    *phase = SimplexPhase::kDualPhase1;
  else if (f.primal > 0) *phase = SimplexPhase::kDual;
  else *phase = SimplexPhase::kPrimal;
  return true;
}

}  // namespace

Status Simplex::Impl::run() {
  detail::SimplexCore& s = core;
  detail::BasisState& b = s.basis;
  s.stats = SimplexStats{};
  s.iterations = 0;
  s.basicObjectiveValid = false;
  s.accuracyRefactors = 0;
  s.message.clear();
  s.clockStarted = false;
  s.dropPrimalMark();
  s.dropRowEpStash();
  if (!loaded) {
    s.message = "no model loaded";
    return Status::kNotSolved;
  }
  if (!s.factorValid) {
    s.startClock();
    ++s.stats.rebuilds[static_cast<int>(RebuildReason::kInvalidFactor)];
    if (!s.repairAndFactor(RebuildReason::kInvalidFactor)) {
      s.message = "basis could not be repaired to a non-singular one";
      return Status::kNumericalFailure;
    }
    b.duals = DualKnowledge::kStale;
  }
  if (s.costsModified) {  // left over from a solve that ended early
    s.workCost = s.lp.cost;
    s.costsModified = false;
    b.duals = DualKnowledge::kStale;
  }
  auto ran = [&](SimplexPhase phase) { ++s.stats.phaseRuns[static_cast<int>(phase)]; };
  auto removeShifts = [&]() {  // kRemoveShifts, wherever the driver restores the costs
    ran(SimplexPhase::kRemoveShifts);
    s.restoreCosts();
  };
  auto optimal = [&]() {
    b.coldStart = false;
    b.duals = DualKnowledge::kFeasible;
    return finishOptimal();
  };
  DriverState state;
  state.cleanBasisPending = b.coldStart && s.options.prepareWarmStart;
  const int primalInfeasible = s.computePrimal();
  // Stale duals (after a refactorisation: arm-wall's wall rows) are recomputed with their
  // infeasibility counts in the same pass; they stand for the scans below until d or a status
  // changes (the zero-pivot test and the loop's first round; kWarmDual needs kFeasible, which
  // computeDual does not set, so nothing runs in between).
  bool freshCounts = false;
  detail::DualInfeasibilities fresh;
  if (b.duals == DualKnowledge::kStale) {
    fresh = s.computeDualCounting();
    freshCounts = true;
  }

  // kZeroPivot: the held basis is already optimal. Dual feasibility is known without a scan when
  // nothing that can break it changed since the last optimal solve.
  if (primalInfeasible == 0 &&
      (b.duals == DualKnowledge::kFeasible ||
       (freshCounts ? fresh.all : s.countDualInfeasibilities(false)) == 0)) {
    ran(SimplexPhase::kZeroPivot);
    s.stats.zeroPivotPath = s.stats.refactorizations == 0;
    s.basicObjectiveValid = s.sumBasicObjective;  // x unchanged since computePrimal summed (or not)
    b.coldStart = false;
    b.duals = DualKnowledge::kFeasible;
    return Status::kOptimal;
  }
  s.startClock();  // every limitReached() call comes after this point

  // kWarmDual, the per-sample path: only bounds moved, the held basis is still dual feasible. The
  // dual simplex keeps dual feasibility and ends on a fresh primal feasibility check, so its
  // optimum is final.
  if (b.duals == DualKnowledge::kFeasible) {
    ran(SimplexPhase::kWarmDual);
    b.duals = DualKnowledge::kComputed;
    freshCounts = false;  // (not reached with fresh counts: kFeasible is never set with them)
    int enteredInfeasible = 0;
    // x_B is computePrimal's: its list of infeasible positions holds.
    const int exchanged = twins.exchange(&enteredInfeasible, primalInfeasible);
    // The exchange changed x_B at the exchanged positions only (x_B' = D x_B), each of which was
    // one of computePrimal's primal infeasibilities: when they were all of them and every
    // entering twin is feasible, the dual simplex would rebuild its infeasibility list, find no
    // leaving row and end at once with the same basis, x and d (its kOptimal return below).
    // Skipped then, unless it would first stop at a limit or refactorise (issue 20: 52 k of the
    // 252 k instructions of the chain's 492-twin sample).
    PhaseResult limit;
    if (twins.shortcuts() && exchanged > 0 && exchanged == primalInfeasible &&
        enteredInfeasible == 0 &&
        !s.costsModified && !s.factor.needsRefactor() && !s.limitReached(&limit)) {
      s.stats.twinExchangeOptimal = true;
      b.coldStart = false;
      return optimal();
    }
    // x_B was computed from the factors just above, and the exchange keeps it exact. Without an
    // exchange nothing changed since computePrimal: its solve is the dual simplex's mark for the
    // fresh x_B at its optimum (SimplexCore::markPrimal; after an exchange the mark would not
    // hold, and the one-step chain's exchanges would pay O(m) for it).
    if (exchanged == 0) s.markPrimal();
    // Without an exchange, computePrimal's count holds for x_B (DualSimplex::run's
    // knownInfeasible); after one, the dual simplex scans all of it.
    const PhaseResult result =
        dual.run(/*primalFresh=*/true, exchanged == 0 && s.pivotSampleShortcuts ? primalInfeasible : -1);
    s.dropPrimalMark();  // (notePivotAfterMark follows this dual simplex only)
    b.coldStart = false;
    if (result == PhaseResult::kOptimal && !s.costsModified) return optimal();
    if (result != PhaseResult::kOptimal && result != PhaseResult::kLostFeasibility &&
        result != PhaseResult::kUncertifiedInfeasible)
      return finalStatus(result);
    if (s.costsModified) removeShifts();
    state.primalDecides = result == PhaseResult::kUncertifiedInfeasible;
  }

  for (int round = 0; round < detail::kMaxPhaseRounds; ++round) {
    Feasibility f;
    f.primal = s.countPrimalInfeasibilities();
    if (round == 0 && freshCounts) {  // d and the statuses as computeDualCounting saw them
      f.dualUnboxed = fresh.unboxed;
      f.dual = fresh.all;
    } else {
      f.dualUnboxed = s.countDualInfeasibilities(true);
      f.dual = s.countDualInfeasibilities(false);
    }
    SimplexPhase phase;
    if (!nextPhase(f, state, s.costsModified, &phase)) return optimal();
    if (phase != SimplexPhase::kRemoveShifts) ran(phase);
    PhaseResult result = PhaseResult::kOptimal;
    switch (phase) {
      case SimplexPhase::kRemoveShifts:
        removeShifts();
        continue;
      case SimplexPhase::kCleanBasis:
        // The clean-up pivots leave x_B feasible up to rounding, which the next round confirms
        // (or the dual simplex repairs); without any, the basis is final as it is.
        state.cleanBasisPending = false;
        if (dual.driveOutFixedBasics() == 0) return optimal();
        s.computePrimal();
        continue;
      case SimplexPhase::kDualPhase1:
        state.dualPhase1Done = true;
        if (b.coldStart && !s.stats.costPerturbed) s.perturbCosts();
        result = dual.runPhase1();
        if (result == PhaseResult::kOptimal || result == PhaseResult::kInfeasible) continue;
        break;
      case SimplexPhase::kDual:
        if (s.flipBoxedToDualFeasible() > 0) s.computePrimal();
        s.shiftCostsToDualFeasible();
        if (b.coldStart && !s.stats.costPerturbed) s.perturbCosts();
        twins.exchange();
        result = dual.run();
        if (result == PhaseResult::kOptimal && s.costsModified) {
          removeShifts();
          continue;
        }
        break;
      case SimplexPhase::kPrimal:
        state.primalDecides = false;
        if (s.costsModified) removeShifts();
        result = primal.run();
        break;
      default:  // kZeroPivot and kWarmDual are not chosen by nextPhase
        break;
    }
    b.coldStart = false;
    if (result == PhaseResult::kUncertifiedInfeasible) {
      if (state.uncertifiedRuns++ >= detail::kMaxUncertifiedRuns)
        return finalStatus(PhaseResult::kNumericalFailure);
      state.primalDecides = true;
      continue;
    }
    if (result == PhaseResult::kOptimal || result == PhaseResult::kLostFeasibility)
      continue;  // the next round checks both feasibilities again
    return finalStatus(result);
  }
  s.message = "no convergence between dual and primal phases";
  return Status::kNumericalFailure;
}

// SolverOptions::refactorAfterPivots (issue 20, the horizon LP's median; off by default because
// it changes x at rounding level). The median sample has no pivot and sweeps the eta file the
// pivots of earlier samples left (profile_horizon, 6,283 samples, at the zero-pivot samples'
// start: mass-offset H = 50 (m = 100): 4.0 etas / 231 entries mean, median 2 / 180; H = 200
// (m = 400): 3.8 / 1,103, median 3 / 1,089; chain-long H = 20 (m = 200): 11.3 / 1,445, median
// 3 / 588; arm-offset 4.0 / 1,247; arm-wall 3.0 / 910). Callgrind per zero-pivot sample, default
// -> refactorAfterPivots = 1 (fill 0): mass-offset H = 50 8,581 -> 6,900, H = 200 34,507 ->
// 26,599 (fill 0.5: 6,935, 27,139); mean over all samples at H = 50 20,783 -> 21,218 (346
// factorisations instead of 79). bench_horizon (in-house only, min of 3 replays, load 13-14,
// two runs each), median / p99 us, default -> P = 1 fill 1.0 (-> fill 0):
//   mass-offset H = 50   0.70 / 27.1 -> 0.62 / 24.0-25.0 (0.61 / 28.1)
//   mass-offset H = 200  2.98 / 110  -> 2.65 / 92.4     (2.50 / 93.8)
//   chain-long H = 20    2.62 / 70.0 -> 2.55 / 64.5     (2.40 / 264: its dense LU refactorised
//                                                         153 times instead of 7)
//   arm-offset H = 50    2.35 / 34.2 -> 2.05 / 29.2; arm-wall 3.01 / 60.6 -> 2.30 / 61.3;
//   ur5-circle H = 10    1.75 / 24.6 -> 1.37 / 20.7     (fill 0.25: 1.67 / 27.2, 1.83 / 77.1,
//                                                         1.09 / 19.6)
// With P = 2 the 1-pivot samples (the stage crossings) keep their etas: mass-offset H = 50's
// median stays 0.71. The closed loops' CSVs change by up to ~5e-11 in u and some samples'
// pivot counts (the lead's README has the list).
Status Simplex::Impl::finishOptimal() {
  detail::SimplexCore& s = core;
  // SolverOptions::refactorAfterPivots (above): the same refactorisation after any solve with
  // that many pivots whose update file is above its fill.
  const bool afterPivots =
      s.options.refactorAfterPivots > 0 && s.iterations >= s.options.refactorAfterPivots &&
      s.factor.numUpdates() > 0 &&
      static_cast<double>(s.factor.updateEntries()) >
          s.options.refactorAfterPivotsFill * s.factor.densityUnit();
  if (afterPivots || (s.iterations >= detail::kBurstPivots &&
                      2 * s.factor.numUpdates() > detail::BasisFactor::kMaxUpdates)) {
    ++s.stats.rebuilds[static_cast<int>(RebuildReason::kPivotBurst)];
    ++s.stats.refactorizations;
    ++s.stats.refactorizationsBy[static_cast<int>(RebuildReason::kPivotBurst)];
    if (s.factor.factorize(s.lp.columns(), s.basis.basicVar.data()) != s.lp.m)
      s.factorValid = false;  // the next solve repairs
  }
  return Status::kOptimal;
}

Status Simplex::Impl::finalStatus(PhaseResult result) {
  Status status = Status::kOptimal;
  const char* text = nullptr;
  switch (result) {
    case PhaseResult::kInfeasible: status = Status::kInfeasible, text = "primal infeasible"; break;
    case PhaseResult::kUnbounded: status = Status::kUnbounded, text = "primal unbounded"; break;
    case PhaseResult::kIterationLimit:
      status = Status::kIterationLimit, text = "iteration limit reached";
      break;
    case PhaseResult::kTimeLimit: status = Status::kTimeLimit, text = "time limit reached"; break;
    case PhaseResult::kInterrupted: status = Status::kInterrupted, text = "interrupted"; break;
    case PhaseResult::kNumericalFailure:  // keeps the message of the part that failed
      status = Status::kNumericalFailure;
      if (core.message.empty()) text = "numerical failure";
      break;
    default: break;
  }
  if (text) core.message = text;
  return status;
}

double Simplex::Impl::userValue(int j) const {
  const double v = core.basis.x[j] * core.lp.colScale[j];
  return std::clamp(v, model.colLower[j], model.colUpper[j]);
}

// Σ c_v clamp(x_v) over the basic structurals in position order (objectiveValue's reference;
// Simplex::setPivotSampleShortcuts(false) takes it always).
double Simplex::Impl::basicObjectiveReference() const {
  const detail::ScaledLp& lp = core.lp;
  const detail::BasisState& b = core.basis;
  const int m = lp.m, n = lp.n;
  const double* c = lp.cost.data();
  const double* xs = b.x.data();
  const double* lower = lp.lower.data();
  const double* upper = lp.upper.data();
  double obj = 0.0;
  for (int k = 0; k < m; ++k) {
    const int v = b.basicVar[k];
    if (v < n) obj += c[v] * std::clamp(xs[v], lower[v], upper[v]);
  }
  return obj;
}

double Simplex::Impl::objectiveValue() const {
  // Σ c_j x_j with the returned (clipped) x: in the scaled space c'_j x'_j = c_j x_j exactly
  // (power-of-two scales), non-basics sit exactly on their bounds, so only basics need the clip.
  const detail::ScaledLp& lp = core.lp;
  const detail::BasisState& b = core.basis;
  const int m = lp.m, n = lp.n;
  const double* c = lp.cost.data();
  const double* xs = b.x.data();
  const double* lower = lp.lower.data();
  const double* upper = lp.upper.data();
  double obj = 0.0;
  if (b.nonzeroNonbasicValid) {
    // Basics (clipped; summed by computePrimal on the zero-pivot path) plus the non-basics that
    // can be non-zero: O(m + their count), not O(n).
    if (core.basicObjectiveValid) {
      obj = core.lastBasicObjective;
    } else if (core.pivotSampleShortcuts) {
      // The reference loop without its v < n branch, four positions a round (issue 20, the
      // one-step chain's exchange samples: 12 instructions a basic → ~7.8; sample 4713's
      // objectiveValue 12.0k → 8.8k instructions). The same sum: c_v = +0 for a
      // logical (ScaledLp::cost), so a logical's term is ±0 for a finite x_v, and adding ±0
      // leaves the sum as it is: it starts at +0.0 and is never −0 (round to nearest: s + t = −0
      // only for s = t = −0), and s + ±0 = s for every other s. A non-finite logical x_v makes
      // the sum NaN (0·±inf, NaN), and a NaN sum, whatever made it, is formed again by the
      // reference loop (basicObjectiveReference), so the bits are the reference's in all cases.
      const int* basicVar = b.basicVar.data();
      int k = 0;
      for (; k + 4 <= m; k += 4) {
        const int v0 = basicVar[k], v1 = basicVar[k + 1];
        const int v2 = basicVar[k + 2], v3 = basicVar[k + 3];
        obj += c[v0] * std::clamp(xs[v0], lower[v0], upper[v0]);
        obj += c[v1] * std::clamp(xs[v1], lower[v1], upper[v1]);
        obj += c[v2] * std::clamp(xs[v2], lower[v2], upper[v2]);
        obj += c[v3] * std::clamp(xs[v3], lower[v3], upper[v3]);
      }
      for (; k < m; ++k) {
        const int v = basicVar[k];
        obj += c[v] * std::clamp(xs[v], lower[v], upper[v]);
      }
      if (std::isnan(obj)) obj = basicObjectiveReference();
    } else {
      obj = basicObjectiveReference();
    }
    for (int j : b.nonzeroNonbasic)
      if (!b.isBasic(j)) obj += c[j] * xs[j];
    return obj + model.objectiveOffset;
  }
  double acc[4] = {0.0, 0.0, 0.0, 0.0};  // independent sums: no add-latency chain
  int j = 0;
  for (; j + 4 <= n; j += 4)
    for (int t = 0; t < 4; ++t) acc[t] += c[j + t] * xs[j + t];
  for (; j < n; ++j) acc[0] += c[j] * xs[j];
  obj = (acc[0] + acc[1]) + (acc[2] + acc[3]);
  for (int k = 0; k < m; ++k) {
    const int v = b.basicVar[k];
    if (v >= n) continue;
    const double clipped = std::clamp(xs[v], lower[v], upper[v]);
    if (clipped != xs[v]) obj += c[v] * (clipped - xs[v]);
  }
  return obj + model.objectiveOffset;
}

void Simplex::Impl::fillResult(Result& r) const {
  const detail::ScaledLp& lp = core.lp;
  const detail::BasisState& b = core.basis;
  const int m = lp.m, n = lp.n;
  r.status = lastStatus;
  r.iterations = core.iterations;
  r.solveSeconds = lastSolveSeconds;
  r.message = core.message;
  r.basis.colStatus.assign(b.status.begin(), b.status.begin() + n);
  r.basis.rowStatus.assign(b.status.begin() + n, b.status.end());
  if (lastStatus != Status::kOptimal) {
    r.objective = 0.0;
    r.x.clear();
    r.rowActivity.clear();
    r.rowDual.clear();
    r.reducedCost.clear();
    return;
  }
  r.x.resize(n);
  r.reducedCost.resize(n);
  r.rowDual.resize(m);
  r.rowActivity.assign(m, 0.0);
  for (int j = 0; j < n; ++j) {
    r.x[j] = userValue(j);
    r.reducedCost[j] = b.isBasic(j) ? 0.0 : b.d[j] / lp.colScale[j];
  }
  for (int i = 0; i < m; ++i) r.rowDual[i] = b.isBasic(n + i) ? 0.0 : b.d[n + i] * lp.rowScale[i];
  const SparseMatrix& A = model.A;
  for (int j = 0; j < n; ++j)
    for (int p = A.colStart[j]; p < A.colStart[j + 1]; ++p)
      r.rowActivity[A.rowIndex[p]] += A.value[p] * r.x[j];
  r.objective = objectiveValue();
}

}  // namespace lp
