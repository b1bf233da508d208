// lp::Simplex — the project's own LP solver: revised primal and dual simplex on the bounded form
// (non-basic variables sit at a bound, free non-basics at zero; no variable doubling), with one
// logical variable per row, a sparse LU of the basis with product-form updates, and warm start.
//
// Parts (one file pair each in lp/simplex/, HiGHS-like; listed with their state in
// lp/simplex/SimplexImpl.h): the scaled problem (ScaledLp, Scaling), the basis and its values
// (BasisState), the shared state and its operations (SimplexCore), dual pricing and row choice
// (DualPricing), the priced row (PivotRow), the dual ratio test (DualRatioTest), the dual and
// primal algorithms (DualSimplex, PrimalSimplex), the split-twin exchange (SplitTwins), the
// batched setters (SimplexBatchUpdate.cpp) and the driver (SimplexDriver.cpp). The LU and its
// sparse vectors are lp/factor/BasisFactor.h and lp/factor/SparseVector.h.
//
// Internal form: [A  −I] (x; s) = 0 with s the row activities, l ≤ x ≤ u and rl ≤ s ≤ ru.
//
// Sign conventions of the Result (as in lp/solver/Solver.h):
//   y = rowDual,  d = reducedCost = c − Aᵀy.  At an optimum d_j ≥ 0 for x_j at its lower bound,
//   d_j ≤ 0 at its upper bound, d_j = 0 when basic; y_i ≥ 0 when row i is active at its lower bound
//   rl_i, y_i ≤ 0 at ru_i. y_i = ∂ objective / ∂ (active row bound).
//
// Tolerances (SolverOptions): primalFeasibilityTolerance and dualFeasibilityTolerance (default 1e-9)
// are absolute in the model's own (unscaled) units as far as scaling allows: internally each
// variable gets the scaled tolerance kToleranceSafety (0.5) · tol · clamp(scale ratio,
// kMinToleranceFactor = 1e-3, 1), so a basic variable's bound violation and a wrong-signed reduced
// cost stay below the option's value in the user's units for well-scaled models; Harris ratio
// tests relax bounds by kHarrisFraction (0.5) of that. Returned column values are additionally
// clipped into their bounds (the clip is at most the feasibility tolerance), so a returned x always
// satisfies l ≤ x ≤ u exactly; rowActivity is A x recomputed from the returned x. Other named
// constants (pivot tolerance 1e-7, refactorisation after 100 updates, Markowitz threshold 0.1, …)
// are in lp/simplex/SimplexConstants.h and lp/factor/BasisFactor.h.
//
// Algorithm choice per solve (warm start from the held basis; the SimplexPhase names below):
//   - basis primal and dual feasible            → optimal with zero pivots (kZeroPivot, the
//                                                  per-sample case: one ftran with the kept LU,
//                                                  one fused feasibility scan; dual feasibility is
//                                                  known from the last solve unless a change
//                                                  broke it)
//   - dual feasible, primal infeasible           → dual simplex (kWarmDual when the held basis is
//                                                  known dual feasible, else kDual after flipping
//                                                  boxed non-basics to their dual-feasible bound)
//   - primal feasible, dual infeasible           → primal simplex (kPrimal)
//   - neither (e.g. a cold start)                → dual phase 1 on auxiliary bounds (kDualPhase1,
//     HiGHS style), then the dual simplex; a cold start also perturbs the costs slightly against
//     degeneracy (removed at the end, kRemoveShifts; the primal simplex cleans up what the removal
//     leaves). Residual dual infeasibilities (numerical) are removed by cost shifts that are
//     likewise undone.
// Anti-cycling: the dual perturbs costs after kStallIterations degenerate steps; the primal then
// picks a random eligible column (deterministic generator) and, if that does not help, perturbs
// the bounds of basic variables (undone at the end; the dual removes what that leaves).
// Infeasibility is reported only with a certificate (the dual's pivotal row cannot reach the
// violated bound over the non-basic box, or primal phase 1 ends with infeasibilities); a dual
// without a certificate hands the decision to the primal. Both stop at iterationLimit with
// Status::kIterationLimit. A held basis that is invalid (wrong number of basics) or singular is
// repaired by replacing dependent columns with row logicals.
//
// Memory: load() allocates all work arrays (and reserves the LU's working storage from the
// model's column and row lengths). solveInPlace() then performs no heap allocation on the
// zero-pivot path, and pivoting or refactorising solves reuse the capacity of earlier ones (tested:
// zero allocations over hundreds of pivoting warm solves after a warm-up); solve() allocates only
// the Result's vectors.
//
// Cost of the per-sample zero-pivot solve: O(m + nnz of the non-zero non-basic columns + nnz(LU))
// — one dense ftran, one fused scatter/feasibility pass over the m basics, and the objective over
// the basics — and no clock read (~26 ns each here): SolverOptions::timeLimitSeconds counts from
// the solve's first refactorisation or phase on (the x_B and d computed before are not counted),
// and only solve() measures Result::solveSeconds. Pivots use hypersparse ftran/btran (depth-first reach) when the right-hand side is
// sparse and O(#infeasible) row choice.
#pragma once

