// lp::detail::PrimalSimplex: composite phase 1 and phase 2 with Devex pricing, the Harris
// two-pass ratio test and the bound perturbation (lp/simplex/PrimalSimplex.h).
#include "lp/simplex/PrimalSimplex.h"

#include <algorithm>
#include <cmath>

namespace lp::detail {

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

void PrimalSimplex::setup(int m, int N) {
  devexWeight_.assign(N, 1.0);
  costPhase1_.assign(m, 0.0);
  yPhase1_.assign(m, 0.0);
  dPhase1_.assign(N, 0.0);
  boundsPerturbed_ = false;
  perturbed_.assign(N, 0);
  savedLower_.assign(N, 0.0);
  savedUpper_.assign(N, 0.0);
}

void PrimalSimplex::perturbBound(int j) {
  ScaledLp& lp = s_.lp;
  if (perturbed_[j]) return;
  perturbed_[j] = 1;
  if (std::isfinite(lp.lower[j]))
    lp.lower[j] -= kBoundPerturbation * (1.0 + std::fabs(lp.lower[j])) * (1.0 + s_.random.next());
  if (std::isfinite(lp.upper[j]))
    lp.upper[j] += kBoundPerturbation * (1.0 + std::fabs(lp.upper[j])) * (1.0 + s_.random.next());
}

void PrimalSimplex::restoreBounds() {
  ScaledLp& lp = s_.lp;
  std::copy(savedLower_.begin(), savedLower_.end(), lp.lower.begin());
  std::copy(savedUpper_.begin(), savedUpper_.end(), lp.upper.begin());
  std::fill(perturbed_.begin(), perturbed_.end(), 0);
  for (int j = 0; j < lp.N; ++j)
    if (!s_.basis.isBasic(j)) s_.placeNonbasic(j);
  s_.basis.nonzeroNonbasicValid = false;
  s_.basis.dualsMayBeInfeasible();
  boundsPerturbed_ = false;
  s_.computePrimal();
}

PhaseResult PrimalSimplex::run() {
  const PhaseResult result = iterate();
  if (boundsPerturbed_) restoreBounds();
  return result;
}

PhaseResult PrimalSimplex::iterate() {
  SimplexCore& s = s_;
  BasisState& b = s.basis;
  ScaledLp& lp = s.lp;
  const int m = lp.m, n = lp.n, N = lp.N;
  std::vector<double>& x = b.x;
  std::vector<double>& d = b.d;
  const SparseVector& col = s.colAq;
  std::fill(devexWeight_.begin(), devexWeight_.end(), 1.0);  // fresh reference framework
  bool fresh = false;
  bool phase2DualsStale = false;
  int troubles = 0;
  int degenerateRun = 0;  // consecutive basis changes with a zero step (possible cycling)
  // Refactorise and recompute x_B and d.
  auto rebuild = [&](RebuildReason why) -> bool {
    if (!s.rebuild(why)) return false;
    phase2DualsStale = false;
    fresh = true;
    return true;
  };
  for (;;) {
    PhaseResult limit;
    if (s.limitReached(&limit)) return limit;
    if (s.factor.needsRefactor() && !rebuild(RebuildReason::kUpdateLimit))
      return PhaseResult::kNumericalFailure;

    // Phase: any basic variable infeasible → phase 1 with its own costs.
    int numInf = 0;
    for (int k = 0; k < m; ++k) {
      const int v = b.basicVar[k];
      double c = 0.0;
      if (x[v] < lp.lower[v] - lp.tolP[v]) c = -1.0;
      else if (x[v] > lp.upper[v] + lp.tolP[v]) c = 1.0;
      costPhase1_[k] = c;
      if (c != 0.0) ++numInf;
    }
    const bool phase1 = numInf > 0;
    const double* dd = d.data();
    if (phase1) {
      std::copy(costPhase1_.begin(), costPhase1_.end(), yPhase1_.begin());
      s.factor.btran(yPhase1_.data());
      for (int j = 0; j < n; ++j) {
        if (b.isBasic(j)) continue;
        double dj = 0.0;
        for (int t = lp.aStart[j]; t < lp.aStart[j + 1]; ++t)
          dj -= lp.aValue[t] * yPhase1_[lp.aIndex[t]];
        dPhase1_[j] = dj;
      }
      for (int i = 0; i < m; ++i) dPhase1_[n + i] = yPhase1_[i];
      dd = dPhase1_.data();
    } else if (phase2DualsStale) {
      s.computeDual();
      phase2DualsStale = false;
    }

    // Pricing (Devex): the largest infeasibility² / reference weight. Anti-cycling: after a run
    // of degenerate steps, a uniformly random eligible column enters instead (deterministic
    // generator).
    const bool randomPricing = degenerateRun > kStallIterations;
    int q = -1, eligible = 0;
    double best = 0.0;
    for (int j = 0; j < N; ++j) {
      if (b.isBasic(j)) continue;
      const double dj = dd[j];
      double infeas = 0.0;
      switch (b.status[j]) {
        case VarStatus::kAtLower: infeas = -dj; break;
        case VarStatus::kAtUpper: infeas = dj; break;
        case VarStatus::kAtZero: infeas = std::fabs(dj); break;
        default: break;
      }
      if (infeas <= lp.tolD[j]) continue;
      if (randomPricing) {
        if (s.random.next() * ++eligible < 1.0) q = j;  // reservoir sampling
      } else if (infeas * infeas > best * devexWeight_[j]) {
        best = infeas * infeas / devexWeight_[j];
        q = j;
      }
    }
    if (q < 0) {
      if (!fresh && s.factor.numUpdates() > 0) {
        ++s.stats.rebuilds[static_cast<int>(RebuildReason::kPossiblyOptimal)];
        s.computePrimal();
        s.computeDual();
        phase2DualsStale = false;
        fresh = true;
        continue;
      }
      if (s.factor.numUpdates() > 0 && s.accuracyRefactors < kMaxAccuracyRefactors &&
          !s.primalResidualSmall()) {
        ++s.accuracyRefactors;
        if (!rebuild(RebuildReason::kAccuracy)) return PhaseResult::kNumericalFailure;
        continue;
      }
      if (phase1) return PhaseResult::kInfeasible;
      return PhaseResult::kOptimal;
    }
    const double dir = dd[q] < 0.0 ? 1.0 : -1.0;  // +1: x_q increases

    s.ftranColumn(q);

    // Harris pass 1: the largest step that keeps every basic within bounds + tolerance.
    double thetaMax = kInf;
    for (int t = 0; t < col.count; ++t) {
      const int k = col.index[t];
      if (std::fabs(col.value[k]) < kPivotTolerance) continue;
      const int v = b.basicVar[k];
      double target;
      thetaMax = std::min(thetaMax,
                          blockingStep(x[v], lp.lower[v], lp.upper[v], -dir * col.value[k],
                                       kHarrisFraction * lp.tolP[v], lp.tolP[v], phase1, &target));
    }
    const double range = lp.upper[q] - lp.lower[q];
    const bool canFlip = std::isfinite(range) && b.status[q] != VarStatus::kAtZero;
    if (thetaMax == kInf && !canFlip) {
      if (!fresh && s.factor.numUpdates() > 0) {
        if (!rebuild(RebuildReason::kPossiblyUnbounded)) return PhaseResult::kNumericalFailure;
        continue;
      }
      if (phase1) {
        s.message = "primal phase 1: unbounded ray of the infeasibility objective";
        return PhaseResult::kNumericalFailure;
      }
      return PhaseResult::kUnbounded;
    }
    // Pass 2: among the steps within thetaMax, the largest |pivot|.
    int r = -1;
    double bestAbs = 0.0, step = 0.0, leaveTarget = 0.0;
    for (int c = 0; c < col.count; ++c) {
      const int k = col.index[c];
      if (std::fabs(col.value[k]) < kPivotTolerance) continue;
      const int v = b.basicVar[k];
      double target = 0.0;
      const double t = blockingStep(x[v], lp.lower[v], lp.upper[v], -dir * col.value[k], 0.0,
                                    lp.tolP[v], phase1, &target);
      if (t <= thetaMax && std::fabs(col.value[k]) > bestAbs) {
        bestAbs = std::fabs(col.value[k]);
        r = k;
        step = t;
        leaveTarget = target;
      }
    }

    if (canFlip && (r < 0 || range <= step)) {
      // The entering variable reaches its other bound first: flip, no basis change.
      b.moveBasics(col, dir * range);
      b.flipBound(q, lp.lower[q], lp.upper[q]);
      b.nonzeroNonbasicValid = false;
      ++s.iterations;
      ++s.stats.primalIterations;
      fresh = false;
      continue;
    }

    const int p = b.basicVar[r];
    const double alphaCol = col.value[r];
    if (!phase1) {
      // Pivotal row for the reduced cost update; also a check of the pivot.
      s.btranUnitRow(r);
      s.priceRow(s.rowEp);
      const double alphaRow = s.row.value[q];
      if (SimplexCore::pivotsDisagree(alphaRow, alphaCol)) {
        s.row.clear();
        if (++troubles > kMaxPivotTroubles) {
          s.message = "primal simplex: repeated pivot disagreement between row and column";
          return PhaseResult::kNumericalFailure;
        }
        if (s.factor.numUpdates() > 0) {
          if (!s.rebuild(RebuildReason::kPivotMismatch)) return PhaseResult::kNumericalFailure;
          fresh = true;
          continue;
        }
      }
      const double thetaD = d[q] / alphaCol;
      // Devex reference weights (Forrest–Goldfarb approximation of the steepest edge).
      const double wq = devexWeight_[q];
      for (int j : s.row.list) {
        if (b.isBasic(j)) continue;
        d[j] -= thetaD * s.row.value[j];
        const double ratio = s.row.value[j] / alphaCol;
        devexWeight_[j] = std::max(devexWeight_[j], ratio * ratio * wq);
      }
      devexWeight_[p] = std::max(wq / (alphaCol * alphaCol), 1.0);
      d[p] = -thetaD;
      d[q] = 0.0;
      s.row.clear();
    } else {
      phase2DualsStale = true;
    }

    b.moveBasics(col, dir * step);
    x[q] += dir * step;

    if (s.pivotLog) s.pivotLog->insert(s.pivotLog->end(), {p, q});
    b.replaceBasic(r, q, leavingStatus(lp.lower[p], lp.upper[p], leaveTarget == lp.lower[p]),
                   leaveTarget);
    if (phase1) d[p] = 0.0;
    // Degenerate: a step too small to change the objective (Harris leaves tiny positive steps).
    degenerateRun = step < kDegenerateStep ? degenerateRun + 1 : 0;
    if (boundsPerturbed_) {
      perturbBound(q);
    } else if (!phase1 && degenerateRun > 2 * kStallIterations) {
      std::copy(lp.lower.begin(), lp.lower.end(), savedLower_.begin());
      std::copy(lp.upper.begin(), lp.upper.end(), savedUpper_.begin());
      boundsPerturbed_ = true;
      for (int k = 0; k < m; ++k) perturbBound(b.basicVar[k]);
      degenerateRun = 0;
    }
    s.dualPricing.resetWeight(r);
    if (s.options.forrestTomlinUpdates) s.factor.update(lp.columns(), q, col, r);
    else s.factor.update(col, r);
    b.nonzeroNonbasicValid = false;
    ++s.iterations;
    ++s.stats.primalIterations;
    fresh = false;
  }
}

}  // namespace lp::detail
