// lp::detail::SimplexCore: set-up, the slack basis, rebuilds, primal and dual values, the linear
// algebra of a pivot, feasibility counts, cost shifts and perturbation.
#include "lp/simplex/SimplexCore.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace lp::detail {

void SimplexCore::setup(const Model& model) {
  const int m = lp.m, n = lp.n, N = lp.N;
  basis.setup(m, n);
  workCost = lp.cost;
  costsModified = false;
  dualPricing.setup(m);
  row.setup(N);
  rowEp.setup(m);
  colAq.setup(m);
  y.assign(m, 0.0);
  primalRhs.assign(m, 0.0);
  infeasiblePos.assign(m, 0);
  residual.assign(m, 0.0);
  markRhs_.assign(m, 0.0);
  markSolved_.assign(m, 0.0);
  primalMark_.valid = false;
  int maxCol = 0, maxRow = 0;
  std::vector<int> rowCount(m, 0);
  for (int j = 0; j < n; ++j) {
    maxCol = std::max(maxCol, model.A.colStart[j + 1] - model.A.colStart[j]);
    for (int p = model.A.colStart[j]; p < model.A.colStart[j + 1]; ++p)
      ++rowCount[model.A.rowIndex[p]];
  }
  for (int i = 0; i < m; ++i) maxRow = std::max(maxRow, rowCount[i] + 1);  // + the logical
  factor.setup(m, maxCol, maxRow);
  factorValid = false;
}

void SimplexCore::slackBasis() {
  const int m = lp.m, n = lp.n;
  for (int j = 0; j < n; ++j) {
    basis.basisPos[j] = -1;
    basis.status[j] = defaultNonbasicStatus(lp.lower[j], lp.upper[j], workCost[j]);
    placeNonbasic(j);
  }
  for (int i = 0; i < m; ++i) {
    basis.basicVar[i] = n + i;
    basis.basisPos[n + i] = i;
    basis.status[n + i] = VarStatus::kBasic;
  }
  dualPricing.resetWeights();  // exact for B = −I
  basis.nonzeroNonbasicValid = false;
  factorValid = false;
  basis.duals = DualKnowledge::kStale;
  basis.coldStart = true;
}

// ----------------------------------------------------------------------------------------------
// Rebuilds, primal and dual values
// ----------------------------------------------------------------------------------------------

bool SimplexCore::repairAndFactor(RebuildReason why) {
  const int m = lp.m, n = lp.n;
  basis.nonzeroNonbasicValid = false;
  for (int attempt = 0; attempt < kMaxRepairAttempts; ++attempt) {
    ++stats.refactorizations;
    ++stats.refactorizationsBy[static_cast<int>(why)];
    const int rank = factor.factorize(lp.columns(), basis.basicVar.data());
    if (rank == m) {
      factorValid = true;
      return true;
    }
    const auto& bad = factor.singularPositions();
    const auto& freeRows = factor.unpivotedRows();
    const std::size_t count = std::min(bad.size(), freeRows.size());
    for (std::size_t t = 0; t < count; ++t) {
      const int pos = bad[t];
      const int old = basis.basicVar[pos];
      if (old >= 0) {
        basis.basisPos[old] = -1;
        basis.status[old] = defaultNonbasicStatus(lp.lower[old], lp.upper[old], workCost[old]);
        placeNonbasic(old);
      }
      const int logical = n + freeRows[t];
      if (basis.basisPos[logical] >= 0) {  // cannot happen for an unpivoted row; be safe
        basis.basicVar[basis.basisPos[logical]] = -1;
      }
      basis.basicVar[pos] = logical;
      basis.basisPos[logical] = pos;
      basis.status[logical] = VarStatus::kBasic;
      dualPricing.resetWeight(pos);
      ++stats.basisRepairs;
    }
    basis.duals = DualKnowledge::kStale;
  }
  factorValid = false;
  return false;
}

