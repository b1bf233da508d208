// Internal: the named tolerances and limits of lp::Simplex, all in the scaled space (see
// lp/simplex/ScaledLp.h). The user-facing tolerances are SolverOptions' (lp/solver/Solver.h);
// lp/simplex/Simplex.h says how they become the per-variable tolP and tolD below. The LU's own
// constants (Markowitz threshold, update limit, ...) are in lp/factor/BasisFactor.h.
#pragma once

#include <cstdint>

namespace lp::detail {

// ---- tolerances ----
// Smallest |α| a ratio test accepts as a pivot (dual: |α_j| of the pivotal row; primal: |α_i| of
// the entering column).
inline constexpr double kPivotTolerance = 1e-7;
// Row-wise and column-wise pivot values α_r,q must agree to this relative tolerance, else the
// factors are rebuilt (RebuildReason::kPivotMismatch).
inline constexpr double kAlphaMismatchTolerance = 1e-7;
// Internal feasibility tests use this fraction of the user's tolerance, so that rounding in the
// unscaling and in an independent check (lp::checkKkt) still lands inside the user's figure.
inline constexpr double kToleranceSafety = 0.5;
// Floor of the per-variable tolerance factor clamp(scale ratio, kMinToleranceFactor, 1): a
// variable scaled by 2^k keeps at least this fraction of the tolerance in scaled units. Below
// the floor the user's tolerance is no longer kept in model units (it grows by 1/(scale ·
// floor)); at 1e-3 a row with a 1e9 entry, scaled by ~2^-30, ended 8.6e-7 off its bound
// against a 1e-9 tolerance (issue 14 differential test; SimplexFindings.RowWithA1e9Entry...).
// 1e-6 covers scale ratios down to 1e-6 with Netlib iterations and scenario CSVs unchanged.
inline constexpr double kMinToleranceFactor = 1e-6;
// Harris ratio tests relax bounds by this fraction of the feasibility tolerance, so values they
// leave slightly infeasible stay well inside the tolerance the optimality tests (and users) apply.
inline constexpr double kHarrisFraction = 0.5;
// |α| below this is treated as zero where a pivotal row's reach is summed
// (DualRatioTest::rowChangeBound).
inline constexpr double kZeroEntry = 1e-14;
// |A'x' − s'| allowed per row, as a multiple of the row's tolP, before an optimum is declared.
inline constexpr double kResidualFactor = 0.25;
// Dual steepest-edge weights never drop below this.
inline constexpr double kDseWeightFloor = 1e-6;
// |α| a clean-up pivot (DualSimplex::driveOutFixedBasics) needs: well-conditioned pivots only.
inline constexpr double kDriveOutPivotTolerance = 1e-3;

// ---- anti-degeneracy ----
inline constexpr double kCostPerturbation = 5e-7;   // relative size of the cost perturbation
inline constexpr double kBoundPerturbation = 1e-7;  // relative size of the primal bound perturbation
inline constexpr double kDegenerateStep = 1e-11;    // |step| below this counts as degenerate
// Degenerate steps in a row before acting: the dual perturbs the costs after this many, the
// primal prices at random after this many and perturbs bounds after twice this many.
inline constexpr int kStallIterations = 50;

// ---- limits ----
inline constexpr int kMaxAccuracyRefactors = 3;  // accuracy refactorisations per solve
inline constexpr int kMaxPivotTroubles = 20;     // pivot disagreements per phase before failing
inline constexpr int kMaxPhaseRounds = 12;       // driver rounds (dual ↔ primal) before giving up
inline constexpr int kMaxUncertifiedRuns = 3;    // uncertified dual infeasibilities the primal decides
// A solve with at least this many pivots refactorises at its end when the eta file is over half
// full (SimplexDriver.cpp: finishOptimal), so that a later cheap sample does not pay for it.
inline constexpr int kBurstPivots = 20;
inline constexpr int kTwinRetries = 3;  // split-twin exchange attempts per solve (SplitTwins.cpp)
// Pivotal rows ρ_r denser than this fraction of m are priced column-wise (PivotRow::price).
inline constexpr double kDenseRowFraction = 0.1;
// Basis repairs (dependent columns replaced by logicals) tried before a basis counts as singular.
inline constexpr int kMaxRepairAttempts = 4;

// Deterministic random numbers for perturbations and random pricing (xorshift64*: the same
// sequence on every platform). One generator per solver, never reseeded: a solve's draws depend
// on the draws of the solves before it.
class Random {
 public:
  double next() {  // in [0, 1)
    state_ ^= state_ >> 12;
    state_ ^= state_ << 25;
    state_ ^= state_ >> 27;
    return static_cast<double>((state_ * 2685821657736338717ULL) >> 11) *
           (1.0 / 9007199254740992.0);
  }

 private:
  std::uint64_t state_ = 0x9E3779B97F4A7C15ULL;
};

}  // namespace lp::detail
