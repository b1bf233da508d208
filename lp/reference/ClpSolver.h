// lp::ClpSolver — COIN-OR CLP's simplex (ClpSimplex, CLP 1.17) behind lp::Solver, as a reference
// for tests and benchmarks. Not for the controller.
//
// Warm start, the best way CLP's API allows: one ClpSimplex lives for the solver's lifetime and
// every solve passes startFinishOptions to keep CLP's work arrays and basis factorisation:
//   1 = keep work areas and factorisation at the end, 2 = reuse the old factorisation,
//   4 = skip re-initialising work areas that CLP's whatsChanged flags say are unchanged.
// In-place bound and cost changes go through ClpSimplex's setters, which update the kept (scaled)
// work copies and clear the matching whatsChanged bits. Options 2|4 are dropped for the next solve
// after a matrix change, setBasis, a load, or a solve that did not end optimal (CLP then rebuilds
// and refactorises from the held basis). Method choice per solve:
//   - cold start, or previous solve optimal and only bounds changed: dual() (CLP's dual handles a
//     dual infeasible start with its composite "fake bounds" approach, so it is also the cold solver).
//     Exception: a cold start on a model with free columns uses primal(): CLP's dual mishandles
//     free columns left non-basic in the slack basis (seen on random LPs: wrong "optimal" or
//     "infeasible" answers; ClpSimplex::crash did not cure it);
//   - after a cost change or setBasis: primal() from the held basis (the basis usually stays
//     primal feasible when only costs change).
//   An "infeasible" or "unbounded" verdict of dual() is checked by primal() from the dual's final
//   basis, whose verdict is reported (CLP's dual called feasible random LPs with free columns
//   infeasible); this costs nothing on the per-sample optimal path. An optimum that CLP flags as
//   infeasible once unscaled (secondary status 2-4) is cleaned up by primal() without scaling.
// CLP repairs a singular or miscounted basis itself (it replaces columns by slacks when
// factorising), so setBasis input is not trusted blindly.
//
// Tolerances: SolverOptions' primal/dual tolerances go to setPrimalTolerance/setDualTolerance (CLP
// applies them on its scaled problem; default automatic scaling, switched off for a model with an
// empty column, to which CLP's scaling gives a factor near 1e20). Output is silenced
// (setLogLevel(0)) unless verbose.
//
// Basis mapping: basic <-> kBasic, atLowerBound <-> kAtLower, atUpperBound <-> kAtUpper,
// isFree <-> kAtZero, isFixed <-> kFixed (superBasic is reported as kAtZero for a free variable,
// kAtLower otherwise). For rows, kAtLower means the row activity (A x)_i sits at rowLower_i, as
// for GLPK; the adapter translates CLP's row status convention (see the .cpp).
//
// Signs: rowDual = dualRowSolution() (y), reducedCost = reducedCost() (d = c − Aᵀy), minimisation.
// If lpctl was built without reference solvers, the constructor throws std::invalid_argument.
// Issue 20, chain-long H = 20 (answers checked by app::checkAnswers; no setting changed): warm CLP
// answers are feasible (worst 3.7e-7 relative) but J is below the in-house optimum beyond 1e-6 on
// 634 of 6,283 samples (worst −1.34: violations at the tolerance of columns with costs of 1e9).
// Tried through temporary hooks (failing of 1,000 samples): scaling 0: 1,000 (−0.071); scaling 1:
// 1,000; tolerances 1e-11: 30 (−0.014); perturbation off (102): 82, as the default; primal
// every solve: over 100 s. The other default cases of bench_horizon: no failing answer.
#pragma once

#include <memory>

#include "lp/solver/Solver.h"

namespace lp {

class ClpSolver final : public Solver {
 public:
  ClpSolver();
  ~ClpSolver() override;
  ClpSolver(const ClpSolver&) = delete;
  ClpSolver& operator=(const ClpSolver&) = delete;

  std::string name() const override { return "clp"; }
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

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lp
