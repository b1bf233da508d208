// lp::Solver — the one interface behind which the in-house simplex and the GLPK and CLP reference
// solvers sit, so that tests, benchmarks and the controller switch solvers with one option.
//
// Life cycle: load(model) once; then any number of (in-place data changes, solve()) rounds. Each
// solve() warm-starts from the basis the solver holds (the last solve's final basis, or one given
// with setBasis()). Data changes never alter the model's structure (sizes, sparsity pattern), so
// a solver may keep its factorisation and work arrays across solves.
//
// Bounds: every solver reads a bound through lp::solverBound (lp/model/Model.h): magnitudes from
// lp::kInfiniteBound = 1e20 on are ±infinity, in load() and in every setter alike, so the
// in-house simplex, GLPK and CLP solve the same LP whatever their own infinity conventions. A
// lower bound >= 1e20 or an upper bound <= -1e20 is rejected (it reads as lower = +inf).
#pragma once

#include <csignal>
#include <memory>
#include <string>
#include <vector>

#include "lp/model/Model.h"

namespace lp {

// Outcome of a solve. Kept apart from set-up errors, which throw std::invalid_argument.
enum class Status {
  kNotSolved,
  kOptimal,
  kInfeasible,        // primal infeasible
  kUnbounded,         // primal unbounded (dual infeasible)
  kIterationLimit,
  kTimeLimit,
  kNumericalFailure,  // e.g. a basis that cannot be repaired, loss of accuracy
  kInterrupted,       // SolverOptions::interrupt was set during the solve (in-house simplex)
};
const char* toString(Status s);

// Where a variable (column or row logical) sits in a basis.
enum class VarStatus : unsigned char {
  kBasic,
  kAtLower,
  kAtUpper,
  kAtZero,   // non-basic free variable held at zero
  kFixed,    // non-basic, lower == upper
};

// A simplex basis: one status per column and one per row (the row's logical/slack variable).
// Exactly numRows entries are kBasic in a valid basis; solvers repair anything else.
struct Basis {
  std::vector<VarStatus> colStatus;
  std::vector<VarStatus> rowStatus;
  bool empty() const { return colStatus.empty() && rowStatus.empty(); }
};

struct SolverOptions {
  int iterationLimit = 1000000;
  double timeLimitSeconds = 1e30;
  // In-house simplex only (GLPK and CLP run their solve to its end or its limits): when set, a
  // non-zero value read here ends the solve within 64 pivots with Status::kInterrupted, e.g. the
  // flag a signal handler sets (app::Interruption). Read, never written; may be null.
  const volatile std::sig_atomic_t* interrupt = nullptr;
  // Feasibility/optimality tolerances (absolute, on the scaled problem where the solver scales).
  double primalFeasibilityTolerance = 1e-9;
  double dualFeasibilityTolerance = 1e-9;
  bool verbose = false;
  // In-house simplex only (GLPK and CLP ignore it): after an optimum reached from the slack
  // basis, pivot basic fixed variables (e.g. equality-row logicals) out of the basis, so that the
  // following warm solves do not pay one dual pivot each for them when the data moves. Costs up
  // to one extra pivot per equality row in that first solve, so it is off by default (one-off
  // solves, Netlib) and on for a warm-started control loop (lp::TrackingLp sets it).
  bool prepareWarmStart = false;
  // In-house simplex only: pivots update the basis LU by Forrest–Tomlin (lp/factor/
  // ForrestTomlin.h) instead of product-form etas. Off by default: it changes x at rounding level
  // (and so the bytes of every CSV of the closed loops) while its speed is being measured.
  bool forrestTomlinUpdates = false;
  // In-house simplex only (issue 20, the horizon LP's median sample): an optimal solve with at
  // least refactorAfterPivots pivots refactorises its final basis at its end when the update file
  // holds more than refactorAfterPivotsFill · (nnz(L + U) + m) entries, so that the zero-pivot
  // solves after it sweep a short eta file. x and d of that solve are kept as computed. 0: off
  // (the default; only the kBurstPivots rule of lp/simplex/SimplexConstants.h). On, it changes x
  // at rounding level (and so the bytes of the closed loops' CSVs) and costs each pivoting
  // solve a factorisation of a new basis; lp/simplex/SimplexDriver.cpp has the measurements.
  int refactorAfterPivots = 0;
  double refactorAfterPivotsFill = 0.0;  // >= 0; 0: whenever the update file is not empty
};

struct Result {
  Status status = Status::kNotSolved;
  double objective = 0.0;            // cᵀx + objectiveOffset
  std::vector<double> x;             // column values
  std::vector<double> rowActivity;   // A x
  std::vector<double> rowDual;       // y: ∂objective/∂(row bound), sign as in cᵀ - yᵀA = d
  std::vector<double> reducedCost;   // d = c - Aᵀy
  Basis basis;
  int iterations = 0;
  double solveSeconds = 0.0;
  std::string message;               // free text on what happened (why a failure, etc.)
};

class Solver {
 public:
  virtual ~Solver() = default;
  virtual std::string name() const = 0;

