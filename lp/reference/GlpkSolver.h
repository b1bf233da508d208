// lp::GlpkSolver — GLPK's simplex (glp_simplex, GLPK 5.0) behind lp::Solver, as a reference for
// tests and benchmarks. Not for the controller.
//
// Warm start, the best way GLPK's API allows: one glp_prob lives for the solver's lifetime; the
// basis and its factorisation stay in it between solves. In-place bound and cost changes
// (glp_set_row_bnds/glp_set_col_bnds/glp_set_obj_coef) keep the factorisation valid; a matrix
// change (glp_set_mat_col) invalidates it, and GLPK refactorises on the next solve. The presolver
// is off (it would discard the basis). Method choice per solve:
//   - previous solve optimal and only bounds changed since: the basis is still dual feasible ->
//     dual simplex (GLP_DUALP: dual, primal if the dual fails), with no extra work;
//   - otherwise (cold start, cost or matrix change, basis from setBasis): glp_warm_up computes
//     the basic solution and its statuses; dual simplex if it is dual feasible, primal otherwise.
// An invalid or singular basis (glp_warm_up or glp_simplex report GLP_EBADB/ESING/ECOND) is
// replaced by GLPK's advanced (crash) basis and the solve is retried once; Result::message says so.
//
// Tolerances: SolverOptions' primal/dual tolerances go to tol_bnd/tol_dj (GLPK applies them relative
// to the bound/cost magnitude on its scaled problem). The model is scaled once at load
// (glp_scale_prob with GLP_SF_AUTO). Output is silenced (msg_lev = GLP_MSG_OFF) unless verbose.
//
// Known wrong answers, measured on chain-long H = 20 (issue 20; bench_horizon, answers checked by
// app::checkAnswers, app/studies/TraceReplay.h; 1,000 samples, 1 replay, loaded machine, unless
// said): with scaling (GLP_SF_AUTO, tol 1e-9) GLPK's "optimal" answers violate the model at every
// sample (6,283 of 6,283; up to 266 relative). Measured and removed: checking every optimum on the
// unscaled model (O(n + nnz) of glp_get_col_prim and A x inside the solve) and re-solving it
// unscaled when it violates tol_bnd, the problem kept unscaled until the next load. It cost every
// GLPK solve the check (the one-step chain n = 1000 compact median 53.95 → 65.11 µs; arm-offset's
// and arm-wall's horizon medians +9 %, where GLPK is the faster reference, so the ratios
// would have improved by GLPK's slowdown) and the answers were still not right: 0 primal failures (worst 1.2e-8), but J still
// below the in-house optimum beyond 1e-6 relative on 5,255 of 6,282 (worst −0.106: violations at
// tol_bnd of columns whose costs are 1e9, the terminal weights), 1 sample not optimal, warm
// median / p99 / max 25.2 / 64.5 / 4,782 µs → 23.6 / 219 / 275,683 µs (6,283 samples, 3 replays),
// 0.41 → 4.36 pivots a sample; cold samples clean up every time (runtime-study, 300 samples:
// p99 13.5 s, 40 not optimal). Other settings, tried through temporary hooks and not kept (counts
// of failing samples of 1,000): unscaled from the load, tol 1e-9: 1,000 (objective only, −0.071),
// p99 4 ms; unscaled, tol 1e-7 (GLPK's default): 1,000 (+2.4); unscaled 1e-10: 67; 1e-11: 321;
// 1e-12: 59 and 1 not optimal, max 148 ms; scaled, tol 1e-7: 1,000 (primal, up to 2.7e4);
// GLP_SF_GM only: 998 (primal 470); GLP_SF_EQ only: 1,000 (objective −0.071); primal simplex
// every solve: over 100 s for 1,000 samples. No setting gives right answers on every sample; the
// other five default cases of bench_horizon have no failing answer with any adapter.
//
// Basis mapping: GLP_BS <-> kBasic, GLP_NL <-> kAtLower, GLP_NU <-> kAtUpper, GLP_NF <-> kAtZero,
// GLP_NS <-> kFixed. For rows, kAtLower means the row activity (A x)_i sits at rowLower_i (GLPK's
// auxiliary variable r = A x). A status that does not fit the bounds (e.g. kAtUpper on a variable
// without an upper bound) is replaced by the one that does.
//
// Sign conventions of lp::Result hold as they are in GLPK: rowDual = glp_get_row_dual (y),
// reducedCost = glp_get_col_dual (d = c − Aᵀy), minimisation.
// If lpctl was built without reference solvers (LPCTL_WITH_REFERENCE_SOLVERS off), the constructor
// throws std::invalid_argument.
#pragma once

#include <memory>

#include "lp/solver/Solver.h"

namespace lp {

class GlpkSolver final : public Solver {
 public:
  GlpkSolver();
  ~GlpkSolver() override;
  GlpkSolver(const GlpkSolver&) = delete;
  GlpkSolver& operator=(const GlpkSolver&) = delete;

  std::string name() const override { return "glpk"; }
  void load(const Model& model) override;
  void setOptions(const SolverOptions& options) override;
  void setRowBounds(int row, double lower, double upper) override;
  void setColBounds(int col, double lower, double upper) override;
  void setRowBoundsRange(int first, int count, const double* lower, const double* upper) override;
  void setColBoundsRange(int first, int count, const double* lower, const double* upper) override;
  void setCost(int col, double cost) override;
  void setCoefficient(int row, int col, double value) override;
  void setBasis(const Basis& basis) override;
  Result solve() override;
  Status solveInPlace(double* objective, int* iterations) override;
  double primalValue(int col) const override;

  // The loaded model solved in exact rational arithmetic by GLPK's glp_exact: the arbiter of the
  // differential test (tests/lp/TestSolverDifferential.cpp). glp_exact takes integers exactly
  // but replaces other doubles by simple fractions within 1e-9 relative, so it runs on an
  // equivalent copy scaled by powers of two (rows, columns, objective) until every number is an
  // integer; bounds from ±1e20 on are infinite. The answer is then exact for the model's doubles.
  // Fills status, objective (exact, rounded to double), iterations and message; no vectors, no
  // basis. Iteration and time limits from the options. Does not touch the held basis.
  Result solveExact();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lp
