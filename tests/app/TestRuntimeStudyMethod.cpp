// Issue 20: `lpctl runtime-study` and bench/bench_horizon measure one way, through one
// implementation (app/studies/TraceReplay.h): the same recorded LPs, per-sample minimum over R
// replays, samples 1..S, ratios to the faster of GLPK and CLP per statistic. Timings are not
// asserted (noise); what is: the sample set, the replays, the pivots per sample, and that the
// CSV's ratio columns are the quotients of its own per-sample-minimum statistics.
#include <algorithm>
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
#include "lp/model/Model.h"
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

// A solver whose answer is whatever the test sets (primalValue returns x): the answer check must
// judge the returned x against the LP, whatever the solver says.
class FixedAnswer final : public lp::Solver {
 public:
  std::vector<double> x;
  std::string name() const override { return "fixed"; }
  void load(const lp::Model&) override {}
  void setOptions(const lp::SolverOptions&) override {}
  void setRowBounds(int, double, double) override {}
  void setColBounds(int, double, double) override {}
  void setCost(int, double) override {}
  void setCoefficient(int, int, double) override {}
  void setBasis(const lp::Basis&) override {}
  lp::Result solve() override { return {}; }
  lp::Status solveInPlace(double*, int*) override { return lp::Status::kOptimal; }
  double primalValue(int col) const override { return x[col]; }
};

// min x0 + 2 x1  s.t.  x0 + x1 >= 1,  0 <= x <= 10: the optimum is x = (1, 0), J = 1 (+ offset 0.5).
lp::Model smallLp() {
  lp::Model m;
  m.addRow(1.0, lp::kInf);
  m.addColumn(1.0, 0.0, 10.0, {0}, {1.0});
  m.addColumn(2.0, 0.0, 10.0, {0}, {1.0});
  m.objectiveOffset = 0.5;
  return m;
}

struct AnswerLp {
  lp::Model m = smallLp();
  FixedAnswer s;
  int numCols() const { return 2; }
  int numRows() const { return 1; }
  const lp::Model& model() const { return m; }
  const lp::Solver& solver() const { return s; }
};

TEST(AnswerCheck, FlagsWrongAnswersAndPassesRightOnes) {
  // The in-house answer of the LP (the real simplex): feasible, J = 1.5.
  lp::Model m = smallLp();
  auto simplex = lp::makeSolver("simplex");
  simplex->load(m);
  double objective = 0.0;
  int iterations = 0;
  ASSERT_EQ(simplex->solveInPlace(&objective, &iterations), lp::Status::kOptimal);
  std::vector<double> x, ax;
  const app::AnswerFigures right = app::measureAnswer(m, *simplex, &x, &ax);
  EXPECT_NEAR(right.objective, 1.5, 1e-12);
  EXPECT_EQ(right.primalInfeasibility, 0.0);

  // Samples 1..6 answered by FixedAnswer: right, right within the tolerances, infeasible (row),
  // infeasible (column), feasible but not optimal, no answer (not optimal).
  const std::vector<std::vector<double>> answers{
      {1, 0}, {1, 0}, {1, 1e-9}, {0.4, 0.4}, {1, -1e-3}, {0, 1}, {1, 0}};
  const app::ReplayCosts c = app::replayLoop(
      6, 1, [] { return std::make_unique<AnswerLp>(); }, [](AnswerLp&, int) {},
      [&](AnswerLp& lpm, int k) {
        lpm.s.x = answers[k];
        app::SampleCost sc;
        sc.status = k == 6 ? lp::Status::kIterationLimit : lp::Status::kOptimal;
        return sc;
      });
  ASSERT_EQ(c.objective.size(), 6u);
  EXPECT_NEAR(c.objective[0], 1.5, 1e-15);
  EXPECT_NEAR(c.primalInfeasibility[2], 0.2 / 2.0, 1e-15);  // (1 - 0.8) / (1 + |1|)
  EXPECT_NEAR(c.primalInfeasibility[3], 1e-3 / 1.0, 1e-15);  // column below 0: 1e-3 / (1 + 0)
  EXPECT_TRUE(std::isnan(c.objective[5]));                  // no answer to check

  app::ReplayCosts reference;  // the in-house answer on every sample
  reference.objective.assign(6, right.objective);
  reference.primalInfeasibility.assign(6, right.primalInfeasibility);
  const app::AnswerCheck a = app::checkAnswers(c, &reference);
  EXPECT_EQ(a.checked, 5);
  EXPECT_EQ(a.primalFailing, 2);    // samples 3 and 4
  EXPECT_EQ(a.objectiveFailing, 3);  // samples 3 (J = 1.7), 4 (1.498: below, infeasible), 5 (2.5)
  EXPECT_EQ(a.failing, 3);
  EXPECT_NEAR(a.worstPrimal, 0.1, 1e-15);
  EXPECT_NEAR(a.worstObjectiveGap, (2.5 - 1.5) / 2.5, 1e-15);
  EXPECT_EQ(a.worstSample, 5);  // the largest in units of the tolerances: gap 0.4 / 1e-6

  // The reference itself, and the right answers alone, pass.
  const app::AnswerCheck self = app::checkAnswers(reference, &reference);
  EXPECT_EQ(self.failing, 0);
  EXPECT_TRUE(std::isnan(self.worstObjectiveGap));  // no other reference
  app::ReplayCosts rightOnly;
  rightOnly.objective.assign(c.objective.begin(), c.objective.begin() + 2);
  rightOnly.primalInfeasibility.assign(c.primalInfeasibility.begin(), c.primalInfeasibility.begin() + 2);
  reference.objective.resize(2);
  reference.primalInfeasibility.resize(2);
  const app::AnswerCheck ok = app::checkAnswers(rightOnly, &reference);
  EXPECT_EQ(ok.checked, 2);
  EXPECT_EQ(ok.failing, 0);
  EXPECT_LE(std::abs(ok.worstObjectiveGap), 1e-9);
  EXPECT_THROW(app::checkAnswers(c, &reference), std::invalid_argument);  // 6 samples against 2
}

