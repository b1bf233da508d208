// Dual simplex (phase 2) on the bounded form: dual steepest-edge row choice, bound-flipping
// ratio test with Harris tolerances, product-form basis updates.
//
// Dual step convention: with ρ_r = B⁻ᵀe_r and α_j = ρ_rᵀ a_j, a step θ_d = d_q/α_q changes
// d_j ← d_j − θ_d α_j for non-basic j and gives the leaving variable d_p = −θ_d. When x_p is below
// its lower bound it leaves at the lower bound and needs d_p ≥ 0; above its upper bound it needs
// d_p ≤ 0. With sign s = +1 (to lower) or −1 (to upper) and t = |θ_d|: d_j(t) = d_j + s t α_j.
#include <algorithm>
#include <cmath>

#include "lp/simplex/SimplexImpl.h"

namespace lp {

void Simplex::Impl::recomputeInfeasibilities() {
  for (int k : infeasList) inInfeasList[k] = 0;
  infeasList.clear();
  for (int k = 0; k < m; ++k) updateInfeasibility(k);
}

int Simplex::Impl::chooseRow() {
  // Largest infeasibility² / DSE weight over the infeasible list; entries that became feasible
  // are dropped on the way.
  int best = -1, kept = 0;
  double bestScore = 0.0;
  const int count = static_cast<int>(infeasList.size());
  for (int t = 0; t < count; ++t) {
    const int k = infeasList[t];
    const double inf2 = infeasSq[k];
    if (inf2 == 0.0) {
      inInfeasList[k] = 0;
      continue;
    }
    infeasList[kept++] = k;
    const double score = inf2 / dseWeight[k];
    if (score > bestScore || (score == bestScore && k < best)) {
      bestScore = score;
      best = k;
    }
  }
  infeasList.resize(kept);
  return best;
}

bool Simplex::Impl::chooseColumn(int r, double sign, double slope, int* entering,
                                 int* numFlips) {
  // Passing a group of breakpoints is worth it only while the leaving variable stays infeasible
  // beyond its tolerance afterwards; otherwise (also when the remainder is rounding noise, as on a
  // feasible set that is a single vertex) one of the group enters.
  const double slopeTol = tolP[basicVar[r]];
  int nc = 0;
  for (int j : rowList) {
    if (basisPos[j] >= 0) continue;
    const double a = row[j];
    const double absA = std::fabs(a);
    if (absA < kPivotTolerance) continue;
    double dfeas;
    if (!enteringSlack(j, sign * a, &dfeas)) continue;
    candidate[nc] = j;
    candAbsAlpha[nc] = absA;
    candRatio[nc] = std::max(dfeas, 0.0) / absA;
    candHarris[nc] = (dfeas + kHarrisFraction * tolD[j]) / absA;
    ++nc;
  }
  *numFlips = 0;
  *entering = -1;
  while (nc > 0) {
    double thetaMax = kInf;
    for (int k = 0; k < nc; ++k) thetaMax = std::min(thetaMax, candHarris[k]);
    double sumRange = 0.0, bestAbs = -1.0;
    bool allBoxed = true;
    int best = -1;
    for (int k = 0; k < nc; ++k) {
      if (candRatio[k] > thetaMax) continue;
      const int j = candidate[k];
      const double range = upper[j] - lower[j];
      if (!std::isfinite(range) || status[j] == VarStatus::kAtZero) allBoxed = false;
      else sumRange += candAbsAlpha[k] * range;
      if (candAbsAlpha[k] > bestAbs) {
        bestAbs = candAbsAlpha[k];
        best = k;
      }
    }
    if (best < 0) break;  // cannot happen: the Harris minimiser is in the group
    if (allBoxed && slope - sumRange > slopeTol) {
      // Passing all these breakpoints still improves the dual objective: flip them.
      int kept = 0;
      for (int k = 0; k < nc; ++k) {
        if (candRatio[k] <= thetaMax) {
          flips[(*numFlips)++] = candidate[k];
        } else {
          candidate[kept] = candidate[k];
          candAbsAlpha[kept] = candAbsAlpha[k];
          candRatio[kept] = candRatio[k];
          candHarris[kept] = candHarris[k];
          ++kept;
        }
      }
      nc = kept;
      slope -= sumRange;
      continue;
    }
    *entering = candidate[best];
    return true;
  }
  return false;
}

double Simplex::Impl::rowChangeBound(double sign) const {
  double total = 0.0;
  for (int j : rowList) {
    if (basisPos[j] >= 0) continue;
    const double a = row[j];
    if (std::fabs(a) <= 1e-14) continue;
    const double sa = sign * a;
    const double range = upper[j] - lower[j];
    switch (status[j]) {
      case VarStatus::kAtLower:
        if (sa < 0.0) total += std::fabs(a) * range;
        break;
      case VarStatus::kAtUpper:
        if (sa > 0.0) total += std::fabs(a) * range;
        break;
      case VarStatus::kAtZero:
        return kInf;
      default:
        break;
    }
    if (!std::isfinite(total)) return kInf;
  }
  return total;
}

void Simplex::Impl::updateDse(int r, double alphaR, double rhoNorm2) {
  for (int t = 0; t < colAq.count; ++t) {
    const int k = colAq.index[t];
    if (k == r) continue;
    const double a = colAq.value[k];
    const double ratio = a / alphaR;
    const double w = dseWeight[k] + ratio * (ratio * rhoNorm2 - 2.0 * colDse.value[k]);
    dseWeight[k] = std::max(w, kDseWeightFloor);
  }
  dseWeight[r] = std::max(rhoNorm2 / (alphaR * alphaR), kDseWeightFloor);
}

double Simplex::Impl::applyDualPivot(int r, int q, bool toLower, double target, double sign,
                                     double alphaRow, double alphaCol, double rhoNorm2) {
  const int p = basicVar[r];
  // Dual steepest-edge needs τ = B⁻¹ρ_r with the old basis.
  colDse.copyFrom(rowEp);
  factor.ftranSparse(colDse);

  // Dual step (Harris may leave d_q slightly wrong-signed: shift its cost to make it zero).
  double thetaD = d[q] / alphaRow;
  if (sign * thetaD > 0.0) {
    workCost[q] -= d[q];
    d[q] = 0.0;
    thetaD = 0.0;
    workCostModified = true;
  }
  for (int j : rowList) {
    if (basisPos[j] >= 0) continue;
    d[j] -= thetaD * row[j];
  }
  d[q] = 0.0;

  // Primal step: x_p reaches its bound exactly.
  const double thetaP = (x[p] - target) / alphaCol;
  for (int t = 0; t < colAq.count; ++t) x[basicVar[colAq.index[t]]] -= thetaP * colAq.value[colAq.index[t]];
  x[q] += thetaP;

  updateDse(r, alphaCol, rhoNorm2);

  // Basis change.
  basicVar[r] = q;
  basisPos[q] = r;
  basisPos[p] = -1;
  status[q] = VarStatus::kBasic;
  status[p] = lower[p] == upper[p] ? VarStatus::kFixed
                                   : (toLower ? VarStatus::kAtLower : VarStatus::kAtUpper);
  x[p] = target;
  d[p] = -thetaD;
  for (int t = 0; t < colAq.count; ++t) updateInfeasibility(colAq.index[t]);
  updateInfeasibility(r);
  factor.update(colAq, r);
  nonzeroNonbasicValid = false;
  clearRow();
  ++iterations;
  ++stats.dualIterations;

  return thetaD;
}

int Simplex::Impl::driveOutFixedBasics() {
  int count = 0;
  for (int r = 0; r < m; ++r) {
    const int p = basicVar[r];
    if (lower[p] != upper[p]) continue;
    if (factor.needsRefactor()) {
      ++stats.updateLimitRefactorizations;
      if (!rebuild(RebuildReason::kUpdateLimit)) return count;
    }
    const double rhoNorm2 = btranUnitRow(r);
    computeRow(rowEp);
    // Exact ratio test in both directions (x_p may leave towards either side of its value):
    // candidates with d_j of the right sign only, so the step never needs a cost shift; ties go
    // to the larger |α| (better conditioned basis).
    int q = -1;
    double bestRatio = kInf, bestAbs = 0.0, bestSign = 1.0;
    for (int j : rowList) {
      if (basisPos[j] >= 0) continue;
      const double a = row[j];
      const double absA = std::fabs(a);
      if (absA < kDriveOutPivotTolerance) continue;
      for (const double sign : {1.0, -1.0}) {
        double dfeas;
        if (!enteringSlack(j, sign * a, &dfeas) || dfeas < 0.0) continue;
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
      const double alphaRow = row[q];
      ftranColumn(q);
      const double alphaCol = colAq.value[r];
      if (std::fabs(alphaCol - alphaRow) <= kAlphaMismatchTolerance * (1.0 + std::fabs(alphaCol)) &&
          std::fabs(alphaCol) >= kDriveOutPivotTolerance) {
        applyDualPivot(r, q, bestSign > 0.0, lower[p], bestSign, alphaRow, alphaCol, rhoNorm2);
        pivoted = true;
        ++count;
      }
    }
    if (!pivoted) clearRow();
  }
  stats.fixedBasicsDrivenOut += count;
  return count;
}

PhaseResult Simplex::Impl::dualSimplex(bool primalFresh) {
  int degenerateRun = 0;
  int troubles = 0;
  bool fresh = primalFresh;  // primal values were just recomputed from the factor
  auto refresh = [&](bool refactor) -> bool {
    if (refactor) {
      if (!rebuild(RebuildReason::kUpdateLimit)) return false;
    } else {
      computePrimal();
      computeDual();
    }
    if (flipBoxedToDualFeasible() > 0) computePrimal();
    shiftCostsToDualFeasible();
    recomputeInfeasibilities();
    fresh = true;
    return true;
  };
  recomputeInfeasibilities();

  for (;;) {
    if (iterations >= options.iterationLimit) return PhaseResult::kIterationLimit;
    if ((iterations & 63) == 0 && timeUp()) return PhaseResult::kTimeLimit;
    if (factor.needsRefactor()) {
      ++stats.updateLimitRefactorizations;
      if (!refresh(true)) return PhaseResult::kNumericalFailure;
    }

    const int r = chooseRow();
    if (r < 0) {
      // Possibly optimal: confirm primal feasibility with x_B recomputed from the factors (the
      // duals were updated exactly as the pivots dictate and are refreshed at refactorisations).
      if (!fresh && factor.numUpdates() > 0) {
        fresh = true;
        if (computePrimal() > 0) {
          recomputeInfeasibilities();
          continue;
        }
      }
      // The residual test guards the pivots of this solve; without any, x_B came from the same
      // factors (and exact sign records) that the zero-pivot path trusts.
      if (iterations > 0 && factor.numUpdates() > 0 && accuracyRefactors < kMaxAccuracyRefactors) {
        if (!primalResidualSmall()) {
          ++accuracyRefactors;
          ++stats.accuracyRefactorizations;
          if (!refresh(true)) return PhaseResult::kNumericalFailure;
          continue;
        }
      }
      return PhaseResult::kOptimal;
    }
    const int p = basicVar[r];
    const bool toLower = x[p] < lower[p];
    const double target = toLower ? lower[p] : upper[p];
    const double sign = toLower ? 1.0 : -1.0;
    const double slope = std::fabs(x[p] - target);

    const double rhoNorm2 = btranUnitRow(r);
    dseWeight[r] = rhoNorm2;  // exact weight of the chosen row
    computeRow(rowEp);

    int q = -1, numFlips = 0;
    chooseColumn(r, sign, slope, &q, &numFlips);
    if (q < 0) {
      const double reachable = rowChangeBound(sign);
      clearRow();
      if (!fresh && factor.numUpdates() > 0) {
        if (!refresh(true)) return PhaseResult::kNumericalFailure;
        continue;
      }
      // Certificate: row r of B⁻¹[A −I] shows x_p cannot reach its bound over the non-basic box.
      if (reachable < slope - tolP[p]) return PhaseResult::kInfeasible;
      message = "dual ratio test empty without an infeasibility certificate";
      return PhaseResult::kUncertifiedInfeasible;
    }
    const double alphaRow = row[q];

    ftranColumn(q);
    const double alphaCol = colAq.value[r];
    if (std::fabs(alphaCol - alphaRow) > kAlphaMismatchTolerance * (1.0 + std::fabs(alphaCol)) ||
        std::fabs(alphaCol) < kPivotTolerance) {
      clearRow();
      if (++troubles > 20) {
        message = "dual simplex: repeated pivot disagreement between row and column";
        return PhaseResult::kNumericalFailure;
      }
      if (factor.numUpdates() > 0) {
        if (!refresh(true)) return PhaseResult::kNumericalFailure;
        continue;
      }
      if (std::fabs(alphaCol) < kPivotTolerance) {
        message = "dual simplex: tiny pivot on a fresh factorisation";
        return PhaseResult::kNumericalFailure;
      }
      // Fresh factor and a modest disagreement: trust the column.
      computeRow(rowEp);
    }

    // Bound flips chosen by the ratio test move x_B by B⁻¹(−N Δx_N).
    if (numFlips > 0) {
      colBfrt.clear();
      double* flipRhs = colBfrt.value.data();
      for (int f = 0; f < numFlips; ++f) {
        const int j = flips[f];
        const double old = x[j];
        if (status[j] == VarStatus::kAtLower) {
          status[j] = VarStatus::kAtUpper;
          x[j] = upper[j];
        } else {
          status[j] = VarStatus::kAtLower;
          x[j] = lower[j];
        }
        const double delta = x[j] - old;
        if (j < n) {
          for (int t = aStart[j]; t < aStart[j + 1]; ++t) flipRhs[aIndex[t]] -= aValue[t] * delta;
        } else {
          flipRhs[j - n] += delta;
        }
      }
      colBfrt.count = detail::SparseVector::kUnknownPattern;  // scattered, not listed
      factor.ftranSparse(colBfrt);
      for (int t = 0; t < colBfrt.count; ++t) {
        const int k = colBfrt.index[t];
        x[basicVar[k]] += flipRhs[k];
        updateInfeasibility(k);
      }
      stats.boundFlips += numFlips;
      nonzeroNonbasicValid = false;
    }

    const double thetaD = applyDualPivot(r, q, toLower, target, sign, alphaRow, alphaCol, rhoNorm2);
    fresh = false;

    degenerateRun = (std::fabs(thetaD) < kDegenerateStep) ? degenerateRun + 1 : 0;
    if (degenerateRun > kStallIterations && !stats.costPerturbed) {
      perturbCosts();
      degenerateRun = 0;
    }
  }
}

// Dual phase 1 (as in HiGHS): the dual simplex on the same matrix and costs with auxiliary bounds
//   free → [−1000, 1000],  lower only → [0, 1],  upper only → [−1, 0],  boxed/fixed → [0, 0]
// (x = 0 is feasible for it, so it always has an optimum). Its optimal basis has d_j of the right
// sign for every variable with a one-sided or no bound whenever the original LP is dual
// feasible; boxed variables need no sign since they can sit at either bound. Afterwards the
// original bounds are restored and each non-basic variable is put at the bound its d_j asks for.
PhaseResult Simplex::Impl::dualPhase1() {
  stats.dualPhase1 = true;
  std::copy(lower.begin(), lower.end(), savedLower.begin());
  std::copy(upper.begin(), upper.end(), savedUpper.begin());
  for (int j = 0; j < N; ++j) {
    const bool fl = std::isfinite(savedLower[j]), fu = std::isfinite(savedUpper[j]);
    if (fl && fu) lower[j] = upper[j] = 0.0;
    else if (fl) { lower[j] = 0.0; upper[j] = 1.0; }
    else if (fu) { lower[j] = -1.0; upper[j] = 0.0; }
    else { lower[j] = -1000.0; upper[j] = 1000.0; }
  }
  for (int j = 0; j < N; ++j) {
    if (basisPos[j] >= 0) continue;
    if (lower[j] == upper[j]) status[j] = VarStatus::kFixed;
    else status[j] = d[j] >= 0.0 ? VarStatus::kAtLower : VarStatus::kAtUpper;
    x[j] = status[j] == VarStatus::kAtUpper ? upper[j] : lower[j];
  }
  nonzeroNonbasicValid = false;
  computePrimal();
  const PhaseResult result = dualSimplex();
  std::copy(savedLower.begin(), savedLower.end(), lower.begin());
  std::copy(savedUpper.begin(), savedUpper.end(), upper.begin());
  for (int j = 0; j < N; ++j) {
    if (basisPos[j] >= 0) continue;
    const bool fl = std::isfinite(lower[j]), fu = std::isfinite(upper[j]);
    VarStatus st;
    if (lower[j] == upper[j]) st = VarStatus::kFixed;
    else if (d[j] > tolD[j]) st = fl ? VarStatus::kAtLower : (fu ? VarStatus::kAtUpper : VarStatus::kAtZero);
    else if (d[j] < -tolD[j]) st = fu ? VarStatus::kAtUpper : (fl ? VarStatus::kAtLower : VarStatus::kAtZero);
    else st = fl ? VarStatus::kAtLower : (fu ? VarStatus::kAtUpper : VarStatus::kAtZero);
    status[j] = st;
    setNonbasicValue(j);
  }
  nonzeroNonbasicValid = false;
  dualFeasibleKnown = false;
  computePrimal();
  return result;
}

}  // namespace lp
