// Internal: lp::detail::SimplexCore — the state lp::Simplex's algorithms share (HiGHS's HEkk):
// the scaled problem, the basis and its values, the working costs, the LU of the basis, the dual
// pricing state, the pivotal row and column, and the bookkeeping of the current solve; plus the
// operations every algorithm uses on them (rebuild, primal and dual values, btran/ftran of a
// pivot, pricing, feasibility counts, cost shifts and perturbation).
//
// Parts that only one algorithm needs live with it: the dual ratio test and the bound-flip and DSE
// vectors in DualSimplex, Devex weights, phase-1 costs and the bound perturbation in
// PrimalSimplex, the twin pairs in SplitTwins. Not part of the public API.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "lp/factor/BasisFactor.h"
#include "lp/factor/SparseVector.h"
#include "lp/simplex/BasisState.h"
#include "lp/simplex/DualPricing.h"
#include "lp/simplex/PivotRow.h"
#include "lp/simplex/ScaledLp.h"
#include "lp/simplex/Simplex.h"
#include "lp/simplex/SimplexConstants.h"

namespace lp::detail {

// Outcome of one run of the dual or primal algorithm.
// kUncertifiedInfeasible: the dual ratio test found no entering variable, but the row's own
// bound (the largest change of x_p the non-basic bounds allow) does not prove infeasibility,
// e.g. because candidates were rejected for tiny pivots; the primal (composite phase 1) decides.
enum class PhaseResult { kOptimal, kInfeasible, kUnbounded, kLostFeasibility, kIterationLimit,
                         kTimeLimit, kInterrupted, kNumericalFailure, kUncertifiedInfeasible };

// Dual infeasible non-basics of the held d: countDualInfeasibilities(false) and (true).
struct DualInfeasibilities {
  int all = 0;
  int unboxed = 0;
};

// Whether a non-basic variable with status st and reduced cost dj is dual infeasible at
// tolerance tol (kFixed and kBasic never are). One definition for SimplexCore::
// dualInfeasibleWith and the loops that test on raw pointers (SplitTwins).
inline bool dualInfeasibleAt(VarStatus st, double dj, double tol) {
  switch (st) {
    case VarStatus::kAtLower: return dj < -tol;
    case VarStatus::kAtUpper: return dj > tol;
    case VarStatus::kAtZero: return dj > tol || dj < -tol;
    default: return false;
  }
}

struct SimplexCore {
  SolverOptions options;
  ScaledLp lp;
  BasisState basis;
  // Costs the algorithms work with: lp.cost plus cost shifts (to reach dual feasibility, or a
  // Harris step's wrong-signed d_q) and the anti-degeneracy perturbation; d is computed from
  // these. costsModified says they differ from lp.cost (restoreCosts undoes them).
  std::vector<double> workCost;  // size N
  bool costsModified = false;
  BasisFactor factor;
  bool factorValid = false;  // factor is the LU of the held basis (else run() refactorises)
  DualPricing dualPricing;
  PivotRow row;               // α_r of the current iteration (or a twin exchange's Δd)
  SparseVector rowEp;         // size m: ρ_r = B⁻ᵀe_r (btranUnitRow)
  SparseVector colAq;         // size m: B⁻¹a_q (ftranColumn)
  std::vector<double> y;          // size m: row duals (computeDual)
  std::vector<double> primalRhs;  // size m: computePrimal's right-hand side, then x_B
  // size m: the positions computePrimal found primal infeasible (its count of them, in position
  // order); the list holds for x_B until x changes (SplitTwins::exchange reads it on the warm
  // dual's first call only, right after computePrimal).
  std::vector<int> infeasiblePos;
  std::vector<double> residual;   // size m: row residuals (primalResidualSmall)
  Random random;

  // ---- the current solve ----
  SimplexStats stats;
  int iterations = 0;
  // Diagnostics only (Simplex::setPivotLog; bench/diag_horizon_basis): when set, every basis
  // change appends (leaving, entering) N-indices. Null by default.
  std::vector<int>* pivotLog = nullptr;
  int accuracyRefactors = 0;  // accuracy refactorisations in this solve (bounded)
  // The time limit's clock (options.timeLimitSeconds): started by startClock(), read by
  // limitReached(); only when the limit is finite.
  std::chrono::steady_clock::time_point startTime;
  bool clockStarted = false;  // reset by Simplex::Impl::run() at the start of every solve
  std::string message;
  double lastBasicObjective = 0.0;   // Σ c_B clip(x_B) from the last computePrimal
  bool basicObjectiveValid = false;  // true only on the zero-pivot path (x untouched since)
  // Whether computePrimal sums lastBasicObjective: Simplex::solveInPlace sets it for its solve
  // from whether the caller asks for J* (app::LpController does not: issue 20, seventh round,
  // 3.0 k of the one-step chain's 31.3 k instructions a sample, n = 1000). Constant through a
  // solve, and every computePrimal path ends in scatterPrimal, so within a solve it also says
  // whether lastBasicObjective holds this x_B's sum (the zero-pivot path's basicObjectiveValid).
  bool sumBasicObjective = true;