// Issue 20: on chain-long H = 20 (terminal costs of 1e9) the in-house answers pass the check on
// every sample; GLPK's "optimal" answers violate the model (up to 266 relative, its scaled
// tolerance: lp/reference/GlpkSolver.h), recorded here, not asserted (a third party's result).
TEST(AnswerCheck, InHouseAnswersOnChainLongPassAndGlpksAreRecorded) {
  app::RuntimeStudyOptions o;
  o.scenario = "chain-long";
  o.samples = 12;
  o.dt = 1e-3;
  o.umaxGiven = false;
  const app::HorizonTrace trace = app::recordStudyTrace(o, 0, 20, {});
  const app::ReplayCosts inHouse = app::replayHorizonTrace(trace, "simplex", true, 1);
  const app::AnswerCheck self = app::checkAnswers(inHouse, nullptr);
  EXPECT_EQ(self.checked, 12);
  EXPECT_EQ(self.failing, 0) << "worst " << self.worstPrimal << " at sample " << self.worstSample;
  const std::vector<std::string> solvers = lp::availableSolvers();
  if (std::find(solvers.begin(), solvers.end(), "glpk") != solvers.end()) {
    const app::ReplayCosts glpk = app::replayHorizonTrace(trace, "glpk", true, 1);
    const app::AnswerCheck a = app::checkAnswers(glpk, &inHouse);
    RecordProperty("glpk_primal_failing", a.primalFailing);
    RecordProperty("glpk_worst_primal", std::to_string(a.worstPrimal));
  }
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

// The pivot budget of bench_horizon: which samples pivot, what a pivot adds over the median (only
// samples without a refactorisation), and the pivots of the p99-rank and slowest samples.
TEST(TraceReplay, PivotCostCountsPivotingSamplesAndTheTimeAPivotAdds) {
  app::ReplayCosts c;
  // 200 samples: 196 without a pivot at 1 µs; 2 pivots at 5 µs (+2 µs a pivot), 3 pivots at 10 µs
  // (+3 µs a pivot), 1 pivot at 4 µs (+3), and one of 40 µs with 4 pivots and a refactorisation
  // (left out of the per-pivot median).
  c.solveUs.assign(200, 1.0);
  c.iterations.assign(200, 0);
  c.refactorizations.assign(200, 0);
  c.solveUs[10] = 5.0, c.iterations[10] = 2;
  c.solveUs[20] = 10.0, c.iterations[20] = 3;
  c.solveUs[30] = 4.0, c.iterations[30] = 1;
  c.solveUs[40] = 40.0, c.iterations[40] = 4, c.refactorizations[40] = 1;
  const app::PivotCost p = app::summarizePivotCost(c);
  EXPECT_EQ(p.pivotingSamples, 4);
  EXPECT_DOUBLE_EQ(p.pivotingFraction, 0.02);
  EXPECT_DOUBLE_EQ(p.usPerPivot, 3.0);         // median of {2, 3, 3}
  EXPECT_DOUBLE_EQ(p.fastestPivotingUs, 4.0);  // sample 30
  EXPECT_EQ(p.pivotsAtP99, 2);                 // rank 198 of 200: the 5 µs sample
  EXPECT_EQ(p.pivotsAtMax, 4);
  // No pivot anywhere: NaN per pivot, nothing pivoting.
  c.iterations.assign(200, 0);
  const app::PivotCost none = app::summarizePivotCost(c);
  EXPECT_EQ(none.pivotingSamples, 0);
  EXPECT_TRUE(std::isnan(none.usPerPivot));
  EXPECT_TRUE(std::isnan(none.fastestPivotingUs));
  c.iterations.pop_back();
  EXPECT_THROW(app::summarizePivotCost(c), std::invalid_argument);
  EXPECT_THROW(app::summarizePivotCost(app::ReplayCosts{}), std::invalid_argument);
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
  for (const char* name : {"replays", "timed_samples", "median_ratio", "p99_ratio", "answers_checked",
                           "answers_failing", "worst_primal_infeasibility", "worst_objective_gap"})
    ASSERT_TRUE(col.count(name)) << name;
  std::vector<std::vector<std::string>> rows;
  while (std::getline(f, line)) rows.push_back(splitCsv(line));
  ASSERT_EQ(rows.size(), 6u);
  auto number = [&](const std::vector<std::string>& r, const char* c) { return std::stod(r[col[c]]); };
  for (const auto& r : rows) {
    ASSERT_EQ(r.size(), header.size()) << line;
    EXPECT_EQ(r[col["replays"]], "2");
    EXPECT_EQ(r[col["timed_samples"]], "40");
    // Every answer checked and right on this well-scaled LP (the simplex's gap column: empty for
    // itself, as for a configuration without it).
    EXPECT_EQ(r[col["answers_checked"]], "40") << r[col["solver"]];
    EXPECT_EQ(r[col["answers_failing"]], "0") << r[col["solver"]];
    EXPECT_LE(number(r, "worst_primal_infeasibility"), app::kAnswerPrimalTolerance);
    if (r[col["solver"]] == "simplex") EXPECT_EQ(r[col["worst_objective_gap"]], "");
    else EXPECT_LE(std::abs(number(r, "worst_objective_gap")), app::kAnswerObjectiveTolerance);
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
