// Session 6 tester findings: bad-input messages that name their option, plot/compare refusing
// files lpctl never writes, compare showing a failed run, NaN and overflow in the summary, and
// the sweep's cosmetics. Each test fails on the behaviour the tester saw.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "app/cli/ExitCodes.h"
#include "app/output/Summary.h"
#include "app/studies/SweepTable.h"
#include "tests/app/TestCliSupport.h"

namespace fs = std::filesystem;
using lpctl_test::freshTempPath;
using lpctl_test::readCsv;
using lpctl_test::readFile;
using lpctl_test::readJson;
using lpctl_test::runLpctl;
using lpctl_test::writeFile;

namespace {

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

// Exit 2, one stderr line holding every `needles`, nothing on stdout, no --out folder.
void expectBadInput(std::vector<std::string> args, const std::vector<std::string>& needles) {
  const fs::path out = freshTempPath("msg-bad");
  args.push_back("--out");
  args.push_back(out.string());
  const auto r = runLpctl(args);
  EXPECT_EQ(r.code, app::kExitBadInput) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  for (const std::string& n : needles) EXPECT_NE(r.err.find(n), std::string::npos) << n << " in: " << r.err;
  EXPECT_FALSE(fs::exists(out));
}

// The column `name` of a CSV read by readCsv (header first); -1 if absent.
int columnOf(const std::vector<std::vector<std::string>>& rows, const std::string& name) {
  const auto& h = rows.front();
  const auto it = std::find(h.begin(), h.end(), name);
  return it == h.end() ? -1 : static_cast<int>(it - h.begin());
}

// A minimal lpctl-like CSV with `rows` rows of t, x1, xd1, u1 (no JSON beside it).
std::string smallCsv(int rows) {
  std::string s = "t,x1,xd1,u1\n";
  for (int k = 0; k < rows; ++k) s += std::to_string(0.001 * k) + ",0.5,0.25,1\n";
  return s;
}

}  // namespace

// ---- 1. bad-input messages name the option ----

TEST(InputMessages, NoiseStdAndKalmanVariancesHaveRangesNamedByTheirOption) {
  // Before: "KalmanFilter: measurement noise must be finite and > 0, got inf" (R = 1e300² = inf)
  // and Riccati messages naming no option.
  expectBadInput({"mass", "--noise-std", "1e300"}, {"--noise-std", "[0, 1e+50]"});
  expectBadInput({"mass", "--noise-std", "1e150"}, {"--noise-std", "[0, 1e+50]"});
  expectBadInput({"mass", "--noise-std", "1e-60"}, {"--noise-std", "[1e-50, 1e50]", "1e-60"});
  expectBadInput({"mass", "--estimator", "kalman", "--kalman-q", "1e-300"}, {"--kalman-q", "[1e-100, 1e+100]"});
  expectBadInput({"mass", "--estimator", "kalman", "--kalman-r", "1e101"}, {"--kalman-r", "[1e-100, 1e+100]"});
  expectBadInput({"mass", "--estimate-disturbance", "--kalman-qd", "1e-101"}, {"--kalman-qd", "[1e-100, 1e+100]"});
  // The ends of the ranges are accepted (the run is short).
  const fs::path out = freshTempPath("msg-noise-ok");
  const auto ok = runLpctl({"mass", "--noise-std", "1e-50", "--duration", "0.01", "--out", out.string()});
  EXPECT_EQ(ok.code, 0) << ok.err;
}

TEST(InputMessages, ARiccatiFailureNamesTheFilterOptions) {
  // Inside the ranges a filter may still have no accurate Riccati solution: the message names
  // the options that set Q and R (here R from --noise-std).
  expectBadInput({"mass", "--noise-std", "1e50", "--kalman-q", "1e-100"},
                 {"--kalman-q 1e-100", "(--noise-std 1e+50 squared)", "--measure full", "Riccati",
                  "did not settle", "larger --kalman-q / --kalman-r ratio"});
  // Measured edge: Q/R = 1e-58 settles (the message's figure), 1e-63 does not.
  expectBadInput({"mass", "--estimator", "kalman", "--kalman-q", "1e-75", "--measure", "positions"},
                 {"--kalman-q 1e-75", "--kalman-r 1e-12 (default)", "--measure positions", "Riccati"});
  const auto ok = runLpctl({"mass", "--estimator", "kalman", "--kalman-q", "1e-70", "--duration", "0.01", "--out",
                            freshTempPath("msg-riccati-ok").string()});
  EXPECT_EQ(ok.code, 0) << ok.err;
}

