#include "app/studies/TraceReplay.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <cmath>
#include <memory>
#include <numeric>
#include <stdexcept>

#include "app/control/HorizonTrace.h"
#include "app/studies/RuntimeStudy.h"
#include "lp/tracking/HorizonLp.h"

namespace app {

ReplayCosts replayHorizonTrace(const HorizonTrace& tr, const std::string& solver, bool warm, int replays,
                               const std::function<long()>& allocationCount) {
  if (replays < 1) throw std::invalid_argument("replayHorizonTrace: replays must be >= 1, got " + std::to_string(replays));
  if (tr.x.empty()) throw std::invalid_argument("replayHorizonTrace: the trace has no samples");
  Eigen::VectorXd u;
  return replayLoop(
      static_cast<int>(tr.x.size()) - 1, replays,
      [&] {
        auto lpm = std::make_unique<lp::HorizonLp>(tr.spec, lp::makeSolver(solver));
        lpm->setWarmStart(warm);
        return lpm;
      },
      [&](lp::HorizonLp& lpm, int k) { applyTraceModel(tr, k, &lpm); },
      [&](lp::HorizonLp& lpm, int k) {
        const lp::HorizonSolution s = lpm.solve(traceSample(tr, k), &u);
        return SampleCost{s.solveMicros + s.loadMicros, s.updateMicros, s.iterations, s.status};
      },
      allocationCount);
}

ReplaySummary summarizeReplay(const ReplayCosts& c) {
  if (c.solveUs.empty()) throw std::invalid_argument("summarizeReplay: no timed sample");
  ReplaySummary s;
  s.samples = static_cast<int>(c.solveUs.size());
  s.replays = c.replays;
  s.medianUs = quantile(c.solveUs, 0.5);
  s.p99Us = quantile(c.solveUs, 0.99);
  s.maxUs = quantile(c.solveUs, 1.0);
  s.meanIterations =
      std::accumulate(c.iterations.begin(), c.iterations.end(), 0.0) / static_cast<double>(c.iterations.size());
  return s;
}

PivotCost summarizePivotCost(const ReplayCosts& c) {
  const std::size_t S = c.solveUs.size();
  if (S == 0) throw std::invalid_argument("summarizePivotCost: no timed sample");
  if (c.iterations.size() != S || c.refactorizations.size() != S)
    throw std::invalid_argument("summarizePivotCost: per-sample vectors of different sizes");
  PivotCost p;
  const double median = quantile(c.solveUs, 0.5);
  std::vector<double> perPivot;
  for (std::size_t k = 0; k < S; ++k) {
    if (c.iterations[k] <= 0) continue;
    ++p.pivotingSamples;
    if (!(c.solveUs[k] >= p.fastestPivotingUs)) p.fastestPivotingUs = c.solveUs[k];  // NaN start
    if (c.refactorizations[k] == 0) perPivot.push_back((c.solveUs[k] - median) / c.iterations[k]);
  }
  p.pivotingFraction = static_cast<double>(p.pivotingSamples) / static_cast<double>(S);
  if (!perPivot.empty()) p.usPerPivot = quantile(perPivot, 0.5);
  // The samples at the p99 rank and at the maximum, by the nearest rank of app::quantile: the
  // (stable) order of the times, so that equal times keep the earlier sample.
  std::vector<std::size_t> order(S);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return c.solveUs[a] < c.solveUs[b]; });
  const auto rank = [&](double q) {
    const double r = std::ceil(q * static_cast<double>(S));
    return order[static_cast<std::size_t>(std::max(1.0, r)) - 1];
  };
  p.pivotsAtP99 = c.iterations[rank(0.99)];
  p.pivotsAtMax = c.iterations[order.back()];
  return p;
}

