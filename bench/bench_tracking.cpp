// bench_tracking — per-sample cost of the tracking LP on the chain, for every solver, and the
// closed-loop real-time factor of the chain (n = 1000) and the arm.
//
// Outline
// 1. Traces: for each order n the chain closed loop (LP controller, in-house simplex, compact form,
//    x_d(k) target, u_max = 10, 1 ms) is run once and the per-sample LP data (free response p and
//    target x_t) recorded. Every solver then replays the same trace, so all see identical LPs.
// 2. solve/<solver>/n:<n>/<form>/<warm|cold>: replays samples 1..S of the trace through one
//    lp::TrackingLp (sample 0, the solve from the slack basis, is done untimed first); warm runs
//    do R such replays, each through a fresh TrackingLp (identical LPs and pivots), and a
//    sample's time is its minimum over them (the first replay alone is kept as "raw"); see
//    bench::replayTrace. One benchmark iteration = all replays; its time = the sum of the whole
//    TrackingLp::solve calls (data update + solve + tie-break); counters give the
//    solver's own solve time (median/p99/max, µs), iterations, and heap allocations per sample
//    counted by the malloc hook below. Cold = fresh problem loaded + solved from the slack basis
//    every sample (the report's set-up); its time includes the load.
// 3. closed_loop/chain1000/<solver> and closed_loop/arm/<solver>: the full loop (reference, plant
//    model, controller, Simbody step, recording into preallocated storage) with the time split;
//    closed_loop/<plant>-simbody-integrator/simplex: the same with Simbody's own
//    RungeKuttaMersonIntegrator instead of the project's stepper (same method and results).
// 4. After the run: output/bench_tracking.csv, output/bench_tracking.json, and a ratio table
//    (in-house / GLPK and in-house / CLP, median and p99 of the solver's solve time) on stdout.
//
// Defaults keep the run short: S = 1000 warm samples (the performance issue's minimum), 20 cold
// samples, R = 3 replays. Environment: LPCTL_BENCH_SAMPLES, LPCTL_BENCH_COLD_SAMPLES,
// LPCTL_BENCH_REPLAYS, LPCTL_BENCH_OUT (folder, default "output"). Standard Google Benchmark flags (e.g. --benchmark_filter) apply.
//
// glibc's allocator is configured for long-running processes (no trimming, no mmap for big
// blocks), which GLPK needs to perform at its best (shared/simplex-notes.md); every solver runs
// in the same configuration.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "app/control/LpController.h"
#include "bench/BenchSupport.h"
#include "bench/LpTraces.h"
#include "app/studies/RuntimeStudy.h"
#include "dynamics/IntegratorChain.h"
#include "dynamics/TwoLinkArm.h"
#include "lp/reference/ReferenceSolvers.h"
#include "lp/solver/Solver.h"
#include "lp/tracking/TrackingLp.h"
#include "trajectories/Sinusoid.h"
#include "trajectories/TaskCircle.h"

// ---- Counting malloc hook (tests/support/CountingMalloc.h; GLPK allocates with malloc, CLP and
// the in-house code with operator new, which calls malloc) ------------------------------------
#include "tests/support/CountingMalloc.h"
using lpctl_support::gAllocations;

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kDt = bench::kChainDt;  // s
const int kOrders[] = {50, 100, 200, 400, 600, 800, 1000};

using bench::envInt;
int warmSamples() { return envInt("LPCTL_BENCH_SAMPLES", 1000); }
int coldSamples() { return envInt("LPCTL_BENCH_COLD_SAMPLES", 20); }
int warmReplays() { return envInt("LPCTL_BENCH_REPLAYS", 3); }

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

using bench::chainSettings;

// ---- 1. Traces (bench/LpTraces.h) ----------------------------------------------------------
const bench::LpTrace& chainTrace(int n) {
  static std::map<int, bench::LpTrace> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  const int samples = std::max(warmSamples(), coldSamples());
  return cache.emplace(n, bench::recordChainTrace(n, samples)).first->second;
}

