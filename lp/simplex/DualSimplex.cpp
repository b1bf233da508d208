// lp::detail::DualSimplex: phase 2 (DSE row choice, bound-flipping Harris ratio test, product-form
// updates), the auxiliary-bounds phase 1 and the clean-up of basic fixed variables. Conventions in
// lp/simplex/DualSimplex.h.
#include "lp/simplex/DualSimplex.h"

#include <algorithm>
#include <cmath>

namespace lp::detail {

void DualSimplex::setup(int m, int N) {
  ratioTest_.setup(N);
  colDse_.setup(m);
  colBfrt_.setup(m);
  phase1SavedLower_.assign(N, 0.0);
  phase1SavedUpper_.assign(N, 0.0);
}

double DualSimplex::applyPivot(int r, int q, bool toLower, double target, double sign,
                               double alphaRow, double alphaCol, double rhoNorm2) {
  SimplexCore& s = s_;
  BasisState& b = s.basis;
  const int p = b.basicVar[r];
  // Dual steepest-edge needs τ = B⁻¹ρ_r with the old basis; updateWeights reads it by position
  // only, so its pattern is not built (ftranValues: the same values, issue 20).
  colDse_.copyFrom(s.rowEp);
  s.factor.ftranValues(colDse_);

  // Dual step (Harris may leave d_q slightly wrong-signed: shift its cost to make it zero).
  double thetaD = b.d[q] / alphaRow;
  if (sign * thetaD > 0.0) {
    s.workCost[q] -= b.d[q];
    b.d[q] = 0.0;
    thetaD = 0.0;
    s.costsModified = true;
  }
  {
    const int* basisPos = b.basisPos.data();
    const double* alphaRowValue = s.row.value.data();
    double* d = b.d.data();
    for (const int j : s.row.list) {
      if (basisPos[j] >= 0) continue;
      d[j] -= thetaD * alphaRowValue[j];
    }
  }
  b.d[q] = 0.0;

  // Primal step: x_p reaches its bound exactly.
  const SparseVector& col = s.colAq;
  const double thetaP = (b.x[p] - target) / alphaCol;
  b.moveBasics(col, thetaP);
  b.x[q] += thetaP;

  s.dualPricing.updateWeights(col, colDse_, r, alphaCol, rhoNorm2);

  if (s.pivotLog) s.pivotLog->insert(s.pivotLog->end(), {p, q});
  b.replaceBasic(r, q, leavingStatus(s.lp.lower[p], s.lp.upper[p], toLower), target);
  b.d[p] = -thetaD;
  s.dualPricing.updateInfeasibilities(col.index.data(), col.count, b, s.lp);
  s.dualPricing.updateInfeasibility(r, b, s.lp);
  if (s.options.forrestTomlinUpdates) s.factor.update(s.lp.columns(), q, col, r);
  else s.factor.update(col, r);
  b.nonzeroNonbasicValid = false;
  s.row.clear();
  ++s.iterations;
  ++s.stats.dualIterations;
  return thetaD;
}

void DualSimplex::applyBoundFlips() {
  SimplexCore& s = s_;
  BasisState& b = s.basis;
  const ScaledLp& lp = s.lp;
  const int numFlips = ratioTest_.numFlips();
  colBfrt_.clear();
  double* flipRhs = colBfrt_.value.data();
  for (int f = 0; f < numFlips; ++f) {
    const int j = ratioTest_.flips()[f];
    const double old = b.x[j];
    b.flipBound(j, lp.lower[j], lp.upper[j]);
    const double delta = b.x[j] - old;
    if (j < lp.n) {
      for (int t = lp.aStart[j]; t < lp.aStart[j + 1]; ++t)
        flipRhs[lp.aIndex[t]] -= lp.aValue[t] * delta;
    } else {
      flipRhs[j - lp.n] += delta;
    }
  }
  colBfrt_.count = SparseVector::kUnknownPattern;  // scattered, not listed
  s.factor.ftranSparse(colBfrt_);
  for (int t = 0; t < colBfrt_.count; ++t) {
    const int k = colBfrt_.index[t];
    b.x[b.basicVar[k]] += flipRhs[k];
    s.dualPricing.updateInfeasibility(k, b, lp);
  }
  s.stats.boundFlips += numFlips;
  b.nonzeroNonbasicValid = false;
}

int DualSimplex::driveOutFixedBasics() {
  SimplexCore& s = s_;
  BasisState& b = s.basis;
  int count = 0;
  for (int r = 0; r < s.lp.m; ++r) {
    const int p = b.basicVar[r];
    if (s.lp.lower[p] != s.lp.upper[p]) continue;
    if (s.factor.needsRefactor() && !s.rebuild(RebuildReason::kUpdateLimit)) return count;
    const double rhoNorm2 = s.btranUnitRow(r);
    s.priceRow(s.rowEp);
    // Exact ratio test in both directions (x_p may leave towards either side of its value):
    // candidates with d_j of the right sign only, so the step never needs a cost shift; ties go
    // to the larger |α| (better conditioned basis).
    int q = -1;
    double bestRatio = kInf, bestAbs = 0.0, bestSign = 1.0;
    for (int j : s.row.list) {
      if (b.isBasic(j)) continue;
      const double a = s.row.value[j];
      const double absA = std::fabs(a);
      if (absA < kDriveOutPivotTolerance) continue;
      for (const double sign : {1.0, -1.0}) {
        double dfeas;
        if (!enteringSlack(b.status[j], b.d[j], sign * a, &dfeas) || dfeas < 0.0) continue;
        const double ratio = dfeas / absA;
        if (ratio < bestRatio || (ratio == bestRatio && absA > bestAbs)) {
          bestRatio = ratio;
          bestAbs = absA;
          bestSign = sign;
          q = j;
        }
      }
    }
    bool pivoted = false;
    if (q >= 0) {
      const double alphaRow = s.row.value[q];
      s.ftranColumn(q);
      const double alphaCol = s.colAq.value[r];
      if (!SimplexCore::pivotsDisagree(alphaRow, alphaCol) &&
          std::fabs(alphaCol) >= kDriveOutPivotTolerance) {
        applyPivot(r, q, bestSign > 0.0, s.lp.lower[p], bestSign, alphaRow, alphaCol, rhoNorm2);
        pivoted = true;
        ++count;
      }
    }
    if (!pivoted) s.row.clear();
  }
  s.stats.fixedBasicsDrivenOut += count;
  return count;
}

PhaseResult DualSimplex::run(bool primalFresh, int knownInfeasible) {
  SimplexCore& s = s_;
  BasisState& b = s.basis;
  const ScaledLp& lp = s.lp;
  DualPricing& pricing = s.dualPricing;
  int degenerateRun = 0;
  int troubles = 0;
  bool fresh = primalFresh;  // primal values were just recomputed from the factor
  // Refactorise, recompute x_B and d, and restore dual feasibility (flips, cost shifts).
  auto rebuild = [&](RebuildReason why) -> bool {
    if (!s.rebuild(why)) return false;
    if (s.flipBoxedToDualFeasible() > 0) s.computePrimal();
    s.shiftCostsToDualFeasible();
    pricing.recomputeInfeasibilities(b, lp);
    fresh = true;
    return true;
  };
  pricing.recomputeInfeasibilities(b, lp, knownInfeasible);

  for (;;) {
    PhaseResult limit;
    if (s.limitReached(&limit)) return limit;
    if (s.factor.needsRefactor() && !rebuild(RebuildReason::kUpdateLimit))
      return PhaseResult::kNumericalFailure;

    const int r = pricing.chooseRow();
    if (r < 0) {
      // Possibly optimal: confirm primal feasibility with x_B recomputed from the factors (the
      // duals were updated exactly as the pivots dictate and are refreshed at refactorisations).
      if (!fresh && s.factor.numUpdates() > 0) {
        fresh = true;
        ++s.stats.rebuilds[static_cast<int>(RebuildReason::kPossiblyOptimal)];
        if (s.computePrimalFromMark() > 0) {  // computePrimal, bitwise (SimplexCore.h)
          pricing.recomputeInfeasibilities(b, lp);
          continue;
        }
      }
      // The residual test guards the pivots of this solve; without any, x_B came from the same
      // factors (and exact sign records) that the zero-pivot path trusts.
      if (s.iterations > 0 && s.factor.numUpdates() > 0 &&
          s.accuracyRefactors < kMaxAccuracyRefactors && !s.primalResidualSmall()) {
        ++s.accuracyRefactors;
        if (!rebuild(RebuildReason::kAccuracy)) return PhaseResult::kNumericalFailure;
        continue;
      }
      return PhaseResult::kOptimal;
    }
    const int p = b.basicVar[r];
    const bool toLower = b.x[p] < lp.lower[p];
    const double target = toLower ? lp.lower[p] : lp.upper[p];
    const double sign = toLower ? 1.0 : -1.0;
    const double slope = std::fabs(b.x[p] - target);

    const double rhoNorm2 = s.btranUnitRow(r);
    pricing.setWeight(r, rhoNorm2);  // exact weight of the chosen row
    s.priceRow(s.rowEp);

    const int q = ratioTest_.chooseColumn(s.row, b, lp, sign, slope, lp.tolP[p]);
    if (q < 0) {
      const double reachable = DualRatioTest::rowChangeBound(s.row, b, lp, sign);
      s.row.clear();
      if (!fresh && s.factor.numUpdates() > 0) {
        if (!rebuild(RebuildReason::kPossiblyInfeasible)) return PhaseResult::kNumericalFailure;
        continue;
      }
      // Certificate: row r of B⁻¹[A −I] shows x_p cannot reach its bound over the non-basic box.
      if (reachable < slope - lp.tolP[p]) return PhaseResult::kInfeasible;
      s.message = "dual ratio test empty without an infeasibility certificate";
      return PhaseResult::kUncertifiedInfeasible;
    }
    const double alphaRow = s.row.value[q];

    s.ftranColumn(q);
    const double alphaCol = s.colAq.value[r];
    if (SimplexCore::pivotsDisagree(alphaRow, alphaCol) || std::fabs(alphaCol) < kPivotTolerance) {
      s.row.clear();
      if (++troubles > kMaxPivotTroubles) {
        s.message = "dual simplex: repeated pivot disagreement between row and column";
        return PhaseResult::kNumericalFailure;
      }
      if (s.factor.numUpdates() > 0) {
        if (!rebuild(RebuildReason::kPivotMismatch)) return PhaseResult::kNumericalFailure;
        continue;
      }
      if (std::fabs(alphaCol) < kPivotTolerance) {
        s.message = "dual simplex: tiny pivot on a fresh factorisation";
        return PhaseResult::kNumericalFailure;
      }
      // Fresh factor and a modest disagreement: trust the column.
      s.priceRow(s.rowEp);
    }

    // Bound flips chosen by the ratio test move x_B by B⁻¹(−N Δx_N).
    s.notePivotAfterMark(target == 0.0, ratioTest_.numFlips() > 0);
    if (ratioTest_.numFlips() > 0) applyBoundFlips();

    const double thetaD = applyPivot(r, q, toLower, target, sign, alphaRow, alphaCol, rhoNorm2);
    fresh = false;

    degenerateRun = (std::fabs(thetaD) < kDegenerateStep) ? degenerateRun + 1 : 0;
    if (degenerateRun > kStallIterations && !s.stats.costPerturbed) {
      s.perturbCosts();
      degenerateRun = 0;
    }
  }
}

PhaseResult DualSimplex::runPhase1() {
  SimplexCore& s = s_;
  BasisState& b = s.basis;
  ScaledLp& lp = s.lp;
  const int N = lp.N;
  s.stats.dualPhase1 = true;
  std::copy(lp.lower.begin(), lp.lower.end(), phase1SavedLower_.begin());
  std::copy(lp.upper.begin(), lp.upper.end(), phase1SavedUpper_.begin());
  for (int j = 0; j < N; ++j) {
    const bool fl = std::isfinite(phase1SavedLower_[j]), fu = std::isfinite(phase1SavedUpper_[j]);
    if (fl && fu) lp.lower[j] = lp.upper[j] = 0.0;
    else if (fl) { lp.lower[j] = 0.0; lp.upper[j] = 1.0; }
    else if (fu) { lp.lower[j] = -1.0; lp.upper[j] = 0.0; }
    else { lp.lower[j] = -1000.0; lp.upper[j] = 1000.0; }
  }
  for (int j = 0; j < N; ++j) {
    if (b.isBasic(j)) continue;
    if (lp.lower[j] == lp.upper[j]) b.status[j] = VarStatus::kFixed;
    else b.status[j] = b.d[j] >= 0.0 ? VarStatus::kAtLower : VarStatus::kAtUpper;
    b.x[j] = nonbasicValue(b.status[j], lp.lower[j], lp.upper[j]);
  }
  b.nonzeroNonbasicValid = false;
  s.computePrimal();
  const PhaseResult result = run();
  std::copy(phase1SavedLower_.begin(), phase1SavedLower_.end(), lp.lower.begin());
  std::copy(phase1SavedUpper_.begin(), phase1SavedUpper_.end(), lp.upper.begin());
  constexpr VarStatus kLower = VarStatus::kAtLower, kUpper = VarStatus::kAtUpper,
                      kZero = VarStatus::kAtZero;
  for (int j = 0; j < N; ++j) {
    if (b.isBasic(j)) continue;
    const bool fl = std::isfinite(lp.lower[j]), fu = std::isfinite(lp.upper[j]);
    VarStatus st;
    if (lp.lower[j] == lp.upper[j]) st = VarStatus::kFixed;
    else if (b.d[j] > lp.tolD[j]) st = fl ? kLower : (fu ? kUpper : kZero);
    else if (b.d[j] < -lp.tolD[j]) st = fu ? kUpper : (fl ? kLower : kZero);
    else st = fl ? kLower : (fu ? kUpper : kZero);
    b.status[j] = st;
    s.placeNonbasic(j);
  }
  b.nonzeroNonbasicValid = false;
  b.dualsMayBeInfeasible();
  s.computePrimal();
  return result;
}

}  // namespace lp::detail