TEST(InputMessages, SweepSaysPlotCannotVary) {
  // Before: "mass has no option --plot", though `lpctl mass --plot` exists.
  const fs::path dir = freshTempPath("msg-sweep-plot");
  const auto r = runLpctl({"sweep", "mass", "--vary", "plot=true,false", "--out", dir.string()});
  EXPECT_EQ(r.code, app::kExitBadInput);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("--plot"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cannot vary"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("has no option"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir));
}

TEST(InputMessages, UmaxMessageFitsTheController) {
  // mass-lqr solves no LP: its --umax message gives the shared rule, not the LP's precision.
  expectBadInput({"mass-lqr", "--umax", "1e7"}, {"--umax 1e+07", "at most 1e+06", "LP scenarios"});
  const auto lqr = runLpctl({"mass-lqr", "--umax", "1e7", "--out", freshTempPath("msg-umax").string()});
  EXPECT_EQ(lqr.err.find("the LP loses"), std::string::npos) << lqr.err;
  expectBadInput({"mass", "--umax", "1e7"}, {"--umax 1e+07", "the LP loses"});
}

// ---- 2. plot and compare refuse files lpctl never writes ----

TEST(InputMessages, AFolderWhereTheJsonBelongsIsBadInputNamingIt) {
  // Before: exit 4, "failed: basic_filebuf::underflow error reading the file: Is a directory".
  const fs::path dir = freshTempPath("msg-json-folder");
  fs::create_directories(dir / "A.json");
  writeFile(dir / "A.csv", smallCsv(3));
  writeFile(dir / "B.csv", smallCsv(3));
  const fs::path out = dir / "cmp";
  const auto c = runLpctl({"compare", (dir / "A.csv").string(), (dir / "B.csv").string(), "--out", out.string()});
  EXPECT_EQ(c.code, app::kExitBadInput) << c.err;
  EXPECT_EQ(lines(c.err), 1) << c.err;
  EXPECT_NE(c.err.find((dir / "A.json").string()), std::string::npos) << c.err;
  EXPECT_NE(c.err.find("is a folder"), std::string::npos) << c.err;
  EXPECT_NE(c.err.find("expected the run's JSON summary"), std::string::npos) << c.err;
  EXPECT_FALSE(fs::exists(out));
  const auto p = runLpctl({"plot", (dir / "A.csv").string()});
  EXPECT_EQ(p.code, app::kExitBadInput) << p.err;
  EXPECT_NE(p.err.find("is a folder"), std::string::npos) << p.err;
  EXPECT_FALSE(fs::exists(dir / "A.svg"));
}

TEST(InputMessages, ARowWithMoreCellsThanTheHeaderIsRefused) {
  const fs::path dir = freshTempPath("msg-csv-wide");
  fs::create_directories(dir);
  writeFile(dir / "wide.csv", "t,x1,xd1,u1\n0,1,1,0\n0.001,1,1,0,7\n");
  const auto p = runLpctl({"plot", (dir / "wide.csv").string()});
  EXPECT_EQ(p.code, app::kExitBadInput) << p.err;
  EXPECT_NE(p.err.find((dir / "wide.csv").string() + ":3: row has 5 cells, the header 4 columns"), std::string::npos)
      << p.err;
}

TEST(InputMessages, NonFiniteNumbersAreRefusedWhereLpctlWritesThemFiniteAndShownInU) {
  const fs::path dir = freshTempPath("msg-csv-nan");
  fs::create_directories(dir);
  writeFile(dir / "nanx.csv", "t,x1,xd1,u1\n0,1,1,0\n0.001,nan,1,0\n0.002,3,1,0\n");
  writeFile(dir / "infxd.csv", "t,x1,xd1,u1\n0,1,1,0\n0.001,1,-inf,0\n");
  const auto x = runLpctl({"plot", (dir / "nanx.csv").string()});
  EXPECT_EQ(x.code, app::kExitBadInput) << x.err;
  EXPECT_NE(x.err.find("nanx.csv:3: column x1 is nan"), std::string::npos) << x.err;
  const auto xd = runLpctl({"compare", (dir / "infxd.csv").string(), (dir / "nanx.csv").string(), "--out",
                            (dir / "cmp").string()});
  EXPECT_EQ(xd.code, app::kExitBadInput) << xd.err;
  EXPECT_NE(xd.err.find("infxd.csv:3: column xd1 is -inf"), std::string::npos) << xd.err;
  // u may be non-finite (a diverging run's last input): compare shows it instead of a smaller max.
  writeFile(dir / "nanu.csv", "t,x1,xd1,u1\n0,1,1,2\n0.001,1,1,nan\n");
  writeFile(dir / "ok.csv", "t,x1,xd1,u1\n0,1,1,2\n0.001,1,1,3\n");
  const auto c = runLpctl({"compare", (dir / "nanu.csv").string(), (dir / "ok.csv").string(), "--out",
                           (dir / "cmp").string()});
  ASSERT_EQ(c.code, 0) << c.err;
  const auto rows = readCsv(dir / "cmp" / "compare.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1][columnOf(rows, "max_abs_u")], "nan");
  EXPECT_EQ(rows[2][columnOf(rows, "max_abs_u")], "3");
}

// ---- 3. compare shows a failed run ----

TEST(InputMessages, CompareShowsEachRunsExitCodeAndSamplesAndExitsFourForAFailedRun) {
  // Before: exit 0 and the failed run (only sample 0 recorded) as a perfect row.
  const fs::path dir = freshTempPath("msg-compare-failed");
  const auto r = runLpctl({"compare", "--run", "mass --disturbance sin:1e10:1e10 --duration 0.1", "--run",
                           "mass --duration 0.1", "--out", dir.string()});
  EXPECT_EQ(r.code, app::kExitRunFailure) << r.err;
  EXPECT_NE(r.err.find("lpctl compare: 1 of 2 runs ended with a non-zero exit code"), std::string::npos) << r.err;
  const auto rows = readCsv(dir / "compare.csv");
  ASSERT_EQ(rows.size(), 3u);
  // The existing columns stay first, the new ones are appended.
  EXPECT_EQ(rows[0][0], "run");
  EXPECT_EQ(rows[0][17], "lp_max_us");
  const int code = columnOf(rows, "exit_code"), recorded = columnOf(rows, "samples_recorded"),
            planned = columnOf(rows, "samples_planned");
  ASSERT_EQ(code, 18);
  ASSERT_EQ(recorded, 19);
  ASSERT_EQ(planned, 20);
  EXPECT_EQ(rows[1][code], "4");
  EXPECT_EQ(rows[1][recorded], "1");
  EXPECT_EQ(rows[1][planned], "101");
  EXPECT_EQ(rows[2][code], "0");
  EXPECT_EQ(rows[2][recorded], "101");
  const std::string md = readFile(dir / "compare.md");
  EXPECT_NE(md.find("| exit code | samples |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 4 | 1 of 101 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 0 | 101 of 101 |"), std::string::npos) << md;
}

TEST(InputMessages, CompareExitsThreeWhenARunsLpsFailed) {
  const fs::path dir = freshTempPath("msg-compare-lp");
  const auto r = runLpctl({"compare", "--run", "mass --xmax 0.05,50 --duration 0.1", "--run", "mass --duration 0.1",
                           "--out", dir.string()});
  EXPECT_EQ(r.code, app::kExitLpFailure) << r.err;
  const auto rows = readCsv(dir / "compare.csv");
  ASSERT_EQ(rows.size(), 3u);
  // The label "mass --xmax 0.05,50 ..." is a quoted cell with a comma: count from the end.
  ASSERT_GE(rows[1].size(), 3u);
  EXPECT_EQ(rows[1][rows[1].size() - 3], "3");
  EXPECT_EQ(rows[2][rows[2].size() - 3], "0");
}

// ---- 4. overflow and NaN in the summary ----

TEST(InputMessages, ErrorStatsKeepNaNAndScaleTheRms) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> withNan{1.0, nan, 3.0};
  EXPECT_TRUE(std::isnan(app::errorStatsOf(withNan.data(), withNan.size()).max));
  EXPECT_TRUE(std::isnan(app::maxAbsOf(withNan.data(), withNan.size())));
  const std::vector<double> huge{1e300, -1e300, 0.0, 0.0};
  const app::ErrorStats h = app::errorStatsOf(huge.data(), huge.size());
  EXPECT_EQ(h.max, 1e300);
  EXPECT_NEAR(h.rms / 1e300, std::sqrt(0.5), 1e-15);  // e² = 1e600 would overflow
  const std::vector<double> tiny{1e-200, 0.0};
  EXPECT_NEAR(app::errorStatsOf(tiny.data(), tiny.size()).rms / 1e-200, std::sqrt(0.5), 1e-15);
  const std::vector<double> plain{3.0, 4.0};
  EXPECT_EQ(app::errorStatsOf(plain.data(), plain.size()).rms, std::sqrt(12.5));
}

TEST(InputMessages, AHugeErrorHasAFiniteRmsInTheJson) {
  // Before: tracking_error[0].rms = null (e² overflowed to inf).
  const fs::path dir = freshTempPath("msg-rms");
  const auto r = runLpctl({"mass-lqr", "--x0", "1e300,0", "--duration", "0.01", "--out", dir.string()});
  const auto j = readJson(dir / "mass-lqr.json");
  ASSERT_TRUE(j["tracking_error"][0]["rms"].is_number()) << j["tracking_error"][0] << " exit " << r.code;
  const double rms = j["tracking_error"][0]["rms"].get<double>(), max = j["tracking_error"][0]["max"].get<double>();
  EXPECT_GT(rms, 0.0);
  EXPECT_LE(rms, max);
  EXPECT_GE(rms, max / std::sqrt(static_cast<double>(j["samples_recorded"].get<int>())));
}

TEST(InputMessages, ANaNInputDoesNotVanishFromTheSummary) {
  // Before: "max |u| 0 N" while u1 was -nan.
  const fs::path dir = freshTempPath("msg-nan-u");
  const auto r = runLpctl({"mass-lqr", "--no-clip", "--x0", "1e308,-1e308", "--lqr-q", "1e4,1e4", "--out",
                           dir.string()});
  EXPECT_EQ(r.code, app::kExitRunFailure) << r.err;
  EXPECT_NE(r.out.find("max |u| nan N"), std::string::npos) << r.out;
  const auto j = readJson(dir / "mass-lqr.json");
  EXPECT_TRUE(j["max_abs_u"].is_null()) << j["max_abs_u"];  // NaN is null in the JSON
  EXPECT_TRUE(j["failed"].get<bool>());
}

// ---- 5. cosmetics ----

TEST(InputMessages, SweepColumnsCarryTheScenariosUnits) {
  EXPECT_EQ(app::axisUnit("input units", {"m", "m/s"}, "N"), "N");
  EXPECT_EQ(app::axisUnit("state units", {"m", "m/s"}, "N"), "m;m/s");
  EXPECT_EQ(app::axisUnit("state units^2", {"m", "m/s"}, "N"), "m^2;(m/s)^2");
  EXPECT_EQ(app::axisUnit("state units", {"state units", "state units"}, "input units"), "state units");
  EXPECT_EQ(app::axisUnit("s", {"m"}, "N"), "s");
  const fs::path dir = freshTempPath("msg-sweep-units");
  const auto r = runLpctl({"sweep", "mass", "--vary", "disturbance=none,const:0.1", "--vary",
                           "x0-offset=0;0,0.1;0", "--duration", "0.05", "--jobs", "1", "--out", dir.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = readCsv(dir / "sweep.csv");
  EXPECT_EQ(rows[0][1], "disturbance_N");
  EXPECT_EQ(rows[0][2], "x0-offset_m;m/s");
}

TEST(InputMessages, TheSbatchCommentLineCanBeRunAgain) {
  const fs::path dir = freshTempPath("msg-sbatch");
  const auto r = runLpctl({"sweep", "mass", "--vary", "weights=1,1;10,1", "--vary", "xmax=6;50", "--duration", "0.05",
                           "--emit", "slurm", dir.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  // One list alone is spelled with ';' ("xmax=6,50" would be the two values 6 and 50).
  const std::string script = readFile(dir / "sweep.sbatch");
  EXPECT_NE(script.find("# lpctl sweep mass --vary 'weights=1,1;10,1' --vary 'xmax=6;50' --duration 0.05\n"),
            std::string::npos)
      << script;
}

TEST(InputMessages, AResumedSweepCountsTheSkippedPointsExitCodes) {
  const fs::path dir = freshTempPath("msg-resume");
  const std::vector<std::string> grid{"sweep", "mass", "--vary", "xmax=6;50,0.05;50", "--duration", "0.05",
                                      "--jobs", "1", "--out", dir.string()};
  ASSERT_EQ(runLpctl(grid).code, app::kExitLpFailure);
  fs::remove(dir / "points" / "000000.json");
  std::vector<std::string> resume = grid;
  resume.push_back("--resume");
  const auto r = runLpctl(resume);
  EXPECT_EQ(r.code, app::kExitLpFailure) << r.err;
  // Before: "0 ended with a non-zero exit code" (only point 0, which ends 0, ran).
  EXPECT_NE(r.out.find("(1 run, 1 already finished, 1 ended with a non-zero exit code, 1 of them earlier)"),
            std::string::npos)
      << r.out;
}

TEST(InputMessages, MpsMessagesEscapeNonPrintableBytes) {
  const fs::path dir = freshTempPath("msg-mps");
  fs::create_directories(dir);
  writeFile(dir / "junk.mps", std::string("NAME x\nROWS\n N obj\n \x01\xff\x1b[31m bad\n"));
  const auto r = runLpctl({"lp", (dir / "junk.mps").string()});
  EXPECT_EQ(r.code, app::kExitBadInput) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  for (char c : r.err) {
    const unsigned char b = static_cast<unsigned char>(c);
    EXPECT_TRUE(c == '\n' || (b >= 0x20 && b < 0x7f)) << "raw byte " << int(b) << " in: " << r.err;
  }
  EXPECT_NE(r.err.find("\\x1b"), std::string::npos) << r.err;
}

TEST(InputMessages, BareLpctlIsOneUsageLine) {
  const auto r = runLpctl({});
  EXPECT_EQ(r.code, app::kExitBadInput);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("usage: lpctl <scenario> [options]"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("lpctl --help"), std::string::npos) << r.err;
}
