#include "lp/reference/ClpSolver.h"

#include <stdexcept>

#ifndef LPCTL_WITH_REFERENCE_SOLVERS

namespace lp {
struct ClpSolver::Impl {};
ClpSolver::ClpSolver() {
  throw std::invalid_argument("solver 'clp' was not compiled in (LPCTL_WITH_REFERENCE_SOLVERS=OFF)");
}
ClpSolver::~ClpSolver() = default;
void ClpSolver::load(const Model&) {}
void ClpSolver::setOptions(const SolverOptions&) {}
void ClpSolver::setRowBounds(int, double, double) {}
void ClpSolver::setColBounds(int, double, double) {}
void ClpSolver::setRowBoundsRange(int, int, const double*, const double*) {}
void ClpSolver::setColBoundsRange(int, int, const double*, const double*) {}
void ClpSolver::setCost(int, double) {}
void ClpSolver::setCoefficient(int, int, double) {}
void ClpSolver::setBasis(const Basis&) {}
Result ClpSolver::solve() { return {}; }
Status ClpSolver::solveInPlace(double*, int*) { return Status::kNotSolved; }
double ClpSolver::primalValue(int) const { return 0.0; }
}  // namespace lp

#else

#include <ClpSimplex.hpp>
#include <ClpSolve.hpp>
#include <CoinFinite.hpp>

#include <chrono>
#include <cmath>
#include <sstream>
#include <type_traits>

#include "lp/reference/AdapterChecks.h"

namespace lp {
namespace {

static_assert(std::is_same_v<CoinBigIndex, int>, "CLP built with a non-int CoinBigIndex");

// CLP's infinity is COIN_DBL_MAX, and CLP itself turns bounds beyond ±1e27 into it (ClpModel's
// loaders and setters), while its algorithms assert on values beyond 1e100 that get through some
// other way (seen: ClpNonLinearCost "fabs(lowerValue) < 1.0e100" with a row bound of 1e300).
// Bounds are read as every lpctl solver reads them (lp::solverBound: from ±1e20 on infinite), so
// CLP only ever sees COIN_DBL_MAX or a value below 1e20 in magnitude.
double toClp(double v) {
  const double b = solverBound(v);
  if (b == kInf) return COIN_DBL_MAX;
  if (b == -kInf) return -COIN_DBL_MAX;
  return b;
}

// CLP aborts the process (ClpSimplex::createRim assertion "fabs(obj[i]) < 1.0e25") on a large
// objective entry, after its own scaling; entries from kClpMaxCost on are refused before they
// reach it (std::invalid_argument naming the column), with margin for that scaling.
constexpr double kClpMaxCost = 1e20;

template <typename Where>
void checkClpCost(double cost, const Where& where) {
  if (std::fabs(cost) >= kClpMaxCost) {
    std::ostringstream os;
    os << detail::whereText(where) << ": objective coefficient " << cost
       << " is beyond what CLP accepts (|c| < " << kClpMaxCost
       << "; CLP aborts the process on larger entries)";
    throw std::invalid_argument(os.str());
  }
}

ClpSimplex::Status toClpStatus(VarStatus s, double lower, double upper) {
  if (s == VarStatus::kBasic) return ClpSimplex::basic;
  lower = solverBound(lower);
  upper = solverBound(upper);
  const bool hasLower = lower > -kInf, hasUpper = upper < kInf;
  if (hasLower && hasUpper && lower == upper) return ClpSimplex::isFixed;
  if (!hasLower && !hasUpper) return ClpSimplex::isFree;
  if (!hasLower) return ClpSimplex::atUpperBound;
  if (!hasUpper) return ClpSimplex::atLowerBound;
  return s == VarStatus::kAtUpper ? ClpSimplex::atUpperBound : ClpSimplex::atLowerBound;
}

VarStatus fromClpStatus(ClpSimplex::Status s, double lower, double upper) {
  switch (s) {
    case ClpSimplex::basic: return VarStatus::kBasic;
    case ClpSimplex::atLowerBound: return VarStatus::kAtLower;
    case ClpSimplex::atUpperBound: return VarStatus::kAtUpper;
    case ClpSimplex::isFree: return VarStatus::kAtZero;
    case ClpSimplex::isFixed: return VarStatus::kFixed;
    case ClpSimplex::superBasic:
      return (solverBound(lower) == -kInf && solverBound(upper) == kInf) ? VarStatus::kAtZero
                                                                          : VarStatus::kAtLower;
  }
  return VarStatus::kAtLower;
}

// startFinishOptions bits of ClpSimplex::dual/primal (ClpSimplex.hpp).
constexpr int kKeepWorkAreas = 1;       // do not delete work areas and factorisation at the end
constexpr int kReuseFactorisation = 2;  // use the old factorisation if the row count is the same
constexpr int kSkipInitialisation = 4;  // re-initialise only what whatsChanged says changed

}  // namespace

struct ClpSolver::Impl {
  std::unique_ptr<ClpSimplex> clp;
  Model model;  // copy of the loaded model, kept in step with in-place changes
  bool loaded = false;
  SolverOptions options;
  bool lastOptimal = false;
  bool costChanged = false;
  bool basisSet = false;
  bool matrixChanged = false;  // reload into a fresh ClpSimplex (keeping the basis) at next solve
  bool reuseFactorisation = false;
  bool coldStart = true;  // slack basis from load() or setBasis({})
  bool hasFreeColumn = false;