// ---- 2. Per-sample solves ------------------------------------------------------------------
struct SolveResult {
  std::string solver, form;
  int n = 0, numCols = 0, numRows = 0;
  bool warm = true;
  int samples = 0;
  int replays = 1;
  // Solver's solve (cold: load + solve), per sample the minimum over the replays ...
  double medianUs = 0, p99Us = 0, maxUs = 0;
  // ... and as measured in the first replay alone (with operating-system noise).
  double rawMedianUs = 0, rawP99Us = 0, rawMaxUs = 0;
  double totalMedianUs = 0, totalP99Us = 0;         // whole TrackingLp::solve call
  double updateMedianUs = 0, updateP99Us = 0;       // in-place data update (solver setters)
  double meanIterations = 0;
  int iterationsAtMax = 0, sampleAtMax = 0, maxIterations = 0;
  double allocationsPerSample = 0;
  int nonOptimal = 0;
  // Worst-case diagnosis: samples slower than 3× the median, and how many of them pivoted (the
  // rest are refactorisations, cache or scheduling effects).
  int slowSamples = 0, slowWithPivots = 0;
};
std::vector<SolveResult> gSolveResults;

void solveBenchmark(benchmark::State& state, std::string solver, int n,
                    lp::TrackingFormulation form, bool warm) {
  const bench::LpTrace& tr = chainTrace(n);
  const int S = warm ? warmSamples() : coldSamples();
  // Warm: 3 replays through fresh TrackingLps, per-sample minimum as the solver's cost, the first
  // replay as the raw figures (bench/LpTraces.h). Cold solves take milliseconds: one replay.
  const int replays = warm ? warmReplays() : 1;
  bench::ReplayCosts c;
  for (auto _ : state) {
    c = bench::replayTrace(tr, solver, form, warm, S, replays,
                           [] { return gAllocations.load(std::memory_order_relaxed); });
    state.SetIterationTime(c.callSeconds);
  }
  const std::vector<double>& solveUs = c.solveUs;
  const std::vector<int>& iterations = c.iterations;
  SolveResult r;
  r.solver = solver;
  r.form = lp::toString(form);
  r.n = n;
  r.numCols = c.numCols;
  r.numRows = c.numRows;
  r.warm = warm;
  r.samples = static_cast<int>(solveUs.size());
  r.replays = c.replays;
  r.medianUs = app::quantile(solveUs, 0.5);
  r.p99Us = app::quantile(solveUs, 0.99);
  r.maxUs = app::quantile(solveUs, 1.0);
  r.rawMedianUs = app::quantile(c.rawSolveUs, 0.5);
  r.rawP99Us = app::quantile(c.rawSolveUs, 0.99);
  r.rawMaxUs = app::quantile(c.rawSolveUs, 1.0);
  r.totalMedianUs = app::quantile(c.rawCallUs, 0.5);
  r.totalP99Us = app::quantile(c.rawCallUs, 0.99);
  r.updateMedianUs = app::quantile(c.rawUpdateUs, 0.5);
  r.updateP99Us = app::quantile(c.rawUpdateUs, 0.99);
  r.meanIterations = std::accumulate(iterations.begin(), iterations.end(), 0.0) / r.samples;
  r.sampleAtMax = static_cast<int>(std::max_element(solveUs.begin(), solveUs.end()) - solveUs.begin()) + 1;
  r.iterationsAtMax = iterations[r.sampleAtMax - 1];
  r.maxIterations = *std::max_element(iterations.begin(), iterations.end());
  r.allocationsPerSample =
      static_cast<double>(c.allocations) / (static_cast<double>(r.samples) * c.replays);
  r.nonOptimal = c.nonOptimal;
  for (std::size_t i = 0; i < solveUs.size(); ++i)
    if (solveUs[i] > 3.0 * r.medianUs) {
      ++r.slowSamples;
      if (iterations[i] > 0) ++r.slowWithPivots;
    }
  state.counters["slow_samples"] = r.slowSamples;
  state.counters["slow_with_pivots"] = r.slowWithPivots;
  state.counters["N"] = r.numCols;
  state.counters["M"] = r.numRows;
  state.counters["median_us"] = r.medianUs;
  state.counters["p99_us"] = r.p99Us;
  state.counters["raw_p99_us"] = r.rawP99Us;
  state.counters["max_us"] = r.maxUs;
  state.counters["total_median_us"] = r.totalMedianUs;
  state.counters["update_median_us"] = r.updateMedianUs;
  state.counters["mean_iter"] = r.meanIterations;
  state.counters["iter_at_max"] = r.iterationsAtMax;
  state.counters["allocs_per_sample"] = r.allocationsPerSample;
  state.counters["non_optimal"] = r.nonOptimal;
  // Google Benchmark may call the function more than once (e.g. repetitions): keep the last.
  auto same = [&](const SolveResult& o) {
    return o.solver == r.solver && o.form == r.form && o.n == r.n && o.warm == r.warm;
  };
  gSolveResults.erase(std::remove_if(gSolveResults.begin(), gSolveResults.end(), same),
                      gSolveResults.end());
  gSolveResults.push_back(r);
}

