// lp::HorizonLp — the receding-horizon L1 tracking LP (issue 10), built once and updated in place
// every control sample, warm-started from the solver's held basis.
//
// Per sample k the caller gives the prediction model x̂(j+1) = Φ x̂(j) + Δ u(j) + c (held over
// the horizon; Φ and Δ by value on the construction pattern, only when they change), the state
// x̂(0) = x(k), the targets t(j) of the predicted states j = 1..H, the last applied input u(k−1)
// and, with general constraints, h. HorizonLp solves
//
//   minimise  Σ_{j=1..H} Σ_i w_i |x̂_i(j) − t_i(j)|  +  Σ_i wT_i |x̂_i(H) − t_i(H)|
//             + R Σ_{j=0..H−1} Σ_l |u_l(j)|  +  S Σ_{j=0..H−1} Σ_l |u_l(j) − u_l(j−1)|
//             (+ W Σ violations, soft bounds only)
//   subject to α ≤ u(j) ≤ β (j = 0..H−1),  θ ≤ x̂(j) ≤ λ and G x̂(j) ≤ h (j = 1..H),
//
// with u(−1) = u(k−1), and returns u(0) (receding horizon: the caller applies it and re-solves at
// the next sample). Units are the plant's; the prediction step Δt_pred is the caller's (it is in
// Φ, Δ, c and in the targets' times), it may be coarser than the sample time.
//
// Formulation (sparse: the predicted errors are the variables): x̂(j) = t(j) + e⁺(j) − e⁻(j),
// e± ≥ 0, and the dynamics are nH equality rows
//       e(1) − Δ u(0)              = Φ x(k) + c − t(1)
//       e(j) − Φ e(j−1) − Δ u(j−1) = c + Φ t(j−1) − t(j)        (j = 2..H)
// (e = e⁺ − e⁻). Each column has O(nnz(Φ) or nnz(Δ)) entries; a time-varying Δ changes H·nnz(Δ)
// coefficients (in the u columns only), a time-varying Φ (H−1)·nnz(Φ) (in the e columns).
// The condensed alternative (the same rows premultiplied by the block lower-triangular [Φ^{j−m}]:
// e(j) − Σ_{m<j} Φ^{j−1−m} Δ u(m) = Φ^j x(k) + Σ_{m<j} Φ^m c − t(j); same columns, unit e columns,
// the H(H+1)/2 blocks Φ^k Δ in the u columns) was measured and removed (bench_horizon at commit
// 801a5ee, in-house median / p99 per sample): mass-offset H = 50 sparse 0.80 / 30 µs, condensed
// 5.8 / 63 µs; mass-offset H = 200 condensed 38 / 4930 µs; arm-offset H = 50 sparse 32 / 75 µs,
// condensed 917 / 5256 µs (all its blocks change with Δ). It is never smaller in L1 form: the
// error split keeps every predicted state's columns, so condensing removes no column, only adds
// fill.
// Hard state bounds are column bounds of the error split (as in lp::TrackingLp's compact
// form): e⁺ ∈ [max(0, θ − t), max(0, λ − t)], e⁻ ∈ [max(0, t − λ), max(0, t − θ)], whose
// differences are exactly [θ − t, λ − t]; input bounds are column bounds of u. G rows:
//       G (e⁺(j) − e⁻(j)) ≤ h − G t(j)          (m_G rows per step).
// R > 0 splits every u(j) into u⁺ − u⁻ (boxes as for e±, cost R); S > 0 adds rH rows
//       u(j) − u(j−1) − d⁺(j) + d⁻(j) = 0  (j ≥ 1),   u(0) − d⁺(0) + d⁻(0) = u(k−1),
// d± ≥ 0 of cost S. Soft state bounds (softStateBoundWeight W > 0): the e± columns keep [0, ∞)
// and each state with a finite bound gets one range row per step,
//       θ_i − t_i(j) ≤ e⁺_i(j) − e⁻_i(j) + v⁻_i(j) − v⁺_i(j) ≤ λ_i − t_i(j),   v± ≥ 0 of cost W,
// and each G row a violation column s ≥ 0 of cost W (G(...) − s ≤ ...), so the LP is feasible for
// any data (inputs inside their box) and returns the input of least weighted violation (W large
// against the weights: violations first, tracking second). Sizes: numCols()/numRows().
//
// Tie-break (several first inputs can be optimal, e.g. a look-ahead too short to see u(0)'s
// effect on a weighted state): the first input is always split, u(0) = u⁺(0) − u⁻(0), and carries
// the secondary cost ε_l |u_l(0)| with ε_l = kHorizonTieBreak · σ_l, σ_l = Σ_j Σ_i w̄_i(j)
// |(Φ^{j−1} Δ)_il| the total weighted sensitivity of the horizon cost to u_l(0) (computed once
// from the construction's Φ and Δ; w̄ includes wT at j = H and R). ε is far below every slope of
// the primary cost in u(0) that is not zero (a relative 1e-6), so among the optimal first inputs
// the LP returns the one of least Σ ε_l |u_l(0)|: for r = 1 exactly u(0) = argmin{|u(0)| : u(0)
// optimal}, independent of the solver (GLPK, CLP and the in-house simplex agree) and equal to
// lp::TrackingLp's tie-break at H = 1. The primary objective moves by at most ε·|u(0)|;
// HorizonSolution::objective reports J without the ε term.
//
// Warm start: every sample starts from the basis the solver holds (the previous sample's optimum).
// Shifting that basis by one prediction step (each variable taking its successor's status, as MPC
// codes do) was measured and removed (commit 8e4604f's setShiftedWarmStart, bench_horizon with
// LPCTL_BENCH_HORIZON_SHIFT on mass-offset H = 200 at Δt_pred = dt, where a shift matches the
// receding horizon exactly; median / p99 µs per sample, held → shifted): in-house 4.8 / 136 →
// 109 / 10838, GLPK 57 / 705 → 9244 / 25554, CLP 51 / 1068 → 366 / 4546. In steady tracking the
// optimal basis is the same at every step, so the held basis is already the shifted one, and a
// set basis costs every solver a refactorisation (GLPK and CLP also leave their dual simplex).
//
// Pivot bursts at Δt_pred > dt (issue 20, 2026-12-24; bench/diag_horizon_basis prints the basis
// changes of every sample, decoded by stage, state and input). On mass-offset H = 50 (Δt_pred =
// 10 dt) 330 of 6,283 warm samples pivot (1,300 pivots, 79 refactorisations; the same counts as
// bench_horizon). The targets sit at t + j·Δt_pred, so a feature of the plan fixed in absolute
// time (the end of the saturated arc u = 10) moves one stage down every Δt_pred/dt samples: the
// period follows Δt_pred (at 8 ms the bursts come every 8 samples). At that sample (x1 below: 1–5
// pivots) the switching stage's input enters the basis one stage earlier. In the transient
// (samples 405–602, while the 1 m offset is removed) every stage crossing also brings a pair of
// bursts at x0 = x1 − 1 and x2 = x1 + 1 (14–33 pivots, 1–2 refactorisations; the maximum):
// a segment of ~15–20 stages (j ≈ 11..25 at sample 500, j ≈ 1..20 at 600) switches from the
// family "position exact, velocity error carried" (e⁺(j, x1) basic, e(j, x0) non-basic) to
// "velocity exact, position error carried" and u(0) leaves its bound (9.9875 instead of 10); at
// x2 u(0) returns to 10 and the segment switches back. These are different optima, not ties:
// GLPK gives the same u(0) (to 1e-13) and J; with the tie-break costs removed the optimum keeps
// u(0) = 9.9875, and fixing u(0) = 10 raises J by 1.5e-5–6.9e-5 (J = 1.5–9.6) at x0 and x1,
// by 0 at x2. No tie-break or perturbation can remove a change of the optimum. The path to it
// is not the shortest, though (corrected in issue 20's sixth round, DIAG_DISTANCE of
// diag_horizon_basis, lp/simplex/DualSimplex.h): 1,300 pivots for a basis distance of 1,021,
// the bursts ~3 pivots per switched stage (a carrier pair enters and leaves at each), and a
// stage-crossing sample 4 pivots for a distance of 2. arm-offset
// H = 50 has the same segment switch between a joint's position and velocity errors (34 pivots
// over j = 1..22 at sample 36; 22–26 at 82, 88, 128, 134) in its first 0.2 s; chain-long H = 20
// bursts (8–20 pivots) only in its first 25 samples. Measured and not kept (pivot and
// refactorisation counts, diag_horizon_basis; "proxy" = 5 µs per pivot + 10 µs per
// refactorisation, mass-offset H = 50): anticipating the stage shift by replaying, one stage
// earlier, the basis change made Δt_pred/dt samples before onto the held basis (stage-0 changes
// in place; set only when it differs from the held basis in >= 4 basic positions and keeps m
// basics) takes the x1 samples to a refactorisation and 0–3 pivots and about half the x0/x2
// samples to 0–1 pivots, but the other half start neither primal nor dual feasible (bound
// flips, then 11–54 dual pivots): pivots 1,300 → 1,086, refactorisations 79 → 116, proxy p99
// 25 → 15 µs but the worst sample 33 → 48–58 pivots (proxy max 185 → 250–300); with a guard that keeps the candidate only when it starts primal feasible
// (one more refactorisation each time it is refused): 1,076 pivots, worst 39 pivots (proxy max
// 215). The cause: the tail's optimal bases alternate with the stage parity (position exact at
// every stage, the velocity residual large at odd and small at even stages), which a one-stage
// shift misaligns, and the primal-degenerate vertices have many optimal bases, so the held path
// and the replayed change drift apart. Shifting the whole basis of Δt_pred/dt samples before
// (rather than replaying its change) costs 16,526–51,019 pivots. What bounds the p99 there: 330
// pivoting samples are 5.3 % of 6,283, so the p99 (the 63rd slowest) is a 3–5-pivot sample (x1
// samples before 400, the settling at 617–716) and would stay at 2–3 pivots without any burst;
// p99 ≤ 0.1× the peers (5.8 µs) allows at most 62 samples with a pivot (one costs ~5 µs), and
// the worst sample ≤ the peer's median (8.8 µs) about one pivot, unless pivots get far cheaper.
// Untried: a prediction grid anchored in absolute time (stage boundaries at multiples of
// Δt_pred, a first stage of variable length), under which a plan feature fixed in time keeps its
// stage between crossings and the one-stage shift at a crossing maps each absolute stage onto
// itself (parity kept); it changes the controller (every horizon CSV) and puts the phase in the
// first stage's Δ (u(0)'s column).
//
// G rows that change every sample (arm-wall's linearised wall) change coefficients of basic error
// columns in rows whose logical is non-basic while the wall is active, and each such change
// invalidates the LU (a refactorisation at the next solve: 35 % of arm-wall's samples, ~30 µs
// each at m = 350). Replacing each changed basic column exactly in the factor instead (α = B⁻¹a'_j
// and one basis update per column, as a pivot does) was measured and removed (issue 20, 2026-12-
// 23): 30–97 distinct basic columns change per such sample, so with at most 6 column updates per
// solve the refactorisation rate stayed 0.34 per sample, and with no bound it fell to 0.05 but the
// p99 rose from 69 µs to 6.1 ms (one ftran and one ~m-entry eta per column). A rank-k (Schur
// complement / Woodbury) record of the changed rows, or a wall row whose changing coefficients sit
// on a column with a basic logical (as the factored inputs do), would be the next thing to try.
//
// Per-sample cost: O(H·(n + nnz(Φ) + m_G·n)) updates of right-hand sides and bounds, only the
// changed values sent to the solver (in runs through Solver::set{Row,Col}BoundsRange); model
// changes O(H·nnz(Δ)) when Δ changes. A source that changes alone in its columns (G in the e
// columns, K in the u columns: arm-wall's every sample) is updated through the list of the LP
// entries made of it, O(H·nnz(source)), not by regenerating those columns (arm-wall's controller
// 402 k → 339 k instructions per sample, callgrind, 2026-12-24). The sample's data are written
// on local pointers (writeSample, sendDirty: 73 k → 59 k on arm-offset). What remains of
// arm-offset's 172 k controller instructions per sample (2026-12-24): the solve 63 k, the
// solver's setters 69 k (setCoefficient ~177 each for K's 200 entries: find, checks and the
// factor's row record; setColBoundsRange ~67 a column for the 400 e± columns, whose bounds from
// the ±100 rad state box move with the targets), HorizonLp's own update 25 k, the targets 7 k.
// Issue 20, 2026-12-24 (callgrind, 1 s closed loops, HorizonController::control per sample,
// arm-wall / arm-offset; every CSV byte-identical): 463.3 k / 206.2 k before;
// BasisFactor::addLogicalRowChange tries the entry after the last one found before its hash
// (inline; the K entries come in the same order every sample), refreshSource queues on local
// pointers (the member count was reloaded per entry), the twin call skipped for unpaired
// columns: 454.0 k / 196.8 k; setColBoundsRange on restrict pointers: 453.6 k / 196.4 k; each
// source's entries registered once as a solver coefficient list (Solver::addCoefficientList:
// the changed entries sent as list indices, the simplex resolving storage, rows and columns at
// registration, no argument or hint checks per entry): 446.5 k / 193.0 k. Tried and dropped: the
// list sending every value and the solver skipping the unchanged ones (444.2 k / 192.2 k, but
// its default for other solvers had to send every entry, which for a wrapped lp::Simplex is
// not the same: an unchanged value on a basic column still invalidates the factor); a local
// factorValid and restrict pointers in Simplex::setCoefficients (455.2 k / 196.9 k: worse).
// What is left of the update is per entry: ~20 instructions in refreshSource and ~70 in the
// simplex's list setter per changed coefficient (386 a sample on arm-wall: G's 200 and K's
// ~200), ~55 per error-column bound (400) and ~12 + 40 in writeSample per row / column pair.
// Tried and removed (2026-12-24): a 2-way memo of Φ·t(j−1) keyed by the target column's exact
// bits (the targets recur: trajectories/ReferenceMemo): −0.39 % of arm-wall's loop instructions
// (530.9 k → 528.9 k per sample, --duration 2; a product is only ~143 instructions and a hit
// still hashes and compares n values) and no measurable wall-clock gain on the idle machine,
// for a table of up to 1 MiB.
// Issue 20, fourth round (callgrind, HorizonController::control, arm-wall 6,283 samples, 235.0 k
// instructions a sample before): what is left per sample is spread over the LP's data update
// (setCoefficientList 32.9 k, setColBoundsRange 18.8 k, writeSample 25.5 k with Φ·t 7.0 k,
// setRowBoundsRange 9.6 k) and the solve (computePrimal 37.7 k, the dual simplex 33.7 k,
// factorize 34.1 k: full 15.2 k, replays 12.7 k, builds 6.0 k; computeDual and its dual
// infeasibility scans 18.7 k). The scans now come out of the dual pass itself
// (SimplexCore::computeDualCounting): 235.0 k -> 230.9 k. writeSample's h − G t(j) runs as one
// pass over G's stored entries in storage order (a register for one row), not a loop over the
// states and each column's entries: writeSample 25.5 k -> 22.0 k, 230.9 k -> 227.5 k; Φ x(k) and
// Φ t(j−1) the same way (multiplyFlat, a zero x_k still skipping its products): 22.0 k -> 20.7 k,
// 227.5 k -> 226.1 k (the same operations in the same order: TestHorizonLpConstraintRows, which
// fails for the reverse order). BasisReplay.cpp has the counts of the
// factorisations, Simplex.cpp's CoefficientWriter those of the row records and a tried run object.
// Issue 20, fifth round (callgrind, `lpctl arm-wall --duration 1`, toggle
// HorizonController::control with lp::Simplex::solveInPlace excluded, 1,001 samples with the
// first sample's build; every CSV byte-identical): 112.43 M -> 106.04 M. Per sample, of ~107 k
// outside the solve, 60 k are the simplex's setters (setCoefficientList 31.7 k with the
// factor's row records, setColBoundsRange 18.5 k, setRowBoundsRange 9.7 k), 20.7 k writeSample,
// 6.9 k refreshSource, 6.2 k the wall's Simbody Jacobian, 5.7 k the reference memo, 2.0 k K's
// LU. Here: the products Φ t(j) kept by absolute stage (setTargetPeriod; 49 -> 5.9 formed a
// sample on arm-wall): 112.43 M -> 110.81 M; the error boxes two steps at once in SSE2 lanes,
// the kept products' target test without a branch per value, c through a zero vector, allFinite
// on four partial sums: -> 108.85 M (writeSample 17.3 k). Tried and removed: the products kept
// per sample slot and matched against the slot's next column, with the targets copied into
// the slot (a memcmp and two copies per column: 112.43 M -> 112.37 M, no gain); setCol without
// its branch (selects and an or-ed mark): writeSample 18.0 k -> 21.6 k (not vectorised).
// No heap allocation in HorizonLp itself after the first solve (the lists are registered at
// construction). Not thread-safe.
#pragma once

