// lp::TrackingLp — the report's one-step tracking LP (shared/method.md), built once and updated in
// place every control sample.
//
// Per sample k the caller supplies the free response p = Φ x(k) + g dt (n), the target x_t
// (x_d(k) as in the report, or x_d(k+1)) and, for a time-varying plant, new values of Δ = B dt
// (n × r, same sparsity pattern as at construction). TrackingLp solves
//
//     minimise    J(u) = Σ_i w_i |x̂_i − x_t,i|,      x̂ = p + Δ u
//     subject to  α ≤ u ≤ β,   θ ≤ x̂ ≤ λ
//
// and returns u(k). Only data changes between samples (right-hand sides, bounds, Δ values), so the
// solver keeps its basis (and factors) and warm-starts: for an LTI plant the previous optimal basis
// stays dual feasible.
//
// Formulations (both kept; N columns, M rows):
// - kStandard: the report's standard form exactly, z = [x⁺ x⁻ ũ xs⁺ xs⁻ us⁺] ≥ 0 (sizes n, n, r,
//   n, n, r), N = 4n + 2r, M = 3n + r, every row an equality, cost [w w 0 0 0 0]:
//       x⁺ − x⁻ − Δ ũ       = p − x_t + Δ α      (rows 0 .. n−1)
//       x⁺ − x⁻ − xs⁻       = θ − x_t            (rows n .. 2n−1)
//       x⁺ − x⁻ + xs⁺       = λ − x_t            (rows 2n .. 3n−1)
//       ũ + us⁺             = β − α              (rows 3n .. 3n+r−1)
//   u = ũ + α (read as β − us⁺ when us⁺ < ũ, so a saturated input is exactly β). An infinite bound (θ_i = −∞, λ_i = +∞, or β_j − α_j = +∞) makes its row free
//   (bounds (−∞, +∞)) instead of dropping it, so N and M never depend on the data. An input
//   without lower bound (α_j = −∞) is not shifted: ũ_j = u_j with column bounds (−∞, +∞) and
//   row ũ + us⁺ = β (free when β_j = +∞ too), the only departure from z ≥ 0.
// - kCompact: N = 2n + r, M = n. Columns e⁺ (n), e⁻ (n), u (r); rows
//       e⁺ − e⁻ − Δ u = p − x_t                 (n equalities: e⁺ − e⁻ = x̂ − x_t)
//   with the input bounds as column bounds u ∈ [α, β] and the state bounds folded into the column
//   bounds of the error split:
//       e⁺ ∈ [max(0, θ − x_t), max(0, λ − x_t)],   e⁻ ∈ [max(0, x_t − λ), max(0, x_t − θ)].
//   The set of e⁺ − e⁻ these boxes allow is exactly [θ − x_t, λ − x_t], i.e. θ ≤ x̂ ≤ λ, and at
//   most one of the two lower bounds is positive, so for w_i > 0 the optimum has e⁺_i e⁻_i = 0 and
//   the objective is J. This is the 2n-row "range rows" form of shared/simplex-notes.md with the
//   range moved onto columns: half the rows, same optimum. Infinite state bounds give infinite
//   column bounds (structure unchanged). For a state Δ does not touch, x̂_i = p_i whatever u is:
//   when p_i lies within [θ_i, λ_i] its boxes cannot be active, so e±_i keep [0, ∞) (no update;
//   same optimum, same u), and when p_i violates them the boxes above are set and the LP is
//   infeasible, as it must be. This makes the per-sample update n row bounds plus 2 column
//   bounds per touched state (the chain: n + 2) instead of 3n.
// Both formulations have the same optimal value J* and, after the tie-break below, the same u.
//
// Tie-break (the LP can have several optimal u: with a one-step prediction only the states Δ
// touches depend on u, and e.g. with weight only on x1 of a chain every u in the box is optimal).
// Documented rule: after the LP solve, for each input j = 0 .. r−1 in turn, u_j is moved from the
// LP's value towards 0 (clipped into [α_j, β_j]) as far as J stays at its optimum and every bound
// still holds, i.e. along the optimal set. For r = 1 the result is exactly
//     u = argmin { |u| : u optimal for the LP },
// independent of which optimal vertex the solver returned (so GLPK, CLP and the in-house simplex,
// and both formulations, agree). For r ≥ 2 it is this coordinate-wise rule applied to the
// solver's optimal vertex (deterministic; ties there are non-generic). The move is computed from
// J's one-sided slopes along u_j (O(nnz(Δ)) per input): a slope counts as zero when
// |slope| ≤ 1e-12 · Σ_i w_i |Δ_ij|, a residual x̂_i − x_t,i counts as a kink when it is within
// 1e-11 · (1 + |p_i| + |x_t,i|) of zero; the move stops at the first kink, at the state bounds and
// at the input bounds, so J changes by no more than rounding. The primary optimum is untouched
// (the LP itself carries no secondary cost).
//
// Bound policy (issue 14: huge bounds gave a silently wrong u). All bounds are first read as every
// solver reads them (lp::solverBound, lp/model/Model.h): a magnitude from lp::kInfiniteBound =
// 1e20 on means no bound, exactly like ±inf, in both formulations and every solver. Then:
// - Input bounds: a finite α_j, β_j must satisfy |·| <= kMaxFiniteInputBound = 1e6 (input units);
//   the constructor rejects 1e6 < |·| < 1e20 (std::invalid_argument naming the entry and the
//   limit; lpctl rejects --umax there with exit 2). Why: a finite input bound costs u about
//   |bound| · 1e-16 absolute. The standard form computes u = ũ + α with ũ ≈ |α| and adds Δα to
//   the right-hand sides, and GLPK's compact solve carries u at its bound through the iterations
//   (the in-house simplex and CLP are exact there). Measured on `lpctl mass --duration 0.05`,
//   max over the 51 samples of |u(U) − u(10)| (N), U = --umax, every solver and form:
//       U = 1e3: ≤ 1.9e-13    1e6: ≤ 3.0e-10    1e7: ≤ 3.7e-9    1e9: ≤ 3.1e-7
//       1e12: ≤ 2.5e-4        1e16: 1.9 (u = 0 at sample 1 instead of −0.0025)
//   (before this policy; 1e20 and beyond gave 0.247 N, CLP "optimal" u = 1e50 N at 1e50 and a
//   CLP assertion at 1e300). So with |bound| <= 1e6 every solver and form returns u within 1e-9
//   of the same LP without that bound when the bound is inactive; tests/lp/TestHugeBounds.cpp and
//   tests/app/TestHugeBoundsCli.cpp check it for every solver and form.
// - State bounds: no limit below 1e20. They enter only as right-hand sides of rows whose slack
//   is basic (standard) or as column bounds of e± that sit at 0 or are basic (compact), so they
//   never carry u: measured |u(X) − u(default)| ≤ 5.3e-15 for symmetric bounds ±X, X = 1e6 ..
//   1e19 on the mass (weights 1,1; 1,0; 0,1) and a chain of order 20, every solver and form.
//
// Per-sample cost: O(n + nnz(Δ)) updates, no heap allocation in TrackingLp itself. Only values
// that changed go to the solver: row bounds as runs of consecutive changed rows through
// Solver::setRowBoundsRange (one call per sample for the chain), column bounds and Δ entries
// one by one. If a solver setter throws (e.g. p − x_t overflows to ±inf), the next sample resends
// all data, so the solver never keeps a stale value. Not thread-safe.
#pragma once

