// lpctl command line: help texts, bad input (exit code 2, one message naming the input, no output
// files), the config file (command line wins), and a few runs through the real binary.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "TestCliSupport.h"
#include "app/cli/Cli.h"

namespace fs = std::filesystem;
using lpctl_test::CliRun;
using lpctl_test::freshTempPath;
using lpctl_test::runLpctl;

namespace {

// Runs `args` with --out pointing at a folder that does not exist yet, expects exit code 2 with a
// message on stderr containing every string in `mentions`, nothing on stdout, and afterwards no
// output folder (so certainly no output files).
void expectBadInput(std::vector<std::string> args, const std::vector<std::string>& mentions) {
  const fs::path out = freshTempPath("bad");
  // --out right after the scenario, so that the option under test may come last.
  const auto at = args.empty() ? args.end() : args.begin() + 1;
  args.insert(at, {"--out", out.string()});
  const CliRun r = runLpctl(args);
  std::string cmd;
  for (const auto& a : args) cmd += a + " ";
  EXPECT_EQ(r.code, app::kExitBadInput) << cmd << "\nstderr: " << r.err;
  for (const auto& m : mentions) EXPECT_NE(r.err.find(m), std::string::npos) << cmd << "\nstderr: " << r.err << "\nexpected to mention: " << m;
  EXPECT_EQ(r.out, "") << cmd;
  // One message: a single line.
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << cmd << "\nstderr: " << r.err;
  EXPECT_FALSE(fs::exists(out)) << cmd << " created " << out;
}

}  // namespace

TEST(CliHelp, ToolHelpListsEveryScenario) {
  const CliRun r = runLpctl({"--help"});
  EXPECT_EQ(r.code, 0);
  for (const char* s : {"mass", "mass-lqr", "chain", "arm-circle", "lp", "runtime-study", "plot"})
    EXPECT_NE(r.out.find(std::string("  ") + s + " "), std::string::npos) << s;
  EXPECT_EQ(r.err, "");
}

TEST(CliHelp, ScenarioHelpShowsOptionsWithDefaultsAndUnits) {
  const CliRun mass = runLpctl({"mass", "--help"});
  EXPECT_EQ(mass.code, 0);
  for (const char* s : {"--dt", "(=0.001)", "(s)", "--umax", "(=10)", "--weights", "--xmin", "--xmax",
                        "--formulation", "(=compact)", "--solver", "(=simplex)", "--reference-at",
                        "--accuracy", "--out", "(=output)", "--name", "--mass", "(kg)", "--config"})
    EXPECT_NE(mass.out.find(s), std::string::npos) << s << "\n" << mass.out;

  const CliRun arm = runLpctl({"arm-circle", "--help"});
  EXPECT_EQ(arm.code, 0);
  for (const char* s : {"--l1", "--l2", "--m1", "--m2", "--elbow", "--center", "(=1,0)", "--radius",
                        "(=0.5)", "--period", "(=50)", "N m"})
    EXPECT_NE(arm.out.find(s), std::string::npos) << s;

  const CliRun lqr = runLpctl({"mass-lqr", "--help"});
  EXPECT_EQ(lqr.code, 0);
  for (const char* s : {"--lqr-q", "(=10,1)", "--lqr-r", "(=0.1)", "--no-clip"})
    EXPECT_NE(lqr.out.find(s), std::string::npos) << s;
  EXPECT_EQ(lqr.out.find("--weights"), std::string::npos) << "LQR has no LP weights";

  const CliRun chain = runLpctl({"chain", "--help"});
  EXPECT_NE(chain.out.find("--order"), std::string::npos);
  EXPECT_NE(chain.out.find("(=400)"), std::string::npos);

  for (const char* s : {"lp", "runtime-study", "plot"}) {
    const CliRun h = runLpctl({s, "--help"});
    EXPECT_EQ(h.code, 0) << s;
    EXPECT_NE(h.out.find("Usage: lpctl " + std::string(s)), std::string::npos) << s;
  }
  EXPECT_NE(runLpctl({"runtime-study", "--help"}).out.find("--orders"), std::string::npos);
}

