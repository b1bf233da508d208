// Internal: the state of lp::Simplex shared by the driver (Simplex.cpp), the dual simplex
// (DualSimplex.cpp) and the primal simplex (PrimalSimplex.cpp). Not part of the public API.
//
// Variables 0..n-1 are the columns, n..n+m-1 the row logicals (column −e_i, value = row activity).
// Everything here is in the scaled space (see lp/simplex/Scaling.h): x'_j = x_j / C_j, s'_i = R_i s_i,
// c'_j = C_j c_j, A' = R A C.
#pragma once

#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "lp/factor/BasisFactor.h"
#include "lp/model/Model.h"
#include "lp/simplex/Simplex.h"

namespace lp {

// Named tolerances and limits (scaled space). See lp/simplex/Simplex.h for the user-facing ones.
inline constexpr double kPivotTolerance = 1e-7;        // smallest |α| accepted in a ratio test
inline constexpr double kAlphaMismatchTolerance = 1e-7;  // row vs column pivot disagreement → rebuild
inline constexpr double kMinToleranceFactor = 1e-3;
// Internal feasibility tests use this fraction of the user's tolerance, so that rounding in the
// unscaling and in an independent check (lp::checkKkt) still lands inside the user's figure.
inline constexpr double kToleranceSafety = 0.5;
// Harris ratio tests relax bounds by this fraction of the feasibility tolerance, so values they
// leave slightly infeasible stay well inside the tolerance the optimality tests (and users) apply.
inline constexpr double kHarrisFraction = 0.5;    // floor of the per-variable tolerance factor
inline constexpr double kCostPerturbation = 5e-7;      // relative size of the anti-degeneracy perturbation
inline constexpr double kDseWeightFloor = 1e-6;        // dual steepest-edge weights never drop below
inline constexpr double kResidualFactor = 0.25;       // |A'x' − s'| allowed, × tolP of the row
inline constexpr int kMaxAccuracyRefactors = 3;     // per solve
inline constexpr double kBoundPerturbation = 1e-7;    // relative size of the primal bound perturbation
inline constexpr double kDegenerateStep = 1e-11;      // |step| below this counts as degenerate
inline constexpr int kBurstPivots = 20;  // a solve with this many pivots refactorises at its end
                                         // when the eta file is over half full (see finishOptimal)
inline constexpr int kStallIterations = 50;            // degenerate dual steps before perturbing
inline constexpr int kMaxPhaseRounds = 12;             // driver rounds (dual ↔ primal) before giving up
inline constexpr double kDenseRowFraction = 0.1;       // ρ denser than this → price column-wise
inline constexpr double kDriveOutPivotTolerance = 1e-3;  // |α| of a clean-up pivot (driveOutFixedBasics)
inline constexpr int kTwinRetries = 3;  // split-twin exchange attempts per solve (SplitTwins.cpp)

// A bound pair the setters reject: NaN, lo > hi, lo = +inf or hi = −inf. Written as one
// subtraction and compare: lo − hi is NaN for a NaN operand and for lo = hi = ±inf, and > 0
// (possibly +inf) exactly when lo > hi, lo = +inf > hi or hi = −inf < lo; for lo ≤ hi the
// correctly rounded difference is ≤ 0 (−inf when one bound is infinite). Branch-free, so the
// batched setters' all-good check vectorises.
inline bool badBoundPair(double lo, double hi) { return !(lo - hi <= 0.0); }
// Throws the setters' std::invalid_argument for a bad pair of `what` ("row"/"column") `label`.
[[noreturn]] void throwBoundPair(const char* what, const std::string& label, double lo, double hi);

// Whether a non-basic status still fits bounds [lo, up], so that only the value needs placing
// (x = up for kAtUpper, lo otherwise); otherwise setNonbasicValue normalises the status.
inline bool statusFitsBounds(VarStatus st, double lo, double up) {
  switch (st) {
    case VarStatus::kAtLower: return lo != up && lo != -kInf;
    case VarStatus::kAtUpper: return lo != up && up != kInf;
    case VarStatus::kFixed: return lo == up;
    default: return false;
  }
}

// Why the factor was rebuilt (recorded for statistics and debugging).
enum class RebuildReason { kNone, kUpdateLimit, kNumericalTrouble, kPossiblyOptimal,
                           kPossiblyInfeasible, kPossiblyUnbounded, kBasisChanged };

// Outcome of one run of the dual or primal algorithm.
// kUncertifiedInfeasible: the dual ratio test found no entering variable, but the row's own
// bound (the largest change of x_p the non-basic bounds allow) does not prove infeasibility,
// e.g. because candidates were rejected for tiny pivots; the primal (composite phase 1) decides.
enum class PhaseResult { kOptimal, kInfeasible, kUnbounded, kLostFeasibility, kIterationLimit,
                         kTimeLimit, kNumericalFailure, kUncertifiedInfeasible };

struct Simplex::Impl {
  // ---- model (unscaled copy, kept current by the setters) ----
  Model model;
  SolverOptions options;
  int m = 0, n = 0, N = 0;
  bool loaded = false;

