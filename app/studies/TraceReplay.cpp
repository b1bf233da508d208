#include "app/studies/TraceReplay.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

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
      [&](lp::HorizonLp& lpm, int k) {
        if (tr.phi[k].size() > 0) lpm.setPhi(tr.phi[k]);
        if (tr.factored) lpm.setInputMap(tr.model[k]);
        else lpm.setDelta(tr.model[k]);
        if (tr.constrained) lpm.setConstraintMatrix(tr.G[k]);
      },
      [&](lp::HorizonLp& lpm, int k) {
        lp::HorizonSample sample;
        sample.x = &tr.x[k];
        sample.targets = &tr.targets[k];
        sample.c = &tr.c[k];
        if (tr.constrained) sample.h = &tr.h[k];
        const lp::HorizonSolution s = lpm.solve(sample, &u);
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
