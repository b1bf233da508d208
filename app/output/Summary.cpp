#include "app/output/Summary.h"

#include <algorithm>
#include <cmath>

#include "app/output/CsvColumns.h"

namespace app {

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double rank = std::ceil(p / 100.0 * static_cast<double>(v.size()));
  const std::size_t index = static_cast<std::size_t>(std::clamp(rank, 1.0, double(v.size()))) - 1;
  return v[index];
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 == 1 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

double maxAbsOf(const double* v, std::size_t n, std::ptrdiff_t stride) {
  double m = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double a = std::fabs(v[static_cast<std::ptrdiff_t>(k) * stride]);
    if (std::isnan(a)) return a;
    m = std::max(m, a);
  }
  return m;
}

ErrorStats errorStatsOf(const double* v, std::size_t n, std::ptrdiff_t stride) {
  ErrorStats s;
  s.max = maxAbsOf(v, n, stride);
  if (n == 0 || s.max == 0.0) return s;
  if (!std::isfinite(s.max)) {  // NaN stays NaN, inf: the RMS is infinite too
    s.rms = s.max;
    return s;
  }
  // Plain sum of squares where no square can overflow or lose the largest term to underflow
  // (the figures of every ordinary run stay bit for bit what they were); scaled beyond.
  const bool plain = s.max >= 1e-140 && s.max <= 1e140;
  const double scale = plain ? 1.0 : s.max;
  double sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double q = v[static_cast<std::ptrdiff_t>(k) * stride] / scale;  // scaled: in [-1, 1]
    sum += q * q;
  }
  s.rms = scale * std::sqrt(sum / static_cast<double>(n));
  return s;
}

RunSummary summarize(const Recorder& rec, double dt, double umax) {
  RunSummary s;
  const int N = rec.numSamples();
  const int n = rec.numStates();
  const int r = rec.numInputs();
  s.numSamples = N;

  s.stateError.resize(n);
  const Eigen::MatrixXd e = rec.state() - rec.reference();
  for (int i = 0; i < n; ++i) {
    s.stateError[i] = errorStatsOf(e.data() + i, static_cast<std::size_t>(N), e.rows());  // row i
    if (s.stateError[i].max > s.stateError[s.worstState].max) s.worstState = i;
  }
  Eigen::Index worstSample = 0;
  if (N > 0) e.row(s.worstState).cwiseAbs().maxCoeff(&worstSample);
  s.worstStateSample = static_cast<int>(worstSample);
  s.worstStateTime = rec.time()[s.worstStateSample];

  int ee[4];
  for (int i = 0; i < 4; ++i) ee[i] = rec.extraIndex(csv::kEndEffector[i]);
  if (std::all_of(ee, ee + 4, [](int row) { return row >= 0; })) {
    s.hasEndEffector = true;
    const Eigen::MatrixXd& x = rec.extras();
    std::vector<double> d(static_cast<std::size_t>(N));
    // Robots (issue 19) add the heights: the error is then the 3-D distance.
    const int z = rec.extraIndex(csv::kEndEffectorZ), zRef = rec.extraIndex(csv::kEndEffectorZRef);
    for (int k = 0; k < N; ++k)
      d[k] = z >= 0 && zRef >= 0
                 ? std::hypot(x(ee[0], k) - x(ee[2], k), x(ee[1], k) - x(ee[3], k), x(z, k) - x(zRef, k))
                 : std::hypot(x(ee[0], k) - x(ee[2], k), x(ee[1], k) - x(ee[3], k));
    s.endEffectorError = errorStatsOf(d.data(), d.size());
  }

  s.maxAbsInput.resize(r);
  s.inputEffort.assign(r, 0.0);
  const Eigen::MatrixXd& u = rec.input();
  for (int i = 0; i < r; ++i) {
    s.maxAbsInput[i] = maxAbsOf(u.data() + i, static_cast<std::size_t>(N), u.rows());  // row i
    s.maxAbsU = maxKeepingNan(s.maxAbsU, s.maxAbsInput[i]);
    if (N > 1) s.inputEffort[i] = u.row(i).head(N - 1).cwiseAbs().sum() * dt;
  }
  const double atBound = umax * (1.0 - 1e-9);
  for (int k = 0; k < N; ++k)
    if (u.col(k).cwiseAbs().maxCoeff() >= atBound) ++s.samplesAtInputBound;

  if (rec.hasLpStats()) {
    s.hasLp = true;
    const std::vector<double>& t = rec.lpMicros();
    s.lpMedianMicros = median(t);
    s.lpP99Micros = percentile(t, 99.0);
    s.lpMaxMicros = t.empty() ? 0.0 : *std::max_element(t.begin(), t.end());
    double sum = 0.0;
    for (double v : t) sum += v;
    s.lpMeanMicros = t.empty() ? 0.0 : sum / static_cast<double>(t.size());
    for (int it : rec.lpIterations()) s.lpTotalIterations += it;
    if (t.size() >= 2) {
      const auto worst = std::max_element(t.begin() + 1, t.end());
      s.lpWarmMaxMicros = *worst;
      s.lpWarmMaxSample = static_cast<int>(worst - t.begin());
      s.lpWarmMaxIterations = rec.lpIterations()[s.lpWarmMaxSample];
      const double warmMedian = median(std::vector<double>(t.begin() + 1, t.end()));
      s.lpWarmMaxOverMedian = warmMedian > 0.0 ? *worst / warmMedian : 0.0;
    }
    for (int k = 0; k < static_cast<int>(rec.lpStatus().size()); ++k) {
      const lp::Status st = rec.lpStatus()[k];
      ++s.lpStatusCounts[lp::toString(st)];
      if (st != lp::Status::kOptimal) {
        ++s.lpNonOptimal;
        if (!s.lpNonOptimalRanges.empty() && s.lpNonOptimalRanges.back().second == k - 1)
          s.lpNonOptimalRanges.back().second = k;
        else
          s.lpNonOptimalRanges.emplace_back(k, k);
      }
    }
  }
  return s;
}

}  // namespace app
