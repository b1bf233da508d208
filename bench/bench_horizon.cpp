// bench_horizon — per-sample warm solve time of the receding-horizon LP (issue 10), in-house
// simplex against GLPK and CLP on identical LP sequences.
//
// Each case (scenario, horizon H) is recorded once as a closed loop under the in-house controller
// (bench/HorizonTraces.h) and replayed R times per solver through fresh lp::HorizonLps:
// sample 0 (from the slack basis) untimed, samples 1..S warm, each solver warm-started its own way
// through the lp::Solver adapters (GLPK and CLP keep their basis and factorisation between
// calls, as in bench_tracking). A sample's time is its minimum over the replays (the LPs and the
// pivots are identical in every replay); reported: median and p99 over samples 1..S, max, mean
// pivots, and the in-house / min(GLPK, CLP) ratios of median and p99 (issue 10's target: ≤ 0.1).
//
// Scenario set-ups (bench/HorizonTraces.h) use the defaults documented there; env overrides:
//   LPCTL_BENCH_HORIZON_CASES    comma list of scenario:H (default mass-offset:50,mass-offset:200,
//                                arm-offset:50,arm-wall:50)
//   LPCTL_BENCH_HORIZON_SAMPLES  S (default 6283: 2π s at 1 ms)
//   LPCTL_BENCH_HORIZON_REPLAYS  R (default 3)
//   LPCTL_BENCH_HORIZON_SOLVERS  comma list (default simplex,glpk,clp as available)
//   LPCTL_BENCH_HORIZON_FACTORED 1 (default): the arm with factored inputs (accelerations), 0: Δ
//   LPCTL_BENCH_HORIZON_DTPRED, _DISCRETIZATION, _SOFT: override the prediction step (s), the
//                                discretisation (euler, zoh) and the soft-bound weight
//   LPCTL_BENCH_HORIZON_DUMP     factor f: print samples slower than f × median to stderr
//   LPCTL_BENCH_OUT              results folder (default output): bench_horizon.{csv,json}
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "app/studies/RuntimeStudy.h"
#include "bench/BenchSupport.h"
#include "bench/HorizonTraces.h"
#include "lp/reference/ReferenceSolvers.h"

