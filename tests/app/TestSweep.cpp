// lpctl sweep / sweep-task / sweep-merge: the grid, validation, the table, threads, resume,
// Slurm emission without Slurm (the real-Slurm test is tests/slurm/, label slurm).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/scenarios/Registry.h"
#include "app/studies/SweepGrid.h"
#include "app/studies/SweepSlurm.h"
#include "app/studies/SweepTable.h"
#include "tests/app/TestCliSupport.h"

namespace fs = std::filesystem;
using lpctl_test::freshTempPath;
using lpctl_test::readFile;
using lpctl_test::runLpctl;

namespace {

// A short mass run keeps each point at a few hundred samples.
const std::vector<std::string> kShort{"--duration", "0.4"};

std::vector<std::string> args(std::vector<std::string> a, const std::vector<std::string>& more = kShort) {
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

// sweep.csv without the timing columns, as rows of cells.
std::vector<std::vector<std::string>> withoutTiming(const fs::path& csv) {
  const app::SweepTable t = app::readSweepCsv(csv.string());
  std::vector<std::vector<std::string>> rows{{}};
  std::vector<bool> keep;
  for (const std::string& h : t.header) {
    keep.push_back(!app::isTimingColumn(h));
    if (keep.back()) rows[0].push_back(h);
  }
  for (const auto& r : t.rows) {
    rows.emplace_back();
    for (std::size_t c = 0; c < r.size(); ++c)
      if (keep[c]) rows.back().push_back(r[c]);
  }
  return rows;
}

}  // namespace

TEST(SweepGrid, RangeIncludesHiAndRoundsToTwelveDigits) {
  const auto v = app::rangeValues("2:10:0.5", "--vary");
  ASSERT_EQ(v.size(), 17u);
  EXPECT_EQ(v.front(), "2");
  EXPECT_EQ(v[1], "2.5");
  EXPECT_EQ(v.back(), "10");
  const auto tenths = app::rangeValues("0.1:0.5:0.1", "--vary");
  EXPECT_EQ(tenths, (std::vector<std::string>{"0.1", "0.2", "0.3", "0.4", "0.5"}));
  EXPECT_THROW(app::rangeValues("1:0:1", "--vary"), std::invalid_argument);
  EXPECT_THROW(app::rangeValues("0:1:0", "--vary"), std::invalid_argument);
  EXPECT_THROW(app::rangeValues("0:1", "--vary"), std::invalid_argument);
  EXPECT_THROW(app::rangeValues("0:1e9:1", "--vary"), std::invalid_argument);
}

TEST(SweepGrid, AListOptionTakesItsListsSeparatedBySemicolons) {
  // Both spellings of two weight vectors: lists separated by ';', or values by ',' with ';'
  // inside a list. A text that is valid only one way is read that way.
  const app::SweepGrid a = app::makeSweepGrid("mass", {}, {"weights=1,1;10,1"});
  EXPECT_EQ(a.pointValues(0), (std::vector<std::string>{"1,1"}));
  EXPECT_EQ(a.pointValues(1), (std::vector<std::string>{"10,1"}));
  const app::SweepGrid b = app::makeSweepGrid("mass", {}, {"weights=1;1,10;1"});
  EXPECT_EQ(b.pointValues(0), (std::vector<std::string>{"1,1"}));
  EXPECT_EQ(b.pointValues(1), (std::vector<std::string>{"10,1"}));
  EXPECT_EQ(app::makeSweepGrid("mass", {}, {"weights=2,1;3,1;4,1"}).size(), 3u);
}

TEST(SweepGrid, FirstVaryIsTheSlowestAxis) {
  const app::SweepGrid g = app::makeSweepGrid("mass", {{"dt", "0.002"}},
                                              {"umax=2,4,6", "weights=10;1,1;1"});
  ASSERT_EQ(g.size(), 6u);
  EXPECT_EQ(g.pointValues(0), (std::vector<std::string>{"2", "10,1"}));
  EXPECT_EQ(g.pointValues(1), (std::vector<std::string>{"2", "1,1"}));
  EXPECT_EQ(g.pointValues(2), (std::vector<std::string>{"4", "10,1"}));
  EXPECT_EQ(g.pointValues(5), (std::vector<std::string>{"6", "1,1"}));
  const app::OptionMap p = g.pointOptions(3);
  EXPECT_EQ(p.at("umax"), "4");
  EXPECT_EQ(p.at("weights"), "1,1");
  EXPECT_EQ(p.at("dt"), "0.002");
  EXPECT_THROW(g.pointValues(6), std::out_of_range);
  // The description file reads back to the same grid.
  const app::SweepGrid back = app::sweepGridFromJson(app::sweepGridJson(g), "x");
  EXPECT_EQ(back.pointOptions(4), g.pointOptions(4));
}

TEST(SweepGrid, VaryIsCheckedWithTheOptionsOwnRules) {
  const auto message = [](const std::vector<std::string>& vary, app::OptionMap base = {}) {
    try {
      app::makeSweepGrid("mass", base, vary);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({"order=1,2"}).find("mass has no option --order"), std::string::npos);
  EXPECT_NE(message({"dt=0.001,-1"}).find("--dt must be a finite number > 0"), std::string::npos);
  EXPECT_NE(message({"umax"}).find("--vary 'umax'"), std::string::npos);
  EXPECT_NE(message({"weights=1:3:1"}).find("range needs a number option"), std::string::npos);
  EXPECT_NE(message({"umax=1,2"}, {{"umax", "3"}}).find("also given as a fixed option"),
            std::string::npos);
  EXPECT_NE(message({"umax=1", "umax=2"}).find("varied twice"), std::string::npos);
  EXPECT_NE(message({"out=a,b"}).find("cannot vary"), std::string::npos);
  EXPECT_NE(message({"umax=1,1"}).find("listed twice"), std::string::npos);
  EXPECT_NE(message({}).find("at least one"), std::string::npos);
  EXPECT_EQ(message({"umax=1,2"}, {{"bogus", "1"}}), "unknown option --bogus (see lpctl mass --help)");
}

TEST(SweepGrid, PointCountIsLimitedBeforeTheProductCouldWrapAround) {
  // Four axes of 2^16 values multiply to 2^64, which is 0 in size_t: the grid must be refused
  // as too large when the second axis joins, not accepted as an empty sweep.
  const std::vector<std::string> vary{"umax=1:65536:1", "mass=1:65536:1", "duration=1:65536:1",
                                      "kalman-q=1:65536:1"};
  try {
    app::makeSweepGrid("mass", {}, vary);
    FAIL() << "a grid of 2^64 points was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("the grid has 4294967296 points (at most 100000)"), std::string::npos)
        << e.what();
  }
}

TEST(SweepSlurm, TimeLimitTakesSlurmsFormsAndNothingElse) {
  for (const char* ok : {"5", "05:30", "1:00:00", "2-12", "2-12:30", "2-12:30:15", "999999999"})
    EXPECT_NO_THROW(app::checkSlurmTimeLimit(ok)) << ok;
  for (const char* bad : {"", "ten", "1:", "1:2:3:4", "1:234", "1-", "-5", "1-123", "1-2-3", "5 ",
                                "1000000000", "1:2a"})
    EXPECT_THROW(app::checkSlurmTimeLimit(bad), std::invalid_argument) << "'" << bad << "'";
  // A million digits is refused with a short message (a std::regex overflowed the stack here).
  try {
    app::checkSlurmTimeLimit(std::string(1000000, '7'));
    FAIL() << "a million digits accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_LT(std::string(e.what()).size(), 200u);
    EXPECT_EQ(std::string(e.what()).rfind("--time-limit '7777", 0), 0u) << e.what();
  }
}

TEST(SweepSlurm, PartitionAndAccountCannotLeaveTheirSbatchLine) {
  for (const std::string& ok : std::vector<std::string>{"short", "gpu,cpu", "a_b.c-d", std::string(128, 'p')})
    EXPECT_NO_THROW(app::checkSlurmName("partition", ok)) << ok;
  for (const std::string& bad : std::vector<std::string>{"", "a b", "a\nexec rm -rf ~", "x#y", "$(id)", std::string(129, 'p')})
    EXPECT_THROW(app::checkSlurmName("account", bad), std::invalid_argument) << "'" << bad << "'";
}

TEST(SweepTable, UnitsBecomeColumnSuffixes) {
  EXPECT_EQ(app::unitSuffix("N m"), "Nm");
  EXPECT_EQ(app::unitSuffix("N\xC2\xB7m"), "Nm");
  EXPECT_EQ(app::unitSuffix("rad/s"), "rad/s");
}

TEST(SweepCli, BadInputExitsTwoWithoutAFolder) {
  const fs::path dir = freshTempPath("sweep-bad");
  for (const auto& a : std::vector<std::vector<std::string>>{
           {"sweep", "mass", "--vary", "umax=-1,2", "--out", dir.string()},
           {"sweep", "mass", "--vary", "nothere=1,2", "--out", dir.string()},
           {"sweep", "nosuch", "--vary", "umax=1,2", "--out", dir.string()},
           {"sweep", "mass", "--vary", "umax=1,2", "--order", "3", "--out", dir.string()},
           {"sweep", "mass", "--vary", "umax=1,2", "--vary", "dt=0.001,0.002", "--vary",
            "weights=1;1,2;2", "--plot", "--out", dir.string()},
           {"sweep", "mass", "--vary", "umax=1,2", "--weights", "1,2,3", "--out", dir.string()},
           {"sweep", "mass", "--vary", "umax=1,2", "--emit", "pbs", dir.string()},
           {"sweep", "mass", "--vary", "umax=1,2", "--time-limit", "ten", "--emit", "slurm",
            dir.string()}}) {
    const auto r = runLpctl(a);
    EXPECT_EQ(r.code, 2) << a[3] << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("lpctl sweep: ", 0), 0u) << r.err;
    EXPECT_FALSE(fs::exists(dir)) << r.err;
  }
}

TEST(SweepCli, RowsDoNotDependOnJobs) {
  const fs::path one = freshTempPath("sweep-j1"), two = freshTempPath("sweep-j2");
  const std::vector<std::string> grid{"sweep", "mass", "--vary", "umax=3:7:1", "--vary",
                                      "weights=10;1,1;1"};
  // 2 s: the reference's force 5 sin t passes the 3 N and 4 N bounds, not 7 N.
  const auto a = runLpctl(args(grid, {"--duration", "2", "--jobs", "1", "--out", one.string()}));
  const auto b = runLpctl(args(grid, {"--duration", "2", "--jobs", "2", "--out", two.string()}));
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  const auto rowsA = withoutTiming(one / "sweep.csv"), rowsB = withoutTiming(two / "sweep.csv");
  ASSERT_EQ(rowsA.size(), 11u);  // header + 5 x 2 points
  EXPECT_EQ(rowsA, rowsB);
  const std::vector<std::string> header{"point", "umax_N", "weights", "x1_err_max_m", "x1_err_rms_m",
                                        "x2_err_max_m/s", "x2_err_rms_m/s", "u_max_abs_N",
                                        "effort_N_s", "samples_at_bound", "lp_non_optimal",
                                        "exit_code"};
  EXPECT_EQ(rowsA[0], header);
  // The table's figures are the run's: max |u| never above the point's umax, and a bound of 3 N
  // binds more often than 7 N.
  const app::SweepTable t = app::readSweepCsv((one / "sweep.csv").string());
  for (const auto& row : t.rows)
    EXPECT_LE(std::stod(row[t.column("u_max_abs_N")]), std::stod(row[t.column("umax_N")]) * (1 + 1e-9));
  EXPECT_GT(std::stoi(t.rows[0][t.column("samples_at_bound")]),
            std::stoi(t.rows[8][t.column("samples_at_bound")]));
  EXPECT_EQ(t.rows[3][t.column("weights")], "1,1");
  // The row equals the point's own run.
  const auto single = runLpctl({"mass", "--umax", "3", "--weights", "1,1", "--duration", "2",
                                "--out", (one / "single").string()});
  ASSERT_EQ(single.code, 0) << single.err;
  const std::string json = readFile(one / "single" / "mass.json");
  ASSERT_EQ(t.rows[1][t.column("umax_N")], "3");
  ASSERT_EQ(t.rows[1][t.column("weights")], "1,1");
  EXPECT_NE(json.find("\"max\": " + t.rows[1][t.column("x1_err_max_m")]), std::string::npos);
}

TEST(SweepCli, ResumeRunsOnlyMissingPointsAndKeepRunsWritesEachRun) {
  const fs::path dir = freshTempPath("sweep-resume");
  const std::vector<std::string> grid{"sweep", "mass", "--vary", "umax=2,4,8", "--keep-runs",
                                      "--out", dir.string()};
  const auto first = runLpctl(args(grid));
  ASSERT_EQ(first.code, 0) << first.err;
  EXPECT_TRUE(fs::exists(dir / "runs" / "point-000001.csv"));
  EXPECT_TRUE(fs::exists(dir / "runs" / "point-000001.json"));
  const std::string before = readFile(dir / "sweep.csv");
  fs::remove(dir / "points" / "000001.json");
  fs::remove(dir / "sweep.csv");
  const auto resumed = runLpctl(args(grid, {"--duration", "0.4", "--resume"}));
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("(1 run, 2 already finished"), std::string::npos) << resumed.out;
  EXPECT_EQ(withoutTiming(dir / "sweep.csv").size(), 4u);
  // Another grid in the same folder is refused with --resume.
  const auto other = runLpctl(args({"sweep", "mass", "--vary", "umax=2,5", "--resume", "--out",
                                    dir.string()}));
  EXPECT_EQ(other.code, 2);
  EXPECT_NE(other.err.find("describes another sweep"), std::string::npos) << other.err;
  (void)before;
}

