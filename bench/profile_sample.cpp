// profile_sample — one warm sample of the one-step tracking LP under callgrind, plus a bitwise
// fingerprint of every sample's solution.
//
// Records the chain trace of bench_worst_case (bench/LpTraces.h, compact form, in-house simplex),
// replays samples 1..S warm through one lp::TrackingLp, and wraps the solve of sample K alone in
// CALLGRIND_START_INSTRUMENTATION / CALLGRIND_STOP_INSTRUMENTATION, so
//
//   valgrind --tool=callgrind --instr-atstart=no build/bench/profile_sample
//
// counts that sample's instructions only (outside valgrind the macros do nothing). Prints sample
// K's pivots and twin exchanges, and an FNV-1a hash of every sample's objective, pivot count and
// column's primal value (bit patterns): two builds with the same hash returned bitwise the same
// solutions on every sample.
// Environment: LPCTL_PROFILE_N (chain order, default 1000), LPCTL_PROFILE_SAMPLE (K, default 4713,
// the twin-exchange sample at t = 3π/2 s), LPCTL_PROFILE_SAMPLES (S, default 6283),
// LPCTL_PROFILE_OBJECTIVE (1 by default: the LP reports J*, which the hash covers; 0 solves as
// app::LpController and bench_worst_case do, without J*, and hashes NaN for it).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <valgrind/callgrind.h>

#include "bench/BenchSupport.h"
#include "bench/LpTraces.h"
#include "lp/simplex/Simplex.h"

int main() {
  const int n = bench::envInt("LPCTL_PROFILE_N", 1000);
  const int K = bench::envInt("LPCTL_PROFILE_SAMPLE", 4713);
  const int S = bench::envInt("LPCTL_PROFILE_SAMPLES", 6283);
  const bench::LpTrace tr = bench::recordChainTrace(n, S);
  lp::TrackingLpSpec spec = tr.spec;
  spec.formulation = lp::TrackingFormulation::kCompact;
  const char* objective = std::getenv("LPCTL_PROFILE_OBJECTIVE");  // envInt clamps to >= 1
  spec.reportObjective = !(objective != nullptr && std::string(objective) == "0");
  lp::TrackingLp lpm(spec, lp::makeSolver("simplex"));
  lpm.setWarmStart(true);
  Eigen::VectorXd u(spec.delta.cols());
  std::uint64_t hash = 0xCBF29CE484222325ULL;
  int nonOptimal = 0;
  for (int k = 0; k <= S; ++k) {
    if (k == K) CALLGRIND_START_INSTRUMENTATION;
    const lp::TrackingSolution s = lpm.solve(tr.p[k], tr.target[k], &u);
    if (k == K) {
      CALLGRIND_STOP_INSTRUMENTATION;
      const auto& simplex = dynamic_cast<const lp::Simplex&>(lpm.solver());
      std::printf("sample %d: %.2f us, %d pivots, %d twin exchanges, %d refactorisations\n", K,
                  s.solveMicros, s.iterations, simplex.stats().twinExchanges,
                  simplex.stats().refactorizations);
    }
    if (s.status != lp::Status::kOptimal) ++nonOptimal;
    hash = bench::hashBits(hash, s.objective);
    hash = bench::hashBits(hash, static_cast<double>(s.iterations));
    for (int j = 0; j < lpm.numCols(); ++j) hash = bench::hashBits(hash, lpm.solver().primalValue(j));
  }
  std::printf("samples 0..%d: %d not optimal, solution hash %016llx\n", S, nonOptimal,
              static_cast<unsigned long long>(hash));
  return 0;
}