// ---- 3. Closed loops -----------------------------------------------------------------------
struct LoopResult {
  std::string plant, solver;
  int samples = 0;
  double wallSeconds = 0, realTimeFactor = 0;
  double referenceS = 0, modelS = 0, controlS = 0, stepS = 0, recordS = 0;  // s, totals
  double lpSolveS = 0;   // s, the solver's own share of controlS
  double lpUpdateS = 0;  // s, TrackingLp's in-place data update, part of controlS
  double allocationsPerSample = 0;
  // Steady-state allocations per sample by phase (sample 0 excluded).
  double allocReference = 0, allocModel = 0, allocControl = 0, allocStep = 0;
};
std::vector<LoopResult> gLoopResults;

template <class PlantT, class RefT>
LoopResult closedLoop(const std::string& plantName, PlantT& plant, const RefT& ref,
                      app::LpController& c, int samples) {
  const int n = plant.numStates(), r = plant.numInputs();
  // Touched before the loop so that recording measures copies, not first-touch page faults.
  Eigen::MatrixXd xRec = Eigen::MatrixXd::Zero(n, samples + 1);
  Eigen::MatrixXd uRec = Eigen::MatrixXd::Zero(r, samples + 1);
  Eigen::VectorXd xd, xdNext, u(r);
  ref.evaluate(0.0, &xd);
  plant.reset(xd, 0.0);
  dynamics::LinearModel model;
  LoopResult res;
  res.plant = plantName;
  res.samples = samples;
  long allocations = 0;
  long aRef = 0, aModel = 0, aControl = 0, aStep = 0;
  auto allocs = [] { return gAllocations.load(std::memory_order_relaxed); };
  const auto start = Clock::now();
  for (int k = 0; k <= samples; ++k) {
    const long a0 = allocs();
    const auto t0 = Clock::now();
    ref.evaluate(plant.time(), &xd);
    ref.evaluate(plant.time() + kDt, &xdNext);
    const auto t1 = Clock::now();
    const long a1 = allocs();
    plant.model(&model);
    const auto t2 = Clock::now();
    const long a2 = allocs();
    app::ControlInput in;
    in.t = plant.time();
    in.x = &plant.state();
    in.xd = &xd;
    in.xdNext = &xdNext;
    in.model = &model;
    in.dt = kDt;
    const app::ControlStats st = c.control(in, &u);
    const auto t3 = Clock::now();
    const long a3 = allocs();
    xRec.col(k) = plant.state();
    uRec.col(k) = u;
    const auto t4 = Clock::now();
    const long a4 = allocs();
    if (k < samples) plant.step(u);
    const auto t5 = Clock::now();
    if (k > 0) {
      allocations += allocs() - a0;
      aRef += a1 - a0;
      aModel += a2 - a1;
      aControl += a3 - a2;
      aStep += allocs() - a4;
    }
    res.lpUpdateS += c.lastSolution().updateMicros * 1e-6;
    res.referenceS += seconds(t0, t1);
    res.modelS += seconds(t1, t2);
    res.controlS += seconds(t2, t3);
    res.recordS += seconds(t3, t4);
    res.stepS += seconds(t4, t5);
    res.lpSolveS += st.solveMicros * 1e-6;
  }
  res.wallSeconds = seconds(start, Clock::now());
  res.realTimeFactor = samples * kDt / res.wallSeconds;
  res.allocationsPerSample = static_cast<double>(allocations) / samples;
  res.allocReference = static_cast<double>(aRef) / samples;
  res.allocModel = static_cast<double>(aModel) / samples;
  res.allocControl = static_cast<double>(aControl) / samples;
  res.allocStep = static_cast<double>(aStep) / samples;
  benchmark::DoNotOptimize(xRec.data());
  benchmark::DoNotOptimize(uRec.data());
  return res;
}

