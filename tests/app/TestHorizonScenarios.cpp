// Issue 10's scenarios under the receding-horizon controller, checked on the CSV each run writes
// (app::runScenario with files, read back with lpctl_test::readRunCsv), plus the horizon-1
// equivalence with the report's one-step controller and the options' validation (exit 2 naming
// the option). Durations are as short as each claim allows (the suite runs on 2 cores).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "TestCliSupport.h"
#include "TestCsv.h"
#include "app/cli/ExitCodes.h"
#include "app/control/SampleIterationLimit.h"
#include "app/run/RunScenario.h"

namespace {

namespace fs = std::filesystem;
using lpctl_test::Csv;

// |u| difference allowed between the one-step LP and the horizon LP at H = 1: the same LP in
// another column order and scaling, solved to the simplex's tolerances (input units).
constexpr double kHorizonOneTolerance = 1e-9;

struct ScenarioRun {
  app::RunOutcome outcome;
  Csv csv;
  std::string log;  // what the run wrote to its error stream (LP failures)
};

// Runs scenario `name` with `options`, writing its CSV and JSON to a fresh folder, and reads the
// CSV back (exit codes 0 and 3 write files).
ScenarioRun runWithFiles(const std::string& name, app::OptionMap options) {
  const fs::path dir = lpctl_test::freshTempPath("horizon");
  options["out"] = dir.string();
  std::ostringstream log;
  app::RunRequest request;
  request.writeFiles = true;
  request.log = &log;
  ScenarioRun r;
  r.outcome = app::runScenario(name, options, request);
  r.log = log.str();
  if (!r.outcome.csvPath.empty() && fs::exists(r.outcome.csvPath))
    r.csv = lpctl_test::readRunCsv(r.outcome.csvPath);
  fs::remove_all(dir);
  return r;
}

std::vector<double> errorOf(const Csv& csv, int i) {
  const std::vector<double>&x = csv["x" + std::to_string(i)], &xd = csv["xd" + std::to_string(i)];
  std::vector<double> e(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) e[k] = std::abs(x[k] - xd[k]);
  return e;
}

double maxAbsFrom(const Csv& csv, const std::vector<double>& v, double fromTime) {
  double m = 0.0;
  for (std::size_t k = 0; k < v.size(); ++k)
    if (csv["t"][k] >= fromTime) m = std::max(m, std::abs(v[k]));
  return m;
}

int countStatus(const Csv& csv, const std::string& status) {
  return static_cast<int>(std::count(csv.lpStatus.begin(), csv.lpStatus.end(), status));
}

}  // namespace

TEST(MassOffset, OneStepKeepsTheOffsetAndSurvivesItsInfeasibleLp) {
  // The report's one-step LP cannot move the position (u enters x̂(k+1) only through the velocity):
  // the 1 m offset stays, and near t = pi/2 the prediction leaves |x1| <= 6 m (5 + 1 > 6).
  const ScenarioRun r = runWithFiles("mass-offset", {{"horizon", "1"}, {"duration", "2.5"}});
  ASSERT_EQ(r.outcome.exitCode, app::kExitLpFailure) << r.outcome.message;
  ASSERT_EQ(r.csv.rows(), 2501u);  // survived: every sample recorded
  const std::vector<double> e = errorOf(r.csv, 1);
  EXPECT_GT(*std::min_element(e.begin(), e.end()), 0.9);
  int infeasible = 0;
  double first = -1.0;
  for (std::size_t k = 0; k < r.csv.rows(); ++k)
    if (r.csv.lpStatus[k] != "optimal") {
      ++infeasible;
      if (first < 0) first = r.csv["t"][k];
    }
  EXPECT_GT(infeasible, 0);
  EXPECT_NEAR(first, M_PI / 2, 0.3);  // near pi/2, where x_d,1 + 1 = 5 sin t + 1 reaches 6
  EXPECT_NE(r.log.find("LP failed at sample"), std::string::npos) << r.log;
  EXPECT_FALSE(r.outcome.report["parameters"].contains("horizon"));  // the report's LP ran
}