#include <cmath>
#include <csignal>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include "lp/model/Model.h"
#include "lp/solver/Solver.h"

namespace lp {

enum class TrackingFormulation { kStandard, kCompact };

// The largest finite input bound the tracking LP accepts (input units; see the bound policy).
inline constexpr double kMaxFiniteInputBound = 1e6;
// The largest objective weight the tracking LPs accept (TrackingLp and HorizonLp: tracking,
// terminal, input, rate and soft-bound weights). CLP aborts the process on an objective entry
// from 1e25 on (ClpSimplex assertion), and far below that the solvers' 1e-9 tolerances no longer
// resolve the small weights beside the large ones (measured: weights 1e16,1 on the mass, GLPK
// leaves x2 4.4 m/s off where the in-house simplex is 0.0024 m/s off). lpctl limits the weights
// users give to kMaxObjectiveWeight / 1000, so that --on-infeasible soft's 1000-times weight fits.
inline constexpr double kMaxObjectiveWeight = 1e15;
// Whether v is an input bound the tracking LP accepts: NaN no; |v| <= 1e6 or |v| >= 1e20 (none).
inline bool inputBoundCarried(double v) {
  const double a = std::fabs(v);
  return a <= kMaxFiniteInputBound || a >= kInfiniteBound;
}

// "standard" | "compact". Throws std::invalid_argument naming the input and the accepted names.
TrackingFormulation parseTrackingFormulation(const std::string& name);
const char* toString(TrackingFormulation formulation);  // "standard" | "compact"

// N (columns) and M (rows) of a formulation for n states and r inputs.
int trackingNumCols(TrackingFormulation formulation, int numStates, int numInputs);
int trackingNumRows(TrackingFormulation formulation, int numStates, int numInputs);

// The fixed part of a tracking LP. Units are the plant's (state units, input units).
struct TrackingLpSpec {
  TrackingFormulation formulation = TrackingFormulation::kCompact;
  // n × r: the sparsity pattern of Δ = B dt for the whole run (every entry that may ever be
  // non-zero must be stored; stored zeros are allowed). Its values are the initial Δ.
  Eigen::SparseMatrix<double> delta;
  Eigen::VectorXd weights;         // n, 0 ≤ w_i ≤ kMaxObjectiveWeight
  // r, α ≤ β, α < +∞, β > −∞ (may be infinite); finite ones within ±kMaxFiniteInputBound, and
  // magnitudes from 1e20 on mean ±∞ (bound policy above).
  Eigen::VectorXd uLower, uUpper;
  Eigen::VectorXd xLower, xUpper;  // n, θ ≤ λ (may be ±∞; magnitudes from 1e20 on mean ±∞)
  // Passed to the solver at construction (TrackingLp then owns the solver's options), with
  // prepareWarmStart set by the warm/cold mode (on while warm: see setWarmStart).
  SolverOptions solverOptions;
  // Whether solve() asks the solver for J* (TrackingSolution::objective). The closed loop needs
  // only u, and on the chain's samples with twin exchanges J* is an O(m) sum over the basics
  // (~7.8 k of ~98 k instructions at n = 1000, issue 20), so app::LpController turns it off;
  // TrackingSolution::objective is then NaN. Library users and the Python module keep it on.
  bool reportObjective = true;
};

// Outcome of one sample's solve.
struct TrackingSolution {
  Status status = Status::kNotSolved;
  int iterations = 0;
  double solveMicros = 0.0;  // µs, steady clock around the solver's solve call only
  double loadMicros = 0.0;   // µs, model load before the solve (cold mode only, else 0)
  double updateMicros = 0.0; // µs, writing the sample's data (bounds, right-hand sides) in place
  // J* = Σ w_i |x̂_i − x_t,i| as reported by the solver (0 after a solve that did not end
  // optimal); NaN when spec.reportObjective is off.
  double objective = 0.0;
  // max over j of how far the solver's u_j lay outside [α_j, β_j] (within its tolerance); the
  // returned u is clipped into the box.
  double inputBoundViolation = 0.0;
  // max over j of |u_j(returned) − u_j(LP vertex)|: how far the tie-break moved the input.
  double tieBreakShift = 0.0;
};

class TrackingLp {
 public:
  // Builds the LP of spec.formulation and loads it into solver (which TrackingLp then owns).
  // Throws std::invalid_argument naming the offending field on wrong sizes, NaN, negative or
  // infinite weights, α > β or θ > λ, an input bound outside the bound policy, or a null solver.
  TrackingLp(const TrackingLpSpec& spec, std::unique_ptr<Solver> solver);
  ~TrackingLp();
  TrackingLp(const TrackingLp&) = delete;
  TrackingLp& operator=(const TrackingLp&) = delete;