  // Loads (copies) a model; validates it (throws std::invalid_argument on bad data).
  virtual void load(const Model& model) = 0;
  virtual void setOptions(const SolverOptions& options) = 0;

  // In-place data changes on the loaded model (structure unchanged).
  virtual void setRowBounds(int row, double lower, double upper) = 0;
  virtual void setColBounds(int col, double lower, double upper) = 0;
  virtual void setCost(int col, double cost) = 0;
  // Changes an entry that exists in the loaded model's sparsity pattern (throws otherwise).
  virtual void setCoefficient(int row, int col, double value) = 0;

  // Batched bound changes for a contiguous range: row (column) first + k gets [lower[k],
  // upper[k]] for k = 0 .. count − 1 (lower and upper hold count entries, model units).
  // Contract: exactly the effect, and the errors, of calling setRowBounds(first + k, lower[k],
  // upper[k]) (setColBounds) for k = 0, 1, … in order: the same validation and messages (an
  // index outside the model or a bad pair throws std::invalid_argument naming that row or
  // column, and the entries before it keep their new bounds), the same solver state after
  // success. count = 0 does nothing; count < 0, or a null array with count > 0, throws
  // std::invalid_argument. Cost: O(count) without per-entry virtual calls or allocations where
  // a solver overrides it; the default loops over the single setter. The tracking LP writes n
  // (compact) or 3n (standard) row bounds per control sample through this.
  virtual void setRowBoundsRange(int first, int count, const double* lower, const double* upper);
  virtual void setColBoundsRange(int first, int count, const double* lower, const double* upper);
  // Batched coefficient changes: entry (rows[k], cols[k]) gets values[k] for k = 0 .. count − 1.
  // positions (may be null) holds hints: positions[k] is the entry's index in the A storage
  // (SparseMatrix::rowIndex / value) of the model last passed to load(). A solver may use a hint
  // in place of searching the column but must check it; a wrong hint costs the search, never a
  // wrong entry. Contract: exactly the effect, and the errors, of calling
  // setCoefficient(rows[k], cols[k], values[k]) for k = 0, 1, … in order (the entries before a
  // throwing one keep their new values). count = 0 does nothing; count < 0, or a null rows, cols
  // or values with count > 0, throws std::invalid_argument. The default loops over
  // setCoefficient. The tracking LP sends each sample's changed coefficients through this.
  virtual void setCoefficients(int count, const int* rows, const int* cols, const int* positions,
                               const double* values);
  // Coefficient lists, for a caller that sends changes of the same entries again and again
  // (lp::HorizonLp: the LP entries made of one model source, each sample). addCoefficientList
  // registers count entries (rows[t], cols[t]) of the loaded pattern (positions: hints as for
  // setCoefficients, may be null) and returns the list's id (0, 1, …).
  // setCoefficientList(id, count, entries, values): entry entries[k] of the list gets values[k]
  // for k = 0 .. count − 1; contract: exactly the effect and the errors of setCoefficients(count,
  // its rows, its cols, its hints, values) over those entries in that order. A list lives as
  // long as the solver; load() re-resolves it against the new model (which must hold its
  // entries, else std::invalid_argument at the next setCoefficientList). Throws
  // std::invalid_argument for a bad count, a null array, an unknown id or an entry index outside
  // the list, and as setCoefficients for an entry outside the pattern (lp::Simplex: already at
  // addCoefficientList). The default keeps the list here and calls setCoefficients; lp::Simplex
  // resolves each entry's storage index once, so a sent entry costs no argument checks, hint
  // check or search.
  virtual int addCoefficientList(int count, const int* rows, const int* cols, const int* positions);
  virtual void setCoefficientList(int id, int count, const int* entries, const double* values);