void reportLoop(benchmark::State& state, LoopResult res, const std::string& solver) {
  res.solver = solver;
  state.SetIterationTime(res.wallSeconds);
  state.counters["real_time_factor"] = res.realTimeFactor;
  state.counters["plant_step_us"] = res.stepS / res.samples * 1e6;
  state.counters["model_us"] = res.modelS / res.samples * 1e6;
  state.counters["control_us"] = res.controlS / res.samples * 1e6;
  state.counters["lp_solve_us"] = res.lpSolveS / res.samples * 1e6;
  state.counters["lp_update_us"] = res.lpUpdateS / res.samples * 1e6;
  state.counters["allocs_control"] = res.allocControl;
  state.counters["allocs_plant_step"] = res.allocStep;
  state.counters["allocs_model"] = res.allocModel;
  state.counters["reference_us"] = res.referenceS / res.samples * 1e6;
  state.counters["record_us"] = res.recordS / res.samples * 1e6;
  state.counters["allocs_per_sample"] = res.allocationsPerSample;
  gLoopResults.push_back(res);
}

// The plant's integrator: the project's stepper (default) or, for a same-process comparison,
// Simbody's own RungeKuttaMersonIntegrator (same method, allocates per step).
dynamics::IntegratorSettings integratorSettings(dynamics::IntegratorMethod method) {
  dynamics::IntegratorSettings s;
  s.sampleTime = kDt;
  s.method = method;
  return s;
}
std::string loopName(const std::string& plant, dynamics::IntegratorMethod method) {
  return method == dynamics::IntegratorMethod::kSimbodyRungeKuttaMerson
             ? plant + "-simbody-integrator"
             : plant;
}

void chainLoopBenchmark(benchmark::State& state, std::string solver,
                        dynamics::IntegratorMethod method) {
  const int n = 1000, samples = envInt("LPCTL_BENCH_LOOP_SAMPLES", 1000);
  for (auto _ : state) {
    dynamics::IntegratorChain plant(n, integratorSettings(method));
    trajectories::SinusoidStack ref(trajectories::Sinusoid(5.0, 1.0), n);
    app::LpController c(chainSettings(n, solver, lp::TrackingFormulation::kCompact), n, 1);
    reportLoop(state, closedLoop(loopName("chain1000", method), plant, ref, c, samples), solver);
  }
}

void armLoopBenchmark(benchmark::State& state, std::string solver,
                      dynamics::IntegratorMethod method) {
  const int samples = envInt("LPCTL_BENCH_LOOP_SAMPLES", 1000) * 2;
  for (auto _ : state) {
    dynamics::TwoLinkArm plant({}, integratorSettings(method));
    trajectories::ArmCircleReference ref(trajectories::CircleSpec{}, trajectories::ArmGeometry{},
                                         trajectories::ElbowBranch::kPositive, 6.283185307179586);
    app::LpController c(bench::armSettings(solver), 4, 2);
    reportLoop(state, closedLoop(loopName("arm", method), plant, ref, c, samples), solver);
  }
}

// ---- 4. Output -----------------------------------------------------------------------------
const SolveResult* find(const std::string& solver, int n, const std::string& form, bool warm) {
  for (const auto& r : gSolveResults)
    if (r.solver == solver && r.n == n && r.form == form && r.warm == warm) return &r;
  return nullptr;
}

