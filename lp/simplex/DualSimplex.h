// Internal: lp::detail::DualSimplex — the dual simplex on the bounded form (HiGHS's HEkkDual):
// phase 2 from a dual feasible basis, the auxiliary-bounds phase 1, and the clean-up pivots that
// give a warm-started loop a clean first basis. Works on the shared SimplexCore; owns what only
// it needs: the ratio test (candidates, bound flips), τ = B⁻¹ρ_r for the DSE update, the x_B
// change of the bound flips, and the original bounds while phase 1 runs. Not part of the public
// API.
//
// Dual step convention: with ρ_r = B⁻ᵀe_r and α_j = ρ_rᵀ a_j, a step θ_d = d_q/α_q changes
// d_j ← d_j − θ_d α_j for non-basic j and gives the leaving variable d_p = −θ_d. When x_p is below
// its lower bound it leaves at the lower bound and needs d_p ≥ 0; above its upper bound it needs
// d_p ≤ 0. With sign s = +1 (to lower) or −1 (to upper) and t = |θ_d|: d_j(t) = d_j + s t α_j.
//
// Pivots against the basis distance (issue 20, helper pivot4, 2026-12-24; bench/
// diag_horizon_basis DIAG_DISTANCE=1, which logs every pivot through Simplex::setPivotLog). The
// distance of a sample is |B_end \ B_start|, the basis positions whose variable differs between
// the held basis and the optimum it ends on: a lower bound on the pivots of any simplex path
// (no twin exchange and no primal pivot happen on these samples; bound flips: none).
//   mass-offset H = 50: 330 pivoting samples, 1,300 pivots for a distance of 1,021 (247 samples
//     at the distance); the 63 samples with most pivots (the p99 set) 929 pivots for 681; the
//     43 bursts (>= 8 pivots) 835 for 628; the p99 sample (rank 63) 4 pivots for 2.
//   mass-offset H = 200: 2,003 for 1,661 (p99 set 967 for 703); arm-wall H = 50: 1,690 for
//     1,380 (p99 set 594 for 404); chain-long H = 20: 330 for 326 (twin exchanges count in the
//     distance there, so some samples lie below it).
// Where the excess is: (1) a stage-crossing sample (3-5 pivots, distance 2; sample 561):
// (-e-(5,x1) +e-(41,x0)), (-e+(5,x0) +u(4)), (-e+(22,x0) +e+(5,x0)), (-e+(40,x1) +e+(22,x0)):
// the last two pivots repair basics that the steps before drove infeasible, and e+(5,x0) and
// e+(22,x0) leave and re-enter: 2 of the 4 pivots. (2) In
// the transient bursts (samples 405-602) a carrier pair e+(40, x1) / e-(41, x0) enters and leaves
// once per switched stage: at sample 405, 32 pivots for a distance of 10, of which 20 are the
// carrier's (3 pivots a stage: (-e+(j,x0) +e+(j,x1)), (-e+(j+2,x0) +carrier), (-carrier
// +e+(j+1,x0))). A dual pricing that saw the carrier's re-entry coming (or a primal step at the
// end of the burst) would take those bursts to ~1 pivot a stage: 1,300 -> ~1,020 pivots, the p99
// set 929 -> ~680. That changes the path, hence the CSVs; not tried.
#pragma once

#include <vector>

#include "lp/factor/SparseVector.h"
#include "lp/simplex/DualRatioTest.h"
#include "lp/simplex/SimplexCore.h"

namespace lp::detail {

class DualSimplex {
 public:
  explicit DualSimplex(SimplexCore& core) : s_(core) {}
  void setup(int m, int N);

  // Phase 2 from a dual feasible basis until primal feasible (kOptimal), infeasible with a
  // certificate, or a limit. primalFresh: x_B was just computed from the current factors (no
  // update since), so the first "possibly optimal" test need not recompute it. knownInfeasible
  // (≥ 0): the number of primal infeasible basics that computePrimal counted on the x_B held
  // now (the same test as DualPricing's), so the infeasibility list is complete once it holds
  // that many (DualPricing::recomputeInfeasibilities).
  PhaseResult run(bool primalFresh = false, int knownInfeasible = -1);
  // Phase 1 (as in HiGHS): phase 2 on auxiliary bounds
  //   free → [−1000, 1000],  lower only → [0, 1],  upper only → [−1, 0],  boxed/fixed → [0, 0]
  // (x = 0 is feasible for it, so it always has an optimum). Its optimal basis has d_j of the
  // right sign for every variable with a one-sided or no bound whenever the original LP is dual
  // feasible; boxed variables need no sign since they can sit at either bound. Afterwards the
  // original bounds are restored and each non-basic variable is put at the bound its d_j asks for.
  PhaseResult runPhase1();
  // After an optimum reached from the slack basis: each basic fixed variable (typically the
  // logical of an equality row whose activity sits exactly on its value) is pivoted out by a
  // degenerate dual iteration (primal values unchanged up to rounding, duals stay feasible), so
  // that the next warm solve does not spend one dual pivot on each when the row's data moves.
  // Returns the number pivoted out; x_B must be recomputed by the caller afterwards.
  int driveOutFixedBasics();

 private:
  // The basis change of one dual iteration, after the ratio test chose q for leaving row r: τ for
  // DSE, dual step (cost-shifting a Harris-wrong-signed d_q), primal step, weights, statuses,
  // factor update. Needs rowEp (ρ_r), the pivotal row and colAq (B⁻¹a_q). Returns θ_d.
  double applyPivot(int r, int q, bool toLower, double target, double sign, double alphaRow,
                    double alphaCol, double rhoNorm2);
  // The ratio test's bound flips: statuses and values of the flipped non-basics, and
  // x_B += B⁻¹(−N Δx_N) through colBfrt_.
  void applyBoundFlips();

  SimplexCore& s_;
  DualRatioTest ratioTest_;
  SparseVector colDse_;   // size m: τ = B⁻¹ρ_r (old basis), for the DSE update
  SparseVector colBfrt_;  // size m: change of x_B by the ratio test's bound flips
  std::vector<double> phase1SavedLower_, phase1SavedUpper_;  // size N: bounds during phase 1
};

}  // namespace lp::detail
