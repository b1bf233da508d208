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

RunSummary summarize(const Recorder& rec, double dt, double umax) {
  RunSummary s;
  const int N = rec.numSamples();
  const int n = rec.numStates();
  const int r = rec.numInputs();
  s.numSamples = N;

  s.stateError.resize(n);
  const Eigen::MatrixXd e = rec.state() - rec.reference();
  for (int i = 0; i < n; ++i) {
    s.stateError[i].max = e.row(i).cwiseAbs().maxCoeff();
    s.stateError[i].rms = std::sqrt(e.row(i).squaredNorm() / N);
    if (s.stateError[i].max > s.stateError[s.worstState].max) s.worstState = i;
  }
  Eigen::Index worstSample = 0;
  e.row(s.worstState).cwiseAbs().maxCoeff(&worstSample);
  s.worstStateSample = static_cast<int>(worstSample);
  s.worstStateTime = rec.time()[s.worstStateSample];

  int ee[4];
  for (int i = 0; i < 4; ++i) ee[i] = rec.extraIndex(csv::kEndEffector[i]);
  if (std::all_of(ee, ee + 4, [](int row) { return row >= 0; })) {
    s.hasEndEffector = true;
    const Eigen::MatrixXd& x = rec.extras();
    double sumSq = 0.0;
    for (int k = 0; k < N; ++k) {
      const double d = std::hypot(x(ee[0], k) - x(ee[2], k), x(ee[1], k) - x(ee[3], k));
      s.endEffectorError.max = std::max(s.endEffectorError.max, d);
      sumSq += d * d;
    }
    s.endEffectorError.rms = std::sqrt(sumSq / N);
  }

  s.maxAbsInput.resize(r);
  s.inputEffort.assign(r, 0.0);
  const Eigen::MatrixXd& u = rec.input();
  for (int i = 0; i < r; ++i) {
    s.maxAbsInput[i] = u.row(i).cwiseAbs().maxCoeff();
    s.maxAbsU = std::max(s.maxAbsU, s.maxAbsInput[i]);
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
