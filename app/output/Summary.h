// app::RunSummary — the figures of one run computed from its record (tracking errors, inputs, LP
// statistics), as written to NAME.json and used by the scenario regression tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "app/run/Recorder.h"

namespace app {

struct ErrorStats {
  double max = 0.0;  // max over samples of |e|; NaN when some e is NaN
  double rms = 0.0;  // sqrt(mean over samples of e²); NaN when some e is NaN
};

// max |v_k| and RMS of the n values v[0], v[stride], ..., v[(n-1) stride] (n = 0: both 0). A NaN
// among them makes both NaN (it must not vanish from a max); an infinite one makes both inf. The
// RMS is sqrt(mean(v_k²)) while max is in [1e-140, 1e140], else computed scaled,
// max · sqrt(mean((v_k / max)²)), so it stays finite and nonzero for every finite v (v_k²
// overflows from |v_k| > 1.3e154 and underflows to 0 below 1e-162).
ErrorStats errorStatsOf(const double* v, std::size_t n, std::ptrdiff_t stride = 1);
// max |v_k| over those values, NaN when some v_k is NaN (std::max and Eigen's maxCoeff drop it).
double maxAbsOf(const double* v, std::size_t n, std::ptrdiff_t stride = 1);
// max(a, b) that keeps a NaN of either (std::max(a, NaN) returns a).
inline double maxKeepingNan(double a, double b) { return std::isnan(a) || std::isnan(b) ? a + b : std::max(a, b); }

struct RunSummary {
  int numSamples = 0;                  // K + 1 rows
  std::vector<ErrorStats> stateError;  // per state i, e = x_i − x_d,i over all K + 1 samples
  // The worst-tracked state: the index i of the largest stateError[i].max (the first on ties)
  // and the sample k where |x_i − x_d,i| reaches it.
  int worstState = 0;
  int worstStateSample = 0;
  double worstStateTime = 0.0;  // t of that sample, s
  // When the record has the end-effector columns (app/output/CsvColumns.h, the arm):
  bool hasEndEffector = false;
  ErrorStats endEffectorError;         // e = |p − p_ref| (Euclidean, m) over all samples
  std::vector<double> maxAbsInput;     // per input, max |u_i| over all samples (NaN if some u_i is)
  double maxAbsU = 0.0;                // max over inputs of maxAbsInput (NaN if one is NaN)
  // ∑_{k<K} |u_i(k)| dt per input: the effort actually applied (the last row's u is not applied).
  std::vector<double> inputEffort;
  // Samples where some |u_i| ≥ umax (1 − 1e-9): the input bound is active.
  int samplesAtInputBound = 0;
  // LP controllers only:
  bool hasLp = false;
  double lpMedianMicros = 0.0;  // median solve time (mean of the two middle values for even K+1)
  double lpP99Micros = 0.0;     // 99th percentile, nearest rank: sorted[ceil(0.99 N) − 1]
  double lpMaxMicros = 0.0;
  double lpMeanMicros = 0.0;
  // The worst case after the first sample (sample 0 solves from the slack basis; every later
  // sample warm-starts from the previous one in the default warm mode): its time, sample index
  // and pivots, and its ratio to the median over those samples. 0 / −1 with fewer than 2 samples.
  double lpWarmMaxMicros = 0.0;
  int lpWarmMaxSample = -1;
  int lpWarmMaxIterations = 0;
  double lpWarmMaxOverMedian = 0.0;
  long lpTotalIterations = 0;
  int lpNonOptimal = 0;                    // samples whose LP did not end optimal
  // Those samples as runs of consecutive indices [first, last], in order.
  std::vector<std::pair<int, int>> lpNonOptimalRanges;
  std::map<std::string, int> lpStatusCounts;  // lp::toString(status) -> samples
};

// `umax` is the input bound used for samplesAtInputBound; dt (s) weights the effort.
RunSummary summarize(const Recorder& record, double dt, double umax);

// Nearest-rank percentile p in (0, 100] of v (copied and sorted); 0 for an empty v.
double percentile(std::vector<double> v, double p);
// Median (mean of the two middle values for an even count); 0 for an empty v.
double median(std::vector<double> v);

}  // namespace app