#include <array>
#include <memory>

#include "lp/solver/Solver.h"

namespace lp {

// Why a solve rebuilt its working state: refactorised the basis and recomputed x_B and d, or
// (kPossiblyOptimal) recomputed them from the factors it has. SimplexStats counts both by reason.
enum class RebuildReason : unsigned char {
  kInvalidFactor,       // start of a solve without a valid LU (new or loaded basis, a basic
                        // column's coefficient changed, the last refactorisation failed)
  kUpdateLimit,         // the eta file is long or dense (BasisFactor::needsRefactor)
  kAccuracy,            // x_B failed the row-residual check before an optimum was declared
  kPivotMismatch,       // the pivot computed row-wise and column-wise disagree
  kPossiblyInfeasible,  // the dual ratio test found no candidate on updated factors
  kPossiblyUnbounded,   // the primal ratio test found no blocking variable on updated factors
  kPossiblyOptimal,     // no candidate row or column on updated values: recomputed to confirm
  kPivotBurst,          // optimal after a pivot burst with the eta file over half full:
                        // refactorised now so that a later cheap solve does not pay for it
};
inline constexpr int kNumRebuildReasons = 8;
const char* toString(RebuildReason reason);  // "invalid_factor", "update_limit", ...

// The phases of one solve, in the order the driver may take them (lp/simplex/SimplexDriver.cpp
// chooses; SimplexStats::phaseRuns counts them). Before the loop: kZeroPivot or kWarmDual; then
// each round of the loop checks primal and dual feasibility and runs one of the others.
enum class SimplexPhase : unsigned char {
  kZeroPivot,     // the held basis is optimal as it stands: no pivot
  kWarmDual,      // the held basis is dual feasible: twin exchange + dual simplex straight from it
  kDualPhase1,    // dual infeasibilities no bound flip removes: dual phase 1 on auxiliary bounds
  kDual,          // bound flips and cost shifts to dual feasibility, then the dual simplex
  kPrimal,        // primal simplex (composite phase 1 + 2)
  kRemoveShifts,  // cost shifts and perturbation removed, duals recomputed (at an optimum for
                  // the shifted costs, or before a primal or a new round)
  kCleanBasis,    // optimal from a cold start with prepareWarmStart: basic fixed variables
                  // pivoted out for the warm solves that follow
};
inline constexpr int kNumSimplexPhases = 7;
const char* toString(SimplexPhase phase);  // "zero_pivot", "warm_dual", ...

// Statistics of the last solve (reset at the start of each solve).
struct SimplexStats {
  int dualIterations = 0;      // dual simplex basis changes (including bound-flip-only steps: 0)
  int primalIterations = 0;    // primal simplex iterations (basis changes and bound flips)
  int boundFlips = 0;          // non-basic bound flips done by the dual ratio test
  int fixedBasicsDrivenOut = 0;  // basic fixed variables pivoted out after a cold optimum
                                 // (SolverOptions::prepareWarmStart); counted in dualIterations
  int twinExchanges = 0;       // basic split variables exchanged for their negated twin without
                               // a pivot (see lp/simplex/SplitTwins.cpp); not counted as iterations
  // Exchange attempts tested in one pass on a folded signed-permutation factor
  // (SplitTwins::exchangeFoldedRows), and those of them refused (their changes undone).
  int twinFoldedAttempts = 0;
  int twinFoldedRefusals = 0;
  int refactorizations = 0;    // LU factorisations done in this solve (basis repairs included)
  int accuracyRefactorizations = 0;  // rebuilds for RebuildReason::kAccuracy
  int updateLimitRefactorizations = 0;  // rebuilds for RebuildReason::kUpdateLimit
  int basisRepairs = 0;        // dependent basic columns replaced by logicals
  int costShifts = 0;          // costs shifted to make the start dual feasible
  bool costPerturbed = false;  // small random cost perturbation used against degeneracy
  bool zeroPivotPath = false;  // solved by the held basis directly (no pivot, no refactorisation)
  bool dualPhase1 = false;     // the auxiliary-bounds dual phase 1 ran
  // The warm solve's twin exchange removed every primal infeasibility, so no dual simplex ran
  // (SimplexDriver.cpp; it would have ended at once with the same basis and values).
  bool twinExchangeOptimal = false;
  // Pivoting warm solves (SimplexCore.h, SplitTwins.h; issue 20): fresh x_B solves that swept
  // only the records appended since the primal mark, and twin exchanges whose dual-feasibility
  // test stopped at the violation that decided their failure.
  int primalMarkSolves = 0;
  int twinTestsCut = 0;
  // One-candidate exchanges whose Δy and ρ_k came from one solve (SplitTwins::solveOneCandidate), and
  // the dual simplex's first rows that read that ρ_k instead of solving it again.
  int twinUnitRowSolves = 0;
  int unitRowsReused = 0;
  // By RebuildReason (index static_cast<int>(reason)): rebuilds, and the LU factorisations they
  // did (more than one when a basis repair refactorises; 0 for kPossiblyOptimal). The
  // factorisations sum to refactorizations.
  std::array<int, kNumRebuildReasons> rebuilds{};
  std::array<int, kNumRebuildReasons> refactorizationsBy{};
  // By SimplexPhase: how often the driver ran each phase.
  std::array<int, kNumSimplexPhases> phaseRuns{};
  int rebuildsFor(RebuildReason r) const { return rebuilds[static_cast<int>(r)]; }
  int refactorizationsFor(RebuildReason r) const { return refactorizationsBy[static_cast<int>(r)]; }
  int runsOf(SimplexPhase p) const { return phaseRuns[static_cast<int>(p)]; }
};

// The held LU of the basis and its update file (Simplex::factorSize; for benches and
// diagnostics): rows m, nonzeros of L and U off the diagonal, the product-form pivot etas since
// the last factorisation and their entries, and every record of the update file (pivot etas,
// sign and row records) with every record's entries.
struct FactorSize {
  int rows = 0, factorNonzeros = 0, pivotEtas = 0, pivotEtaEntries = 0, records = 0, entries = 0;
};

class Simplex final : public Solver {
 public:
  Simplex();
  ~Simplex() override;
  Simplex(const Simplex&) = delete;
  Simplex& operator=(const Simplex&) = delete;