TEST(MassOffset, DefaultsRemoveTheOffsetWithinThreeSeconds) {
  const ScenarioRun r = runWithFiles("mass-offset", {{"duration", "5"}});
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message;
  EXPECT_EQ(countStatus(r.csv, "optimal"), static_cast<int>(r.csv.rows()));  // every LP optimal
  EXPECT_NEAR(r.csv["x1"][0] - r.csv["xd1"][0], 1.0, 1e-12);                 // started 1 m off
  EXPECT_LT(maxAbsFrom(r.csv, errorOf(r.csv, 1), 3.0), 1e-3);                // and stays below
  EXPECT_LE(maxAbsFrom(r.csv, r.csv["u1"], 0.0), 10.0);
  EXPECT_EQ(r.outcome.report["parameters"]["horizon"], 50);
  EXPECT_EQ(r.outcome.report["lp"]["non_optimal_samples"].size(), 0u);
}

TEST(MassOffset, SoftStateBoundsKeepTheOneStepLpFeasible) {
  // Hard bounds: infeasible near pi/2 (test above); soft bounds: the least-violating input.
  const ScenarioRun r = runWithFiles("mass-offset",
                             {{"horizon", "1"}, {"soft-state-bounds", "1000"}, {"duration", "2.5"}});
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message;
  EXPECT_EQ(countStatus(r.csv, "optimal"), static_cast<int>(r.csv.rows()));
  EXPECT_EQ(r.outcome.report["parameters"]["state_bounds"], "soft");
}

TEST(ArmOffset, DefaultsBringTheJointsOntoTheReferenceWithinThreeSeconds) {
  const ScenarioRun r = runWithFiles("arm-offset", {{"duration", "4"}});
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message;
  EXPECT_NEAR(r.csv["x1"][0] - r.csv["xd1"][0], 0.05, 1e-12);
  EXPECT_NEAR(r.csv["x2"][0] - r.csv["xd2"][0], 0.05, 1e-12);
  EXPECT_LT(maxAbsFrom(r.csv, errorOf(r.csv, 1), 3.0), 1e-3);
  EXPECT_LT(maxAbsFrom(r.csv, errorOf(r.csv, 2), 3.0), 1e-3);
  EXPECT_LE(maxAbsFrom(r.csv, r.csv["u1"], 0.0), 50.0);
  EXPECT_LE(maxAbsFrom(r.csv, r.csv["u2"], 0.0), 50.0);
  EXPECT_EQ(countStatus(r.csv, "optimal"), static_cast<int>(r.csv.rows()));
}

TEST(ArmWall, StaysBelowTheWallAndReturnsToTheCircle) {
  const ScenarioRun r = runWithFiles("arm-wall", {});
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message;
  const Csv& c = r.csv;
  double maxExcess = -1e300, maxRefAbove = -1e300;
  double exitTime = -1.0;
  bool refAbove = false;
  int late = 0, checked = 0;
  for (std::size_t k = 0; k < c.rows(); ++k) {
    maxExcess = std::max(maxExcess, c["ee_y"][k] - c["wall_y"][k]);
    maxRefAbove = std::max(maxRefAbove, c["ee_y_ref"][k] - c["wall_y"][k]);
    const bool above = c["ee_y_ref"][k] > c["wall_y"][k];
    if (refAbove && !above) exitTime = c["t"][k];
    refAbove = above;
    if (!above && exitTime >= 0.0 && c["t"][k] >= exitTime + 0.5) {
      ++checked;
      if (std::hypot(c["ee_x"][k] - c["ee_x_ref"][k], c["ee_y"][k] - c["ee_y_ref"][k]) >= 1e-3) ++late;
    }
  }
  EXPECT_LE(maxExcess, 1e-4);       // never more than 0.1 mm above the wall
  EXPECT_GT(maxRefAbove, 0.15);     // the circle does go above it (0.5 m vs 0.3 m)
  EXPECT_GT(checked, 1000);         // the return was checked on the rest of the turn
  EXPECT_EQ(late, 0);               // back on the circle within 0.5 s
  EXPECT_EQ(countStatus(c, "optimal"), static_cast<int>(c.rows()));
  EXPECT_EQ(r.outcome.report["parameters"]["state_constraints"], "wall y <= 0.3 m");
}

TEST(ArmWall, OneStepCannotEnforceTheWallAndSaysSo) {
  const ScenarioRun r = runWithFiles("arm-wall", {{"horizon", "1"}, {"duration", "1.5"}});
  ASSERT_EQ(r.outcome.exitCode, app::kExitLpFailure) << r.outcome.message;
  EXPECT_NE(r.log.find("LP failed at sample"), std::string::npos);
  const nlohmann::ordered_json& ranges = r.outcome.report["lp"]["non_optimal_samples"];
  ASSERT_GT(ranges.size(), 0u);
  int listed = 0;
  for (const auto& range : ranges) {
    const int first = range[0], last = range[1];
    for (int k = first; k <= last; ++k) EXPECT_NE(r.csv.lpStatus[k], "optimal") << k;
    listed += last - first + 1;
  }
  EXPECT_EQ(listed, r.outcome.report["lp"]["non_optimal"].get<int>());
  EXPECT_EQ(listed, static_cast<int>(r.csv.rows()) - countStatus(r.csv, "optimal"));
  double maxExcess = -1e300;
  for (std::size_t k = 0; k < r.csv.rows(); ++k)
    maxExcess = std::max(maxExcess, r.csv["ee_y"][k] - r.csv["wall_y"][k]);
  EXPECT_GT(maxExcess, 1e-2);  // the held inputs carry the end effector through the wall
}