void writeOutputs() {
  const std::filesystem::path dir = bench::outputDir();
  std::ostringstream csv, json;
  csv << "kind,solver,n,form,warm,N,M,samples,median_us,p99_us,max_us,total_median_us,"
         "total_p99_us,update_median_us,update_p99_us,mean_iterations,max_iterations,iterations_at_max,allocations_per_sample,"
         "non_optimal,slow_samples,slow_with_pivots,real_time_factor,plant_step_us,model_us,control_us,lp_solve_us,record_us,"
         "replays,raw_median_us,raw_p99_us,raw_max_us\n";
  json << "{\n  \"solve\": [\n";
  for (std::size_t i = 0; i < gSolveResults.size(); ++i) {
    const SolveResult& r = gSolveResults[i];
    csv << "solve," << r.solver << ',' << r.n << ',' << r.form << ',' << (r.warm ? 1 : 0) << ','
        << r.numCols << ',' << r.numRows << ',' << r.samples << ',' << r.medianUs << ','
        << r.p99Us << ',' << r.maxUs << ',' << r.totalMedianUs << ',' << r.totalP99Us << ','
        << r.updateMedianUs << ',' << r.updateP99Us << ',' << r.meanIterations << ',' << r.maxIterations << ',' << r.iterationsAtMax << ','
        << r.allocationsPerSample << ',' << r.nonOptimal << ',' << r.slowSamples << ','
        << r.slowWithPivots << ",,,,,,," << r.replays << ',' << r.rawMedianUs << ','
        << r.rawP99Us << ',' << r.rawMaxUs << "\n";
    json << "    {\"solver\": \"" << r.solver << "\", \"n\": " << r.n << ", \"form\": \"" << r.form
         << "\", \"warm\": " << (r.warm ? "true" : "false") << ", \"N\": " << r.numCols
         << ", \"M\": " << r.numRows << ", \"samples\": " << r.samples
         << ", \"median_us\": " << r.medianUs << ", \"p99_us\": " << r.p99Us
         << ", \"max_us\": " << r.maxUs << ", \"total_median_us\": " << r.totalMedianUs
         << ", \"total_p99_us\": " << r.totalP99Us
         << ", \"update_median_us\": " << r.updateMedianUs << ", \"update_p99_us\": " << r.updateP99Us << ", \"mean_iterations\": " << r.meanIterations
         << ", \"max_iterations\": " << r.maxIterations
         << ", \"iterations_at_max\": " << r.iterationsAtMax
         << ", \"allocations_per_sample\": " << r.allocationsPerSample
         << ", \"non_optimal\": " << r.nonOptimal << ", \"slow_samples\": " << r.slowSamples
         << ", \"slow_with_pivots\": " << r.slowWithPivots << ", \"replays\": " << r.replays
         << ", \"raw_median_us\": " << r.rawMedianUs << ", \"raw_p99_us\": " << r.rawP99Us
         << ", \"raw_max_us\": " << r.rawMaxUs << "}"
         << (i + 1 < gSolveResults.size() ? "," : "") << "\n";
  }
  json << "  ],\n  \"closed_loop\": [\n";
  for (std::size_t i = 0; i < gLoopResults.size(); ++i) {
    const LoopResult& r = gLoopResults[i];
    const double per = 1e6 / r.samples;
    csv << "closed_loop," << r.solver << ',' << r.plant << ",compact,1,,," << r.samples
        << ",,,,,,,,,,," << r.allocationsPerSample << ",,,," << r.realTimeFactor << ','
        << r.stepS * per << ',' << r.modelS * per << ',' << r.controlS * per << ','
        << r.lpSolveS * per << ',' << r.recordS * per << ",,,,\n";
    json << "    {\"plant\": \"" << r.plant << "\", \"solver\": \"" << r.solver
         << "\", \"samples\": " << r.samples << ", \"real_time_factor\": " << r.realTimeFactor
         << ", \"plant_step_us\": " << r.stepS * per << ", \"model_us\": " << r.modelS * per
         << ", \"control_us\": " << r.controlS * per << ", \"lp_solve_us\": " << r.lpSolveS * per
         << ", \"reference_us\": " << r.referenceS * per << ", \"record_us\": " << r.recordS * per
         << ", \"allocations_per_sample\": " << r.allocationsPerSample << "}"
         << (i + 1 < gLoopResults.size() ? "," : "") << "\n";
  }
  json << "  ]\n}\n";
  bench::writeAtomically(dir / "bench_tracking.csv", csv.str(), "bench_tracking");
  bench::writeAtomically(dir / "bench_tracking.json", json.str(), "bench_tracking");

  // Ratio table: in-house / reference, solver's solve time.
  std::ostringstream t;
  t << std::fixed << std::setprecision(3);
  t << "\nRatios in-house simplex / reference solver (per-sample solve time; < 1 = in-house faster)\n";
  t << "(each sample's time: minimum over the replays, every solver alike; raw p99 = first replay alone,\n"
       " with operating-system noise, / the faster reference's raw p99; whole call = data update + solve +\n"
       " tie-break, simplex, median us; allocations per steady-state sample)\n";
  t << "   n  form      start  simplex med/p99 us   /glpk med  /glpk p99   /clp med   /clp p99  raw p99 us (ratio)  whole call  allocs/sample (simplex, glpk, clp)\n";
  for (int n : kOrders)
    for (const char* form : {"standard", "compact"})
      for (bool warm : {true, false}) {
        const SolveResult* s = find("simplex", n, form, warm);
        if (!s) continue;
        const SolveResult* g = find("glpk", n, form, warm);
        const SolveResult* c = find("clp", n, form, warm);
        auto ratio = [](double a, const SolveResult* b, bool p99) {
          if (!b) return std::string("      -");
          std::ostringstream o;
          o << std::fixed << std::setprecision(3) << std::setw(9) << a / (p99 ? b->p99Us : b->medianUs);
          return o.str();
        };
        t << std::setw(5) << n << "  " << std::left << std::setw(9) << form << " "
          << std::setw(5) << (warm ? "warm" : "cold") << std::right << "  " << std::setw(8)
          << std::setprecision(2) << s->medianUs << " / " << std::setw(8) << s->p99Us
          << std::setprecision(3) << "  " << ratio(s->medianUs, g, false) << "  "
          << ratio(s->p99Us, g, true) << "  " << ratio(s->medianUs, c, false) << "  "
          << ratio(s->p99Us, c, true) << "  " << std::setw(9) << std::setprecision(2)
          << s->rawP99Us << " (" << std::setprecision(3)
          << (g && c ? s->rawP99Us / std::min(g->rawP99Us, c->rawP99Us) : 0.0) << ")"
          << "  " << std::setw(10) << std::setprecision(2)
          << s->totalMedianUs << std::setprecision(3) << "  " << s->allocationsPerSample << ", "
          << (g ? g->allocationsPerSample : -1) << ", " << (c ? c->allocationsPerSample : -1)
          << "\n";
      }
  for (const LoopResult& r : gLoopResults)
    t << "closed loop " << r.plant << " (" << r.solver << "): " << std::setprecision(1)
      << r.realTimeFactor << "x real time; per sample: plant step " << r.stepS / r.samples * 1e6
      << " us, model " << r.modelS / r.samples * 1e6 << " us, controller "
      << r.controlS / r.samples * 1e6 << " us (LP solve " << r.lpSolveS / r.samples * 1e6
      << " us, LP data update " << r.lpUpdateS / r.samples * 1e6 << " us), reference "
      << r.referenceS / r.samples * 1e6 << " us, recording " << r.recordS / r.samples * 1e6
      << " us; allocations per sample " << r.allocationsPerSample << " (reference "
      << r.allocReference << ", model " << r.allocModel << ", controller " << r.allocControl
      << ", plant step " << r.allocStep << ")\n";
  std::cout << t.str();
  bench::writeAtomically(dir / "bench_tracking_ratios.txt", t.str(), "bench_tracking");
}

}  // namespace