TEST(SweepCli, FailingPointIsARowWithItsExitCode) {
  // --xmax 0.05,50 makes the position bound unreachable: that point's LPs fail (exit 3), the
  // sweep goes on and ends with 3.
  const fs::path dir = freshTempPath("sweep-fail");
  const auto r = runLpctl(args({"sweep", "mass", "--vary", "xmax=6;50,0.05;50", "--out", dir.string()}));
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("point 1 (xmax=0.05,50): exit code 3: "), std::string::npos) << r.err;
  const app::SweepTable t = app::readSweepCsv((dir / "sweep.csv").string());
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][t.column("exit_code")], "0");
  EXPECT_EQ(t.rows[0][t.column("lp_non_optimal")], "0");
  EXPECT_EQ(t.rows[1][t.column("exit_code")], "3");
  EXPECT_GT(std::stoi(t.rows[1][t.column("lp_non_optimal")]), 0);
}

TEST(SweepCli, EveryPointIsBuiltBeforeAnythingIsWritten) {
  // The second point's plant cannot be made (accuracy below the floor), the third names no solver.
  const fs::path dir = freshTempPath("sweep-build");
  const auto plant = runLpctl(args({"sweep", "mass", "--vary", "accuracy=1e-10,1e-20", "--out", dir.string()}));
  EXPECT_EQ(plant.code, 2);
  // --accuracy's range is an option rule now (OptionSpec::minNumber): the --vary value is refused
  // while the grid is parsed, naming the option and the value, before any point is built.
  EXPECT_EQ(plant.err.rfind("lpctl sweep: ", 0), 0u) << plant.err;
  EXPECT_NE(plant.err.find("--accuracy"), std::string::npos) << plant.err;
  EXPECT_NE(plant.err.find("1e-20"), std::string::npos) << plant.err;
  const auto solver = runLpctl(args({"sweep", "mass", "--vary", "solver=simplex,glpk,nosuch", "--out", dir.string()}));
  EXPECT_EQ(solver.code, 2);
  EXPECT_NE(solver.err.find("point 2 (solver=nosuch): --solver: unknown solver 'nosuch'"), std::string::npos)
      << solver.err;
  EXPECT_FALSE(fs::exists(dir));
}