 private:
  struct PrimalMark {
    bool valid = false;
    int records = 0;            // factor.numRecords() at the mark
    int otherUpdates = 0;       // factor.numUpdates() − numRecords(): merged signs, FT
    int refactorizations = 0;   // stats.refactorizations at the mark
    long long twinExchanges = 0;  // stats.twinExchanges at the mark (sign records)
    bool listClean = false;  // notePivotAfterMark
  };
  PrimalMark primalMark_;
  std::vector<double> markRhs_;     // size m: computePrimal's right-hand side at the mark
  std::vector<double> markSolved_;  // size m: its ftran at the mark
  // computePrimal's parts: the right-hand side −N x_N into rhs, and the final pass (scatter,
  // infeasibility count, clipped objective) from the solved rhs.
  void buildPrimalRhs(double* rhs);
  int scatterPrimal(const double* rhs);
  template <bool kObjective>
  int scatterPrimalSumming(const double* rhs);  // scatterPrimal with or without the sum

 public:

  // Sizes every part for lp (loaded) and model's column and row lengths (for the LU's storage).
  void setup(const Model& model);
  void placeNonbasic(int j) { basis.placeNonbasic(j, lp.lower[j], lp.upper[j], workCost[j]); }
  void slackBasis();  // B = −I, non-basics at their default bounds, DSE weights exact (1)

  // ---- rebuilds, primal and dual values ----
  // Factorises the basis, replacing dependent columns by row logicals (up to kMaxRepairAttempts
  // factorisations); false when it stays singular.
  bool repairAndFactor(RebuildReason why);
  // Refactorise + recompute x_B and d.
  bool rebuild(RebuildReason why);
  // x_B from the non-basic values; returns the number of primal infeasible basics. Also sums the
  // basics' clipped objective (lastBasicObjective) when sumBasicObjective is set.
  int computePrimal();
  // For tests: false makes computePrimal's final pass scalar (the reference its SSE2 pass
  // reproduces bit for bit). Default true.
  bool packedScatter = true;
  // The primal mark (issue 20, the horizon LP's pivoting samples): markPrimal(), right after a
  // computePrimal with x_N unchanged since, keeps that solve's right-hand side and its result
  // (L, U and the records so far applied). computePrimalFromMark() is computePrimal(), but when
  // its right-hand side is bitwise the mark's and the factor changed only by appended records
  // (no refactorisation, no sign record, no Forrest–Tomlin U; BasisFactor::ftranSweepsRecords),
  // it sweeps only the records appended since: the same operations on the same values as
  // factor.ftran, so the same x_B bits. The dual simplex's fresh x_B at its optimum uses it
  // (kWarmDual after a failed or no twin exchange): on mass-offset H = 50's one-pivot samples
  // 185 of 193 see the mark's right-hand side (the entering and leaving variables at 0), and
  // that solve with the nonzero list's filter (notePivotAfterMark) costs 3.5 k instructions
  // where computePrimal cost 11.95 k (its ftran 6.6 k, the list's O(n) rebuild ~2.7 k); the
  // mark 0.75 k (profile_horizon LPCTL_PROFILE_CLASS=pivot1). O(m) to mark (the right-hand
  // side rebuilt, the result copied). Not tried: scattering only the new etas' positions (the
  // held x_B elsewhere equals the mark's bit for bit only where no pivot column touched it,
  // and the pivots' column patterns are gone by then).
  void markPrimal();
  void dropPrimalMark() { primalMark_.valid = false; }
  int computePrimalFromMark();
  // The dual simplex, before a pivot after the mark: whether x_N changes beyond the entering
  // variable leaving N (a leaving variable at a non-zero bound, or bound flips). While it does
  // not, the nonzero list that the pivots invalidated is the mark's without its entries now
  // basic or zero, which computePrimalFromMark filters in place of the O(n) rebuild when the
  // result is in increasing order (the rebuild's: the same list, so the same right-hand side).
  void notePivotAfterMark(bool zeroLeavingValue, bool boundFlips) {
    if (!zeroLeavingValue || boundFlips) primalMark_.listClean = false;
  }
  // For tests (Simplex::setPivotSampleShortcuts): false makes computePrimalFromMark() always
  // computePrimal(), the warm dual simplex's first infeasibility scan whole, a failing twin
  // exchange's column-wise test run to its end and a one-candidate exchange's two solves both
  // done (SplitTwins), and primalResidualSmall test each column for zero (the references).
  bool pivotSampleShortcuts = true;
  // Row residuals |A'x' − s'| ≤ kResidualFactor·tolP of the row (O(nnz)): checks that x_B computed
  // with the eta file is accurate before an optimum is declared.
  // (pivotSampleShortcuts false: every column's x_j tested for zero one by one, the reference
  // that its four-column zero test reproduces.)
  bool primalResidualSmall();