  // ---- scaled problem ----
  std::vector<double> rowScale, colScale, invColScale;
  std::vector<int> aStart, aIndex;   // CSC of A' (same pattern as model.A)
  std::vector<double> aValue;
  std::vector<int> arStart, arIndex;  // CSR copy of A'
  std::vector<double> arValue;
  std::vector<int> cscToCsr;          // entry p of the CSC → entry of the CSR
  std::vector<double> lower, upper, cost;  // size N (logicals: scaled row bounds, cost 0)
  std::vector<double> workCost;            // cost + shifts/perturbations during a solve
  std::vector<double> tolP, tolD;          // per-variable scaled tolerances
  bool workCostModified = false;

  // ---- basis and values ----
  std::vector<int> basicVar;        // size m: variable at each basis position
  std::vector<int> basisPos;        // size N: position, or -1 when non-basic
  std::vector<VarStatus> status;    // size N
  std::vector<double> x, d;         // size N (d = workCost − [A −I]ᵀ y; 0 for basics)
  std::vector<double> dseWeight;    // size m: dual steepest-edge weights ‖e_rᵀB⁻¹‖²
  std::vector<double> devexWeight;  // size N: primal Devex reference weights
  // Non-basic columns whose value may be non-zero (a superset): computePrimal touches only these,
  // so its cost is O(m + their entries) instead of O(n). Rebuilt after basis changes and flips.
  std::vector<int> nonzeroNonbasic;
  std::vector<char> inNonzeroNonbasic;  // size n
  bool nonzeroNonbasicValid = false;
  double lastBasicObjective = 0.0;  // Σ c_B clip(x_B) from the last computePrimal
  bool basicObjectiveValid = false; // true only on the zero-pivot path (x untouched since)
  detail::BasisFactor factor;
  bool basisNeedsCheck = true;      // after load/setBasis: count and repair before use
  bool factorValid = false;
  bool dualValid = false;
  // d is known to be dual feasible for the held basis (set by an optimal solve, cleared by any
  // change that can break it): the zero-pivot path then skips the O(N) dual scan.
  bool dualFeasibleKnown = false;
  bool coldStart = true;            // the held basis is the slack basis never solved from

  // ---- work arrays (allocated in load; no allocation in a steady-state solve) ----
  // One vector per job (HiGHS: row_ep, col_aq, col_DSE, col_BFRT), size m:
  detail::SparseVector rowEp;    // ρ_r = B⁻ᵀe_r of the leaving row r (btranUnitRow)
  detail::SparseVector colAq;    // B⁻¹a_q of the entering variable q (ftranColumn)
  detail::SparseVector colDse;   // τ = B⁻¹ρ_r, for the dual steepest-edge update
  detail::SparseVector colBfrt;  // change of x_B by the dual ratio test's bound flips
  std::vector<double> y;          // size m: row duals (computeDual)
  std::vector<double> primalRhs;  // size m: computePrimal's right-hand side, then x_B
  std::vector<double> residual;   // size m: row residuals (primalResidualSmall)
  // Dual simplex: squared primal infeasibility by basis position and a list (superset) of the
  // infeasible positions, kept current where x_B changes, so chooseRow is O(#infeasible).
  std::vector<double> infeasSq;
  std::vector<int> infeasList;
  std::vector<char> inInfeasList;
  std::vector<double> row;          // size N: pivotal row α_r (only touched entries non-zero)
  std::vector<int> rowList;         // indices j with row[j] set
  std::vector<char> rowMark;        // size N
  std::vector<int> candidate;       // size N
  std::vector<double> candRatio, candHarris, candAbsAlpha;
  std::vector<int> flips;           // size N
  std::vector<double> dPhase1;      // size N, primal phase 1 reduced costs
  std::vector<double> cPhase1;      // size m, phase 1 basic costs
  std::vector<double> yPhase1;      // size m, phase 1 row duals B⁻ᵀc_B
  std::uint64_t rng = 0x9E3779B97F4A7C15ULL;

