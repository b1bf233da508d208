// Internal: lp::detail::PrimalSimplex — the primal simplex on the bounded form with a composite
// phase 1 (minimise the sum of primal infeasibilities of the basic variables while non-basics stay
// at bounds), Devex pricing, a Harris two-pass ratio test, bound flips of the entering variable
// and a bound perturbation against degeneracy (HiGHS's HEkkPrimal). Works on the shared
// SimplexCore; owns the Devex reference weights, the phase-1 costs, duals and reduced costs, and
// the perturbation's saved bounds. Not part of the public API.
//
// Phase 1 costs: −1 for a basic variable below its lower bound, +1 above its upper bound, 0
// otherwise; its reduced costs are recomputed every iteration (one btran and one pricing pass),
// the phase 2 reduced costs are updated with the pivotal row. An infeasible basic variable moving
// towards feasibility blocks at the bound it reaches first, so the phase 1 objective never rises.
//
// Bound perturbation (CLP/HiGHS style): after a run of 2·kStallIterations degenerate steps the
// bounds of the basic variables (and of later entering ones) are moved outward by
// ~kBoundPerturbation; run() puts them back before it returns, after which the dual simplex
// removes the small primal infeasibilities this leaves.
#pragma once

#include <vector>

#include "lp/simplex/SimplexCore.h"

namespace lp::detail {

class PrimalSimplex {
 public:
  explicit PrimalSimplex(SimplexCore& core) : s_(core) {}
  void setup(int m, int N);

  // Phases 1 and 2 until optimal, infeasible (phase 1 optimal with infeasibilities left),
  // unbounded or a limit; undoes any bound perturbation before it returns.
  PhaseResult run();

 private:
  PhaseResult iterate();
  void perturbBound(int j);
  void restoreBounds();

  SimplexCore& s_;
  std::vector<double> devexWeight_;  // size N: Devex reference weights (reset at each run)
  std::vector<double> costPhase1_;   // size m: phase 1 costs of the basics
  std::vector<double> yPhase1_;      // size m: phase 1 row duals B⁻ᵀc_B
  std::vector<double> dPhase1_;      // size N: phase 1 reduced costs
  bool boundsPerturbed_ = false;
  std::vector<char> perturbed_;      // size N
  std::vector<double> savedLower_, savedUpper_;  // size N: bounds before the perturbation
};

}  // namespace lp::detail