 private:
  int rowEpStashRow_ = -1;  // stashRowEp
  int rowEpStashUpdates_ = 0, rowEpStashRefactors_ = 0, rowEpStashIterations_ = 0;

 public:
  void computeDual();  // y = B⁻ᵀc_B, d = workCost − [A' −I]ᵀy (0 for basics)
  // computeDual, counting in the same pass what countDualInfeasibilities(false) and (true) would
  // return right after it (the same d bits). run() uses it for stale duals (after a
  // refactorisation) in place of computeDual and the zero-pivot test's and the first round's
  // scans. Issue 20, arm-wall (callgrind, HorizonController::control, 6,283 samples): 2,113
  // calls, 3,141 scans of ~12.9 k instructions each gone, the pass 34.4 k -> 37.3 k a call
  // (with local pointers; 42.0 k without): 1,476.6 M -> 1,450.8 M for the run. Tried and
  // dropped: the test without dualInfeasibleWith's switch (a status table and two compares,
  // branch-free): 3 k a call more than the switch, whose branches predict well.
  DualInfeasibilities computeDualCounting();

  // ---- one pivot's linear algebra ----
  // rowEp = ρ_r = B⁻ᵀe_r; returns ‖ρ_r‖², the row's exact DSE weight.
  double btranUnitRow(int r);
  // rowEp holds ρ_r = B⁻ᵀe_r as btranUnitRow(r) would solve it now (SplitTwins::
  // solveOneCandidate); btranUnitRow(r) then returns its norm without the solve while the
  // factor has neither been updated nor refactorised since (numUpdates, stats.refactorizations)
  // and no iteration happened. One use; dropRowEpStash forgets it (Simplex::Impl::run's start,
  // a basis change by a twin exchange).
  void stashRowEp(int r) {
    rowEpStashRow_ = r;
    rowEpStashUpdates_ = factor.numUpdates();
    rowEpStashRefactors_ = stats.refactorizations;
    rowEpStashIterations_ = iterations;
  }
  void dropRowEpStash() { rowEpStashRow_ = -1; }
  void ftranColumn(int q);  // colAq = B⁻¹a_q
  void priceRow(const SparseVector& v) { row.price(v, lp, basis); }  // row = vᵀ[A' −I]
  // Row- and column-wise values of the pivot disagree beyond kAlphaMismatchTolerance.
  static bool pivotsDisagree(double alphaRow, double alphaCol) {
    return std::fabs(alphaCol - alphaRow) > kAlphaMismatchTolerance * (1.0 + std::fabs(alphaCol));
  }
  // Starts the solve's time-limit clock once (a no-op without a finite time limit or when it
  // already runs). run() calls it before the first refactorisation or the first phase, so the
  // zero-pivot path reads no clock; the time before it (one x_B and d computation, O(m + nnz))
  // is not counted against the limit.
  void startClock() {
    if (clockStarted || options.timeLimitSeconds >= kNoTimeLimit) return;
    startTime = std::chrono::steady_clock::now();
    clockStarted = true;
  }
  static constexpr double kNoTimeLimit = 1e29;  // limits from here on are "none" (default 1e30)
  // The iteration or time limit is reached (checked once per iteration; the clock every 64).
  // Needs startClock() first in this solve (a finite limit with the clock not started reads as
  // not reached).
  bool limitReached(PhaseResult* why) const;

  // ---- feasibility ----
  int countPrimalInfeasibilities() const;
  // Whether non-basic j with reduced cost dj (not necessarily d_j) has the wrong sign beyond tolD.
  bool dualInfeasibleWith(int j, double dj) const {
    return dualInfeasibleAt(basis.status[j], dj, lp.tolD[j]);
  }
  bool dualInfeasible(int j) const { return dualInfeasibleWith(j, basis.d[j]); }
  int countDualInfeasibilities(bool ignoreBoxed) const;

 private:
  template <bool kCount>
  void computeDualImpl(DualInfeasibilities* counts);

 public:
  int flipBoxedToDualFeasible();  // returns the flips; x updated, x_B needs recomputing

  // ---- costs ----
  int shiftCostsToDualFeasible();  // non-boxed dual infeasibilities removed by cost shifts
  // Small random shifts of the non-basic costs further into dual feasibility (d kept consistent).
  void perturbCosts();
  void restoreCosts();  // workCost = lp.cost, d recomputed
};

}  // namespace lp::detail