  // ---- bookkeeping of the current solve ----
  SimplexStats stats;
  int iterations = 0;
  std::chrono::steady_clock::time_point startTime;
  double lastSolveSeconds = 0.0;
  Status lastStatus = Status::kNotSolved;
  std::string message;

  // ---- Simplex.cpp ----
  void allocate();
  void setNonbasicValue(int j);     // x_j from status and bounds (normalises the status)
  void noteNonbasicValue(int j) {   // keeps nonzeroNonbasic a superset after x_j changed
    if (j < n && nonzeroNonbasicValid && x[j] != 0.0 && !inNonzeroNonbasic[j]) {
      inNonzeroNonbasic[j] = 1;
      nonzeroNonbasic.push_back(j);
    }
  }
  void defaultNonbasicStatus(int j);
  void slackBasis();
  bool repairAndFactor();           // validates basicVar/status, factorises, repairs singularity
  bool rebuild(RebuildReason why);  // refactorise + recompute primal and dual values
  int computePrimal();              // x_B from the non-basic values; returns #primal infeasible
  // Row residuals |A'x' − s'| ≤ kResidualFactor·tolP of the row (O(nnz)): checks that x_B computed
  // with the eta file is accurate before an optimum is declared.
  bool primalResidualSmall();
  int accuracyRefactors = 0;        // accuracy refactorisations in this solve (bounded)
  void computeDual();
  // Appends column j of [A' −I] to v (zero on j's rows and with a known pattern on entry).
  void loadColumn(int j, detail::SparseVector& v) const;
  // row = vᵀ[A' −I] over non-basic j (v with a known pattern, e.g. ρ_r).
  void computeRow(const detail::SparseVector& v);
  // rowEp = ρ_r = B⁻ᵀe_r; returns ‖ρ_r‖², the row's exact DSE weight.
  double btranUnitRow(int r);
  // colAq = B⁻¹a_q, the FTRAN'd column of variable q.
  void ftranColumn(int q);
  void clearRow();
  double primalInfeasibility(int j) const;  // > 0 when x_j violates a bound beyond tolP
  int countPrimalInfeasibilities() const;
  // Non-basic j whose d_j has the wrong sign beyond tolD.
  bool dualInfeasible(int j) const { return dualInfeasibleWith(j, d[j]); }
  // Whether non-basic j with reduced cost dj (not necessarily d_j) has the wrong sign beyond tolD.
  bool dualInfeasibleWith(int j, double dj) const {
    switch (status[j]) {
      case VarStatus::kAtLower: return dj < -tolD[j];
      case VarStatus::kAtUpper: return dj > tolD[j];
      case VarStatus::kAtZero: return dj > tolD[j] || dj < -tolD[j];
      default: return false;
    }
  }
  int countDualInfeasibilities(bool ignoreBoxed) const;
  int flipBoxedToDualFeasible();    // returns flips; x updated, x_B needs recompute
  int shiftCostsToDualFeasible();   // non-boxed dual infeasibilities removed by cost shifts
  void perturbCosts();
  void restoreCosts();
  bool timeUp() const;
  double nextRandom();              // deterministic, in [0, 1)
  Status run();
  // Optimal exit: after a pivot burst, refactorise the (same) basis now, so that a later cheap
  // sample does not pay for reaching the update limit. x and d stay as they are.
  Status finishOptimal();
  Status finalStatus(PhaseResult result);  // non-optimal phase outcome → Status + message
  void fillResult(Result& r) const;
  double userValue(int j) const;    // unscaled, clipped column value
  double objectiveValue() const;