bool SimplexCore::rebuild(RebuildReason why) {
  ++stats.rebuilds[static_cast<int>(why)];
  if (why == RebuildReason::kAccuracy) ++stats.accuracyRefactorizations;
  if (why == RebuildReason::kUpdateLimit) ++stats.updateLimitRefactorizations;
  if (!repairAndFactor(why)) return false;
  computePrimal();
  computeDual();
  return true;
}

inline void SimplexCore::buildPrimalRhs(double* rhs) {
  // B x_B = −N x_N with [A −I]: structurals contribute −a_j x_j, logicals +e_i s_i. The row
  // logicals' values go in first (one pass over m, basic ones are skipped by value 0 below).
  const int m = lp.m, n = lp.n;
  const int* bp = basis.basisPos.data();
  const double* x = basis.x.data();
  // Branch-free (the basic/non-basic pattern of the logicals is irregular): x of a basic logical
  // is finite, so multiplying it by 0 is exact.
  for (int i = 0; i < m; ++i) rhs[i] = static_cast<double>(bp[n + i] < 0) * x[n + i];
  std::vector<int>& nonzero = basis.nonzeroNonbasic;
  if (!basis.nonzeroNonbasicValid) {
    for (int j : nonzero) basis.inNonzeroNonbasic[j] = 0;
    nonzero.clear();
    for (int j = 0; j < n; ++j)
      if (bp[j] < 0 && x[j] != 0.0) {
        nonzero.push_back(j);
        basis.inNonzeroNonbasic[j] = 1;
      }
    basis.nonzeroNonbasicValid = true;
  }
  for (int j : nonzero) {
    const double xj = x[j];
    if (xj == 0.0 || bp[j] >= 0) continue;
    for (int p = lp.aStart[j]; p < lp.aStart[j + 1]; ++p) rhs[lp.aIndex[p]] -= lp.aValue[p] * xj;
  }
}

int SimplexCore::computePrimal() {
  double* rhs = primalRhs.data();
  buildPrimalRhs(rhs);
  factor.ftran(rhs);
  return scatterPrimal(rhs);
}

void SimplexCore::markPrimal() {
  primalMark_.valid = pivotSampleShortcuts && factor.ftranSweepsRecords();
  if (!primalMark_.valid) return;
  primalMark_.records = factor.numRecords();
  primalMark_.otherUpdates = factor.numUpdates() - factor.numRecords();
  primalMark_.refactorizations = stats.refactorizations;
  primalMark_.twinExchanges = stats.twinExchanges;
  primalMark_.listClean = basis.nonzeroNonbasicValid;  // (computePrimal left it valid)
  // x_N is computePrimal's (the caller's contract), so this is its right-hand side bit for bit
  // (the same loops over the same list); primalRhs still holds its solve.
  buildPrimalRhs(markRhs_.data());
  std::copy(primalRhs.begin(), primalRhs.end(), markSolved_.begin());
}

int SimplexCore::computePrimalFromMark() {
  const PrimalMark& mark = primalMark_;
  if (!mark.valid || stats.refactorizations != mark.refactorizations ||
      stats.twinExchanges != mark.twinExchanges || !factor.ftranSweepsRecords() ||
      factor.numRecords() < mark.records ||
      factor.numUpdates() - factor.numRecords() != mark.otherUpdates)
    return computePrimal();
  double* rhs = primalRhs.data();
  const int m = lp.m;
  if (!basis.nonzeroNonbasicValid && mark.listClean) {
    // Only entering variables left N and leaving ones joined it at 0 since the mark: the
    // non-basics with x ≠ 0 are the mark's list's (a superset then) that are still non-basic
    // and non-zero. The rebuild lists them by increasing j; when the filtered list is in that
    // order it is the rebuild's list, flags included (else the rebuild runs, from these flags).
    std::vector<int>& nonzero = basis.nonzeroNonbasic;
    const int* bp = basis.basisPos.data();
    const double* x = basis.x.data();
    char* flag = basis.inNonzeroNonbasic.data();
    const int count = static_cast<int>(nonzero.size());
    int* list = nonzero.data();
    int kept = 0, last = -1;
    bool increasing = true;
    for (int t = 0; t < count; ++t) {
      const int j = list[t];
      if (bp[j] < 0 && x[j] != 0.0) {
        increasing &= j > last;
        last = j;
        list[kept++] = j;
      } else {
        flag[j] = 0;
      }
    }
    nonzero.resize(kept);
    basis.nonzeroNonbasicValid = increasing;
  }
  buildPrimalRhs(rhs);
  if (std::memcmp(rhs, markRhs_.data(), sizeof(double) * static_cast<std::size_t>(m)) != 0) {
    factor.ftran(rhs);
    return scatterPrimal(rhs);
  }
  // The same right-hand side through the same L, U and first records: the mark's solve, then
  // the records appended since (the dual pivots' etas).
  std::copy(markSolved_.begin(), markSolved_.end(), primalRhs.begin());
  factor.ftranRecordsFrom(mark.records, rhs);
  ++stats.primalMarkSolves;
  return scatterPrimal(rhs);
}

