// app::replayLoop, app::replayHorizonTrace, app::summarizeReplay, app::ratiosToFasterReference —
// the one measuring method of issue 20, shared by `lpctl runtime-study` (app/studies/RuntimeStudy.h)
// and the benchmarks (bench/bench_horizon.cpp, bench/LpTraces.h): every solver replays the same
// recorded LPs R times, each replay through a fresh LP object (sample 0, the solve from the slack
// basis, untimed), a sample's time is its minimum over the replays (the LPs and the pivots are
// identical in every replay, so the minimum removes what the operating system adds: on this VM a
// timer tick costs ~20 µs and lands in ~1 % of 10 µs windows), the statistics are over samples
// 1..S, and the in-house simplex is compared with the faster of GLPK and CLP per statistic.
// Timer: the solver's solve call only (warm); cold adds the reload of the model (the report's
// per-sample cost). The LP's in-place data update is timed apart (updateUs), never in solveUs.
//
// Answer check (issue 20: a peer's time counts only if its answer is right). After each timed
// call of the first replay, untimed, an LP object that exposes model() (the LP it just solved)
// has its returned x read through solver().primalValue and measured against that model
// (app::measureAnswer: cᵀx + offset, and the primal infeasibility scaled as lp::checkKkt's,
// violation / (1 + |bound|), rows from A x); app::checkAnswers then counts the samples whose
// answer is infeasible or whose objective differs from the in-house simplex's. Why the objective
// and not lp::checkKkt: the timed path is solveInPlace, which returns no duals, and a second
// solve() to get them would change the solver's state (and its statistics) between samples. Why
// the objective is needed besides feasibility: chain-long's LP has costs of 1e9 (terminal
// weights), so violations at a solver's own tolerance (1e-7 of columns of cost 1e9) move J by
// O(100): CLP's "optimal" answers there were feasible to 1e-9 and 0.4 below the optimum.
#pragma once

#include <algorithm>
#include <chrono>
#include <functional>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "lp/model/Model.h"
#include "lp/simplex/Simplex.h"
#include "lp/solver/Solver.h"