TEST(CliBadInput, MissingOrUnknownScenario) {
  const CliRun none = runLpctl({});
  EXPECT_EQ(none.code, app::kExitBadInput);
  EXPECT_NE(none.err.find("missing scenario"), std::string::npos);
  EXPECT_EQ(std::count(none.err.begin(), none.err.end(), '\n'), 1) << none.err;  // one line; --help has the rest
  EXPECT_NE(none.err.find("lpctl --help"), std::string::npos) << none.err;
  expectBadInput({"juggle"}, {"unknown scenario 'juggle'", "arm-circle"});
  expectBadInput({"--dt"}, {"unknown scenario '--dt'"});
}

TEST(CliBadInput, UnknownOption) {
  expectBadInput({"mass", "--velocity", "3"}, {"--velocity"});
  // Abbreviations are not guessed: --dur is not --duration.
  expectBadInput({"mass", "--dur", "3"}, {"--dur"});
  // An option of another scenario.
  expectBadInput({"mass", "--order", "3"}, {"--order"});
  expectBadInput({"mass-lqr", "--weights", "1,1"}, {"--weights"});
  // A stray positional argument.
  expectBadInput({"mass", "extra"}, {"extra"});
}

TEST(CliBadInput, NonPositiveOrMalformedTimes) {
  expectBadInput({"mass", "--dt", "0"}, {"--dt", "> 0"});
  expectBadInput({"mass", "--dt", "-0.001"}, {"--dt"});
  expectBadInput({"mass", "--dt", "1ms"}, {"--dt", "'1ms'", "not a number"});
  expectBadInput({"mass", "--dt", "nan"}, {"--dt"});
  expectBadInput({"mass", "--dt", "inf"}, {"--dt"});
  expectBadInput({"mass-lqr", "--duration", "0"}, {"--duration", "> 0"});
  expectBadInput({"chain", "--duration", "-1"}, {"--duration"});
  expectBadInput({"arm-circle", "--duration", "abc"}, {"--duration", "'abc'"});
  expectBadInput({"mass", "--dt"}, {"--dt"});  // missing value
  // Shorter than half a sample: no step at all.
  expectBadInput({"mass", "--duration", "0.0004"}, {"--duration"});
}

TEST(CliBadInput, OrderOutsideRange) {
  expectBadInput({"chain", "--order", "0"}, {"--order", "1..1000", "0"});
  expectBadInput({"chain", "--order", "1001"}, {"--order", "1..1000", "1001"});
  expectBadInput({"chain", "--order", "-3"}, {"--order"});
  expectBadInput({"chain", "--order", "2.5"}, {"--order", "'2.5'", "integer"});
}

TEST(CliBadInput, ListsOfWrongLengthOrMalformed) {
  expectBadInput({"mass", "--weights", "1,2,3"}, {"--weights", "2 entries", "got 3"});
  expectBadInput({"mass", "--weights", "1"}, {"--weights", "2 entries", "got 1"});
  expectBadInput({"arm-circle", "--weights", "1,1"}, {"--weights", "4 entries"});
  expectBadInput({"chain", "--order", "3", "--weights", "1,1"}, {"--weights", "3 entries"});
  expectBadInput({"mass", "--weights", "1,,2"}, {"--weights", "empty entry"});
  expectBadInput({"mass", "--weights", "1,x"}, {"--weights", "'x'"});
  expectBadInput({"mass", "--weights", "1,-1"}, {"--weights", ">= 0"});
  expectBadInput({"mass", "--xmin", "-6,-50,1"}, {"--xmin", "2 entries"});
  expectBadInput({"mass-lqr", "--lqr-q", "10"}, {"--lqr-q", "2 entries"});
  expectBadInput({"arm-circle", "--center", "1"}, {"--center", "two numbers"});
}

