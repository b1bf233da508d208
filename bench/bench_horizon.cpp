// bench_horizon — per-sample warm solve time of the receding-horizon LP (issue 10), in-house
// simplex against GLPK and CLP on identical LP sequences.
//
// The method is `lpctl runtime-study`'s, one implementation (issue 20): each case (scenario,
// horizon H) is the scenario's own closed loop (lpctl's defaults, dt = 1 ms, duration S·dt)
// recorded once under the in-house controller by app::recordStudyTrace, and every solver replays
// it R times through fresh lp::HorizonLps (app::replayHorizonTrace, app/studies/TraceReplay.h):
// sample 0 (from the slack basis) untimed, samples 1..S warm, each solver warm-started its own way
// through the lp::Solver adapters (GLPK and CLP keep their basis and factorisation between
// calls). A sample's time is its minimum over the replays (the LPs and the pivots are identical in
// every replay); reported (app::summarizeReplay): median and p99 over samples 1..S, max, mean
// pivots, and the in-house / min(GLPK, CLP) ratios of median and p99 (app::ratiosToFasterReference;
// issue 10's target: <= 0.1). glibc's allocator as runtime-study sets it (app::setAllocatorForTiming).
// `lpctl runtime-study --scenario S --horizons H --samples N --replays R` gives the same LPs, the
// same samples and the same statistics (its warm rows; it also times cold starts).
//
// Env overrides:
//   LPCTL_BENCH_HORIZON_CASES    comma list of scenario:H (default mass-offset:50,mass-offset:200,
//                                arm-offset:50,arm-wall:50,chain-long:20,ur5-circle:10: issue
//                                20's cases, each at its scenario's own options)
//   LPCTL_BENCH_HORIZON_SAMPLES  S (default 6283: 2π s at 1 ms)
//   LPCTL_BENCH_HORIZON_REPLAYS  R (default 3)
//   LPCTL_BENCH_HORIZON_SOLVERS  comma list (default simplex,glpk,clp as available)
//   LPCTL_BENCH_HORIZON_DTPRED, _DISCRETIZATION, _SOFT: the scenario's --prediction-dt (s),
//                                --discretization (euler, zoh) and --soft-state-bounds
//   LPCTL_BENCH_HORIZON_FT       1: the in-house simplex replays with Forrest–Tomlin updates (the
//                                trace itself is recorded with the defaults)
//   LPCTL_BENCH_HORIZON_DUMP     factor f: print samples slower than f × median to stderr
//   LPCTL_BENCH_HORIZON_REFACTOR "P" or "P:F": the in-house simplex replays with
//                                SolverOptions::refactorAfterPivots = P, refactorAfterPivotsFill = F
//   LPCTL_BENCH_OUT              results folder (default output): bench_horizon.{csv,json}
//
// Answer check (issue 20, untimed, app::checkAnswers): every solver's returned x of samples 1..S
// (first replay) is checked for primal feasibility (scaled, app::kAnswerPrimalTolerance) and its
// objective against the in-house simplex's on the same sample (app::kAnswerObjectiveTolerance
// relative). Appended to the CSV/JSON of each row: answers_checked, answers_failing,
// answers_primal_failing, answers_objective_failing, worst_primal_infeasibility,
// worst_objective_gap (signed, relative; empty / null without the simplex), worst_answer_sample;
// a WARNING line is printed for every solver with failing answers.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "app/control/HorizonTrace.h"
#include "app/run/ClosedLoop.h"
#include "app/run/Recorder.h"
#include "app/studies/RuntimeStudy.h"
#include "app/studies/TraceReplay.h"
#include "bench/BenchSupport.h"
#include "lp/reference/ReferenceSolvers.h"
#include "trajectories/TwoLinkKinematics.h"