TEST(ChainLong, DefaultsKeepEveryStateOnItsReferenceForSixtySeconds) {
  const ScenarioRun r = runWithFiles("chain-long", {});
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message;
  ASSERT_EQ(r.csv.rows(), 60001u);
  for (int i = 1; i <= 10; ++i) EXPECT_LT(maxAbsFrom(r.csv, errorOf(r.csv, i), 0.0), 1e-2) << "x" << i;
  // The drift regression (session 6): with a flat terminal weight 1e5 the LP left x1 and x2
  // uncorrected and x1's error grew ~t² (1.7e-5 by 20 s, 4.1e-4 by 60 s, 2.8e-2 by 400 s); with
  // the graded terminal weights it is 1.4e-10 from 1 s on and stays there (measured to 400 s).
  EXPECT_LT(maxAbsFrom(r.csv, errorOf(r.csv, 1), 10.0), 1e-8);
  EXPECT_LT(maxAbsFrom(r.csv, errorOf(r.csv, 2), 10.0), 1e-8);
}

TEST(ChainLong, GradedTerminalWeightsFitEveryOrder) {
  // chain-long's default terminal weights 1e9,1e8,1e7,1e6,1e5 (five entries) at another order:
  // the first n entries, the last one repeated (app::perStateOption); a given list still needs n.
  const std::vector<std::pair<std::string, std::vector<double>>> cases{
      {"3", {1e9, 1e8, 1e7}}, {"7", {1e9, 1e8, 1e7, 1e6, 1e5, 1e5, 1e5}}};
  for (const auto& [order, expected] : cases) {
    const std::unique_ptr<app::PreparedScenario> p =
        app::prepareScenario("chain-long", {{"order", order}, {"duration", "0.002"}});
    EXPECT_EQ(p->parameters().at("terminal_weights").get<std::vector<double>>(), expected) << order;
  }
  const app::RunOutcome bad = app::runScenario(
      "chain-long", {{"order", "7"}, {"duration", "0.002"}, {"terminal-weight", "1e9,1e8,1e7,1e6,1e5"}},
      app::RunRequest{});
  EXPECT_EQ(bad.exitCode, app::kExitBadInput);
  EXPECT_NE(bad.message.find("--terminal-weight must have 7 entries"), std::string::npos) << bad.message;
}

TEST(ChainLong, AnLpThatCannotReachAnOptimumEndsTheRunAtItsPivotBound) {
  // Order 14 with chain-long's ZOH over 0.05 s: Δ's coefficients span 1 .. 0.05^14/14! ≈ 7e-30,
  // and sample 0's LP pivots without end (before the bound: 1e6 pivots, 55 s, for one sample).
  // The run must end at that sample, within app::sampleIterationLimit pivots, exit 4, keeping
  // the CSV up to it (one row, the input held at zero).
  // The flat terminal weight 1e5 of the earlier default keeps it at sample 0 (the graded default
  // solves samples 0..2 and stops at sample 3's bound, 18,220 pivots).
  std::string flat = "1e5";
  for (int i = 1; i < 14; ++i) flat += ",1e5";
  const ScenarioRun r =
      runWithFiles("chain-long", {{"order", "14"}, {"duration", "0.003"}, {"terminal-weight", flat}});
  EXPECT_EQ(r.outcome.exitCode, app::kExitRunFailure);
  const std::string& m = r.outcome.message;
  EXPECT_NE(m.find("sample 0 (t = 0 s)"), std::string::npos) << m;
  // M + N of this LP: nH dynamics rows and 2nH + rH + 1 columns (n = 14, r = 1, H = 20).
  const int rows = 14 * 20, cols = 2 * 14 * 20 + 20 + 1;
  EXPECT_NE(m.find(std::to_string(app::sampleIterationLimit(rows, cols)) + " pivots"),
            std::string::npos) << m;
  for (const char* option : {"--order", "--prediction-dt", "--horizon"})
    EXPECT_NE(m.find(option), std::string::npos) << m;
  ASSERT_EQ(r.csv.lpStatus.size(), 1u);
  EXPECT_EQ(r.csv.lpStatus[0], "iteration_limit");
  EXPECT_EQ(r.csv["u1"][0], 0.0);  // held: zero at k = 0
}