namespace app {

// Per-sample costs of replaying a trace, samples k = 1..S (index k − 1); sample 0 (the solve from
// the slack basis) is done untimed at the start of every replay.
struct ReplayCosts {
  int replays = 0, numCols = 0, numRows = 0;
  std::vector<double> solveUs;       // solver's solve (cold: load + solve), minimum over replays
  std::vector<double> rawSolveUs;    // the same in the first replay alone (with OS noise)
  std::vector<double> rawUpdateUs;   // first replay: the LP object's in-place data update
  std::vector<double> rawCallUs;     // first replay: the whole solve call of the LP object
  std::vector<int> iterations, twinExchanges, refactorizations;  // the replays agree on these
  double callSeconds = 0.0;          // sum of the timed whole calls over all replays
  long allocations = 0;              // counted over the timed calls of all replays
  int nonOptimal = 0;                // samples 0..S of the first replay that did not end optimal
  // First replay, untimed (see "Answer check" above; empty when the LP object has no model()):
  // per sample, the returned x's cᵀx + offset and its scaled primal infeasibility; NaN for a
  // sample that did not end optimal (no answer).
  std::vector<double> objective, primalInfeasibility;
};

// One returned answer measured against the LP it answers (model units).
struct AnswerFigures {
  double objective = 0.0;            // cᵀx + objectiveOffset of the returned x
  double primalInfeasibility = 0.0;  // max over columns and rows of violation / (1 + |bound|)
};
// Reads x from solver.primalValue(j), j < model.numCols(), into *x and A x into *ax (scratch,
// resized; allocation only when they grow), bounds as the solvers read them (lp::solverBound).
// Cost O(nnz(A) + m + n) plus n virtual calls. Not for a timed region.
AnswerFigures measureAnswer(const lp::Model& model, const lp::Solver& solver, std::vector<double>* x,
                            std::vector<double>* ax);

namespace detail {
template <class T, class = void>
struct HasModel : std::false_type {};
template <class T>
struct HasModel<T, std::void_t<decltype(std::declval<const T&>().model())>> : std::true_type {};
}  // namespace detail

// One sample's outcome as the replay loop records it.
struct SampleCost {
  double solveUs = 0.0;   // the solver's solve (cold: load + solve)
  double updateUs = 0.0;  // the LP object's in-place data update
  int iterations = 0;
  lp::Status status = lp::Status::kNotSolved;
};

// The replay loop of every replay in the project: `replays` (>= 1) times, a fresh LP from makeLp()
// (a unique_ptr to an object with numCols(), numRows() and solver(), read after sample 0), sample 0
// prepared and solved untimed, then for k = 1..S prepare(lp, k) (untimed: e.g. the sample's model values) and the timed
// solveSample(lp, k) returning its SampleCost. allocationCount, when given, is read around each
// timed call. Cost: replays × the trace's solves.
template <class MakeLp, class Prepare, class SolveSample>
ReplayCosts replayLoop(int S, int replays, MakeLp makeLp, Prepare prepare, SolveSample solveSample,
                       const std::function<long()>& allocationCount = {}) {
  using Clock = std::chrono::steady_clock;
  ReplayCosts c;
  c.replays = replays;
  c.solveUs.assign(S, std::numeric_limits<double>::infinity());
  c.rawSolveUs.resize(S);
  c.rawUpdateUs.resize(S);
  c.rawCallUs.resize(S);
  c.iterations.assign(S, 0);
  c.twinExchanges.assign(S, 0);
  c.refactorizations.assign(S, 0);
  constexpr bool checked = detail::HasModel<std::decay_t<decltype(*makeLp())>>::value;
  if (checked) {
    c.objective.assign(S, std::numeric_limits<double>::quiet_NaN());
    c.primalInfeasibility.assign(S, std::numeric_limits<double>::quiet_NaN());
  }
  std::vector<double> x, ax;  // measureAnswer's scratch
  for (int r = 0; r < replays; ++r) {
    auto lpm = makeLp();
    prepare(*lpm, 0);
    const SampleCost first = solveSample(*lpm, 0);
    if (r == 0 && first.status != lp::Status::kOptimal) ++c.nonOptimal;
    // After sample 0: an LP object may build its LP on its first sample (a closed loop's controller).
    c.numCols = lpm->numCols();
    c.numRows = lpm->numRows();
    const auto* simplex = dynamic_cast<const lp::Simplex*>(&lpm->solver());
    for (int k = 1; k <= S; ++k) {
      prepare(*lpm, k);
      const long a0 = allocationCount ? allocationCount() : 0;
      const auto t0 = Clock::now();
      const SampleCost s = solveSample(*lpm, k);
      const auto t1 = Clock::now();
      if (allocationCount) c.allocations += allocationCount() - a0;
      const double call = std::chrono::duration<double>(t1 - t0).count();
      c.callSeconds += call;
      const int i = k - 1;
      c.solveUs[i] = std::min(c.solveUs[i], s.solveUs);
      c.iterations[i] = s.iterations;
      if (simplex) {
        c.twinExchanges[i] = simplex->stats().twinExchanges;
        c.refactorizations[i] = simplex->stats().refactorizations;
      }
      if (r == 0) {
        c.rawSolveUs[i] = s.solveUs;
        c.rawUpdateUs[i] = s.updateUs;
        c.rawCallUs[i] = call * 1e6;
        if (s.status != lp::Status::kOptimal) ++c.nonOptimal;
        if constexpr (checked) {  // untimed, after the statistics above were read
          if (s.status == lp::Status::kOptimal) {
            const AnswerFigures a = measureAnswer(lpm->model(), lpm->solver(), &x, &ax);
            c.objective[i] = a.objective;
            c.primalInfeasibility[i] = a.primalInfeasibility;
          }
        }
      }
    }
  }
  return c;
}

struct HorizonTrace;

// Replays samples 1..S of a recorded horizon trace (app/control/HorizonTrace.h; S = its samples − 1)
// `replays` (>= 1) times through fresh lp::HorizonLps of `solver` (lp::makeSolver names), warm
// (the basis and factors kept between samples, each solver's own adapter: lp/reference/) or cold
// (reloaded and solved from the slack basis every sample; the load is timed with the solve).
// Per sample, untimed before the solve: the model changes the trace holds (Φ, Δ or K, G). Throws
// std::invalid_argument on replays < 1 or a trace without samples, and what lp::makeSolver throws.
ReplayCosts replayHorizonTrace(const HorizonTrace& trace, const std::string& solver, bool warm,
                               int replays, const std::function<long()>& allocationCount = {});

// The statistics both tools report, over samples 1..S of the per-sample minima.
struct ReplaySummary {
  int samples = 0;   // S, the timed samples (sample 0 left out)
  int replays = 0;   // R
  double medianUs = 0.0, p99Us = 0.0, maxUs = 0.0;  // nearest-rank quantiles (app::quantile)
  double meanIterations = 0.0;
};
// Throws std::invalid_argument when c has no timed sample.
ReplaySummary summarizeReplay(const ReplayCosts& c);

// What a pivot costs a solver on a replayed trace (issue 20's p99 and worst-sample targets): a
// sample whose held basis is no longer optimal needs at least one basis change whatever the
// solver, so the p99 of a trace on which more than 1 % of the samples pivot is a pivoting sample,
// and the target holds only if such a sample fits the budget. Over samples 1..S of c:
struct PivotCost {
  int pivotingSamples = 0;          // samples with at least one pivot (c.iterations > 0)
  double pivotingFraction = 0.0;    // pivotingSamples / S
  int pivotsAtP99 = 0, pivotsAtMax = 0;  // pivots of the sample at the p99 rank and of the slowest
  // The time one pivot adds to a sample: the median, over the pivoting samples without a
  // refactorisation, of (t_k − median t) / pivots_k (µs; NaN when there is no such sample).
  double usPerPivot = std::numeric_limits<double>::quiet_NaN();
  // The cheapest pivoting sample (µs; NaN when none pivots).
  double fastestPivotingUs = std::numeric_limits<double>::quiet_NaN();
};
// Throws std::invalid_argument when c has no timed sample or its per-sample vectors differ in size.
PivotCost summarizePivotCost(const ReplayCosts& c);

// The tolerances of app::checkAnswers. Primal: 1e-6 scaled, ten times the loosest feasibility
// tolerance of the three solvers (GLPK's tol_bnd and CLP's primal tolerance, 1e-7; the in-house
// simplex 1e-9), so an answer beyond it is outside every solver's own tolerance. Objective:
// |J − J_ref| / (1 + |J_ref|) <= 1e-6, where J_ref is the in-house simplex's objective on the same
// sample (the three solvers' optima agree to ~1e-9 on the well-scaled cases).
inline constexpr double kAnswerPrimalTolerance = 1e-6;
inline constexpr double kAnswerObjectiveTolerance = 1e-6;

// Per solver: how many of its answers (samples 1..S of the first replay) fail the check.
struct AnswerCheck {
  int checked = 0;             // samples with an answer (ended optimal); 0 without model()
  int failing = 0;             // of those: primal or objective check failed
  int primalFailing = 0;       // primal infeasibility > kAnswerPrimalTolerance
  int objectiveFailing = 0;    // objective gap beyond kAnswerObjectiveTolerance
  double worstPrimal = 0.0;    // largest scaled primal infeasibility (0 when none checked)
  // Signed (J − J_ref) / (1 + |J_ref|) of the largest magnitude (negative: below the in-house
  // objective); NaN without a reference (or no sample both answered).
  double worstObjectiveGap = std::numeric_limits<double>::quiet_NaN();
  int worstSample = 0;         // sample k (1..S) of the worst failure (0: none failed)
};
// c's answers against the primal tolerance and, when reference (the in-house simplex's costs of
// the same trace and start) is given and not c itself, against its objective on each sample that
// both answered with reference's answer itself primal feasible. Throws std::invalid_argument when
// reference covers another number of samples.
AnswerCheck checkAnswers(const ReplayCosts& c, const ReplayCosts* reference);

// The reference solvers of the ratios: GLPK and CLP ("glpk", "clp").
bool isReferenceSolver(const std::string& solver);

// One solver's summary in a configuration (the same trace, the same start).
struct SolverSummary {
  std::string solver;
  bool warm = true;
  ReplaySummary summary;
};
// s's median and p99 over the smallest median and the smallest p99 of the reference solvers
// (isReferenceSolver) among `all` with the same warm flag: issue 10's "in-house / the faster of
// GLPK and CLP", each statistic on its own. NaN when `all` has no such reference.
struct ReferenceRatios {
  double median = std::numeric_limits<double>::quiet_NaN();
  double p99 = std::numeric_limits<double>::quiet_NaN();
};
ReferenceRatios ratiosToFasterReference(const ReplaySummary& s, bool warm,
                                        const std::vector<SolverSummary>& all);

// glibc's allocator set for a long-running process (no trimming, no mmap for big blocks): GLPK's
// and CLP's times depend on it (shared/simplex-notes.md; measured on mass-offset H = 50: CLP's
// p99 179 µs without, 62 µs with), and every solver is timed in its best configuration. Affects
// the whole calling process; a no-op without glibc.
void setAllocatorForTiming();

}  // namespace app