#include <csignal>
#include <memory>
#include <string>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include "lp/model/Model.h"
#include "lp/solver/Solver.h"

namespace lp {

// Relative size of the tie-break cost on |u(0)| (header).
inline constexpr double kHorizonTieBreak = 1e-6;
// Largest horizon accepted (the issue's --horizon range).
inline constexpr int kMaxHorizon = 200;
// Largest HorizonLp::setTargetPeriod (samples per prediction step whose products are kept).
inline constexpr int kMaxTargetPeriod = 64;
// Factored inputs: an entry of K with |K_lm| <= kInputMapNoise · max|K| enters the LP (and the
// returned u = K a) as exactly 0 (HorizonLpSpec::inputMap, setInputMap). Any K computed in double
// precision (the controller's K = (M⁻¹)⁻¹) carries errors of at least this size in every entry,
// so such a value is rounding noise where the true entry is 0: the UR5's M(5,6) = 0 comes back as
// 3e-20 beside M(2,2) = 1.4. Kept, it spreads the K rows' magnitudes over 1e17, the simplex's
// geometric scaling then scales those rows by 2^36 (row bounds 1.5e13) and the primal simplex
// cycled on ur5-circle's first LP (HorizonLpFactoredSample test); GLPK and CLP solved it.
inline constexpr double kInputMapNoise = 0x1p-52;  // the double's relative precision

// The fixed part of a horizon LP.
struct HorizonLpSpec {
  int horizon = 1;  // H, 1 .. kMaxHorizon
  // n × n and n × r: the sparsity patterns for the whole run (every entry that may ever be
  // non-zero stored; stored zeros allowed); their values are the initial model.
  Eigen::SparseMatrix<double> phi;
  Eigen::SparseMatrix<double> delta;
  Eigen::VectorXd weights;          // n, w_i ≥ 0, finite
  Eigen::VectorXd terminalWeights;  // n, wT_i ≥ 0 on x̂(H); empty = none
  double inputWeight = 0.0;         // R ≥ 0
  double rateWeight = 0.0;          // S ≥ 0
  Eigen::VectorXd uLower, uUpper;   // r, α ≤ β, α < +∞, β > −∞
  Eigen::VectorXd xLower, xUpper;   // n, θ ≤ λ (may be ±∞)
  double softStateBoundWeight = 0.0;  // W: 0 = hard state bounds and G rows; > 0 = soft
  // m_G × n pattern of G (0 rows: no general constraints); values = the initial G.
  Eigen::SparseMatrix<double> constraints;
  // Factored inputs (optional; then delta stays empty and inputWeight = rateWeight = 0):
  // Δ = inputBasis · K⁻¹ with inputBasis (n × r, pattern and values fixed) and K (r × r,
  // invertible) the input map u = K a, given per sample with setInputMap(). The LP's inputs are
  // a(j) = K⁻¹ u(j): the dynamics rows carry the fixed −inputBasis, and the input bounds become r
  // range rows per step, α ≤ K a(j) ≤ β. For the arm, inputBasis = the discretisation of [0; I]
  // and K = H(q), the mass matrix (B = [0; H⁻¹]): a changing K then changes coefficients only in
  // those rows, whose logicals are basic while the torques are inside their box, instead of the
  // basic u columns of the dynamics. The tie-break applies to |a_l(0)| (the same choice as on
  // |u(0)| for r = 1). Entries of K at rounding-noise level are taken as 0 (kInputMapNoise).
  Eigen::SparseMatrix<double> inputBasis;
  Eigen::MatrixXd inputMap;  // K (initial)
  // Passed to the solver (prepareWarmStart set by the warm mode, as lp::TrackingLp does).
  SolverOptions solverOptions;
};

// One sample's data. x and targets are required; c (zero if null), uPrev (needed only with
// rateWeight > 0; null = the input this HorizonLp returned last) and h (needed with
// constraints) as documented.
struct HorizonSample {
  const Eigen::VectorXd* x = nullptr;        // x(k), n
  const Eigen::MatrixXd* targets = nullptr;  // n × H, column j − 1 = t(j)
  const Eigen::VectorXd* c = nullptr;        // n, affine term of the prediction model
  const Eigen::VectorXd* uPrev = nullptr;    // r, u(k − 1)
  const Eigen::VectorXd* h = nullptr;        // m_G
};

struct HorizonSolution {
  Status status = Status::kNotSolved;
  int iterations = 0;
  double solveMicros = 0.0;   // µs, steady clock around the solver's solve call only
  double loadMicros = 0.0;    // µs, model reload (cold mode only)
  double updateMicros = 0.0;  // µs, writing the sample's data in place
  double objective = 0.0;     // J of the returned plan without the tie-break term
  double inputBoundViolation = 0.0;  // how far the solver's u(0) lay outside [α, β] (clipped)
  // Soft bounds: max over the horizon of the planned violation of θ ≤ x̂ ≤ λ and G x̂ ≤ h
  // (state units; 0 when the hard-bounded LP would have been feasible). 0 with hard bounds.
  double plannedViolation = 0.0;
};

class HorizonLp {
 public:
  // Builds the LP and loads it into solver (which HorizonLp then owns). Throws
  // std::invalid_argument naming the field on wrong sizes, NaN or negative weights, α > β,
  // θ > λ, H outside 1..kMaxHorizon, or a null solver.
  HorizonLp(const HorizonLpSpec& spec, std::unique_ptr<Solver> solver);
  ~HorizonLp();
  HorizonLp(const HorizonLp&) = delete;
  HorizonLp& operator=(const HorizonLp&) = delete;

