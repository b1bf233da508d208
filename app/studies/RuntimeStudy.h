// app::runRuntimeStudy — the report's runtime figure, extended: for each chain order and solver,
// time every per-sample LP solve of the chain's closed loop (LP controller, 1 ms samples), warm
// (basis kept across samples) and cold (fresh problem every sample, as the report did).
// Writes OUT_DIR/runtime_study.csv with columns
//   order, N, M, solver, warm, median_us, p99_us, max_us, mean_iterations, scenario, horizon,
//   replays, timed_samples, median_ratio, p99_ratio, answers_checked, answers_failing,
//   worst_primal_infeasibility, worst_objective_gap
//
// --scenario NAME (default chain) and --horizons LIST (default 1) (issue 10): for the chain at
// horizon 1 each solver runs its own closed loop as before (the one-step LP; every solver applies
// the same u by the tie-break); every other (scenario, horizon) runs the scenario's closed loop
// once under the receding-horizon LP with the in-house simplex (its defaults, --dt, --umax,
// duration = samples·dt, for the chains --order from --orders; at H = 1 the one-step LP in the
// horizon form, Euler at dt),
// records the per-sample LP data (app/control/HorizonTrace.h), and every solver, warm and cold,
// replays that trace: all solve the same sequence of LPs. order is then the plant's n.
// (temporary name + rename, so a failed study leaves no partial file).
//
// Measurement (issue 20): the method of bench/bench_horizon, one implementation
// (app/studies/TraceReplay.h): every (solver, start) is run --replays R times (a replay of the
// trace through a fresh LP; the chain at H = 1: its closed loop again, the same LPs), sample 0
// (the one solve from the slack basis a warm run also needs) untimed, a sample's time is its
// minimum over the R runs, and the statistics are over samples 1..samples. Warm time = the
// solver's solve call; cold time = loading the fresh problem into the solver + solving it from the
// slack basis (the report's per-sample cost); the LP's data update is in neither. The chain starts
// on the reference (x(0) = x_d(0)). warm is written as 1 (warm) or 0 (cold). N and M are those of
// the chosen formulation.
// replays = R, timed_samples = the samples the statistics are over; median_ratio and p99_ratio =
// the row's median_us (p99_us) over the smallest median_us (p99_us) of GLPK and CLP with the same
// start in the same (scenario, horizon, order) (app::ratiosToFasterReference; empty when neither
// was run). glibc's allocator is set for a long-running process first (app::setAllocatorForTiming).
// The answer check (issue 20; app/studies/TraceReplay.h, untimed, first replay, samples 1..S):
// answers_checked = samples that ended optimal, answers_failing = those whose returned x is
// primal infeasible beyond app::kAnswerPrimalTolerance (scaled, violation / (1 + |bound|)) or
// whose objective differs from the in-house simplex's on the same sample and start by more than
// app::kAnswerObjectiveTolerance relative; worst_primal_infeasibility = the largest scaled
// violation; worst_objective_gap = the signed (J − J_simplex) / (1 + |J_simplex|) of the largest
// magnitude (empty when the simplex was not run). A configuration with failing answers gets a
// warning line on stderr (its times are of wrong answers); the exit status does not change.
#pragma once

#include <string>
#include <vector>

#include "app/cli/Options.h"
#include "app/studies/TraceReplay.h"
#include "lp/solver/Solver.h"