TEST(CliBadInput, LowerBoundAboveUpperBound) {
  expectBadInput({"mass", "--xmin", "7", "--xmax", "6"}, {"--xmin", "--xmax", "x1", "lower <= upper"});
  expectBadInput({"mass", "--xmin=-6,60"}, {"x2", "--xmin"});
  expectBadInput({"chain", "--order", "4", "--xmax", "1,1,-2e6,1"}, {"x3"});
}

TEST(CliBadInput, OtherValues) {
  expectBadInput({"mass", "--umax", "0"}, {"--umax"});
  expectBadInput({"mass", "--formulation", "sparse"}, {"--formulation", "'sparse'", "standard or compact"});
  expectBadInput({"mass", "--solver", "cplex"}, {"--solver", "'cplex'", "simplex"});
  expectBadInput({"mass", "--reference-at", "k+2"}, {"--reference-at", "k or k+1"});
  expectBadInput({"mass", "--mass", "-1"}, {"--mass"});
  expectBadInput({"mass", "--name", "a/b"}, {"--name"});
  expectBadInput({"mass", "--accuracy", "0"}, {"--accuracy"});
  expectBadInput({"arm-circle", "--elbow", "up"}, {"up", "positive"});
  expectBadInput({"arm-circle", "--l1", "0"}, {"--l1"});
  expectBadInput({"mass-lqr", "--lqr-r", "0"}, {"--lqr-r"});
  // Plant parameters beyond [1e-100, 1e100] and accuracies below 1e-15, named before the run.
  expectBadInput({"arm-circle", "--l1", "1e308"}, {"--l1", "1e+100"});
  expectBadInput({"arm-circle", "--l1", "1e-60", "--m1", "1e-60"}, {"--l1", "--m1"});  // m1 l1^2 = 1e-180
  expectBadInput({"mass-lqr", "--mass", "1e101"}, {"--mass"});
  expectBadInput({"arm-circle", "--accuracy", "1e-30"}, {"--accuracy", "1e-15"});
  expectBadInput({"mass", "--on-infeasible", "drop"}, {"--on-infeasible", "hold, stop or soft"});
  // A circle leaving the workspace (|p| up to 2.5 m > l1 + l2 = 2 m) is rejected before the run.
  expectBadInput({"arm-circle", "--radius", "1.5"}, {"circle"});
}

TEST(CliBadInput, UnwritableOutputFolder) {
  // A path below a regular file cannot become a folder, even for root.
  const fs::path dir = freshTempPath("file-as-dir");
  fs::create_directories(dir);
  const fs::path file = dir / "plain-file";
  lpctl_test::writeFile(file, "x");
  for (const fs::path& out : {file, file / "sub"}) {
    const CliRun r = runLpctl({"mass-lqr", "--duration", "0.01", "--out", out.string()});
    EXPECT_EQ(r.code, app::kExitBadInput) << r.err;
    EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(out.string()), std::string::npos) << r.err;
  }
  EXPECT_EQ(lpctl_test::countEntries(dir), 1);  // only the plain file
  fs::remove_all(dir);
}

TEST(CliConfig, UnreadableOrMalformedConfig) {
  const fs::path dir = freshTempPath("config");
  fs::create_directories(dir);
  expectBadInput({"mass", "--config", (dir / "missing.ini").string()}, {"--config", "missing.ini", "cannot read"});
  lpctl_test::writeFile(dir / "unknown.ini", "dt = 0.001\nspeed = 3\n");
  expectBadInput({"mass", "--config", (dir / "unknown.ini").string()}, {"--config", "speed"});
  lpctl_test::writeFile(dir / "bad-value.ini", "dt = fast\n");
  expectBadInput({"mass", "--config", (dir / "bad-value.ini").string()}, {"--dt", "'fast'"});
  expectBadInput({"mass", "--config", dir.string()}, {"--config", dir.string(), "is a folder"});
  lpctl_test::writeFile(dir / "syntax.ini", "this is not ini\n");
  expectBadInput({"mass", "--config", (dir / "syntax.ini").string()}, {"--config"});
  fs::remove_all(dir);
}

