// bench_worst_case — the per-sample worst case of the warm-started tracking LP.
//
// For each plant (the chain at orders n, and the arm circle, relinearised every sample) and
// formulation, one full period of the reference (2π s, 6,283 samples at 1 ms) is recorded once
// (bench/LpTraces.h) and replayed R times, each time through
// a fresh lp::TrackingLp: sample 0 is the solve from the slack basis (cold, not part of the
// steady state), samples 1.. are warm. The sequence of LPs and of pivots is deterministic, so a
// sample's time is taken as its minimum over the R replays: that removes what the operating system
// adds (preemption, interrupts) and keeps what the solver does (pivots, refactorisations).
//
// Every LP object is built from the controller's own spec (LpTraces.h), so the in-house one
// solves as app::LpController does: without J* (TrackingLpSpec::reportObjective off; the answer
// check below forms J from x itself). On the chain's exchange samples J* is ~7.8 k instructions
// of ~98 k (issue 20; LPCTL_PROFILE_OBJECTIVE of bench/profile_sample measures both).
//
// Reported per case: median, p99 and max per-sample solve time (µs, the solver's own solve call),
// max / median, the sample at the max with its pivots, split-twin exchanges and refactorisations,
// and the worst time of the first replay alone (which includes the OS noise). Written to
// output/bench_worst_case.{csv,json} and as a table on stdout.
//
// Google Benchmark executable (one benchmark worst_case/<solver>/<chainN|arm>/<form> per case, its
// counters hold the figures; standard flags such as --benchmark_filter apply).
// Environment: LPCTL_BENCH_WORST_SAMPLES (default 6283), LPCTL_BENCH_WORST_REPLAYS (default 3),
// LPCTL_BENCH_OUT (folder, default "output"), LPCTL_BENCH_WORST_PLANTS (comma list of chain
// orders and "arm", default 50,400,1000,arm), LPCTL_BENCH_WORST_SOLVERS (comma list, default simplex,glpk,clp when available).
//
// Answer check (issue 20, untimed, app::checkAnswers in app/studies/TraceReplay.h): every
// solver's returned x of samples 1..S (first replay) is checked for primal feasibility (scaled,
// app::kAnswerPrimalTolerance) and its objective against the in-house simplex's in the same case
// (plant, n, form; app::kAnswerObjectiveTolerance relative). Appended to the CSV/JSON:
// answers_checked, answers_failing, worst_primal_infeasibility, worst_objective_gap (signed,
// relative; empty / null without the simplex), worst_answer_sample; a WARNING line per solver
// with failing answers.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "app/studies/RuntimeStudy.h"
#include "bench/BenchSupport.h"
#include "bench/LpTraces.h"
#include "lp/reference/ReferenceSolvers.h"
#include "lp/simplex/Simplex.h"
#include "lp/solver/Solver.h"
#include "lp/tracking/TrackingLp.h"