TEST(HorizonOne, AppliesTheOneStepControllersInputs) {
  // --discretization euler given: the horizon LP at H = 1 (Euler, dt) against the report's LP.
  const std::vector<std::pair<std::string, app::OptionMap>> cases{
      {"mass", {}}, {"chain", {{"duration", "0.5"}}}, {"arm-circle", {}}};
  for (const auto& [name, base] : cases) {
    app::OptionMap horizon = base;
    horizon["horizon"] = "1";
    horizon["discretization"] = "euler";
    const ScenarioRun a = runWithFiles(name, base), b = runWithFiles(name, horizon);
    ASSERT_EQ(a.outcome.exitCode, app::kExitOk) << name << a.outcome.message;
    ASSERT_EQ(b.outcome.exitCode, app::kExitOk) << name << b.outcome.message;
    EXPECT_FALSE(a.outcome.report["parameters"].contains("horizon"));
    EXPECT_EQ(b.outcome.report["parameters"]["horizon"], 1);
    ASSERT_EQ(a.csv.rows(), b.csv.rows());
    for (const std::string& u : {std::string("u1"), std::string(name == "arm-circle" ? "u2" : "u1")}) {
      double diff = 0.0;
      for (std::size_t k = 0; k < a.csv.rows(); ++k) diff = std::max(diff, std::abs(a.csv[u][k] - b.csv[u][k]));
      EXPECT_LE(diff, kHorizonOneTolerance) << name << " " << u;
    }
  }
}

TEST(HorizonOptions, BadValuesAreExitTwoNamingTheOption) {
  const std::vector<std::pair<app::OptionMap, std::string>> cases{
      {{{"horizon", "0"}}, "--horizon"},
      {{{"horizon", "201"}}, "--horizon"},
      {{{"horizon", "2.5"}}, "--horizon"},
      {{{"discretization", "rk4"}}, "--discretization"},
      {{{"prediction-dt", "0"}}, "--prediction-dt"},
      {{{"terminal-weight", "1,2,3"}}, "--terminal-weight"},
      {{{"input-weight", "-1"}}, "--input-weight"},
      {{{"rate-weight", "nan"}}, "--rate-weight"},
      {{{"soft-state-bounds", "-2"}}, "--soft-state-bounds"},
      {{{"x0", "1,2,3"}}, "--x0"},
      {{{"x0-offset", "1"}}, "--x0-offset"},
      {{{"x0", "1,inf"}}, "--x0"},
      {{{"x0", "1,2"}, {"x0-offset", "0,0"}}, "--x0"},
  };
  for (const auto& [options, option] : cases) {
    const app::RunOutcome o = app::runScenario("mass-offset", options);
    EXPECT_EQ(o.exitCode, app::kExitBadInput) << option;
    EXPECT_NE(o.message.find(option), std::string::npos) << o.message;
  }
  const app::RunOutcome wall = app::runScenario("arm-wall", {{"wall-y", "inf"}});
  EXPECT_EQ(wall.exitCode, app::kExitBadInput);
  EXPECT_NE(wall.message.find("--wall-y"), std::string::npos) << wall.message;
}

TEST(HorizonOptions, X0SetsTheStartOfAnyScenario) {
  app::RunRequest request;
  request.keepRecord = true;
  const app::RunOutcome o = app::runScenario("mass", {{"x0", "2,4"}, {"duration", "0.01"}}, request);
  ASSERT_EQ(o.exitCode, app::kExitOk) << o.message;
  EXPECT_EQ(o.record->state()(0, 0), 2.0);
  EXPECT_EQ(o.record->state()(1, 0), 4.0);
  EXPECT_EQ(o.report["parameters"]["x0"].get<std::vector<double>>(), (std::vector<double>{2.0, 4.0}));
  const app::RunOutcome off = app::runScenario("mass-offset", {{"x0-offset", "-0.5,0"}, {"duration", "0.01"}}, request);
  ASSERT_EQ(off.exitCode, app::kExitOk) << off.message;
  EXPECT_EQ(off.record->state()(0, 0), -0.5);  // x_d,1(0) = 5 sin 0 = 0
}