namespace {

struct CaseResult {
  std::string scenario, solver;
  int horizon = 0, samples = 0, replays = 0, numCols = 0, numRows = 0, nonOptimal = 0;
  double medianUs = 0, p99Us = 0, maxUs = 0, meanPivots = 0, meanRefactors = 0;
  double medianUpdateUs = 0, finalError = 0;
};

std::vector<CaseResult> gResults;

// The scenario defaults (see the README's horizon section for why these values).
bench::HorizonSettings settingsFor(const std::string& scenario, int horizon) {
  bench::HorizonSettings s;
  s.horizon = horizon;
  // Look-ahead rule (bench_horizon_tuning): an offset is corrected only when
  // (H − 1)·w_position·Δt_pred > w_velocity; mass: 49·10·0.01 = 4.9 at H = 50. arm-wall's 5 ms
  // keep the end effector within 1e-4 m of the wall (the excess between prediction nodes and of
  // the linearisation grows with Δt_pred²: 2.2e-4 m at 10 ms, 7.4e-5 m at 5 ms), 49·10·0.005 = 2.45;
  // arm-offset keeps 10 ms (lpctl arm-offset's default).
  if (scenario == "mass-offset") {
    s.dtPred = 1e-2;
    s.weights = Eigen::Vector2d(10.0, 1.0);
  } else {
    s.dtPred = scenario == "arm-wall" ? 5e-3 : 1e-2;
    s.weights = Eigen::Vector4d(10.0, 10.0, 1.0, 1.0);
  }
  if (const char* v = std::getenv("LPCTL_BENCH_HORIZON_DTPRED")) s.dtPred = std::atof(v);
  if (const char* v = std::getenv("LPCTL_BENCH_HORIZON_DISCRETIZATION"))
    s.discretization = lp::parseDiscretization(v);
  if (const char* v = std::getenv("LPCTL_BENCH_HORIZON_SOFT")) s.softStateBoundWeight = std::atof(v);
  if (const char* v = std::getenv("LPCTL_BENCH_HORIZON_FACTORED")) s.factoredInputs = std::atoi(v) != 0;
  return s;
}

const bench::HorizonTrace& traceFor(const std::string& scenario, int horizon, int samples) {
  static std::map<std::string, bench::HorizonTrace> cache;
  const std::string key = scenario + ":" + std::to_string(horizon);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  const bench::HorizonSettings s = settingsFor(scenario, horizon);
  bench::HorizonTrace t = scenario == "mass-offset" ? bench::recordMassOffset(s, samples)
                                                    : bench::recordArm(s, scenario == "arm-wall", samples);
  std::fprintf(stderr, "recorded %s H=%d: %d samples, final-second max error %.3g", scenario.c_str(),
               horizon, samples, t.finalError);
  if (scenario == "arm-wall")
    std::fprintf(stderr, ", max wall excess %.3g m, longest return to the circle %.3f s",
                 t.maxWallExcess, t.maxRecovery);
  std::fprintf(stderr, "\n");
  return cache.emplace(key, std::move(t)).first->second;
}

void horizonBenchmark(benchmark::State& state, std::string solver, std::string scenario,
                      int horizon, int samples, int replays) {
  const bench::HorizonTrace& tr = traceFor(scenario, horizon, samples);
  bench::ReplayCosts c;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    c = bench::replayHorizon(tr, solver, replays);
    state.SetIterationTime(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  CaseResult r;
  r.scenario = scenario;
  r.solver = solver;
  r.horizon = horizon;
  r.samples = static_cast<int>(c.solveUs.size());
  r.replays = replays;
  r.numCols = c.numCols;
  r.numRows = c.numRows;
  r.nonOptimal = c.nonOptimal;
  r.medianUs = app::quantile(c.solveUs, 0.5);
  r.p99Us = app::quantile(c.solveUs, 0.99);
  r.maxUs = *std::max_element(c.solveUs.begin(), c.solveUs.end());
  double pivots = 0, refactors = 0;
  for (int i = 0; i < r.samples; ++i) {
    pivots += c.iterations[i];
    refactors += c.refactorizations[i];
  }
  r.meanPivots = pivots / r.samples;
  r.meanRefactors = refactors / r.samples;
  r.medianUpdateUs = app::quantile(c.rawUpdateUs, 0.5);
  r.finalError = tr.finalError;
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
}

const CaseResult* find(const std::string& scenario, int horizon, const std::string& solver) {
  for (const CaseResult& r : gResults)
    if (r.scenario == scenario && r.horizon == horizon && r.solver == solver)
      return &r;
  return nullptr;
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
  std::cout << "\nIn-house / min(GLPK, CLP) (issue 10 target: <= 0.1 for median and p99)\n";
  for (const CaseResult& r : gResults) {
    if (r.solver != "simplex") continue;
    const CaseResult* g = find(r.scenario, r.horizon, "glpk");
    const CaseResult* c = find(r.scenario, r.horizon, "clp");
    if (!g && !c) continue;
    const double refMedian = std::min(g ? g->medianUs : 1e300, c ? c->medianUs : 1e300);
    const double refP99 = std::min(g ? g->p99Us : 1e300, c ? c->p99Us : 1e300);
    std::cout << std::left << std::setw(12) << r.scenario << std::right << std::setw(4)
              << r.horizon << std::fixed << std::setprecision(3) << "  median " << r.medianUs / refMedian
              << " (" << std::setprecision(2) << r.medianUs << " vs " << refMedian << " us)"
              << std::setprecision(3) << "   p99 " << r.p99Us / refP99 << " ("
              << std::setprecision(2) << r.p99Us << " vs " << refP99 << " us)\n";
  }
}

void writeOutputs() {
  std::ostringstream csv, json;
  csv << "scenario,horizon,solver,N,M,samples,replays,median_us,p99_us,max_us,mean_pivots,"
         "mean_refactorizations,median_update_us,non_optimal,final_error\n";
  json << "{\n  \"horizon\": [\n";
  for (std::size_t i = 0; i < gResults.size(); ++i) {
    const CaseResult& r = gResults[i];
    csv << r.scenario << ',' << r.horizon << ',' << r.solver << ',' << r.numCols
        << ',' << r.numRows << ',' << r.samples << ',' << r.replays << ',' << r.medianUs << ','
        << r.p99Us << ',' << r.maxUs << ',' << r.meanPivots << ',' << r.meanRefactors << ','
        << r.medianUpdateUs << ',' << r.nonOptimal << ',' << r.finalError << "\n";
    json << "    {\"scenario\": \"" << r.scenario << "\", \"horizon\": " << r.horizon
         << ", \"solver\": \"" << r.solver << "\", \"N\": "
         << r.numCols << ", \"M\": " << r.numRows << ", \"samples\": " << r.samples
         << ", \"replays\": " << r.replays << ", \"median_us\": " << r.medianUs
         << ", \"p99_us\": " << r.p99Us << ", \"max_us\": " << r.maxUs
         << ", \"mean_pivots\": " << r.meanPivots
         << ", \"mean_refactorizations\": " << r.meanRefactors
         << ", \"median_update_us\": " << r.medianUpdateUs << ", \"non_optimal\": " << r.nonOptimal
         << ", \"final_error\": " << r.finalError << "}" << (i + 1 < gResults.size() ? "," : "")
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
  lp::registerReferenceSolvers();
  benchmark::Initialize(&argc, argv);
  const int samples = bench::envInt("LPCTL_BENCH_HORIZON_SAMPLES", 6283);
  const int replays = bench::envInt("LPCTL_BENCH_HORIZON_REPLAYS", 3);
  const std::vector<std::string> cases = bench::envList(
      "LPCTL_BENCH_HORIZON_CASES", {"mass-offset:50", "mass-offset:200", "arm-offset:50", "arm-wall:50"});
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
  printTable();
  writeOutputs();
  return 0;
}
