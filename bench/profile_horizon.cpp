// profile_horizon — the horizon LP's no-pivot warm solves under callgrind (issue 20's median
// sample), plus a bitwise fingerprint of every sample's solution.
//
// Records bench_horizon's trace of one case (app::recordStudyTrace, the scenario's defaults,
// dt = 1 ms), replays it once through a fresh lp::HorizonLp (in-house simplex, warm) to classify
// the samples, and replays it again with CALLGRIND_START_INSTRUMENTATION / _STOP around the solve
// call of every sample of the chosen class only. bench_horizon times Simplex::solveInPlace alone
// (HorizonLp::solve's solveMicros), so
//
//   valgrind --tool=callgrind --instr-atstart=no
//       --toggle-collect='lp::Simplex::solveInPlace*' build/bench/profile_horizon
//
// counts exactly the timed instructions of those samples; divide by the printed count. Classes
// (LPCTL_PROFILE_CLASS): "zero" (default: 0 pivots, no refactorisation, the zero-pivot path:
// the median sample), "warm0" (0 pivots, no refactorisation, through kWarmDual), "pivot1" (exactly
// 1 pivot, no refactorisation: the stage crossings, the horizon's commonest pivoting sample),
// "all". The printed class counts put pivot1 samples under "other".
// The FNV-1a hash covers every sample's objective, pivot count and every column's primal value
// (bit patterns): two builds with the same hash returned bitwise the same solutions.
// Environment: LPCTL_PROFILE_CASE (scenario:H, default mass-offset:50), LPCTL_PROFILE_SAMPLES (S,
// default 6283), LPCTL_PROFILE_CLASS, LPCTL_PROFILE_REFACTOR ("P" or "P:F": the replays with
// SolverOptions::refactorAfterPivots = P and refactorAfterPivotsFill = F; the trace itself is
// recorded with the defaults).
// It also prints the update file the zero-pivot samples start from (Simplex::factorSize after
// the sample before; pass 1): its pivot etas and entries (mean, median, p90, max), and the run's
// pivots and refactorisations.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <valgrind/callgrind.h>

#include "app/control/HorizonTrace.h"
#include "app/studies/RuntimeStudy.h"
#include "bench/BenchSupport.h"
#include "lp/simplex/Simplex.h"
#include "lp/tracking/HorizonLp.h"

namespace {

enum class SampleClass { kZero, kWarm0, kOther, kPivot1 };

}  // namespace