  // ---- DualSimplex.cpp ----
  // primalFresh: x_B was just computed from the current factors (no update since), so the
  // "possibly optimal" test need not recompute it.
  PhaseResult dualSimplex(bool primalFresh = false);
  PhaseResult dualPhase1();         // auxiliary-bounds dual phase 1 (see DualSimplex.cpp)
  std::vector<double> savedLower, savedUpper;  // size N, original bounds during dualPhase1
  // The basis change of one dual iteration, after the ratio test chose q for leaving row r: τ for
  // DSE, dual step (cost-shifting a Harris-wrong-signed d_q), primal step, weights, statuses,
  // factor update. Needs rowEp (ρ_r), row/rowList (α_r) and colAq (B⁻¹a_q).
  // Returns the dual step θ_d.
  double applyDualPivot(int r, int q, bool toLower, double target, double sign, double alphaRow,
                        double alphaCol, double rhoNorm2);
  // After an optimum reached from the slack basis: each basic fixed variable (typically the
  // logical of an equality row whose activity sits exactly on its value) is pivoted out by a
  // degenerate dual iteration (primal values unchanged up to rounding, duals stay feasible), so
  // that the next warm solve does not spend one dual pivot on each when the row's data moves.
  // Returns the number pivoted out; x_B must be recomputed by the caller afterwards.
  int driveOutFixedBasics();
  int chooseRow();
  void recomputeInfeasibilities();
  void updateInfeasibility(int k) {
    const int v = basicVar[k];
    const double xv = x[v];
    double inf = 0.0;
    if (xv < lower[v] - tolP[v]) inf = lower[v] - xv;
    else if (xv > upper[v] + tolP[v]) inf = xv - upper[v];
    infeasSq[k] = inf * inf;
    if (inf > 0.0 && !inInfeasList[k]) {
      inInfeasList[k] = 1;
      infeasList.push_back(k);
    }
  }
  bool chooseColumn(int r, double sign, double slope, int* entering, int* numFlips);
  // Dual ratio test eligibility of non-basic j with sa = sign·α_j (d_j(t) = d_j + t·sa): true
  // when increasing t drives d_j towards the wrong sign, with *dfeas its current slack (≥ 0
  // when dual feasible). Fixed variables never enter.
  bool enteringSlack(int j, double sa, double* dfeas) const {
    switch (status[j]) {
      case VarStatus::kAtLower:
        *dfeas = d[j];
        return sa < 0.0;
      case VarStatus::kAtUpper:
        *dfeas = -d[j];
        return sa > 0.0;
      case VarStatus::kAtZero:
        *dfeas = sa < 0.0 ? d[j] : -d[j];
        return true;
      default:
        return false;
    }
  }
  void updateDse(int r, double alphaR, double rhoNorm2);
  // Largest change of x_p (in the direction sign) that the non-basic bounds allow along the
  // pivotal row in `row` (+inf when a free or one-sided variable can move it without limit).
  double rowChangeBound(double sign) const;

  // ---- SplitTwins.cpp ----
  // twin[j] = k when structural columns j and k are exact negatives of each other in the scaled
  // matrix (a'_k = −a'_j, same pattern), e.g. the e⁺/e⁻ split of an error |e|; −1 otherwise.
  // Found at load; a pair is dropped for good when setCoefficient breaks the negation.
  std::vector<int> twin;
  bool hasTwins = false;
  std::vector<int> twinPositions;  // size m: positions exchanged by the last exchangeSplitTwins
  std::vector<char> twinRowMark;   // size m: rows of columns an exchange would make dual infeasible
  detail::SparseVector twinDualChange;  // size m: Δy = B⁻ᵀg of an exchange
  void findSplitTwins();
  void breakTwinIfChanged(int j, int p);  // after entry p of column j changed
  // Before a dual simplex from a dual feasible basis: every basic split variable v that is below
  // its lower bound 0 while its twin t sits non-basic at 0 is exchanged for t in one step
  // (B ← B·D, x_t = −x_v), provided the duals stay feasible. Returns the number exchanged (0
  // when the exchange would lose dual feasibility; then nothing changed).
  int exchangeSplitTwins();

  // ---- PrimalSimplex.cpp ----
  PhaseResult primalSimplex();      // primalLoop, then undoes any bound perturbation
  PhaseResult primalLoop();
  // Anti-degeneracy bound perturbation of the primal (CLP/HiGHS style): after a run of
  // degenerate steps the bounds of basic variables (and of later entering ones) are moved outward
  // by ~kBoundPerturbation; restoreBounds() puts them back, after which the dual simplex removes
  // the small primal infeasibilities this leaves.
  void perturbBound(int j);
  void restoreBounds();
  bool boundsPerturbed = false;
  std::vector<char> boundPerturbedVar;  // size N
};

}  // namespace lp
