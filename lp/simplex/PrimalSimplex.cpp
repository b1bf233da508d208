// Primal simplex on the bounded form with a composite phase 1 (minimise the sum of primal
// infeasibilities of the basic variables while non-basics stay at bounds), Devex pricing on the
// scaled problem, Harris two-pass ratio test and bound flips of the entering variable.
//
// Phase 1 costs: −1 for a basic variable below its lower bound, +1 above its upper bound, 0
// otherwise; its reduced costs are recomputed every iteration (one btran and one pricing pass),
// the phase 2 reduced costs are updated with the pivotal row. An infeasible basic variable moving
// towards feasibility blocks at the bound it reaches first, so the phase 1 objective never rises.
#include <algorithm>
#include <cmath>

#include "lp/simplex/SimplexImpl.h"

namespace lp {

namespace {
// Blocking step of basic variable v when it changes at `rate` per unit step, with Harris
// tolerance `tol` (0 for the exact pass). Returns +inf when it does not block; *target gets the
// bound it blocks at. Phase 1: an infeasible variable blocks only when it reaches its near bound.
inline double blockingStep(double xv, double lo, double up, double rate, double tol, double feasTol,
                           bool phase1, double* target) {
  if (phase1 && xv < lo - feasTol) {
    if (rate <= 0.0) return kInf;
    *target = lo;
    return (lo - xv) / rate;
  }
  if (phase1 && xv > up + feasTol) {
    if (rate >= 0.0) return kInf;
    *target = up;
    return (xv - up) / -rate;
  }
  if (rate < 0.0) {
    if (lo == -kInf) return kInf;
    *target = lo;
    return std::max(xv - lo + tol, 0.0) / -rate;
  }
  if (up == kInf) return kInf;
  *target = up;
  return std::max(up - xv + tol, 0.0) / rate;
}
}  // namespace

void Simplex::Impl::perturbBound(int j) {
  if (boundPerturbedVar[j]) return;
  boundPerturbedVar[j] = 1;
  if (std::isfinite(lower[j]))
    lower[j] -= kBoundPerturbation * (1.0 + std::fabs(lower[j])) * (1.0 + nextRandom());
  if (std::isfinite(upper[j]))
    upper[j] += kBoundPerturbation * (1.0 + std::fabs(upper[j])) * (1.0 + nextRandom());
}

void Simplex::Impl::restoreBounds() {
  std::copy(savedLower.begin(), savedLower.end(), lower.begin());
  std::copy(savedUpper.begin(), savedUpper.end(), upper.begin());
  std::fill(boundPerturbedVar.begin(), boundPerturbedVar.end(), 0);
  for (int j = 0; j < N; ++j)
    if (basisPos[j] < 0) setNonbasicValue(j);
  nonzeroNonbasicValid = false;
  dualFeasibleKnown = false;
  boundsPerturbed = false;
  computePrimal();
}

PhaseResult Simplex::Impl::primalSimplex() {
  const PhaseResult result = primalLoop();
  if (boundsPerturbed) restoreBounds();
  return result;
}

PhaseResult Simplex::Impl::primalLoop() {
  std::fill(devexWeight.begin(), devexWeight.end(), 1.0);  // fresh reference framework
  bool fresh = false;
  bool phase2DualsStale = false;
  int troubles = 0;
  int degenerateRun = 0;  // consecutive basis changes with a zero step (possible cycling)
  for (;;) {
    if (iterations >= options.iterationLimit) return PhaseResult::kIterationLimit;
    if ((iterations & 63) == 0 && timeUp()) return PhaseResult::kTimeLimit;
    if (factor.needsRefactor()) {
      ++stats.updateLimitRefactorizations;
      if (!rebuild(RebuildReason::kUpdateLimit)) return PhaseResult::kNumericalFailure;
      phase2DualsStale = false;
      fresh = true;
    }

    // Phase: any basic variable infeasible → phase 1 with its own costs.
    int numInf = 0;
    for (int k = 0; k < m; ++k) {
      const int v = basicVar[k];
      double c = 0.0;
      if (x[v] < lower[v] - tolP[v]) c = -1.0;
      else if (x[v] > upper[v] + tolP[v]) c = 1.0;
      cPhase1[k] = c;
      if (c != 0.0) ++numInf;
    }
    const bool phase1 = numInf > 0;
    const double* dd = d.data();
    if (phase1) {
      std::copy(cPhase1.begin(), cPhase1.end(), yPhase1.begin());
      factor.btran(yPhase1.data());
      for (int j = 0; j < n; ++j) {
        if (basisPos[j] >= 0) continue;
        double dj = 0.0;
        for (int t = aStart[j]; t < aStart[j + 1]; ++t) dj -= aValue[t] * yPhase1[aIndex[t]];
        dPhase1[j] = dj;
      }
      for (int i = 0; i < m; ++i) dPhase1[n + i] = yPhase1[i];
      dd = dPhase1.data();
    } else if (phase2DualsStale) {
      computeDual();
      phase2DualsStale = false;
    }

    // Pricing (Devex): the largest infeasibility² / reference weight. Anti-cycling: after a run
    // of degenerate steps, a uniformly random eligible column enters instead (deterministic
    // generator).
    const bool randomPricing = degenerateRun > kStallIterations;
    int q = -1, eligible = 0;
    double best = 0.0;
    for (int j = 0; j < N; ++j) {
      if (basisPos[j] >= 0) continue;
      const double dj = dd[j];
      double infeas = 0.0;
      switch (status[j]) {
        case VarStatus::kAtLower: infeas = -dj; break;
        case VarStatus::kAtUpper: infeas = dj; break;
        case VarStatus::kAtZero: infeas = std::fabs(dj); break;
        default: break;
      }
      if (infeas <= tolD[j]) continue;
      if (randomPricing) {
        if (nextRandom() * ++eligible < 1.0) q = j;  // reservoir sampling
      } else if (infeas * infeas > best * devexWeight[j]) {
        best = infeas * infeas / devexWeight[j];
        q = j;
      }
    }
    if (q < 0) {
      if (!fresh && factor.numUpdates() > 0) {
        computePrimal();
        computeDual();
        phase2DualsStale = false;
        fresh = true;
        continue;
      }
      if (factor.numUpdates() > 0 && accuracyRefactors < kMaxAccuracyRefactors) {
        if (!primalResidualSmall()) {
          ++accuracyRefactors;
          ++stats.accuracyRefactorizations;
          if (!rebuild(RebuildReason::kNumericalTrouble)) return PhaseResult::kNumericalFailure;
          phase2DualsStale = false;
          fresh = true;
          continue;
        }
      }
      if (phase1) return PhaseResult::kInfeasible;
      return PhaseResult::kOptimal;
    }
    const double dir = dd[q] < 0.0 ? 1.0 : -1.0;  // +1: x_q increases

    ftranColumn(q);

    // Harris pass 1: the largest step that keeps every basic within bounds + tolerance.
    double thetaMax = kInf;
    for (int t = 0; t < colAq.count; ++t) {
      const int k = colAq.index[t];
      if (std::fabs(colAq.value[k]) < kPivotTolerance) continue;
      const int v = basicVar[k];
      double target;
      thetaMax = std::min(thetaMax, blockingStep(x[v], lower[v], upper[v], -dir * colAq.value[k],
                                                 kHarrisFraction * tolP[v], tolP[v], phase1,
                                                 &target));
    }
    const double range = upper[q] - lower[q];
    const bool canFlip = std::isfinite(range) && status[q] != VarStatus::kAtZero;
    if (thetaMax == kInf && !canFlip) {
      if (!fresh && factor.numUpdates() > 0) {
        if (!rebuild(RebuildReason::kPossiblyUnbounded)) return PhaseResult::kNumericalFailure;
        phase2DualsStale = false;
        fresh = true;
        continue;
      }
      if (phase1) {
        message = "primal phase 1: unbounded ray of the infeasibility objective";
        return PhaseResult::kNumericalFailure;
      }
      return PhaseResult::kUnbounded;
    }
    // Pass 2: among the steps within thetaMax, the largest |pivot|.
    int r = -1;
    double bestAbs = 0.0, step = 0.0, leaveTarget = 0.0;
    for (int c = 0; c < colAq.count; ++c) {
      const int k = colAq.index[c];
      if (std::fabs(colAq.value[k]) < kPivotTolerance) continue;
      const int v = basicVar[k];
      double target = 0.0;
      const double t = blockingStep(x[v], lower[v], upper[v], -dir * colAq.value[k], 0.0, tolP[v], phase1,
                                    &target);
      if (t <= thetaMax && std::fabs(colAq.value[k]) > bestAbs) {
        bestAbs = std::fabs(colAq.value[k]);
        r = k;
        step = t;
        leaveTarget = target;
      }
    }

    if (canFlip && (r < 0 || range <= step)) {
      // The entering variable reaches its other bound first: flip, no basis change.
      for (int t = 0; t < colAq.count; ++t)
        x[basicVar[colAq.index[t]]] -= dir * range * colAq.value[colAq.index[t]];
      if (status[q] == VarStatus::kAtLower) {
        status[q] = VarStatus::kAtUpper;
        x[q] = upper[q];
      } else {
        status[q] = VarStatus::kAtLower;
        x[q] = lower[q];
      }
      nonzeroNonbasicValid = false;
      ++iterations;
      ++stats.primalIterations;
      fresh = false;
      continue;
    }

    const int p = basicVar[r];
    const double alphaCol = colAq.value[r];
    if (!phase1) {
      // Pivotal row for the reduced cost update; also a check of the pivot.
      btranUnitRow(r);
      computeRow(rowEp);
      const double alphaRow = row[q];
      if (std::fabs(alphaCol - alphaRow) > kAlphaMismatchTolerance * (1.0 + std::fabs(alphaCol))) {
        clearRow();
        if (++troubles > 20) {
          message = "primal simplex: repeated pivot disagreement between row and column";
          return PhaseResult::kNumericalFailure;
        }
        if (factor.numUpdates() > 0) {
          if (!rebuild(RebuildReason::kNumericalTrouble)) return PhaseResult::kNumericalFailure;
          fresh = true;
          continue;
        }
      }
      const double thetaD = d[q] / alphaCol;
      // Devex reference weights (Forrest–Goldfarb approximation of the steepest edge).
      const double wq = devexWeight[q];
      for (int j : rowList) {
        if (basisPos[j] >= 0) continue;
        d[j] -= thetaD * row[j];
        const double ratio = row[j] / alphaCol;
        devexWeight[j] = std::max(devexWeight[j], ratio * ratio * wq);
      }
      devexWeight[p] = std::max(wq / (alphaCol * alphaCol), 1.0);
      d[p] = -thetaD;
      d[q] = 0.0;
      clearRow();
    } else {
      phase2DualsStale = true;
    }

    for (int t = 0; t < colAq.count; ++t) x[basicVar[colAq.index[t]]] -= dir * step * colAq.value[colAq.index[t]];
    x[q] += dir * step;

    basicVar[r] = q;
    basisPos[q] = r;
    basisPos[p] = -1;
    status[q] = VarStatus::kBasic;
    status[p] = lower[p] == upper[p] ? VarStatus::kFixed
                                     : (leaveTarget == lower[p] ? VarStatus::kAtLower
                                                                : VarStatus::kAtUpper);
    x[p] = leaveTarget;
    if (phase1) d[p] = 0.0;
    // Degenerate: a step too small to change the objective (Harris leaves tiny positive steps).
    degenerateRun = step < kDegenerateStep ? degenerateRun + 1 : 0;
    if (boundsPerturbed) {
      perturbBound(q);
    } else if (!phase1 && degenerateRun > 2 * kStallIterations) {
      std::copy(lower.begin(), lower.end(), savedLower.begin());
      std::copy(upper.begin(), upper.end(), savedUpper.begin());
      boundsPerturbed = true;
      for (int k = 0; k < m; ++k) perturbBound(basicVar[k]);
      degenerateRun = 0;
    }
    dseWeight[r] = 1.0;
    factor.update(colAq, r);
    nonzeroNonbasicValid = false;
    ++iterations;
    ++stats.primalIterations;
    fresh = false;
  }
}

}  // namespace lp