TEST(SweepCli, EmittedTasksMergeToTheLocalSweep) {
  const fs::path local = freshTempPath("sweep-local"), emitted = freshTempPath("sweep-emit");
  const std::vector<std::string> grid{"sweep", "mass", "--vary", "umax=2:5:1"};
  ASSERT_EQ(runLpctl(args(grid, {"--duration", "0.4", "--out", local.string()})).code, 0);
  const auto e = runLpctl(args(grid, {"--duration", "0.4", "--chunk", "3", "--array-throttle", "2",
                                      "--time-limit", "5", "--partition", "short", "--emit",
                                      "slurm", emitted.string()}));
  ASSERT_EQ(e.code, 0) << e.err;
  const std::string script = readFile(emitted / "sweep.sbatch");
  EXPECT_NE(script.find("#SBATCH --array=0-1%2\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --time=5\n"), std::string::npos);
  EXPECT_NE(script.find("#SBATCH --partition=short\n"), std::string::npos);
  EXPECT_NE(script.find(" sweep-task '" + fs::absolute(emitted).lexically_normal().string() + "' \"$SLURM_ARRAY_TASK_ID\""),
            std::string::npos) << script;
  EXPECT_FALSE(fs::exists(emitted / "sweep.csv"));
  // Before any task: every point is missing, named.
  const auto none = runLpctl({"sweep-merge", emitted.string()});
  EXPECT_EQ(none.code, 1);
  EXPECT_NE(none.err.find("4 of 4 points missing"), std::string::npos) << none.err;
  ASSERT_EQ(runLpctl({"sweep-task", emitted.string(), "1"}).code, 0);  // points 3
  const auto partial = runLpctl({"sweep-merge", emitted.string()});
  EXPECT_EQ(partial.code, 1);
  EXPECT_NE(partial.err.find(": 0, 1, 2"), std::string::npos) << partial.err;
  ASSERT_EQ(runLpctl({"sweep-task", emitted.string(), "0"}).code, 0);  // points 0..2
  EXPECT_EQ(runLpctl({"sweep-task", emitted.string(), "2"}).code, 2);  // no such task
  const auto merged = runLpctl({"sweep-merge", emitted.string(), "--plot"});
  ASSERT_EQ(merged.code, 0) << merged.err;
  EXPECT_EQ(withoutTiming(emitted / "sweep.csv"), withoutTiming(local / "sweep.csv"));
  EXPECT_NE(readFile(emitted / "sweep.svg").find("<polyline"), std::string::npos);
}

TEST(SweepCli, PlotDrawsLinesForOneAxisAndHeatMapsForTwo) {
  const fs::path one = freshTempPath("sweep-plot1"), two = freshTempPath("sweep-plot2");
  ASSERT_EQ(runLpctl(args({"sweep", "mass", "--vary", "umax=2,4", "--plot", "--out", one.string()})).code, 0);
  const std::string lines = readFile(one / "sweep.svg");
  EXPECT_NE(lines.find("max |e| over the run, per state"), std::string::npos);
  EXPECT_NE(lines.find("<polyline"), std::string::npos);
  ASSERT_EQ(runLpctl(args({"sweep", "mass", "--vary", "umax=2,4", "--vary", "dt=0.001,0.002",
                           "--plot", "--out", two.string()})).code, 0);
  const std::string heat = readFile(two / "sweep.svg");
  EXPECT_NE(heat.find("max x1 error"), std::string::npos);
  // 4 heat maps of 2 x 2 cells, each cell a rect with its value as tooltip.
  std::size_t cells = 0;
  for (std::size_t at = heat.find("<title>"); at != std::string::npos; at = heat.find("<title>", at + 1)) ++cells;
  EXPECT_EQ(cells, 16u);
}
