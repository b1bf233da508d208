// Issue 20: `lpctl runtime-study` and bench/bench_horizon measure one way, through one
// implementation (app/studies/TraceReplay.h): the same recorded LPs, per-sample minimum over R
// replays, samples 1..S, ratios to the faster of GLPK and CLP per statistic. Timings are not
// asserted (noise); what is: the sample set, the replays, the pivots per sample, and that the
// CSV's ratio columns are the quotients of its own per-sample-minimum statistics.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "app/control/HorizonTrace.h"
#include "app/run/ClosedLoop.h"
#include "app/run/Recorder.h"
#include "app/studies/RuntimeStudy.h"
#include "app/studies/TraceReplay.h"
#include "lp/solver/Solver.h"

namespace {

namespace fs = std::filesystem;

// A stand-in LP for replayLoop: its solve costs come from a table per (replay, sample).
struct FakeLp {
  std::unique_ptr<lp::Solver> s = lp::makeSolver("simplex");
  int numCols() const { return 7; }
  int numRows() const { return 3; }
  const lp::Solver& solver() const { return *s; }
};

TEST(TraceReplay, ReplayLoopTakesThePerSampleMinimumOfSamplesAfterTheFirst) {
  // cost[r][k], k = 0..3; sample 0 is huge and must never be timed.
  const std::vector<std::vector<double>> cost{{1e9, 5, 1, 9}, {1e9, 2, 4, 9}, {1e9, 3, 3, 8}};
  int replay = -1;
  std::vector<int> prepared;
  const app::ReplayCosts c = app::replayLoop(
      3, 3,
      [&] {
        ++replay;
        return std::make_unique<FakeLp>();
      },
      [&](FakeLp&, int k) { prepared.push_back(k); },
      [&](FakeLp&, int k) {
        app::SampleCost s;
        s.solveUs = cost[replay][k];
        s.updateUs = 0.5;
        s.iterations = k;  // the same in every replay
        s.status = replay == 0 && k == 0 ? lp::Status::kInfeasible : lp::Status::kOptimal;
        return s;
      });
  EXPECT_EQ(c.replays, 3);
  EXPECT_EQ(c.numCols, 7);
  EXPECT_EQ(c.numRows, 3);
  EXPECT_EQ(c.solveUs, (std::vector<double>{2, 1, 8}));     // min over replays, samples 1..3
  EXPECT_EQ(c.rawSolveUs, (std::vector<double>{5, 1, 9}));  // the first replay
  EXPECT_EQ(c.iterations, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(c.nonOptimal, 1);  // sample 0 of the first replay counts
  EXPECT_EQ(prepared, (std::vector<int>{0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3}));
  const app::ReplaySummary m = app::summarizeReplay(c);
  EXPECT_EQ(m.samples, 3);
  EXPECT_EQ(m.replays, 3);
  EXPECT_EQ(m.medianUs, 2.0);
  EXPECT_EQ(m.maxUs, 8.0);
  EXPECT_EQ(m.meanIterations, 2.0);
}

TEST(TraceReplay, RatiosAreToTheFasterReferencePerStatisticAndStart) {
  auto summary = [](double median, double p99) {
    app::ReplaySummary s;
    s.medianUs = median;
    s.p99Us = p99;
    return s;
  };
  const std::vector<app::SolverSummary> all{{"simplex", true, summary(1, 10)},
                                            {"glpk", true, summary(4, 20)},
                                            {"clp", true, summary(2, 40)},
                                            {"glpk", false, summary(0.5, 0.5)}};  // cold: not compared
  const app::ReferenceRatios q = app::ratiosToFasterReference(all[0].summary, true, all);
  EXPECT_DOUBLE_EQ(q.median, 0.5);  // 1 / CLP's 2
  EXPECT_DOUBLE_EQ(q.p99, 0.5);     // 10 / GLPK's 20
  const app::ReferenceRatios none = app::ratiosToFasterReference(all[0].summary, true, {all[0]});
  EXPECT_TRUE(std::isnan(none.median));
  EXPECT_TRUE(std::isnan(none.p99));
  EXPECT_TRUE(app::isReferenceSolver("glpk"));
  EXPECT_TRUE(app::isReferenceSolver("clp"));
  EXPECT_FALSE(app::isReferenceSolver("simplex"));
}

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

// The bench's path (app::recordStudyTrace + app::replayHorizonTrace, as bench_horizon calls them)
// and runtime-study's CSV on the same small scenario: the same samples, replays and pivots.
TEST(RuntimeStudyMethod, StudyAndBenchReplayTheSameLpsOverTheSameSamples) {
  app::RuntimeStudyOptions o;
  o.scenario = "mass-offset";
  o.orders = {50};  // unused by mass-offset (no --order), required by the checks
  o.horizons = {10};
  o.samples = 40;
  o.replays = 2;
  o.umaxGiven = false;
  o.solvers = {"simplex", "glpk", "clp"};
  o.outDir = (fs::temp_directory_path() / ("lpctl_method_" + std::to_string(::getpid()))).string();
  fs::remove_all(o.outDir);

  app::RunResult run;
  const app::HorizonTrace trace = app::recordStudyTrace(o, 0, 10, {}, &run);
  ASSERT_EQ(trace.x.size(), 41u);  // samples 0..40
  const std::vector<int>& recorded = run.record->lpIterations();
  ASSERT_EQ(recorded.size(), 41u);
  std::map<std::string, app::ReplaySummary> bench;
  for (const std::string& solver : o.solvers) {
    const app::ReplayCosts a = app::replayHorizonTrace(trace, solver, true, 2);
    const app::ReplayCosts b = app::replayHorizonTrace(trace, solver, true, 1);
    ASSERT_EQ(a.solveUs.size(), 40u) << solver;  // sample 0 left out
    EXPECT_EQ(a.iterations, b.iterations) << solver << ": a replay's pivots do not depend on R";
    EXPECT_EQ(a.nonOptimal, 0) << solver;
    bench[solver] = app::summarizeReplay(a);
    // The recorded LPs themselves: the in-house replay pivots as the recording controller did
    // (the same solver, the same data, the same start).
    if (solver == "simplex") {
      EXPECT_EQ(a.iterations, std::vector<int>(recorded.begin() + 1, recorded.end()));
    }
  }
  ASSERT_EQ(app::runRuntimeStudy(o), 0);
  std::ifstream f(fs::path(o.outDir) / "runtime_study.csv");
  std::string line;
  std::getline(f, line);
  const std::vector<std::string> header = splitCsv(line);
  std::map<std::string, int> col;
  for (std::size_t i = 0; i < header.size(); ++i) col[header[i]] = static_cast<int>(i);
  for (const char* name : {"replays", "timed_samples", "median_ratio", "p99_ratio"})
    ASSERT_TRUE(col.count(name)) << name;
  std::vector<std::vector<std::string>> rows;
  while (std::getline(f, line)) rows.push_back(splitCsv(line));
  ASSERT_EQ(rows.size(), 6u);
  auto number = [&](const std::vector<std::string>& r, const char* c) { return std::stod(r[col[c]]); };
  for (const auto& r : rows) {
    ASSERT_EQ(r.size(), header.size()) << line;
    EXPECT_EQ(r[col["replays"]], "2");
    EXPECT_EQ(r[col["timed_samples"]], "40");
    if (r[col["warm"]] == "1") {  // the same LPs and samples: the same mean pivots as the bench's path
      EXPECT_NEAR(number(r, "mean_iterations"), bench[r[col["solver"]]].meanIterations, 1e-5) << r[col["solver"]];
    }
  }
  // The ratio columns are the row's statistics over the faster reference's, same start.
  for (const auto& r : rows) {
    double refMedian = 1e300, refP99 = 1e300;
    for (const auto& s : rows)
      if (s[col["warm"]] == r[col["warm"]] && s[col["solver"]] != "simplex") {
        refMedian = std::min(refMedian, number(s, "median_us"));
        refP99 = std::min(refP99, number(s, "p99_us"));
      }
    EXPECT_NEAR(number(r, "median_ratio"), number(r, "median_us") / refMedian, 1e-4 * number(r, "median_ratio"));
    EXPECT_NEAR(number(r, "p99_ratio"), number(r, "p99_us") / refP99, 1e-4 * number(r, "p99_ratio"));
  }
  fs::remove_all(o.outDir);
}

TEST(RuntimeStudyMethod, ChainClosedLoopsAreReplayedWithTheSamePivots) {
  double error = -1.0;
  const app::ReplayCosts two = app::timeChainClosedLoops(8, "simplex", true, 30, "compact", 10.0, 1e-3, 2, &error);
  const app::ChainTiming one = app::timeChainClosedLoop(8, "simplex", true, 30, "compact", 10.0, 1e-3);
  EXPECT_EQ(two.replays, 2);
  EXPECT_EQ(two.solveUs.size(), 30u);
  EXPECT_EQ(two.iterations, one.iterations);
  EXPECT_EQ(two.nonOptimal, 0);
  EXPECT_EQ(error, one.maxTrackingErrorX1);
  EXPECT_EQ(two.numCols, one.numCols);
  EXPECT_THROW(app::timeChainClosedLoops(8, "simplex", true, 30, "compact", 10.0, 1e-3, 0), std::invalid_argument);
}

}  // namespace