  std::string name() const override { return "simplex"; }
  void load(const Model& model) override;
  void setOptions(const SolverOptions& options) override;
  void setRowBounds(int row, double lower, double upper) override;
  void setColBounds(int col, double lower, double upper) override;
  // Batched forms (contract in lp/solver/Solver.h; implemented in
  // lp/simplex/SimplexBatchUpdate.cpp): the single setters' work in one pass, no per-row virtual
  // call, no allocation.
  void setRowBoundsRange(int first, int count, const double* lower, const double* upper) override;
  void setColBoundsRange(int first, int count, const double* lower, const double* upper) override;
  void setCost(int col, double cost) override;
  void setCoefficient(int row, int col, double value) override;
  // Batched form (contract in lp/solver/Solver.h; Simplex.cpp): setCoefficient's work per entry
  // in one loop, the column search skipped when the position hint checks out.
  void setCoefficients(int count, const int* rows, const int* cols, const int* positions,
                       const double* values) override;
  // Coefficient lists (contract in lp/solver/Solver.h; Simplex.cpp): each entry's storage index
  // resolved once (and again by load()); a sent entry does setCoefficients' work without its
  // argument checks and hint check.
  int addCoefficientList(int count, const int* rows, const int* cols, const int* positions) override;
  void setCoefficientList(int id, int count, const int* entries, const double* values) override;
  void setBasis(const Basis& basis) override;
  Result solve() override;
  Status solveInPlace(double* objective, int* iterations) override;
  // Column value (model units, clipped into the column's bounds) after the last solve.
  double primalValue(int col) const override;

  const SimplexStats& stats() const;
  // The factor held now (after the last solve, i.e. what the next solve starts from). O(records).
  FactorSize factorSize() const;
  // For tests: false takes the split-twin exchange's reference paths (Δy priced by PivotRow,
  // the dual simplex run after every exchange, one sign record per exchange in the factor and
  // applied as a record in every solve, Δy by btranSparse on a signed-permutation factor),
  // which the default paths reproduce bit for bit. Default true.
  void setTwinExchangeShortcuts(bool on);
  // For tests: false takes the reference paths of x_B's solve (the dense ftran's row batches
  // entry by entry, computePrimal's final pass scalar), which the default paths reproduce bit
  // for bit (BasisFactor::setRowBlocks, SimplexCore::packedScatter). Default true.
  void setZeroPivotShortcuts(bool on);
  // For tests: false takes the reference paths of a pivoting warm solve's fixed work (the fresh
  // x_B at the dual optimum through the whole ftran and the nonzero list's O(n) rebuild, a
  // failing twin exchange's test to its end, the dual simplex's first infeasibility scan over
  // all of x_B), which the default paths reproduce bit for bit (SimplexCore::
  // computePrimalFromMark, SplitTwins::priceAndTestColumnwise, DualPricing::
  // recomputeInfeasibilities), the residual test's column-by-column zero test
  // (SimplexCore::primalResidualSmall) and a hypersparse btran's reach every time (no cached
  // postorder: BasisFactor::btranReach), which the default paths reproduce bit for bit.
  // Default true.
  void setPivotSampleShortcuts(bool on);
  // For tests: the hypersparse btrans whose Uᵀ reach came from BasisFactor's cache since the
  // model was loaded.
  long long btranReachCacheHits() const;
  // Diagnostics (bench/diag_horizon_basis): while set, every basis change of a pivot appends
  // its (leaving, entering) variables (0..n-1 columns, n..n+m-1 row logicals) to *log; null
  // stops it. Twin exchanges are not pivots and are not logged. Default null.
  void setPivotLog(std::vector<int>* log);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lp