  int horizon() const;
  int numStates() const;
  int numInputs() const;
  int numConstraints() const;  // m_G
  int numCols() const;
  int numRows() const;

  // Warm (default): every solve starts from the basis the solver holds. Cold: the model is
  // reloaded and solved from the slack basis every sample (timed in loadMicros).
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

  // New model values on the construction patterns, in the patterns' storage order (compressed,
  // column-major); only changed values reach the solver. Throw std::invalid_argument on a
  // non-finite value. Dense forms: the values at the pattern's positions are taken; an entry
  // outside the pattern must be exactly 0 (else std::invalid_argument: rebuild with a wider
  // pattern). Cost O(nnz) plus, when a value changed, O(H·nnz(Δ)) (sparse form) LP coefficients.
  void setPhiValues(const double* values);
  void setDeltaValues(const double* values);
  void setConstraintValues(const double* values);
  void setPhi(const Eigen::MatrixXd& phi);
  void setDelta(const Eigen::MatrixXd& delta);
  void setConstraintMatrix(const Eigen::MatrixXd& G);
  // Factored inputs: the sample's K (r × r, every entry; finite; rounding noise as 0, see
  // kInputMapNoise). Cost O(r²), and O(H·r²) LP coefficients when it changed.
  void setInputMap(const Eigen::MatrixXd& K);
  bool factoredInputs() const;

