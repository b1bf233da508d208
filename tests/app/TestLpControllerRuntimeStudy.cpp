// app::runRuntimeStudy: the CSV's shape and content on a small study, option errors, quantiles.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "app/studies/RuntimeStudy.h"

namespace {

namespace fs = std::filesystem;

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.push_back("");  // an empty last field (worst_objective_gap)
  return out;
}

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("lpctl_h6_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

TEST(RuntimeStudy, WritesOneRowPerOrderSolverAndStart) {
  const fs::path dir = freshDir("study");
  app::RuntimeStudyOptions o;
  o.orders = {5, 30};
  o.samples = 25;
  o.solvers = {"simplex", "glpk"};
  o.formulation = "standard";
  o.outDir = dir.string();
  ASSERT_EQ(app::runRuntimeStudy(o), 0);
  EXPECT_FALSE(fs::exists(dir / "runtime_study.csv.tmp"));
  std::ifstream f(dir / "runtime_study.csv");
  ASSERT_TRUE(f.good());
  std::string line;
  std::getline(f, line);
  EXPECT_EQ(line,
            "order,N,M,solver,warm,median_us,p99_us,max_us,mean_iterations,scenario,horizon,replays,timed_samples,"
            "median_ratio,p99_ratio,answers_checked,answers_failing,worst_primal_infeasibility,worst_objective_gap");
  int rows = 0, coldSlower = 0;
  double warmMedian = 0.0;
  while (std::getline(f, line)) {
    const auto c = splitCsv(line);
    ASSERT_EQ(c.size(), 19u) << line;
    EXPECT_EQ(c[11], "3") << line;   // default --replays
    EXPECT_EQ(c[12], "25") << line;  // samples 1..25
    EXPECT_EQ(c[9], "chain") << line;
    EXPECT_EQ(c[10], "1") << line;
    const int n = std::stoi(c[0]);
    EXPECT_EQ(std::stoi(c[1]), 4 * n + 2) << line;  // standard form N = 4n + 2r
    EXPECT_EQ(std::stoi(c[2]), 3 * n + 1) << line;  // M = 3n + r
    EXPECT_EQ(c[3], rows / 2 % 2 == 0 ? "simplex" : "glpk") << line;
    const bool warm = c[4] == "1";
    EXPECT_EQ(warm, rows % 2 == 0) << line;
    const double median = std::stod(c[5]), p99 = std::stod(c[6]), mx = std::stod(c[7]);
    EXPECT_GT(median, 0.0);
    EXPECT_LE(median, p99);
    EXPECT_LE(p99, mx);
    const double meanIt = std::stod(c[8]);
    EXPECT_GE(meanIt, 0.0);
    if (warm) {
      warmMedian = median;
    } else {
      // A cold solve pivots from the slack basis every sample: at least one pivot per sample.
      EXPECT_GE(meanIt, 1.0) << line;
      if (median > warmMedian) ++coldSlower;
    }
    ++rows;
  }
  EXPECT_EQ(rows, 2 * 2 * 2);
  EXPECT_GE(coldSlower, 3);  // cold slower than warm (timing, so allow one exception)
  fs::remove_all(dir);
}

TEST(RuntimeStudy, ChainClosedLoopTracksAndReportsSizes) {
  const app::ChainTiming t = app::timeChainClosedLoop(60, "simplex", true, 50, "compact", 10.0, 1e-3);
  EXPECT_EQ(t.numCols, 2 * 60 + 1);
  EXPECT_EQ(t.numRows, 60);
  EXPECT_EQ(t.nonOptimal, 0);
  EXPECT_EQ(t.solveMicros.size(), 50u);
  EXPECT_LE(t.maxTrackingErrorX1, 1e-9);
}

TEST(RuntimeStudy, RejectsBadOptionsNamingThem) {
  auto expectThrowNaming = [](app::RuntimeStudyOptions o, const std::string& needle) {
    try {
      app::runRuntimeStudy(o);
      ADD_FAILURE() << "no exception, expected one naming " << needle;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  app::RuntimeStudyOptions ok;
  ok.orders = {5};
  ok.samples = 5;
  ok.solvers = {"simplex"};
  ok.outDir = freshDir("bad").string();
  auto o = ok;
  o.orders = {0};
  expectThrowNaming(o, "--orders");
  o = ok;
  o.orders = {1001};
  expectThrowNaming(o, "--orders");
  o = ok;
  o.samples = 0;
  expectThrowNaming(o, "--samples");
  o = ok;
  o.solvers = {"gurobi"};
  expectThrowNaming(o, "gurobi");
  o = ok;
  o.formulation = "dense";
  expectThrowNaming(o, "dense");
  o = ok;
  o.umax = -1;
  expectThrowNaming(o, "--umax");
  EXPECT_FALSE(fs::exists(ok.outDir));  // nothing written for bad options
}

TEST(RuntimeStudy, QuantileIsTheNearestRank) {
  std::vector<double> v;
  for (int i = 100; i >= 1; --i) v.push_back(i);
  EXPECT_EQ(app::quantile(v, 0.5), 50.0);
  EXPECT_EQ(app::quantile(v, 0.99), 99.0);
  EXPECT_EQ(app::quantile(v, 1.0), 100.0);
  EXPECT_EQ(app::quantile(v, 0.0), 1.0);
  EXPECT_EQ(app::quantile({7.0}, 0.99), 7.0);
  EXPECT_THROW(app::quantile({}, 0.5), std::invalid_argument);
}

}  // namespace