namespace {

struct CaseResult {
  std::string scenario, solver;
  int horizon = 0, samples = 0, replays = 0, numCols = 0, numRows = 0, nonOptimal = 0;
  double medianUs = 0, p99Us = 0, maxUs = 0, meanPivots = 0, meanRefactors = 0;
  double medianUpdateUs = 0, finalError = 0;
  std::vector<double> objective, primalInfeasibility;  // the answers, for app::checkAnswers
  app::AnswerCheck answers;                            // filled by checkAllAnswers()
  app::PivotCost pivots;                               // app::summarizePivotCost
};

std::vector<CaseResult> gResults;
std::vector<app::SolverSummary> gSummaries;  // parallel to gResults (warm), for the ratios

struct RecordedCase {
  app::HorizonTrace trace;
  double finalError = 0.0;
};

// The scenario's own closed loop, recorded as runtime-study records it (app::recordStudyTrace);
// final error: max over the last second of |position error| (the first n/2 states).
const RecordedCase& traceFor(const std::string& scenario, int horizon, int samples) {
  static std::map<std::string, RecordedCase> cache;
  const std::string key = scenario + ":" + std::to_string(horizon);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  app::RuntimeStudyOptions o;
  o.scenario = scenario;
  o.samples = samples;
  o.dt = 1e-3;
  o.umaxGiven = false;  // the scenario's own bounds
  app::OptionMap extra;
  if (const char* v = std::getenv("LPCTL_BENCH_HORIZON_DTPRED")) extra["prediction-dt"] = v;
  if (const char* v = std::getenv("LPCTL_BENCH_HORIZON_DISCRETIZATION")) extra["discretization"] = v;
  if (const char* v = std::getenv("LPCTL_BENCH_HORIZON_SOFT")) extra["soft-state-bounds"] = v;
  RecordedCase c;
  app::RunResult run;
  c.trace = app::recordStudyTrace(o, 0, horizon, extra, &run);
  if (const char* v = std::getenv("LPCTL_BENCH_HORIZON_FT"))
    c.trace.spec.solverOptions.forrestTomlinUpdates = std::atoi(v) != 0;
  bench::refactorAfterPivotsFromEnv("LPCTL_BENCH_HORIZON_REFACTOR", &c.trace.spec.solverOptions);
  const app::Recorder& rec = *run.record;
  const int positions = rec.numStates() / 2;
  const double tEnd = rec.time().back();
  double wallExcess = -1e300;
  const int wall = rec.extraIndex("wall_y");
  for (int k = 0; k < rec.numSamples(); ++k) {
    if (rec.time()[k] > tEnd - 1.0)
      for (int i = 0; i < positions; ++i)
        c.finalError = std::max(c.finalError, std::abs(rec.state()(i, k) - rec.reference()(i, k)));
    if (wall >= 0) {  // the arm: end-effector height from the joint angles (default geometry)
      const Eigen::Vector2d q = rec.state().col(k).head(2);
      wallExcess = std::max(wallExcess, trajectories::forwardKinematics(trajectories::ArmGeometry{}, q)[1] -
                                            rec.extras()(wall, k));
    }
  }
  std::fprintf(stderr, "recorded %s H=%d: %d samples, final-second max error %.3g", scenario.c_str(), horizon,
               samples, c.finalError);
  if (wall >= 0) std::fprintf(stderr, ", max wall excess %.3g m", wallExcess);
  std::fprintf(stderr, "\n");
  return cache.emplace(key, std::move(c)).first->second;
}

void horizonBenchmark(benchmark::State& state, std::string solver, std::string scenario,
                      int horizon, int samples, int replays) {
  const RecordedCase& rc = traceFor(scenario, horizon, samples);
  app::ReplayCosts c;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    c = app::replayHorizonTrace(rc.trace, solver, /*warm=*/true, replays);
    state.SetIterationTime(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  const app::ReplaySummary m = app::summarizeReplay(c);
  CaseResult r;
  r.scenario = scenario;
  r.solver = solver;
  r.horizon = horizon;
  r.samples = m.samples;
  r.replays = m.replays;
  r.numCols = c.numCols;
  r.numRows = c.numRows;
  r.nonOptimal = c.nonOptimal;
  r.medianUs = m.medianUs;
  r.p99Us = m.p99Us;
  r.maxUs = m.maxUs;
  r.meanPivots = m.meanIterations;
  double refactors = 0;
  for (int i = 0; i < r.samples; ++i) refactors += c.refactorizations[i];
  r.meanRefactors = refactors / r.samples;
  r.medianUpdateUs = app::quantile(c.rawUpdateUs, 0.5);
  r.finalError = rc.finalError;
  r.objective = c.objective;
  r.primalInfeasibility = c.primalInfeasibility;
  r.pivots = app::summarizePivotCost(c);
  if (const char* dump = std::getenv("LPCTL_BENCH_HORIZON_DUMP")) {  // slow samples to stderr
    const double factor = std::atof(dump) > 0 ? std::atof(dump) : 5.0;
    for (int i = 0; i < r.samples; ++i)
      if (c.solveUs[i] > factor * r.medianUs)
        std::fprintf(stderr, "%s H=%d %s sample %d: %.2f us, %d pivots, %d refactors\n",
                     scenario.c_str(), horizon, solver.c_str(), i + 1,
                     c.solveUs[i], c.iterations[i], c.refactorizations[i]);
  }
  state.counters["median_us"] = r.medianUs;
  state.counters["p99_us"] = r.p99Us;
  state.counters["mean_pivots"] = r.meanPivots;
  state.counters["non_optimal"] = r.nonOptimal;
  gResults.push_back(r);
  gSummaries.push_back({solver, true, m});
}

// Each row's answers against the in-house simplex's of the same case; warns on failures.
void checkAllAnswers() {
  bench::checkAnswersAgainstInHouse(
      gResults,
      [](const CaseResult& a, const CaseResult& b) {
        return a.scenario == b.scenario && a.horizon == b.horizon;
      },
      [](const CaseResult& r) {
        return r.scenario + " H=" + std::to_string(r.horizon) + " " + r.solver;
      });
}

void printTable() {
  std::cout << "\nPer-sample warm solve (us; minimum over replays per sample; samples 1..S)\n"
            << "scenario      H   solver    N     M    median      p99      max  "
               "pivots/sample  refactors/sample  update us  non-optimal\n";
  for (const CaseResult& r : gResults)
    std::cout << std::left << std::setw(12) << r.scenario << std::right << std::setw(4)
              << r.horizon << "  " << std::left << std::setw(8) << r.solver << std::right << std::setw(5) << r.numCols << std::setw(6) << r.numRows
              << std::fixed << std::setprecision(2) << std::setw(9) << r.medianUs << std::setw(9)
              << r.p99Us << std::setw(9) << r.maxUs << std::setw(15) << r.meanPivots
              << std::setw(18) << r.meanRefactors << std::setw(11) << r.medianUpdateUs
              << std::setw(13) << r.nonOptimal << "\n";
  std::cout << "\nIn-house / min(GLPK, CLP) (issue 20 targets: median <= 0.05, p99 <= 0.1; worst sample"
               " <= the faster peer's median, i.e. max / peer median <= 1)\n";
  for (std::size_t i = 0; i < gResults.size(); ++i) {
    const CaseResult& r = gResults[i];
    if (r.solver != "simplex") continue;
    std::vector<app::SolverSummary> same;  // this case's solvers
    for (std::size_t j = 0; j < gResults.size(); ++j)
      if (gResults[j].scenario == r.scenario && gResults[j].horizon == r.horizon) same.push_back(gSummaries[j]);
    const app::ReferenceRatios q = app::ratiosToFasterReference(gSummaries[i].summary, true, same);
    if (std::isnan(q.median)) continue;
    std::cout << std::left << std::setw(12) << r.scenario << std::right << std::setw(4)
              << r.horizon << std::fixed << std::setprecision(3) << "  median " << q.median
              << " (" << std::setprecision(2) << r.medianUs << " vs " << r.medianUs / q.median << " us)"
              << std::setprecision(3) << "   p99 " << q.p99 << " ("
              << std::setprecision(2) << r.p99Us << " vs " << r.p99Us / q.p99 << " us)"
              << "   max / peer median " << std::setprecision(1) << r.maxUs / (r.medianUs / q.median)
              << " (" << std::setprecision(2) << r.maxUs << " us)\n";
  }
  // What the p99 and worst-sample targets ask of a pivot (app::PivotCost): when more than 1 % of
  // the samples pivot, at least one pivoting sample is at or above the p99 rank, so p99 <= 0.1x
  // asks all but S/100 of the pivoting samples to fit 0.1 x the faster peer's median; the worst
  // sample (its pivots) must fit the peer's whole median.
  std::cout << "\nPivot budget (issue 20): p99 <= 0.1x allows S/100 samples above the budget 0.1 x the faster"
               " peer's median; the samples that pivot, the cheapest of them in-house, the us a pivot adds"
               " (median over pivoting samples without refactorisation), and the worst target's us a pivot\n"
            << "scenario      H  pivoting  allowed  budget us  cheapest pivoting us  us/pivot simplex  glpk   clp"
               "  p99 pivots  slowest pivots  peer median / slowest pivots us\n";
  for (std::size_t i = 0; i < gResults.size(); ++i) {
    const CaseResult& r = gResults[i];
    if (r.solver != "simplex") continue;
    double peerMedian = std::numeric_limits<double>::infinity();
    double perPivot[2] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
    for (const CaseResult& o : gResults) {
      if (o.scenario != r.scenario || o.horizon != r.horizon) continue;
      if (app::isReferenceSolver(o.solver)) peerMedian = std::min(peerMedian, o.medianUs);
      if (o.solver == "glpk") perPivot[0] = o.pivots.usPerPivot;
      if (o.solver == "clp") perPivot[1] = o.pivots.usPerPivot;
    }
    std::cout << std::left << std::setw(12) << r.scenario << std::right << std::setw(4) << r.horizon
              << std::setw(10) << r.pivots.pivotingSamples << std::setw(9) << r.samples / 100 << std::fixed
              << std::setprecision(2) << std::setw(11) << 0.1 * peerMedian << std::setw(22)
              << r.pivots.fastestPivotingUs << std::setw(18) << r.pivots.usPerPivot << std::setw(6)
              << perPivot[0] << std::setw(6) << perPivot[1] << std::setw(12) << r.pivots.pivotsAtP99
              << std::setw(16) << r.pivots.pivotsAtMax << std::setw(33)
              << peerMedian / std::max(1, r.pivots.pivotsAtMax) << "\n";
  }
}

void writeOutputs() {
  std::ostringstream csv, json;
  csv << "scenario,horizon,solver,N,M,samples,replays,median_us,p99_us,max_us,mean_pivots,"
         "mean_refactorizations,median_update_us,non_optimal,final_error,answers_checked,answers_failing,"
         "answers_primal_failing,answers_objective_failing,worst_primal_infeasibility,worst_objective_gap,"
         "worst_answer_sample,pivoting_samples,us_per_pivot,pivots_at_p99,pivots_at_max\n";
  json << "{\n  \"horizon\": [\n";
  for (std::size_t i = 0; i < gResults.size(); ++i) {
    const CaseResult& r = gResults[i];
    const app::AnswerCheck& a = r.answers;
    csv << r.scenario << ',' << r.horizon << ',' << r.solver << ',' << r.numCols
        << ',' << r.numRows << ',' << r.samples << ',' << r.replays << ',' << r.medianUs << ','
        << r.p99Us << ',' << r.maxUs << ',' << r.meanPivots << ',' << r.meanRefactors << ','
        << r.medianUpdateUs << ',' << r.nonOptimal << ',' << r.finalError << ',' << a.checked << ','
        << a.failing << ',' << a.primalFailing << ',' << a.objectiveFailing << ',' << a.worstPrimal << ',';
    if (!std::isnan(a.worstObjectiveGap)) csv << a.worstObjectiveGap;
    csv << ',' << a.worstSample << ',' << r.pivots.pivotingSamples << ',';
    if (std::isfinite(r.pivots.usPerPivot)) csv << r.pivots.usPerPivot;
    csv << ',' << r.pivots.pivotsAtP99 << ',' << r.pivots.pivotsAtMax << "\n";
    json << "    {\"scenario\": \"" << r.scenario << "\", \"horizon\": " << r.horizon
         << ", \"solver\": \"" << r.solver << "\", \"N\": "
         << r.numCols << ", \"M\": " << r.numRows << ", \"samples\": " << r.samples
         << ", \"replays\": " << r.replays << ", \"median_us\": " << r.medianUs
         << ", \"p99_us\": " << r.p99Us << ", \"max_us\": " << r.maxUs
         << ", \"mean_pivots\": " << r.meanPivots
         << ", \"mean_refactorizations\": " << r.meanRefactors
         << ", \"median_update_us\": " << r.medianUpdateUs << ", \"non_optimal\": " << r.nonOptimal
         << ", \"final_error\": " << r.finalError << ", \"answers_checked\": " << a.checked
         << ", \"answers_failing\": " << a.failing << ", \"answers_primal_failing\": " << a.primalFailing
         << ", \"answers_objective_failing\": " << a.objectiveFailing
         << ", \"worst_primal_infeasibility\": ";
    if (std::isfinite(a.worstPrimal)) json << a.worstPrimal;
    else json << "null";  // a NaN in the answer
    json << ", \"worst_objective_gap\": ";
    if (std::isnan(a.worstObjectiveGap)) json << "null";
    else json << a.worstObjectiveGap;
    json << ", \"worst_answer_sample\": " << a.worstSample
         << ", \"pivoting_samples\": " << r.pivots.pivotingSamples << ", \"us_per_pivot\": ";
    if (std::isfinite(r.pivots.usPerPivot)) json << r.pivots.usPerPivot;
    else json << "null";
    json << ", \"pivots_at_p99\": " << r.pivots.pivotsAtP99 << ", \"pivots_at_max\": " << r.pivots.pivotsAtMax << "}" << (i + 1 < gResults.size() ? "," : "")
         << "\n";
  }
  json << "  ]\n}\n";
  const auto dir = bench::outputDir();
  bench::writeAtomically(dir / "bench_horizon.csv", csv.str(), "bench_horizon");
  bench::writeAtomically(dir / "bench_horizon.json", json.str(), "bench_horizon");
  std::cout << "wrote " << (dir / "bench_horizon.csv").string() << " and "
            << (dir / "bench_horizon.json").string() << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  app::setAllocatorForTiming();  // as runtime-study: every solver in its best configuration
  lp::registerReferenceSolvers();
  benchmark::Initialize(&argc, argv);
  const int samples = bench::envInt("LPCTL_BENCH_HORIZON_SAMPLES", 6283);
  const int replays = bench::envInt("LPCTL_BENCH_HORIZON_REPLAYS", 3);
  const std::vector<std::string> cases = bench::envList(
      "LPCTL_BENCH_HORIZON_CASES", {"mass-offset:50", "mass-offset:200", "arm-offset:50", "arm-wall:50",
                                    "chain-long:20", "ur5-circle:10"});
  const std::vector<std::string> solvers =
      bench::envList("LPCTL_BENCH_HORIZON_SOLVERS", lp::availableSolvers());
  for (const std::string& c : cases) {
    const auto colon = c.find(':');
    const std::string scenario = c.substr(0, colon);
    const int horizon = colon == std::string::npos ? 50 : std::atoi(c.c_str() + colon + 1);
    for (const std::string& solver : solvers) {
        const std::string name = "horizon/" + scenario + "/H:" + std::to_string(horizon) + "/" + solver;
        benchmark::RegisterBenchmark(name.c_str(), horizonBenchmark, solver, scenario, horizon,
                                     samples, replays)
            ->Iterations(1)
            ->UseManualTime()
            ->Unit(benchmark::kMillisecond);
      }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  checkAllAnswers();
  printTable();
  writeOutputs();
  return 0;
}