namespace {

using bench::envInt;
using bench::envList;

struct CaseResult {
  std::string plant, solver, form;
  int n = 0, samples = 0, replays = 0;
  double medianUs = 0, p99Us = 0, maxUs = 0, rawMaxUs = 0;
  int sampleAtMax = 0, iterationsAtMax = 0, twinsAtMax = 0, refactorsAtMax = 0;
  int maxIterations = 0, nonOptimal = 0;
  double firstWarmUs = 0;
  int firstWarmIterations = 0;
  std::vector<double> objective, primalInfeasibility;  // the answers, for app::checkAnswers
  app::AnswerCheck answers;                            // filled by checkAllAnswers
};

using bench::LpTrace;

CaseResult runCase(const LpTrace& tr, const std::string& solver, lp::TrackingFormulation form,
                   int replays) {
  const bench::ReplayCosts c =
      bench::replayTrace(tr, solver, form, /*warm=*/true, static_cast<int>(tr.p.size()) - 1,
                         replays);
  const int S = static_cast<int>(c.solveUs.size());
  CaseResult res;
  res.plant = tr.plant;
  res.solver = solver;
  res.form = lp::toString(form);
  res.n = tr.n;
  res.samples = S;
  res.replays = replays;
  res.nonOptimal = c.nonOptimal;
  const int worst =
      static_cast<int>(std::max_element(c.solveUs.begin(), c.solveUs.end()) - c.solveUs.begin());
  res.maxUs = c.solveUs[worst];
  res.sampleAtMax = worst + 1;
  res.rawMaxUs = *std::max_element(c.rawSolveUs.begin(), c.rawSolveUs.end());
  res.maxIterations = *std::max_element(c.iterations.begin(), c.iterations.end());
  res.medianUs = app::quantile(c.solveUs, 0.5);
  res.p99Us = app::quantile(c.solveUs, 0.99);
  res.iterationsAtMax = c.iterations[worst];
  res.twinsAtMax = c.twinExchanges[worst];
  res.refactorsAtMax = c.refactorizations[worst];
  res.firstWarmUs = c.solveUs[0];
  res.firstWarmIterations = c.iterations[0];
  res.objective = c.objective;
  res.primalInfeasibility = c.primalInfeasibility;
  if (std::getenv("LPCTL_BENCH_WORST_DUMP")) {
    for (int i = 0; i < S; ++i)
      if (c.solveUs[i] > 5.0 * res.medianUs)
        std::fprintf(stderr, "%s %s n=%d %s sample %d: %.2f us, %d pivots, %d twins, %d refactors\n",
                     tr.plant.c_str(), solver.c_str(), tr.n, res.form.c_str(), i + 1,
                     c.solveUs[i], c.iterations[i], c.twinExchanges[i], c.refactorizations[i]);
  }
  return res;
}

void writeOutputs(const std::vector<CaseResult>& results) {
  const std::filesystem::path dir = bench::outputDir();
  std::ostringstream csv, json;
  csv << "plant,solver,n,form,samples,replays,median_us,p99_us,max_us,max_over_median,raw_max_us,"
         "sample_at_max,iterations_at_max,twin_exchanges_at_max,refactorizations_at_max,"
         "max_iterations,first_warm_us,first_warm_iterations,non_optimal,answers_checked,answers_failing,"
         "worst_primal_infeasibility,worst_objective_gap,worst_answer_sample\n";
  json << "{\n  \"worst_case\": [\n";
  for (std::size_t i = 0; i < results.size(); ++i) {
    const CaseResult& r = results[i];
    const double ratio = r.maxUs / r.medianUs;
    csv << r.plant << ',' << r.solver << ',' << r.n << ',' << r.form << ',' << r.samples << ',' << r.replays << ','
        << r.medianUs << ',' << r.p99Us << ',' << r.maxUs << ',' << ratio << ',' << r.rawMaxUs
        << ',' << r.sampleAtMax << ',' << r.iterationsAtMax << ',' << r.twinsAtMax << ','
        << r.refactorsAtMax << ',' << r.maxIterations << ',' << r.firstWarmUs << ','
        << r.firstWarmIterations << ',' << r.nonOptimal << ',' << r.answers.checked << ','
        << r.answers.failing << ',' << r.answers.worstPrimal << ',';
    if (!std::isnan(r.answers.worstObjectiveGap)) csv << r.answers.worstObjectiveGap;
    csv << ',' << r.answers.worstSample << "\n";
    json << "    {\"plant\": \"" << r.plant << "\", \"solver\": \"" << r.solver << "\", \"n\": " << r.n << ", \"form\": \"" << r.form
         << "\", \"samples\": " << r.samples << ", \"replays\": " << r.replays
         << ", \"median_us\": " << r.medianUs << ", \"p99_us\": " << r.p99Us
         << ", \"max_us\": " << r.maxUs << ", \"max_over_median\": " << ratio
         << ", \"raw_max_us\": " << r.rawMaxUs << ", \"sample_at_max\": " << r.sampleAtMax
         << ", \"iterations_at_max\": " << r.iterationsAtMax
         << ", \"twin_exchanges_at_max\": " << r.twinsAtMax
         << ", \"refactorizations_at_max\": " << r.refactorsAtMax
         << ", \"max_iterations\": " << r.maxIterations << ", \"first_warm_us\": " << r.firstWarmUs
         << ", \"first_warm_iterations\": " << r.firstWarmIterations
         << ", \"non_optimal\": " << r.nonOptimal << ", \"answers_checked\": " << r.answers.checked
         << ", \"answers_failing\": " << r.answers.failing
         << ", \"worst_primal_infeasibility\": ";
    if (std::isfinite(r.answers.worstPrimal)) json << r.answers.worstPrimal;
    else json << "null";  // a NaN in the answer
    json << ", \"worst_objective_gap\": ";
    if (std::isnan(r.answers.worstObjectiveGap)) json << "null";
    else json << r.answers.worstObjectiveGap;
    json << ", \"worst_answer_sample\": " << r.answers.worstSample << "}" << (i + 1 < results.size() ? "," : "")
         << "\n";
  }
  json << "  ]\n}\n";
  bench::writeAtomically(dir / "bench_worst_case.csv", csv.str(), "bench_worst_case");
  bench::writeAtomically(dir / "bench_worst_case.json", json.str(), "bench_worst_case");
  std::cout << "wrote " << (dir / "bench_worst_case.csv").string() << " and "
            << (dir / "bench_worst_case.json").string() << "\n";
}

std::vector<CaseResult> gResults;
// Each case's answers against the in-house simplex's of the same plant, n and form; warns on failures.
void checkAllAnswers(std::vector<CaseResult>& results) {
  bench::checkAnswersAgainstInHouse(
      results,
      [](const CaseResult& a, const CaseResult& b) {
        return a.plant == b.plant && a.n == b.n && a.form == b.form;
      },
      [](const CaseResult& r) {
        return r.plant + " n=" + std::to_string(r.n) + " " + r.form + " " + r.solver;
      });
}

// "arm" or a chain order; recorded once per process.
const LpTrace& traceFor(const std::string& plant, int samples) {
  static std::map<std::string, LpTrace> cache;
  auto it = cache.find(plant);
  if (it != cache.end()) return it->second;
  LpTrace t = plant == "arm" ? bench::recordArmTrace(samples)
                              : bench::recordChainTrace(std::atoi(plant.c_str()), samples);
  return cache.emplace(plant, std::move(t)).first->second;
}

void worstCaseBenchmark(benchmark::State& state, std::string solver, std::string plant,
                        lp::TrackingFormulation form, int samples, int replays) {
  const LpTrace& tr = traceFor(plant, samples);
  CaseResult r;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    r = runCase(tr, solver, form, replays);
    state.SetIterationTime(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  state.counters["median_us"] = r.medianUs;
  state.counters["p99_us"] = r.p99Us;
  state.counters["max_us"] = r.maxUs;
  state.counters["max_over_median"] = r.maxUs / r.medianUs;
  state.counters["sample_at_max"] = r.sampleAtMax;
  state.counters["iter_at_max"] = r.iterationsAtMax;
  state.counters["twins_at_max"] = r.twinsAtMax;
  state.counters["raw_max_us"] = r.rawMaxUs;
  state.counters["non_optimal"] = r.nonOptimal;
  gResults.push_back(r);
}

void printTable(const std::vector<CaseResult>& results, int samples, int replays) {
  std::cout << "\nPer-sample solve time over " << samples << " warm samples (min over " << replays
            << " replays per sample; steady state = every warm sample, i.e. samples 1.." << samples
            << ")\n";
  std::cout << "plant  solver   n     form      median us   p99 us    max us  max/median  at sample "
               "(pivots, twin exchanges, refactorisations)  raw max us  first warm us (pivots)\n";
  for (const CaseResult& r : results)
    std::cout << std::left << std::setw(6) << r.plant << " " << std::setw(8) << r.solver << " "
              << std::setw(5) << r.n << " "
              << std::setw(9) << r.form << std::right << std::fixed << std::setprecision(2)
              << std::setw(10) << r.medianUs << std::setw(9) << r.p99Us << std::setw(10)
              << r.maxUs << std::setw(11) << r.maxUs / r.medianUs << "  " << std::setw(9)
              << r.sampleAtMax << " (" << r.iterationsAtMax << ", "
              << (r.solver == "simplex" ? std::to_string(r.twinsAtMax) + ", " +
                                              std::to_string(r.refactorsAtMax)
                                        : std::string("n/a"))
              << ")" << std::setw(12) << r.rawMaxUs << std::setw(12)
              << r.firstWarmUs << " (" << r.firstWarmIterations << ")\n";
}

}  // namespace

int main(int argc, char** argv) {
  lp::registerReferenceSolvers();
  benchmark::Initialize(&argc, argv);
  const int samples = envInt("LPCTL_BENCH_WORST_SAMPLES", 6283);
  const int replays = envInt("LPCTL_BENCH_WORST_REPLAYS", 3);
  const std::vector<std::string> plants =
      envList("LPCTL_BENCH_WORST_PLANTS", {"50", "400", "1000", "arm"});
  const std::vector<std::string> solvers =
      envList("LPCTL_BENCH_WORST_SOLVERS", lp::availableSolvers());
  for (const std::string& plant : plants)
    for (const std::string& solver : solvers)
      for (auto form : {lp::TrackingFormulation::kStandard, lp::TrackingFormulation::kCompact}) {
        const std::string name = "worst_case/" + solver + "/" +
                                 (plant == "arm" ? plant : "chain" + plant) + "/" +
                                 lp::toString(form);
        benchmark::RegisterBenchmark(name.c_str(), worstCaseBenchmark, solver, plant, form,
                                     samples, replays)
            ->Iterations(1)
            ->UseManualTime()
            ->Unit(benchmark::kMillisecond);
      }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  checkAllAnswers(gResults);
  printTable(gResults, samples, replays);
  writeOutputs(gResults);
  return 0;
}