  // Warm start: replaces the held basis. An empty Basis means "cold start" (slack basis).
  virtual void setBasis(const Basis& basis) = 0;

  // Solves from the held basis. Fills every field of Result (vectors only when optimal, except
  // basis which is always the final basis).
  virtual Result solve() = 0;

  // Cheaper variant for the control loop: solves and returns status, objective and iterations;
  // values are then read with primalValue(j) without copying vectors. Either pointer may be
  // null: that output is neither written nor (the in-house simplex) computed.
  virtual Status solveInPlace(double* objective, int* iterations) = 0;
  virtual double primalValue(int col) const = 0;

 private:
  struct CoefficientList {  // the default lists: entries, hints and the call's scratch
    std::vector<int> rows, cols, positions;
    std::vector<int> sentRows, sentCols, sentPositions;  // count entries: no allocation per call
  };
  std::vector<CoefficientList> defaultLists_;
};

// Solvers by name. "simplex" (the in-house lp::Simplex, the default) is always there: makeSolver
// and availableSolvers are part of lpctl::lp. Other solvers become reachable by name when they are
// registered. The GLPK and CLP reference adapters live in lpctl's reference library (lp/reference/,
// linked by the lpctl executable, the tests and the benchmarks; not installed), which registers
// "glpk" and "clp" through the explicit call lp::registerReferenceSolvers()
// (lp/reference/ReferenceSolvers.h) made at the start of those programs. An explicit call rather
// than a static initialiser in the reference library: a static library's object file that nothing
// references is not linked, and its initialiser with it, so such a registration silently vanishes.
//
// makeSolver throws std::invalid_argument for an unknown name (naming it and the available ones:
// "unknown solver 'x' (expected one of: simplex, glpk, clp)") and, for a name registered as
// unavailable, with the reason given at registration (e.g. a reference solver not compiled in).
std::unique_ptr<Solver> makeSolver(const std::string& name);
// "simplex", then the registered available solvers in registration order.
std::vector<std::string> availableSolvers();
using SolverFactory = std::unique_ptr<Solver> (*)();
// Makes factory reachable as name (replacing an earlier registration of name; "simplex" cannot be
// replaced). Registration is meant for start-up: it is serialised with makeSolver, but a solver
// made before a registration does not change.
void registerSolver(const std::string& name, SolverFactory factory);
// Makes name known but unavailable: makeSolver(name) throws std::invalid_argument with
// "solver '<name>' " + reason, and availableSolvers() does not list it.
void registerUnavailableSolver(const std::string& name, const std::string& reason);

namespace detail {
// Shared by the setRowBoundsRange / setColBoundsRange implementations: throws
// std::invalid_argument (prefixed by where) for count < 0 or a null array with count > 0.
void checkBoundsRangeArguments(const char* where, int first, int count, const double* lower,
                               const double* upper);
// Shared by the setCoefficients implementations: throws std::invalid_argument (prefixed by where)
// for count < 0 or a null rows, cols or values with count > 0.
void checkCoefficientsArguments(const char* where, int count, const int* rows, const int* cols,
                                const double* values);
// Shared by the setCoefficientList implementations: throws std::invalid_argument (prefixed by
// where) for an id outside 0..lists−1, count < 0, or a null entries or values with count > 0;
// throwListEntry for entry index `entry` outside list id's 0..size−1.
void checkCoefficientListArguments(const char* where, int id, int lists, int count,
                                   const int* entries, const double* values);
[[noreturn]] void throwListEntry(const char* where, int id, int entry, int size);
}  // namespace detail

}  // namespace lp