TEST(CliConfig, ConfigFileSetsOptionsAndCommandLineWins) {
  const fs::path dir = freshTempPath("config-run");
  fs::create_directories(dir);
  const fs::path ini = dir / "run.ini";
  lpctl_test::writeFile(ini, "# a comment\nduration = 0.02\ndt = 0.002\nname = from-config\numax = 7\n");
  CliRun r = runLpctl({"mass-lqr", "--config", ini.string(), "--out", (dir / "a").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  nlohmann::json json = nlohmann::json::parse(lpctl_test::readFile(dir / "a" / "from-config.json"));
  EXPECT_EQ(json["parameters"]["dt_s"], 0.002) << json;
  EXPECT_EQ(json["parameters"]["samples"], 11) << json;
  EXPECT_EQ(json["parameters"]["umax"], 7.0) << json;

  r = runLpctl({"mass-lqr", "--config", ini.string(), "--dt", "0.001", "--name", "cli", "--out",
                (dir / "b").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  json = nlohmann::json::parse(lpctl_test::readFile(dir / "b" / "cli.json"));
  EXPECT_EQ(json["parameters"]["dt_s"], 0.001) << json;
  EXPECT_EQ(json["parameters"]["samples"], 21) << json;
  EXPECT_EQ(json["parameters"]["umax"], 7.0) << json;  // still from the file
  EXPECT_FALSE(fs::exists(dir / "b" / "from-config.json"));
  fs::remove_all(dir);
}

TEST(CliParse, NumbersAndLists) {
  EXPECT_EQ(app::parseNumber(" 1e-3 ", "--dt"), 1e-3);
  EXPECT_EQ(app::parseNumber("-inf", "--xmin"), -std::numeric_limits<double>::infinity());
  EXPECT_THROW(app::parseNumber("", "--dt"), std::invalid_argument);
  EXPECT_THROW(app::parseNumber("0.1.2", "--dt"), std::invalid_argument);
  EXPECT_THROW(app::parseNumber("1e999", "--dt"), std::invalid_argument);
  EXPECT_EQ(app::parseInteger("400", "--order"), 400);
  EXPECT_THROW(app::parseInteger("4e2", "--order"), std::invalid_argument);
  const std::vector<double> v = app::parseNumberList("10, 10,1 ,-1.5", "--weights");
  EXPECT_EQ(v, (std::vector<double>{10, 10, 1, -1.5}));
  EXPECT_THROW(app::parseNumberList("1,", "--weights"), std::invalid_argument);
  EXPECT_THROW(app::parseNumberList("", "--weights"), std::invalid_argument);
}

// Through the real binary: exit codes and streams as a shell sees them.
TEST(CliBinary, ExitCodesThroughTheExecutable) {
  const std::string lpctl = std::string(LPCTL_BINARY_DIR) + "/app/lpctl";
  ASSERT_TRUE(fs::exists(lpctl)) << lpctl;
  const fs::path dir = freshTempPath("binary");
  fs::create_directories(dir);
  auto run = [&](const std::string& args) {
    const std::string cmd = lpctl + " " + args + " >" + (dir / "stdout").string() + " 2>" + (dir / "stderr").string();
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  EXPECT_EQ(run("--help"), 0);
  EXPECT_NE(lpctl_test::readFile(dir / "stdout").find("arm-circle"), std::string::npos);
  EXPECT_EQ(run("nosuch"), 2);
  EXPECT_NE(lpctl_test::readFile(dir / "stderr").find("nosuch"), std::string::npos);
  EXPECT_EQ(run("mass --dt 0 --out " + (dir / "never").string()), 2);
  EXPECT_FALSE(fs::exists(dir / "never"));
  EXPECT_EQ(run("mass-lqr --duration 0.05 --out " + (dir / "run").string()), 0);
  EXPECT_TRUE(fs::exists(dir / "run" / "mass-lqr.csv"));
  EXPECT_TRUE(fs::exists(dir / "run" / "mass-lqr.json"));
  EXPECT_NE(lpctl_test::readFile(dir / "stdout").find("wrote"), std::string::npos);
  fs::remove_all(dir);
}

TEST(CliLp, SolvesAnMpsFileAndReportsWithUnits) {
  const std::string afiro = std::string(LPCTL_TEST_DATA_DIR) + "/afiro.mps";
  for (const char* solver : {"simplex", "glpk", "clp"}) {
    const CliRun r = runLpctl({"lp", afiro, "--solver", solver});
    ASSERT_EQ(r.code, 0) << solver << ": " << r.err;
    EXPECT_NE(r.out.find("status:     optimal"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("objective:  -464.75314285714"), std::string::npos) << r.out;  // Netlib value
    EXPECT_NE(r.out.find("iterations: "), std::string::npos);
    EXPECT_NE(r.out.find(" us"), std::string::npos);
    EXPECT_NE(r.out.find(std::string("solver:     ") + solver), std::string::npos);
  }
}

// The in-house simplex also reports the phases it ran and its rebuilds by reason; the LU
// factorisations listed per reason add up to the total.
TEST(CliLp, SimplexReportsPhasesAndRebuildsByReason) {
  const std::string afiro = std::string(LPCTL_TEST_DATA_DIR) + "/afiro.mps";
  const CliRun r = runLpctl({"lp", afiro});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto line = [&](const std::string& key) {
    const std::size_t at = r.out.find(key);
    if (at == std::string::npos) return std::string();
    return r.out.substr(at + key.size(), r.out.find('\n', at) - at - key.size());
  };
  const std::string phases = line("phases:     ");
  EXPECT_NE(phases.find("dual"), std::string::npos) << r.out;
  const std::string rebuilds = line("rebuilds:   ");
  // A cold solve starts without a factor: exactly one rebuild for that, with one LU.
  EXPECT_NE(rebuilds.find("invalid_factor 1 (1 LU)"), std::string::npos) << r.out;
  int listed = 0;
  for (std::size_t at = rebuilds.find('('); at != std::string::npos; at = rebuilds.find('(', at + 1))
    listed += std::stoi(rebuilds.substr(at + 1));
  const std::size_t semi = rebuilds.find("; ");
  ASSERT_NE(semi, std::string::npos) << rebuilds;
  EXPECT_EQ(std::stoi(rebuilds.substr(semi + 2)), listed) << rebuilds;
  EXPECT_NE(rebuilds.find(" LU in all"), std::string::npos) << rebuilds;

  const CliRun glpk = runLpctl({"lp", afiro, "--solver", "glpk"});
  ASSERT_EQ(glpk.code, 0) << glpk.err;
  EXPECT_EQ(glpk.out.find("phases:"), std::string::npos) << "only the in-house simplex has phases";
}

TEST(CliLp, NonOptimalIsExitCode1AndBadFilesAre2) {
  const fs::path dir = freshTempPath("lp");
  fs::create_directories(dir);
  // x <= 1 and x >= 5: infeasible.
  lpctl_test::writeFile(dir / "infeasible.mps",
                        "NAME INF\nROWS\n N obj\n G r1\nCOLUMNS\n x obj 1 r1 1\nRHS\n rhs r1 5\n"
                        "BOUNDS\n UP bnd x 1\nENDATA\n");
  CliRun r = runLpctl({"lp", (dir / "infeasible.mps").string()});
  EXPECT_EQ(r.code, app::kExitNotOptimal) << r.out << r.err;
  EXPECT_NE(r.out.find("status:     infeasible"), std::string::npos) << r.out;

  lpctl_test::writeFile(dir / "broken.mps", "NAME B\nROWS\n N obj\n X r1\nENDATA\n");
  r = runLpctl({"lp", (dir / "broken.mps").string()});
  EXPECT_EQ(r.code, app::kExitBadInput);
  EXPECT_NE(r.err.find("broken.mps:4"), std::string::npos) << r.err;

  r = runLpctl({"lp", (dir / "missing.mps").string()});
  EXPECT_EQ(r.code, app::kExitBadInput);
  EXPECT_NE(r.err.find("missing.mps"), std::string::npos) << r.err;
  r = runLpctl({"lp"});
  EXPECT_EQ(r.code, app::kExitBadInput);
  EXPECT_NE(r.err.find("FILE.mps"), std::string::npos) << r.err;
  r = runLpctl({"lp", std::string(LPCTL_TEST_DATA_DIR) + "/afiro.mps", "--solver", "cplex"});
  EXPECT_EQ(r.code, app::kExitBadInput);
  EXPECT_NE(r.err.find("--solver: unknown solver 'cplex'"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

TEST(CliRuntimeStudy, WritesTheDocumentedCsv) {
  const fs::path out = freshTempPath("study");
  const CliRun r = runLpctl({"runtime-study", "--orders", "3,5", "--samples", "4", "--solvers",
                             "simplex,glpk", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = lpctl_test::readCsv(out / "runtime_study.csv");
  ASSERT_FALSE(rows.empty());
  std::string header;
  for (const auto& c : rows[0]) header += (header.empty() ? "" : ",") + c;
  EXPECT_EQ(header,
            "order,N,M,solver,warm,median_us,p99_us,max_us,mean_iterations,scenario,horizon,replays,timed_samples,"
            "median_ratio,p99_ratio,answers_checked,answers_failing,worst_primal_infeasibility,worst_objective_gap");
  EXPECT_EQ(rows.size(), 1u + 2 * 2 * 2);  // orders × solvers × {warm, cold}
  for (std::size_t k = 1; k < rows.size(); ++k) {
    EXPECT_EQ(rows[k][9], "chain");
    EXPECT_EQ(rows[k][10], "1");
  }
  EXPECT_EQ(lpctl_test::countEntries(out), 1);
  fs::remove_all(out);
}

TEST(CliRuntimeStudy, ReplaysAHorizonScenarioForEverySolver) {
  const fs::path out = freshTempPath("study-horizon");
  const CliRun r = runLpctl({"runtime-study", "--scenario", "mass-offset", "--horizons", "1,20",
                             "--samples", "30", "--solvers", "simplex,glpk,clp", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = lpctl_test::readCsv(out / "runtime_study.csv");
  ASSERT_EQ(rows.size(), 1u + 2 * 3 * 2);  // horizons × solvers × {warm, cold}
  std::map<std::string, std::string> sizeOf;  // the same LPs: the same N, M per horizon
  for (std::size_t k = 1; k < rows.size(); ++k) {
    EXPECT_EQ(rows[k][0], "2");  // the mass's n
    EXPECT_EQ(rows[k][9], "mass-offset");
    const std::string size = rows[k][1] + "x" + rows[k][2];
    auto [it, fresh] = sizeOf.emplace(rows[k][10], size);
    EXPECT_EQ(it->second, size) << "horizon " << rows[k][10];
    (void)fresh;
  }
  EXPECT_EQ(sizeOf.size(), 2u);
  fs::remove_all(out);
}

TEST(CliRuntimeStudy, BadOptionsAreExitCode2) {
  expectBadInput({"runtime-study", "--orders", "0,50"}, {"--orders", "1..1000"});
  expectBadInput({"runtime-study", "--orders", "50,x"}, {"--orders", "'x'"});
  expectBadInput({"runtime-study", "--orders", "2.5"}, {"--orders"});
  expectBadInput({"runtime-study", "--samples", "0"}, {"--samples"});
  expectBadInput({"runtime-study", "--solvers", "simplex,cplex"}, {"--solvers", "cplex"});
  expectBadInput({"runtime-study", "--formulation", "dense"}, {"--formulation", "dense"});
  expectBadInput({"runtime-study", "--scenario", "mass-lqr"}, {"--scenario", "mass-lqr"});
  expectBadInput({"runtime-study", "--horizons", "0"}, {"--horizons", "1..200"});
  expectBadInput({"runtime-study", "--horizons", "201"}, {"--horizons"});
  expectBadInput({"runtime-study", "--dt=1e308"}, {"--dt", "1e+308"});
}