  void configure() {
    if (!clp) return;
    clp->setLogLevel(options.verbose ? 1 : 0);
    clp->setPrimalTolerance(options.primalFeasibilityTolerance);
    clp->setDualTolerance(options.dualFeasibilityTolerance);
    clp->setMaximumIterations(options.iterationLimit);
    clp->setMaximumSeconds(options.timeLimitSeconds >= 1e20 ? -1.0 : options.timeLimitSeconds);
  }

  void build() {
    clp = std::make_unique<ClpSimplex>();
    const int m = model.numRows(), n = model.numCols();
    std::vector<double> colLower(n), colUpper(n), rowLower(m), rowUpper(m);
    for (int j = 0; j < n; ++j) {
      colLower[j] = toClp(model.colLower[j]);
      colUpper[j] = toClp(model.colUpper[j]);
    }
    for (int i = 0; i < m; ++i) {
      rowLower[i] = toClp(model.rowLower[i]);
      rowUpper[i] = toClp(model.rowUpper[i]);
    }
    clp->loadProblem(n, m, model.A.colStart.data(), model.A.rowIndex.data(), model.A.value.data(),
                     colLower.data(), colUpper.data(), model.cost.data(), rowLower.data(),
                     rowUpper.data());
    clp->createStatus();  // slack basis; status arrays must exist before set/getRowStatus
    // CLP's automatic scaling gives an empty column a scale near 1e20 (its scaled cost range reads
    // 1e20); seen: unbounded random LPs reported infeasible after 0 iterations. No scaling then.
    bool emptyColumn = false;
    for (int j = 0; j < n && !emptyColumn; ++j)
      emptyColumn = model.A.colStart[j] == model.A.colStart[j + 1];
    if (emptyColumn) clp->scaling(0);
    hasFreeColumn = false;
    for (int j = 0; j < n; ++j)
      if (solverBound(model.colLower[j]) == -kInf && solverBound(model.colUpper[j]) == kInf)
        hasFreeColumn = true;
    configure();
    reuseFactorisation = false;
  }

  void applyBasis(const Basis& b) {
    for (int i = 0; i < model.numRows(); ++i)
      clp->setRowStatus(i, toClpStatus(b.rowStatus[i], model.rowLower[i], model.rowUpper[i]));
    for (int j = 0; j < model.numCols(); ++j)
      clp->setColumnStatus(j, toClpStatus(b.colStatus[j], model.colLower[j], model.colUpper[j]));
  }

  Basis basis() const {
    Basis b;
    b.colStatus.resize(model.numCols());
    b.rowStatus.resize(model.numRows());
    for (int j = 0; j < model.numCols(); ++j)
      b.colStatus[j] = fromClpStatus(clp->getColumnStatus(j), model.colLower[j], model.colUpper[j]);
    for (int i = 0; i < model.numRows(); ++i)
      b.rowStatus[i] = fromClpStatus(clp->getRowStatus(i), model.rowLower[i], model.rowUpper[i]);
    return b;
  }