inline int SimplexCore::scatterPrimal(const double* rhs) {
  return sumBasicObjective ? scatterPrimalSumming<true>(rhs) : scatterPrimalSumming<false>(rhs);
}

template <bool kObjective>
inline int SimplexCore::scatterPrimalSumming(const double* rhs) {
  const int m = lp.m;
  double* x = basis.x.data();
  const double* lower = lp.lower.data();
  const double* upper = lp.upper.data();
  const double* tolP = lp.tolP.data();
  const int* basicVar = basis.basicVar.data();
  int* list = infeasiblePos.data();
  // Scatter, list (and count) the primal infeasible positions and sum the basics' (clipped)
  // objective in one pass. The list (issue 20): the warm dual's twin exchange scans only these
  // positions (SplitTwins.h, sixth round); with none, a pair costs one test of the mask.
  int infeasible = 0;
  double obj0 = 0.0, obj1 = 0.0;  // two sums: half the add-latency chain
  const double* c = lp.cost.data();
  int k = 0;
#if defined(__SSE2__)
  if (packedScatter) {
    // Two basics a round in the two lanes of SSE2 registers (issue 20, the horizon LP's
    // zero-pivot sample: this pass was 23 instructions a basic, ~8 k of arm-wall's 34 k;
    // computePrimal 9.70 k -> 7.77 k on arm-wall (m = 350), 5.00 k -> 4.00 k on ur5-circle,
    // first 800 samples of bench/profile_horizon, solution hashes unchanged): lane 0
    // is the loop below's basic k and obj0, lane 1 basic k + 1 and obj1. Each lane computes the
    // scalar loop's values: the same subtraction and addition of the tolerance, the same strict
    // comparisons (false for NaN), std::max(x, l) = (l > x ? l : x) = _mm_max_pd(l, x) and
    // std::min(y, u) = (u < y ? u : y) = _mm_min_pd(u, y) (both return x, resp. y, on ties), the
    // same product and sum: the same x, count and bits of the objective.
    // Measured before the list (issue 20, sixth round, median4): the count as two 64-bit lanes
    // (psubq of the compare mask, one instruction a pair for movmskpd and five scalar ones) cut
    // computePrimal 2,372 -> 2,126 instructions a zero-pivot sample at mass-offset H = 50 (H = 200
    // 9,023 -> 8,027, arm-wall 7,726 -> 6,855), hashes unchanged; the list needs the mask by
    // position, and its one test a pair (movmskpd, test, branch) keeps most of that saving.
    // Two pairs a round left this pass out of line (+16 a sample).
    __m128d obj = _mm_setzero_pd();
    for (; k + 2 <= m; k += 2) {
      const int v0 = basicVar[k], v1 = basicVar[k + 1];
      const __m128d xv = _mm_loadu_pd(rhs + k);
      _mm_storel_pd(x + v0, xv);
      _mm_storeh_pd(x + v1, xv);
      const __m128d lo = _mm_loadh_pd(_mm_load_sd(lower + v0), lower + v1);
      const __m128d up = _mm_loadh_pd(_mm_load_sd(upper + v0), upper + v1);
      const __m128d tol = _mm_loadh_pd(_mm_load_sd(tolP + v0), tolP + v1);
      const __m128d out = _mm_or_pd(_mm_cmplt_pd(xv, _mm_sub_pd(lo, tol)),
                                    _mm_cmplt_pd(_mm_add_pd(up, tol), xv));
      const int mask = _mm_movemask_pd(out);
      if (mask != 0) {
        if (mask & 1) list[infeasible++] = k;
        if (mask & 2) list[infeasible++] = k + 1;
      }
      if constexpr (kObjective) {
        const __m128d cv = _mm_loadh_pd(_mm_load_sd(c + v0), c + v1);
        obj = _mm_add_pd(obj, _mm_mul_pd(cv, _mm_min_pd(up, _mm_max_pd(lo, xv))));
      }
    }
    obj0 = _mm_cvtsd_f64(obj);
    obj1 = _mm_cvtsd_f64(_mm_unpackhi_pd(obj, obj));
  }
#endif
  for (; k + 2 <= m; k += 2) {
    const int v0 = basicVar[k], v1 = basicVar[k + 1];
    const double x0 = rhs[k], x1 = rhs[k + 1];
    x[v0] = x0;
    x[v1] = x1;
    if ((x0 < lower[v0] - tolP[v0]) | (x0 > upper[v0] + tolP[v0])) list[infeasible++] = k;
    if ((x1 < lower[v1] - tolP[v1]) | (x1 > upper[v1] + tolP[v1])) list[infeasible++] = k + 1;
    if constexpr (kObjective) {
      obj0 += c[v0] * std::min(std::max(x0, lower[v0]), upper[v0]);
      obj1 += c[v1] * std::min(std::max(x1, lower[v1]), upper[v1]);
    }
  }
  for (; k < m; ++k) {
    const int v = basicVar[k];
    const double xv = rhs[k];
    x[v] = xv;
    if ((xv < lower[v] - tolP[v]) | (xv > upper[v] + tolP[v])) list[infeasible++] = k;
    if constexpr (kObjective) obj0 += c[v] * std::min(std::max(xv, lower[v]), upper[v]);
  }
  if constexpr (kObjective) lastBasicObjective = obj0 + obj1;
  return infeasible;
}