  // The targets' stage spacing in samples (Δt_pred / dt: a target column recurs, bitwise, one
  // column down that many samples later), 0..kMaxTargetPeriod; 0 (the default) keeps nothing.
  // With p > 0 the products Φ t(j) of the last p samples are kept (2·p·n·H doubles, allocated
  // here): a column whose target is bitwise the one a kept product (same Φ values) was formed
  // from, one column on p samples ago or the same column one sample ago, takes that product.
  // Bitwise the same right-hand sides for any p (only the count of products formed differs);
  // the controllers pass their Δt_pred / dt. Resets the kept products.
  void setTargetPeriod(int samples);
  int targetPeriod() const;
  // Products Φ t(j) formed and taken from the kept ones (setTargetPeriod), over all samples.
  long long targetProductsFormed() const;
  long long targetProductsReused() const;

  // One sample: writes the data, solves, and sets u (resized to r if needed; allocation only on
  // the first call) to the planned u(0) clipped into [α, β]. On an LP that does not end optimal,
  // u holds the last returned input clipped into the box (hold-last-input), the status says why
  // and the solver's basis is cleared, so the next sample starts afresh. Throws
  // std::invalid_argument on missing or mis-sized data or non-finite values.
  HorizonSolution solve(const HorizonSample& sample, Eigen::VectorXd* u);

  // The last optimal plan: predicted states x̂(1..H) (n × H) and inputs u(0..H−1) (r × H).
  // Resizes its arguments (allocation when the sizes differ). Not for the timed loop.
  void plan(Eigen::MatrixXd* states, Eigen::MatrixXd* inputs) const;

  const Model& model() const;  // with the data of the last solve, kept in sync in place
  const HorizonLpSpec& spec() const;  // as constructed, with Φ, Δ, G and K's current values
  Solver& solver();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lp
