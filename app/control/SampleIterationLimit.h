// app::sampleIterationLimit — the LP controllers' bound on simplex pivots per control sample
// (issue 14: no setting may hang). Without it a per-sample LP that cannot reach an optimum in
// double precision (e.g. chain-long --order 20: the exact ZOH prediction over --prediction-dt
// 0.05 has coefficients from 1 down to ~1e-42) pivots up to the solvers' default 1e6 times, minutes
// for one sample. The closed loop ends a run whose LP stops on this bound (app/run/ClosedLoop.h).
//
// Measured pivots of the real solves (in-house simplex, scenario defaults; M rows, N columns):
// cold first solves, chain --order 1000 (one-step, M + N = 3001) 1000, chain-long (M + N = 621)
// 1447, arm-wall 282, arm-offset 261, mass-offset 103; warm solves after sample 0 at most 46
// (arm-wall). The bound, 1000 + 20 (M + N), is 9x the largest cold count (chain-long) and 60x the
// one-step chain's, while it keeps a failing sample of chain-long --order 20 to seconds.
#pragma once

namespace app {

inline constexpr int kSampleIterationsBase = 1000;
inline constexpr int kSampleIterationsPerRowOrColumn = 20;

// Pivots allowed in one sample's LP of `rows` rows and `columns` columns.
inline int sampleIterationLimit(int rows, int columns) {
  return kSampleIterationsBase + kSampleIterationsPerRowOrColumn * (rows + columns);
}

}  // namespace app