bool SimplexCore::primalResidualSmall() {
  // Local pointers: the stores into res made the loop reload A's arrays every column (issue 20,
  // mass-offset H = 50's one-pivot samples: 6.14 k -> 5.58 k a call; the same sums in the same
  // order). Tried and dropped: two entries of a column a round, 6.42 k (the columns hold 1-2).
  const int m = lp.m, n = lp.n;
  const double* __restrict x = basis.x.data();
  double* __restrict res = residual.data();
  const int* __restrict aStart = lp.aStart.data();
  const int* __restrict aIndex = lp.aIndex.data();
  const double* __restrict aValue = lp.aValue.data();
  const double* __restrict tolP = lp.tolP.data();
  for (int i = 0; i < m; ++i) res[i] = -x[n + i];
  auto addColumn = [&](int j) {
    const double xj = x[j];
    if (xj == 0.0) return;
    for (int p = aStart[j], last = aStart[j + 1]; p < last; ++p) res[aIndex[p]] += aValue[p] * xj;
  };
  // Four columns at zero (±0: the sign bit shifted out) are skipped with one test: the horizon
  // LP's non-basic e± columns sit at 0 in runs (issue 20). The same columns added in the same
  // order, so the same res bits. pivot1 at mass-offset H = 50: 5.58 k -> 4.95 k a call (helper
  // pivot4). Not tried: the row-wise sum (the same order per row, but over all ~750 entries
  // where the column pass reads only the ~100 non-zero columns' ~250).
  int j = 0;
  if (pivotSampleShortcuts) {
    for (; j + 4 <= n; j += 4) {
      std::uint64_t b0, b1, b2, b3;
      std::memcpy(&b0, x + j, 8);
      std::memcpy(&b1, x + j + 1, 8);
      std::memcpy(&b2, x + j + 2, 8);
      std::memcpy(&b3, x + j + 3, 8);
      if (((b0 | b1 | b2 | b3) << 1) == 0) continue;
      addColumn(j);
      addColumn(j + 1);
      addColumn(j + 2);
      addColumn(j + 3);
    }
  }
  for (; j < n; ++j) addColumn(j);
  for (int i = 0; i < m; ++i)
    if (std::fabs(res[i]) > kResidualFactor * tolP[n + i]) return false;
  return true;
}