namespace app {

// Largest --samples of the study (closed-loop samples per configuration).
inline constexpr long kMaxStudySamples = 1000000;
// Largest --dt of the study, s: the chain follows 5 sin t, so 1 s still gives 6 samples per
// period; much longer samples make the LP data (x + dt x', growing with dt) leave the solvers'
// finite range (measured: dt = 1e4 s LPs infeasible, 1e100 s rejected bounds, 1e308 s p = inf).
inline constexpr double kMaxStudyDt = 1.0;
// Largest --replays (runs of every configuration whose per-sample minimum is reported).
inline constexpr long kMaxStudyReplays = 100;

struct RuntimeStudyOptions {
  std::vector<long> orders;          // chain orders, each in 1..dynamics::IntegratorChain::kMaxOrder
  long samples = 200;                // closed-loop samples per (order, solver, warm), 1..kMaxStudySamples
  std::vector<std::string> solvers;  // lp::makeSolver names
  std::string formulation = "compact";  // "standard" | "compact"
  double umax = 10.0;
  double dt = 1e-3;
  std::string outDir = "output";
  std::string scenario = "chain";    // an LP scenario of the registry
  std::vector<long> horizons{1};     // each in 1..lp::kMaxHorizon
  // Issue 19: a --scenario other than chain takes its own --umax (a robot's effort limits) unless
  // --umax is given (umaxGiven), and its own horizon unless --horizons is (horizonsGiven).
  bool umaxGiven = true;
  bool horizonsGiven = true;
  // Runs per (order, solver, start): a sample's time is its minimum over them (issue 20),
  // 1..kMaxStudyReplays.
  long replays = 3;
};

// The study's checks of its options, the one place they are made (the command line only parses
// the text): throws std::invalid_argument naming the option (--orders, --samples, --solvers,
// --formulation, --umax, --dt, --out, --replays) and what was expected.
void checkRuntimeStudyOptions(const RuntimeStudyOptions& options);

// Checks the options (checkRuntimeStudyOptions), then runs. Returns 0 on success, 3 when some LP
// did not end optimal (the CSV is still written and the configurations concerned are named on
// stderr). Throws std::invalid_argument on bad options, std::runtime_error when the file cannot
// be written.
// `progress` (may be null) counts the configurations (scenario, horizon, order, solver, warm/cold)
// done; while it is drawn, the per-configuration lines go above it.
class ProgressBar;
int runRuntimeStudy(const RuntimeStudyOptions& options, ProgressBar* progress = nullptr);

// One (order, solver, warm) closed loop of the study, kept for benchmarks and tests.
struct ChainTiming {
  int order = 0;
  int numCols = 0, numRows = 0;  // N, M
  std::string solver;
  bool warm = true;
  std::vector<double> solveMicros;  // per timed sample (sample 0 excluded), µs
  std::vector<int> iterations;      // per timed sample
  int nonOptimal = 0;               // samples (all, sample 0 included) whose LP was not optimal
  double maxTrackingErrorX1 = 0.0;  // max |x1 − 5 sin t| over the run (state units)
};

// Runs the chain of the given order under the LP controller for samples + 1 samples. Throws
// std::invalid_argument on samples < 1, and what the chain (order outside
// 1..IntegratorChain::kMaxOrder), lp::makeSolver (solver) and lp::parseTrackingFormulation throw.
ChainTiming timeChainClosedLoop(int order, const std::string& solver, bool warm, int samples,
                                const std::string& formulation, double umax, double dt);

// The chain's closed loop of timeChainClosedLoop run `replays` (>= 1) times through app::replayLoop
// (the LPs and pivots are the same in every run): per-sample minimum of the solve times, samples
// 1..samples. maxTrackingErrorX1 (may be null): that of the first run. Throws as timeChainClosedLoop
// and std::invalid_argument on replays < 1.
ReplayCosts timeChainClosedLoops(int order, const std::string& solver, bool warm, int samples,
                                 const std::string& formulation, double umax, double dt, int replays,
                                 double* maxTrackingErrorX1 = nullptr);

// The study's recording of (scenario, order, horizon) for o.samples + 1 samples (see above; an
// order <= 0 keeps the scenario's default order);
// `extra` options (e.g. prediction-dt) are given to the scenario on top. bench_horizon records
// its LPs with it too. run (may be null): the recorded run's result. Throws as
// app::recordHorizonTrace.
struct HorizonTrace;
struct RunResult;
HorizonTrace recordStudyTrace(const RuntimeStudyOptions& o, long order, long horizon,
                              const OptionMap& extra = {}, RunResult* run = nullptr);

// Order statistic of v at quantile q in [0, 1] (nearest rank, so p = 1 is the maximum). v must be
// non-empty (std::invalid_argument otherwise). Copies v.
double quantile(std::vector<double> v, double q);

}  // namespace app