int main(int argc, char** argv) {
  // Long-running-process allocator settings (see the outline), as runtime-study and bench_horizon.
  app::setAllocatorForTiming();

  lp::registerReferenceSolvers();
  benchmark::Initialize(&argc, argv);
  const std::vector<std::string> solvers = lp::availableSolvers();
  for (const std::string& solver : solvers)
    for (int n : kOrders)
      for (auto form : {lp::TrackingFormulation::kStandard, lp::TrackingFormulation::kCompact})
        for (bool warm : {true, false}) {
          const std::string name = "solve/" + solver + "/n:" + std::to_string(n) + "/" +
                                   lp::toString(form) + "/" + (warm ? "warm" : "cold");
          benchmark::RegisterBenchmark(name.c_str(), solveBenchmark, solver, n, form, warm)
              ->Iterations(1)
              ->UseManualTime()
              ->Unit(benchmark::kMicrosecond);
        }
  using dynamics::IntegratorMethod;
  for (const std::string& solver : solvers) {
    // Simbody's integrator only with the in-house solver: the comparison is about the plant.
    for (IntegratorMethod method :
         {IntegratorMethod::kRungeKuttaMerson, IntegratorMethod::kSimbodyRungeKuttaMerson}) {
      if (method == IntegratorMethod::kSimbodyRungeKuttaMerson && solver != "simplex") continue;
      benchmark::RegisterBenchmark(
          ("closed_loop/" + loopName("chain1000", method) + "/" + solver).c_str(),
          chainLoopBenchmark, solver, method)
          ->Iterations(1)
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark(("closed_loop/" + loopName("arm", method) + "/" + solver).c_str(),
                                   armLoopBenchmark, solver, method)
          ->Iterations(1)
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond);
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  writeOutputs();
  return 0;
}