void SimplexCore::computeDual() { computeDualImpl<false>(nullptr); }

DualInfeasibilities SimplexCore::computeDualCounting() {
  DualInfeasibilities counts;
  computeDualImpl<true>(&counts);
  return counts;
}

// The counts are countDualInfeasibilities' tests (dualInfeasibleWith on the non-basics, boxed()
// for the unboxed count) on the values just stored in d, so they are what the two scans after
// this pass would return (issue 20, arm-wall: each scan ~12.9 k instructions at N = 851).
template <bool kCount>
void SimplexCore::computeDualImpl(DualInfeasibilities* counts) {
  const int m = lp.m, n = lp.n;
  // Local pointers: the stores into d would otherwise reload the vectors' data (and the loop's
  // bounds) through this.
  double* __restrict d = basis.d.data();
  double* __restrict yv = y.data();
  const double* __restrict c = workCost.data();
  const int* __restrict basicVar = basis.basicVar.data();
  const int* __restrict basisPos = basis.basisPos.data();
  const int* __restrict aStart = lp.aStart.data();
  const int* __restrict aIndex = lp.aIndex.data();
  const double* __restrict aValue = lp.aValue.data();
  for (int k = 0; k < m; ++k) yv[k] = c[basicVar[k]];
  factor.btran(yv);
  int all = 0, unboxed = 0;
  auto note = [&](int j, double dj) {
    if (!kCount || !dualInfeasibleWith(j, dj)) return;
    ++all;
    if (!lp.boxed(j)) ++unboxed;
  };
  for (int j = 0; j < n; ++j) {
    if (basisPos[j] >= 0) {
      d[j] = 0.0;
      continue;
    }
    double dj = c[j];
    for (int p = aStart[j]; p < aStart[j + 1]; ++p) dj -= aValue[p] * yv[aIndex[p]];
    d[j] = dj;
    note(j, dj);
  }
  for (int i = 0; i < m; ++i) {
    if (basisPos[n + i] >= 0) {
      d[n + i] = 0.0;
      continue;
    }
    const double di = c[n + i] + yv[i];
    d[n + i] = di;
    note(n + i, di);
  }
  basis.duals = DualKnowledge::kComputed;
  if (kCount) {
    counts->all = all;
    counts->unboxed = unboxed;
  }
}

// ----------------------------------------------------------------------------------------------
// One pivot's linear algebra
// ----------------------------------------------------------------------------------------------

double SimplexCore::btranUnitRow(int r) {
  if (rowEpStashRow_ >= 0) {
    const bool held = r == rowEpStashRow_ && factor.numUpdates() == rowEpStashUpdates_ &&
                      stats.refactorizations == rowEpStashRefactors_ &&
                      iterations == rowEpStashIterations_;
    rowEpStashRow_ = -1;
    if (held) {
      ++stats.unitRowsReused;
      return rowEp.squaredNorm();
    }
  }
  rowEp.clear();
  rowEp.push(r, 1.0);
  factor.btranSparse(rowEp);
  return rowEp.squaredNorm();
}

void SimplexCore::ftranColumn(int q) {
  colAq.clear();
  lp.loadColumn(q, colAq);
  factor.ftranSparse(colAq);
}