  TrackingFormulation formulation() const;
  int numStates() const;
  int numInputs() const;
  int numCols() const;  // N
  int numRows() const;  // M

  // Warm (default): every solve starts from the basis the solver holds. Cold: every solve first
  // reloads the current model into the solver and clears its basis (a fresh problem per sample,
  // as the report did); the reload is timed in TrackingSolution::loadMicros. Warm mode turns on
  // SolverOptions::prepareWarmStart (a clean first basis for the warm solves), cold mode off.
  void setWarmStart(bool warm);
  bool warmStart() const;
  // The solver's bound on pivots per solve (SolverOptions::iterationLimit, >= 0; past it the
  // solve ends with Status::kIterationLimit). Controllers scale it to the LP's size.
  void setIterationLimit(int limit);
  // The solver's wall-clock bound per solve (SolverOptions::timeLimitSeconds, > 0, s; past it
  // the solve ends with Status::kTimeLimit) and the flag that ends a solve early
  // (SolverOptions::interrupt, in-house simplex only; null: none).
  void setTimeLimit(double seconds);
  void setInterrupt(const volatile std::sig_atomic_t* flag);

  // New values for Δ (n × r, exactly the pattern given at construction, same storage order;
  // compressed). O(nnz(Δ)); the solver's setCoefficient is called only for entries that changed.
  // Throws std::invalid_argument if the pattern differs.
  void setDelta(const Eigen::SparseMatrix<double>& delta);
  // Same, from the values in the pattern's storage order (size nnz(Δ)); no pattern check.
  void setDeltaValues(const double* values);

  // One sample: updates the data that depend on p (n) and the target x_t (n), solves, and writes
  // u (resized to r if needed; allocation only on the first call). On an LP that does not end
  // optimal, u holds the previous returned input clipped into the box (hold-last-input), the
  // status says why, and the solver's basis is cleared so that the next sample starts afresh.
  // Throws std::invalid_argument on wrong sizes or non-finite p / x_t.
  TrackingSolution solve(const Eigen::VectorXd& p, const Eigen::VectorXd& target,
                         Eigen::VectorXd* u);

  // The model with the data of the last solve (or of construction), for inspection, MPS export
  // and cold replays. Kept in sync in place, O(n) per sample.
  const Model& model() const;
  // The fixed part as given at construction (bounds as solvers read them: ±∞ for magnitudes
  // from 1e20 on), with Δ's current values (what a new TrackingLp
  // needs to pose the same LPs, e.g. to replay recorded samples through another solver).
  TrackingLpSpec spec() const;
  Solver& solver();
  const Solver& solver() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lp
