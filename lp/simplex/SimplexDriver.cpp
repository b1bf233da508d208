// lp::Simplex::Impl: the driver that decides between the zero-pivot path, the dual and the primal
// simplex (lp/simplex/Simplex.h, "Algorithm choice per solve"), and the result in model units.
#include <algorithm>
#include <cmath>

#include "lp/simplex/SimplexImpl.h"

namespace lp {

using detail::PhaseResult;
using detail::DualKnowledge;

Status Simplex::Impl::run() {
  detail::SimplexCore& s = core;
  detail::BasisState& b = s.basis;
  s.stats = SimplexStats{};
  s.iterations = 0;
  s.basicObjectiveValid = false;
  s.accuracyRefactors = 0;
  s.message.clear();
  if (!loaded) {
    s.message = "no model loaded";
    return Status::kNotSolved;
  }
  if (!s.factorValid) {
    ++s.stats.rebuilds[static_cast<int>(RebuildReason::kInvalidFactor)];
    if (!s.repairAndFactor(RebuildReason::kInvalidFactor)) {
      s.message = "basis could not be repaired to a non-singular one";
      return Status::kNumericalFailure;
    }
    b.duals = DualKnowledge::kStale;
  }
  if (s.costsModified) {
    s.workCost = s.lp.cost;
    s.costsModified = false;
    b.duals = DualKnowledge::kStale;
  }
  bool forcePrimal = false;
  int primalRuns = 0;
  bool preparedWarmStart = !(b.coldStart && s.options.prepareWarmStart);
  const int primalInfeasible = s.computePrimal();
  if (b.duals == DualKnowledge::kStale) s.computeDual();

  // Fast path: the held basis is already optimal (zero pivots). Dual feasibility is known without
  // a scan when nothing that can break it changed since the last optimal solve.
  if (primalInfeasible == 0 &&
      (b.duals == DualKnowledge::kFeasible || s.countDualInfeasibilities(false) == 0)) {
    s.stats.zeroPivotPath = s.stats.refactorizations == 0;
    b.coldStart = false;
    b.duals = DualKnowledge::kFeasible;
    s.basicObjectiveValid = true;  // x unchanged since computePrimal summed the basics
    return Status::kOptimal;
  }

  // Per-sample path: only bounds moved, the held basis is still dual feasible. The dual simplex
  // keeps dual feasibility and ends on a fresh primal feasibility check, so its optimum is final.
  if (b.duals == DualKnowledge::kFeasible) {
    b.duals = DualKnowledge::kComputed;
    twins.exchange();
    // x_B was computed from the factors just above, and the exchange keeps it exact.
    const PhaseResult result = dual.run(/*primalFresh=*/true);
    b.coldStart = false;
    if (result == PhaseResult::kOptimal && !s.costsModified) {
      b.duals = DualKnowledge::kFeasible;
      return finishOptimal();
    }
    if (result != PhaseResult::kOptimal && result != PhaseResult::kLostFeasibility &&
        result != PhaseResult::kUncertifiedInfeasible)
      return finalStatus(result);
    if (s.costsModified) s.restoreCosts();
    if (result == PhaseResult::kUncertifiedInfeasible) forcePrimal = true;
  }
  if (b.duals == DualKnowledge::kFeasible) b.duals = DualKnowledge::kComputed;

  bool phase1Done = false;
  for (int round = 0; round < detail::kMaxPhaseRounds; ++round) {
    const int primalInf = s.countPrimalInfeasibilities();
    const int dualInfNonBoxed = s.countDualInfeasibilities(true);
    const int dualInfAll = s.countDualInfeasibilities(false);
    if (primalInf == 0 && dualInfAll == 0) {
      if (!s.costsModified && !preparedWarmStart) {
        // One more round: the clean-up pivots leave x_B feasible up to rounding, which the
        // checks above then confirm (or the dual simplex repairs).
        preparedWarmStart = true;
        if (dual.driveOutFixedBasics() > 0) {
          s.computePrimal();
          continue;
        }
      }
      if (!s.costsModified) {
        b.coldStart = false;
        b.duals = DualKnowledge::kFeasible;
        return finishOptimal();
      }
      s.restoreCosts();
      continue;
    }
    PhaseResult result;
    if (forcePrimal) {
      // The dual could not prove infeasibility: composite primal phase 1 + phase 2 decide.
      forcePrimal = false;
      if (s.costsModified) s.restoreCosts();
      result = primal.run();
    } else if (primalInf > 0 && dualInfNonBoxed > 0 && !phase1Done) {
      // Dual infeasibilities that no bound flip can remove: dual phase 1 on auxiliary bounds.
      phase1Done = true;
      if (b.coldStart && !s.stats.costPerturbed) s.perturbCosts();
      result = dual.runPhase1();
      if (result == PhaseResult::kOptimal || result == PhaseResult::kInfeasible) continue;
    } else if (primalInf > 0) {
      // Dual simplex, after making the basis dual feasible by bound flips and (if needed) shifts.
      if (s.flipBoxedToDualFeasible() > 0) s.computePrimal();
      s.shiftCostsToDualFeasible();
      if (b.coldStart && !s.stats.costPerturbed) s.perturbCosts();
      twins.exchange();
      result = dual.run();
      if (result == PhaseResult::kOptimal && s.costsModified) {
        s.restoreCosts();
        continue;
      }
    } else {
      if (s.costsModified) s.restoreCosts();
      result = primal.run();
    }
    b.coldStart = false;
    if (result == PhaseResult::kUncertifiedInfeasible) {
      if (primalRuns++ > 2) return finalStatus(PhaseResult::kNumericalFailure);
      forcePrimal = true;
      continue;
    }
    if (result == PhaseResult::kOptimal || result == PhaseResult::kLostFeasibility)
      continue;  // the top of the loop checks both feasibilities again
    return finalStatus(result);
  }
  s.message = "no convergence between dual and primal phases";
  return Status::kNumericalFailure;
}

Status Simplex::Impl::finishOptimal() {
  detail::SimplexCore& s = core;
  if (s.iterations >= detail::kBurstPivots &&
      2 * s.factor.numUpdates() > detail::BasisFactor::kMaxUpdates) {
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
    } else {
      for (int k = 0; k < m; ++k) {
        const int v = b.basicVar[k];
        if (v < n) obj += c[v] * std::clamp(xs[v], lower[v], upper[v]);
      }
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