int main() {
  const char* caseEnv = std::getenv("LPCTL_PROFILE_CASE");
  const std::string c = caseEnv ? caseEnv : "mass-offset:50";
  const auto colon = c.find(':');
  const std::string scenario = c.substr(0, colon);
  const int horizon = colon == std::string::npos ? 50 : std::atoi(c.c_str() + colon + 1);
  const int S = bench::envInt("LPCTL_PROFILE_SAMPLES", 6283);
  const char* classEnv = std::getenv("LPCTL_PROFILE_CLASS");
  const std::string wanted = classEnv ? classEnv : "zero";

  app::RuntimeStudyOptions o;
  o.scenario = scenario;
  o.samples = S;
  o.dt = 1e-3;
  o.umaxGiven = false;
  app::HorizonTrace tr = app::recordStudyTrace(o, 0, horizon);
  bench::refactorAfterPivotsFromEnv("LPCTL_PROFILE_REFACTOR", &tr.spec.solverOptions);
  std::vector<double> etas, entries;  // at the start of each zero-pivot sample (pass 1)
  long long pivots = 0, refactors = 0;
  lp::FactorSize before;

  std::vector<SampleClass> cls(S + 1, SampleClass::kOther);
  int profiled = 0, counts[3] = {0, 0, 0};
  std::uint64_t hashes[2] = {0, 0};
  long long reachHits = 0;  // pass 1: hypersparse btrans with a cached Uᵀ reach
  long long unitRowSolves = 0, unitRowsReused = 0;  // pass 1: SimplexStats' counts
  for (int pass = 0; pass < 2; ++pass) {
    lp::HorizonLp lpm(tr.spec, lp::makeSolver("simplex"));
    lpm.setWarmStart(true);
    Eigen::VectorXd u;
    std::uint64_t hash = 0xCBF29CE484222325ULL;
    for (int k = 0; k <= S; ++k) {
      app::applyTraceModel(tr, k, &lpm);
      const lp::HorizonSample sample = app::traceSample(tr, k);
      const bool on = pass == 1 && k > 0 &&
                      (wanted == "all" || (wanted == "zero" && cls[k] == SampleClass::kZero) ||
                       (wanted == "warm0" && cls[k] == SampleClass::kWarm0) ||
                       (wanted == "pivot1" && cls[k] == SampleClass::kPivot1));
      if (on) CALLGRIND_START_INSTRUMENTATION;
      const lp::HorizonSolution s = lpm.solve(sample, &u);
      if (on) {
        CALLGRIND_STOP_INSTRUMENTATION;
        ++profiled;
      }
      const auto& simplex = dynamic_cast<const lp::Simplex&>(lpm.solver());
      if (pass == 1 && k > 0) {
        pivots += s.iterations;
        refactors += simplex.stats().refactorizations;
        unitRowSolves += simplex.stats().twinUnitRowSolves;
        unitRowsReused += simplex.stats().unitRowsReused;
        if (cls[k] == SampleClass::kZero) {
          etas.push_back(before.pivotEtas);
          entries.push_back(before.entries);
        }
      }
      if (pass == 1) before = simplex.factorSize();
      if (pass == 0 && k > 0) {
        const lp::SimplexStats& st = simplex.stats();
        if (s.iterations == 0 && st.refactorizations == 0)
          cls[k] = st.zeroPivotPath ? SampleClass::kZero : SampleClass::kWarm0;
        ++counts[std::min(static_cast<int>(cls[k]), 2)];
        if (s.iterations == 1 && st.refactorizations == 0) cls[k] = SampleClass::kPivot1;
      }
      hash = bench::hashBits(hash, s.objective);
      hash = bench::hashBits(hash, static_cast<double>(s.iterations));
      for (int j = 0; j < lpm.numCols(); ++j) hash = bench::hashBits(hash, lpm.solver().primalValue(j));
    }
    hashes[pass] = hash;
    if (pass == 1) reachHits = dynamic_cast<const lp::Simplex&>(lpm.solver()).btranReachCacheHits();
  }
  std::printf("%s H=%d samples 1..%d: zero-pivot path %d, 0-pivot warm dual %d, other %d; "
              "profiled (%s) %d; solution hash %016llx%s\n",
              scenario.c_str(), horizon, S, counts[0], counts[1], counts[2], wanted.c_str(), profiled,
              static_cast<unsigned long long>(hashes[0]), hashes[0] == hashes[1] ? "" : " (passes differ!)");
  auto stat = [](const std::vector<double>& v, const char* what) {  // quantiles as bench_horizon's
    if (v.empty()) return;
    double sum = 0;
    for (double x : v) sum += x;
    std::printf("  %s: mean %.1f, median %.0f, p90 %.0f, max %.0f\n", what, sum / v.size(),
                app::quantile(v, 0.5), app::quantile(v, 0.9), app::quantile(v, 1.0));
  };
  std::printf("update file at the zero-pivot samples' start (m = %d, nnz(L+U) = %d at the end):\n",
              before.rows, before.factorNonzeros);
  stat(etas, "pivot etas");
  stat(entries, "entries (all records)");
  std::printf("  run (samples 1..%d): %lld pivots, %lld refactorisations, %lld btran reaches cached, "
              "%lld exchange tests from g rho_k, %lld rho_k reused by the dual\n",
              S, pivots, refactors, reachHits, unitRowSolves, unitRowsReused);
  return 0;
}