AnswerFigures measureAnswer(const lp::Model& m, const lp::Solver& solver, std::vector<double>* xp,
                            std::vector<double>* axp) {
  std::vector<double>& x = *xp;
  std::vector<double>& ax = *axp;
  const int n = m.numCols(), rows = m.numRows();
  x.resize(n);
  ax.assign(rows, 0.0);
  AnswerFigures a;
  a.objective = m.objectiveOffset;
  auto violation = [](double v, double lower, double upper) {
    const double l = lp::solverBound(lower), u = lp::solverBound(upper);
    if (v < l) return (l - v) / (1.0 + std::abs(l));
    if (v > u) return (v - u) / (1.0 + std::abs(u));
    return std::isnan(v) ? std::numeric_limits<double>::infinity() : 0.0;
  };
  for (int j = 0; j < n; ++j) {
    x[j] = solver.primalValue(j);
    a.objective += m.cost[j] * x[j];
    a.primalInfeasibility = std::max(a.primalInfeasibility, violation(x[j], m.colLower[j], m.colUpper[j]));
    for (int p = m.A.colStart[j]; p < m.A.colStart[j + 1]; ++p) ax[m.A.rowIndex[p]] += m.A.value[p] * x[j];
  }
  for (int i = 0; i < rows; ++i)
    a.primalInfeasibility = std::max(a.primalInfeasibility, violation(ax[i], m.rowLower[i], m.rowUpper[i]));
  if (std::isnan(a.objective)) a.primalInfeasibility = std::numeric_limits<double>::infinity();
  return a;
}

AnswerCheck checkAnswers(const ReplayCosts& c, const ReplayCosts* reference) {
  AnswerCheck out;
  if (reference == &c) reference = nullptr;
  if (reference != nullptr && reference->objective.size() != c.objective.size())
    throw std::invalid_argument("checkAnswers: the reference covers " + std::to_string(reference->objective.size()) +
                                " samples, the answers " + std::to_string(c.objective.size()));
  double worstFailure = -1.0;  // in units of the tolerances, for worstSample
  for (std::size_t i = 0; i < c.objective.size(); ++i) {
    if (std::isnan(c.primalInfeasibility[i])) continue;  // no answer (the sample did not end optimal)
    ++out.checked;
    const double primal = c.primalInfeasibility[i];
    out.worstPrimal = std::max(out.worstPrimal, primal);
    double gap = 0.0;
    bool compared = false;
    if (reference != nullptr && !std::isnan(reference->objective[i]) &&
        reference->primalInfeasibility[i] <= kAnswerPrimalTolerance) {
      const double jRef = reference->objective[i];
      gap = (c.objective[i] - jRef) / (1.0 + std::abs(jRef));
      compared = true;
      if (std::isnan(out.worstObjectiveGap) || !(std::abs(gap) <= std::abs(out.worstObjectiveGap)))
        out.worstObjectiveGap = gap;
    }
    const bool primalFails = !(primal <= kAnswerPrimalTolerance);
    const bool objectiveFails = compared && !(std::abs(gap) <= kAnswerObjectiveTolerance);
    out.primalFailing += primalFails;
    out.objectiveFailing += objectiveFails;
    if (primalFails || objectiveFails) {
      ++out.failing;
      const double size = std::max(primal / kAnswerPrimalTolerance, std::abs(gap) / kAnswerObjectiveTolerance);
      if (!(size <= worstFailure)) {
        worstFailure = size;
        out.worstSample = static_cast<int>(i) + 1;
      }
    }
  }
  return out;
}

bool isReferenceSolver(const std::string& solver) { return solver == "glpk" || solver == "clp"; }

ReferenceRatios ratiosToFasterReference(const ReplaySummary& s, bool warm, const std::vector<SolverSummary>& all) {
  double median = std::numeric_limits<double>::infinity(), p99 = median;
  bool found = false;
  for (const SolverSummary& r : all)
    if (r.warm == warm && isReferenceSolver(r.solver)) {
      found = true;
      median = std::min(median, r.summary.medianUs);
      p99 = std::min(p99, r.summary.p99Us);
    }
  ReferenceRatios out;
  if (found) {
    out.median = s.medianUs / median;
    out.p99 = s.p99Us / p99;
  }
  return out;
}

void setAllocatorForTiming() {
#if defined(__GLIBC__)
  mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);
  mallopt(M_TOP_PAD, 64 * 1024 * 1024);
  mallopt(M_MMAP_THRESHOLD, 512 * 1024 * 1024);
#endif
}

}  // namespace app