bool SimplexCore::limitReached(PhaseResult* why) const {
  if (iterations >= options.iterationLimit) {
    *why = PhaseResult::kIterationLimit;
    return true;
  }
  if ((iterations & 63) != 0) return false;
  if (options.interrupt != nullptr && *options.interrupt != 0) {
    *why = PhaseResult::kInterrupted;
    return true;
  }
  if (!clockStarted) return false;  // no finite limit (startClock started nothing)
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - startTime).count();
  if (elapsed <= options.timeLimitSeconds) return false;
  *why = PhaseResult::kTimeLimit;
  return true;
}

// ----------------------------------------------------------------------------------------------
// Feasibility
// ----------------------------------------------------------------------------------------------

int SimplexCore::countPrimalInfeasibilities() const {
  int count = 0;
  for (int k = 0; k < lp.m; ++k) {
    const int v = basis.basicVar[k];
    if (lp.primalInfeasibility(v, basis.x[v]) > 0.0) ++count;
  }
  return count;
}

int SimplexCore::countDualInfeasibilities(bool ignoreBoxed) const {
  int count = 0;
  for (int j = 0; j < lp.N; ++j) {
    if (basis.isBasic(j) || !dualInfeasible(j)) continue;
    if (ignoreBoxed && lp.boxed(j)) continue;
    ++count;
  }
  return count;
}

int SimplexCore::flipBoxedToDualFeasible() {
  int count = 0;
  basis.nonzeroNonbasicValid = false;
  for (int j = 0; j < lp.N; ++j) {
    if (basis.isBasic(j) || !dualInfeasible(j)) continue;
    if (!lp.boxed(j)) continue;
    basis.flipBound(j, lp.lower[j], lp.upper[j]);  // at a bound: a boxed non-fixed variable
    ++count;
  }
  return count;
}

// ----------------------------------------------------------------------------------------------
// Costs
// ----------------------------------------------------------------------------------------------

int SimplexCore::shiftCostsToDualFeasible() {
  int count = 0;
  std::vector<double>& d = basis.d;
  for (int j = 0; j < lp.N; ++j) {
    if (basis.isBasic(j) || !dualInfeasible(j)) continue;
    // Shift so that d_j becomes slightly feasible (a margin keeps it off the breakpoint).
    const VarStatus st = basis.status[j];
    const double margin =
        (st == VarStatus::kAtZero)
            ? 0.0
            : kCostPerturbation * (1.0 + std::fabs(lp.cost[j])) * (1.0 + random.next());
    double target = 0.0;
    if (st == VarStatus::kAtLower) target = margin;
    else if (st == VarStatus::kAtUpper) target = -margin;
    workCost[j] += target - d[j];
    d[j] = target;
    ++count;
  }
  if (count) costsModified = true;
  stats.costShifts += count;
  return count;
}

void SimplexCore::perturbCosts() {
  // Non-basic costs only, moved further into dual feasibility: d stays consistent without a
  // recomputation of y. The perturbation breaks ties that make dual steps degenerate.
  const int n = lp.n;
  double maxCost = 0.0;
  for (int j = 0; j < n; ++j) maxCost = std::max(maxCost, std::fabs(lp.cost[j]));
  const double base = kCostPerturbation * std::max(1.0, std::min(maxCost, 1e3));
  for (int j = 0; j < n; ++j) {
    if (basis.isBasic(j)) continue;
    double delta =
        base * (1.0 + std::fabs(lp.cost[j]) / std::max(1.0, maxCost)) * (1.0 + random.next());
    if (basis.status[j] == VarStatus::kAtLower) {
    } else if (basis.status[j] == VarStatus::kAtUpper) {
      delta = -delta;
    } else {
      continue;
    }
    workCost[j] += delta;
    basis.d[j] += delta;
  }
  costsModified = true;
  stats.costPerturbed = true;
}

void SimplexCore::restoreCosts() {
  workCost = lp.cost;
  costsModified = false;
  computeDual();
}

}  // namespace lp::detail