  struct Outcome {
    Status status;
    int iterations;
    std::string message;
  };

  Outcome run() {
    std::string note;
    if (matrixChanged) {
      // CLP keeps scaled and row-wise copies of the matrix in its work areas; a fresh ClpSimplex
      // with the held basis is the reliable way to change values (O(nnz), rare in our use).
      const Basis held = basis();
      build();
      applyBasis(held);
      matrixChanged = false;
      note = "matrix changed: reloaded with the held basis; ";
    }
    int options = kKeepWorkAreas;
    if (reuseFactorisation && !basisSet) options |= kReuseFactorisation | kSkipInitialisation;
    // Primal after a cost change or a given basis (primal feasibility is what survives those);
    // dual otherwise (cold start, or only bounds changed since an optimal solve).
    // CLP's dual mishandles free columns left non-basic in the slack basis (seen on random LPs:
    // "optimal" 1e-7 off the optimum, or a feasible LP called infeasible; ClpSimplexDual.cpp says
    // free variables "should normally be in basis"). ClpSimplex::crash(1000, 1) did not cure it
    // (it left x inconsistent with A x by 3e-7), so a cold start with free columns uses primal.
    const bool usePrimal = costChanged || basisSet || (coldStart && hasFreeColumn);
    int iterations = 0;
    bool initialSolveUsed = false;
    if (usePrimal) {
      clp->primal(0, options);
      iterations = clp->numberIterations();
    } else {
      clp->dual(0, options);
      iterations = clp->numberIterations();
      if (clp->status() == 1 || clp->status() == 2) {
        // CLP's dual has called feasible LPs with free columns infeasible (random LPs, with and
        // without crash); its primal, continued from the dual's final basis, decides.
        note += std::string("dual simplex said ") + (clp->status() == 1 ? "infeasible" : "unbounded") +
                "; checked by ";
        clp->primal(0, kKeepWorkAreas);
        iterations += clp->numberIterations();
      }
    }
    if (coldStart && usePrimal && (clp->status() == 1 || clp->status() == 2)) {
      // Issue 14: primal() from the slack basis called 37 of 3,856 one-entry mutations of stair
      // (an entry set to -1e9; tests/data/regression/stair-entry36-1e9.mps) infeasible, where the
      // standalone clp solves them: it runs ClpSimplex::initialSolve (crash, its own choice of
      // dual or primal). So a primal cold start that ends infeasible or unbounded is re-run by
      // initialSolve on a copy from the slack basis, without presolve (answer and basis stay the
      // loaded model's); an optimal answer there replaces the verdict, anything else leaves it
      // (initialSolve called a random unbounded LP infeasible). initialSolve as THE cold start was
      // measured worse: optimal answers with x off A x by up to 7e-6 on random LPs. Not after
      // the dual cold start: its verdict is checked by primal above, and initialSolve there cost
      // 40x the solve time on the infeasible tracking LPs of `lpctl mass --xmax 0.05,50`.
      auto second = std::make_unique<ClpSimplex>(*clp);
      second->allSlackBasis(true);
      ClpSolve how;
      how.setPresolveType(ClpSolve::presolveOff);
      second->initialSolve(how);
      iterations += second->numberIterations();
      note += std::string(clp->status() == 1 ? "infeasible" : "unbounded") +
              " from the cold start; initialSolve from the slack basis: CLP status " +
              std::to_string(second->status()) + "; ";
      if (second->status() == 0) {
        clp = std::move(second);
        configure();
        initialSolveUsed = true;
      }
    }
    const int secondary = clp->secondaryStatus();
    if (clp->status() == 0 && secondary >= 2 && secondary <= 4) {
      // "Scaled problem optimal, unscaled problem has primal/dual infeasibilities": the tolerances
      // held on the scaled problem only (seen: 2.4e-9 bound violations on badly scaled LPs).
      // Clean up without scaling from the current basis, then restore the scaling mode.
      note += "unscaled infeasibilities after the scaled solve (CLP secondary status " +
              std::to_string(secondary) + "): unscaled primal clean-up; ";
      const int scalingMode = clp->scalingFlag();
      clp->scaling(0);
      clp->primal(0, kKeepWorkAreas);
      iterations += clp->numberIterations();
      clp->scaling(scalingMode);
    }
    coldStart = false;
    Outcome out{Status::kNumericalFailure, iterations, note};
    out.message += std::string(initialSolveUsed                ? "initialSolve"
                               : usePrimal || !note.empty() ? "primal simplex"
                                                            : "dual simplex") +
                   ": ";
    switch (clp->status()) {
      case 0: out.status = Status::kOptimal; break;
      case 1: out.status = Status::kInfeasible; break;
      case 2: out.status = Status::kUnbounded; break;
      case 3:
        out.status = clp->secondaryStatus() == 9 ? Status::kTimeLimit : Status::kIterationLimit;
        break;
      default: out.status = Status::kNumericalFailure; break;
    }
    out.message += toString(out.status);
    if (clp->secondaryStatus() != 0)
      out.message += " (CLP secondary status " + std::to_string(clp->secondaryStatus()) + ")";
    lastOptimal = out.status == Status::kOptimal;
    costChanged = false;
    basisSet = false;
    // After a non-optimal end the kept factorisation may not match the basis CLP reports, and
    // initialSolve keeps no work areas.
    reuseFactorisation = lastOptimal && !initialSolveUsed;
    return out;
  }
};

ClpSolver::ClpSolver() : impl_(std::make_unique<Impl>()) {}
ClpSolver::~ClpSolver() = default;

void ClpSolver::load(const Model& model) {
  model.validate();
  detail::checkNoDuplicateEntries(model, "ClpSolver");
  for (int j = 0; j < model.numCols(); ++j)
    checkClpCost(model.cost[j], [&] { return "ClpSolver::load(column " + model.colName(j) + ")"; });
  Impl& s = *impl_;
  s.model = model;
  s.loaded = true;
  s.build();
  s.lastOptimal = false;
  s.costChanged = false;
  s.basisSet = false;
  s.matrixChanged = false;
  s.coldStart = true;
}

void ClpSolver::setOptions(const SolverOptions& options) {
  detail::checkOptions(options, "ClpSolver");
  impl_->options = options;
  impl_->configure();
}

void ClpSolver::setRowBounds(int row, double lower, double upper) {
  Impl& s = *impl_;
  detail::requireLoaded(s.loaded, "ClpSolver", "setRowBounds");
  detail::checkRowIndex(s.model, row, "ClpSolver::setRowBounds");
  detail::checkBoundPair(lower, upper, [&] {
    return "ClpSolver::setRowBounds(row " + s.model.rowName(row) + ")";
  });
  s.model.rowLower[row] = lower;
  s.model.rowUpper[row] = upper;
  s.clp->setRowBounds(row, toClp(lower), toClp(upper));  // updates kept work copies too
}

void ClpSolver::setColBounds(int col, double lower, double upper) {
  Impl& s = *impl_;
  detail::requireLoaded(s.loaded, "ClpSolver", "setColBounds");
  detail::checkColIndex(s.model, col, "ClpSolver::setColBounds");
  detail::checkBoundPair(lower, upper, [&] {
    return "ClpSolver::setColBounds(column " + s.model.colName(col) + ")";
  });
  s.model.colLower[col] = lower;
  s.model.colUpper[col] = upper;
  s.clp->setColumnBounds(col, toClp(lower), toClp(upper));
}

// CLP's batched setters (setRowSetBounds, setColumnSetBounds) want an index list and interleaved
// bound pairs, i.e. copies per call; instead the loop of single setters runs here, called directly
// (no virtual dispatch per entry), each entry going to ClpSimplex::setRowBounds, which updates
// CLP's kept (scaled) work copies in place. The checks build their messages only on failure, so
// the loop does not allocate.
void ClpSolver::setRowBoundsRange(int first, int count, const double* lower, const double* upper) {
  detail::checkBoundsRangeArguments("ClpSolver::setRowBoundsRange", first, count, lower, upper);
  for (int k = 0; k < count; ++k) ClpSolver::setRowBounds(first + k, lower[k], upper[k]);
}

void ClpSolver::setColBoundsRange(int first, int count, const double* lower, const double* upper) {
  detail::checkBoundsRangeArguments("ClpSolver::setColBoundsRange", first, count, lower, upper);
  for (int k = 0; k < count; ++k) ClpSolver::setColBounds(first + k, lower[k], upper[k]);
}

void ClpSolver::setCost(int col, double cost) {
  Impl& s = *impl_;
  detail::requireLoaded(s.loaded, "ClpSolver", "setCost");
  detail::checkColIndex(s.model, col, "ClpSolver::setCost");
  const auto where = [&] { return "ClpSolver::setCost(column " + s.model.colName(col) + ")"; };
  detail::checkFiniteValue(cost, where);
  checkClpCost(cost, where);
  s.model.cost[col] = cost;
  s.clp->setObjectiveCoefficient(col, cost);
  s.costChanged = true;
}

void ClpSolver::setCoefficient(int row, int col, double value) {
  Impl& s = *impl_;
  detail::requireLoaded(s.loaded, "ClpSolver", "setCoefficient");
  detail::checkRowIndex(s.model, row, "ClpSolver::setCoefficient");
  detail::checkColIndex(s.model, col, "ClpSolver::setCoefficient");
  detail::checkFiniteValue(value, "ClpSolver::setCoefficient");
  const int p = s.model.A.find(row, col);
  if (p < 0)
    throw std::invalid_argument("ClpSolver::setCoefficient: entry (" + s.model.rowName(row) + ", " +
                                s.model.colName(col) +
                                ") is not in the loaded sparsity pattern (expected an existing entry)");
  s.model.A.value[p] = value;
  s.matrixChanged = true;
  s.costChanged = true;  // the held basis need not stay dual feasible: use primal
}

void ClpSolver::setBasis(const Basis& basis) {
  Impl& s = *impl_;
  detail::requireLoaded(s.loaded, "ClpSolver", "setBasis");
  detail::checkBasisSizes(s.model, basis, "ClpSolver");
  if (basis.empty()) {
    s.clp->allSlackBasis(true);
    s.coldStart = true;
    s.basisSet = false;  // a cold start: dual, as for a fresh load
    s.costChanged = false;
    s.reuseFactorisation = false;
  } else {
    s.applyBasis(basis);
    s.basisSet = true;
    s.coldStart = false;
  }
  s.lastOptimal = false;
}

Result ClpSolver::solve() {
  Impl& s = *impl_;
  detail::requireLoaded(s.loaded, "ClpSolver", "solve");
  const auto t0 = std::chrono::steady_clock::now();
  Impl::Outcome out = s.run();
  Result r;
  r.status = out.status;
  r.iterations = out.iterations;
  r.message = "clp " + out.message;
  r.objective = s.clp->objectiveValue() + s.model.objectiveOffset;
  const int m = s.model.numRows(), n = s.model.numCols();
  if (r.status == Status::kOptimal) {
    const double* x = s.clp->primalColumnSolution();
    const double* d = s.clp->dualColumnSolution();
    const double* ax = s.clp->primalRowSolution();
    const double* y = s.clp->dualRowSolution();
    r.x.assign(x, x + n);
    r.reducedCost.assign(d, d + n);
    r.rowActivity.assign(ax, ax + m);
    r.rowDual.assign(y, y + m);
  }
  r.basis = s.basis();
  r.solveSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

Status ClpSolver::solveInPlace(double* objective, int* iterations) {
  Impl& s = *impl_;
  detail::requireLoaded(s.loaded, "ClpSolver", "solveInPlace");
  const Impl::Outcome out = s.run();
  if (objective) *objective = s.clp->objectiveValue() + s.model.objectiveOffset;
  if (iterations) *iterations = out.iterations;
  return out.status;
}

double ClpSolver::primalValue(int col) const {
  const Impl& s = *impl_;
  detail::requireLoaded(s.loaded, "ClpSolver", "primalValue");
  detail::checkColIndex(s.model, col, "ClpSolver::primalValue");
  return s.clp->primalColumnSolution()[col];
}

}  // namespace lp

#endif  // LPCTL_WITH_REFERENCE_SOLVERS
