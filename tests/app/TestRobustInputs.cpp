// Regressions found by session 14's hidden-checker pass (extreme and malformed inputs), one test
// per defect, each with what went wrong before the fix:
//   - compare: a --run's files written over another input's (same --name, a RUN.csv in DIR,
//     --name compare), and a --run's own --out silently overridden;
//   - sweep --plot when every point failed: an internal SVG error and exit 4 instead of 3;
//   - readers of user files (--config, plot/compare CSVs, --urdf, --joint-reference,
//     --input-file) read a device such as /dev/zero for ever;
//   - plot of finite but huge values (±1e308): "-nan" coordinates in the SVG.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "app/cli/ExitCodes.h"
#include "tests/app/TestCliSupport.h"

namespace fs = std::filesystem;
using lpctl_test::countEntries;
using lpctl_test::freshTempPath;
using lpctl_test::readCsv;
using lpctl_test::readFile;
using lpctl_test::runLpctl;
using lpctl_test::writeFile;

namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

// ---- compare: every input has its own files ----

TEST(RobustInputs, CompareRefusesARunWithTheNameOfAnotherRun) {
  // Before: exit 0; the second run wrote over the first's DIR/a.csv before either was read, so
  // both rows showed the umax 4.5 run's figures.
  const fs::path dir = freshTempPath("robust-cmp-dup");
  const auto r = runLpctl({"compare", "--run", "mass --duration 0.1 --name a", "--run",
                           "mass --duration 0.1 --umax 4.5 --name a", "--out", dir.string()});
  EXPECT_EQ(r.code, app::kExitBadInput) << r.err;
  EXPECT_TRUE(contains(r.err, "--name a is also the name of --run 'mass --duration 0.1 --name a'")) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(dir));
  // A --name equal to another run's default name runI-SCENARIO is the same clash.
  const auto d = runLpctl({"compare", "--run", "mass --duration 0.1", "--run", "mass --duration 0.1 --name run1-mass",
                           "--out", dir.string()});
  EXPECT_EQ(d.code, app::kExitBadInput) << d.err;
  EXPECT_TRUE(contains(d.err, "--name run1-mass is also the name of --run 'mass --duration 0.1'")) << d.err;
  EXPECT_FALSE(fs::exists(dir));
}

TEST(RobustInputs, CompareRefusesARunThatWouldOverwriteAComparedFile) {
  // Before: the --run wrote DIR/a.csv over the user's RUN.csv DIR/a.csv (here the umax 4.5 run,
  // max |x1 - xd1| = 0.24 m), and its row showed the new run's 0.01 m.
  const fs::path dir = freshTempPath("robust-cmp-file");
  ASSERT_EQ(runLpctl({"mass", "--umax", "4.5", "--duration", "0.5", "--name", "a", "--out", dir.string()}).code, 0);
  const std::string before = readFile(dir / "a.csv");
  for (const std::string& file : {(dir / "a.csv").string(), (dir / "." / "a.csv").string()}) {
    const auto r = runLpctl({"compare", file, "--run", "mass --duration 0.5 --name a", "--out", dir.string()});
    EXPECT_EQ(r.code, app::kExitBadInput) << r.err;
    EXPECT_TRUE(contains(r.err, "the RUN.csv '" + file + "' being compared")) << r.err;
  }
  EXPECT_EQ(readFile(dir / "a.csv"), before);
  EXPECT_EQ(countEntries(dir), 2);  // a.csv, a.json: nothing else written
}

TEST(RobustInputs, CompareRefusesTheNameCompareAndARunsOwnOut) {
  // Before: --name compare had its CSV replaced by the table (exit 0); a --run's --out was
  // dropped without a word (its files went to compare's DIR).
  const fs::path dir = freshTempPath("robust-cmp-own"), elsewhere = freshTempPath("robust-cmp-elsewhere");
  const auto n = runLpctl({"compare", "--run", "mass --duration 0.1 --name compare", "--run", "mass --duration 0.1",
                           "--out", dir.string()});
  EXPECT_EQ(n.code, app::kExitBadInput) << n.err;
  EXPECT_TRUE(contains(n.err, "--name compare is taken by compare's own files")) << n.err;
  const auto o = runLpctl({"compare", "--run", "mass --duration 0.1 --out " + elsewhere.string(), "--run",
                           "mass --duration 0.1", "--out", dir.string()});
  EXPECT_EQ(o.code, app::kExitBadInput) << o.err;
  EXPECT_TRUE(contains(o.err, "--out is compare's own")) << o.err;
  EXPECT_FALSE(fs::exists(dir));
  EXPECT_FALSE(fs::exists(elsewhere));
  // Distinct names in the same DIR still compare.
  const auto ok = runLpctl({"compare", "--run", "mass --duration 0.1 --name a", "--run",
                            "mass --duration 0.1 --umax 4.5 --name b", "--out", dir.string()});
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_EQ(readCsv(dir / "compare.csv").size(), 3u);
}

// ---- sweep --plot when no point succeeded ----

TEST(RobustInputs, SweepPlotOfPointsThatAllFailedIsDrawnAndExitsThree) {
  // Before: "lpctl sweep: failed: DIR/sweep.svg: SVG series 'at bound' has 2 x values but 0 y
  // values", exit 4 and no figure: a table whose points all failed has no figure columns.
  for (const std::vector<std::string>& vary :
       {std::vector<std::string>{"--vary", "x0=1e308,0;-1e308,0"},
        std::vector<std::string>{"--vary", "x0=1e308,0;-1e308,0", "--vary", "umax=1,2"}}) {
    const fs::path dir = freshTempPath("robust-sweep-failed");
    std::vector<std::string> args{"sweep", "mass-lqr", "--no-clip", "--duration", "0.01", "--plot", "--quiet",
                                  "--out", dir.string()};
    args.insert(args.end(), vary.begin(), vary.end());
    const auto r = runLpctl(args);
    EXPECT_EQ(r.code, app::kExitLpFailure) << r.err;
    EXPECT_FALSE(contains(r.err, "lpctl sweep: failed")) << r.err;
    EXPECT_TRUE(fs::is_regular_file(dir / "sweep.svg")) << r.err;
    EXPECT_TRUE(contains(readFile(dir / "sweep.svg"), "</svg>"));
  }
}

// ---- readers refuse devices (they never end) ----

TEST(RobustInputs, ReadersRefuseADeviceInsteadOfReadingItForEver) {
  // Before: each of these read /dev/zero until killed (a minute in the checker, the memory
  // growing). Now exit 2 naming the path, no output.
  ASSERT_TRUE(fs::is_character_file("/dev/zero"));
  const fs::path dir = freshTempPath("robust-device");
  const std::string urdf = std::string(LPCTL_SOURCE_DIR) + "/models/ur5.urdf";
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{"mass", "--config", "/dev/zero"}, "--config '/dev/zero': is a device"},
      {{"plot", "/dev/zero", "--out", (dir / "p.svg").string()}, "'/dev/zero' is a device"},
      {{"compare", "/dev/zero", "/dev/zero"}, "'/dev/zero' is a device"},
      {{"robot", "--urdf", "/dev/zero"}, "/dev/zero: file: is a device"},
      {{"robot", "--urdf", urdf, "--joint-reference", "/dev/zero"}, "/dev/zero: is a device"},
      {{"robot", "--urdf", urdf, "--controller", "open-loop", "--input-file", "/dev/zero"}, "/dev/zero: is a device"},
  };
  for (const auto& [args, message] : cases) {
    std::vector<std::string> withOut = args;
    if (args.front() != "plot") withOut.insert(withOut.end(), {"--out", dir.string()});
    const auto r = runLpctl(withOut);
    EXPECT_EQ(r.code, app::kExitBadInput) << args.front() << " " << args[1] << ": " << r.err;
    EXPECT_TRUE(contains(r.err, message)) << r.err;
    EXPECT_EQ(r.out, "");
  }
  EXPECT_FALSE(fs::exists(dir));
  // A folder given as a joint reference was "empty file"; it is named as a folder now.
  const auto folder = runLpctl({"robot", "--urdf", urdf, "--joint-reference", dir.parent_path().string(), "--out",
                                dir.string()});
  EXPECT_EQ(folder.code, app::kExitBadInput);
  EXPECT_TRUE(contains(folder.err, ": is a folder, expected a CSV file")) << folder.err;
}

// ---- plot of huge finite values ----

TEST(RobustInputs, PlotOfHugeFiniteValuesHasNoNaNCoordinates) {
  // Before: x1 = 1.7e308 beside xd1 = -1.7e308 (finite, so accepted) made the panel's span
  // hi - lo = inf and every coordinate "-nan".
  const fs::path dir = freshTempPath("robust-huge");
  fs::create_directories(dir);
  writeFile(dir / "huge.csv", "t,x1,xd1,u1\n0,1.7e308,-1.7e308,1.7e308\n1,-1.7e308,1.7e308,-1.7e308\n2,1,1,1\n");
  writeFile(dir / "same.csv", "t,x1,xd1,u1\n0,1e308,1e308,1e308\n1,1e308,1e308,1e308\n");
  for (const std::string name : {"huge", "same"}) {
    const auto r = runLpctl({"plot", (dir / (name + ".csv")).string()});
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string svg = readFile(dir / (name + ".svg"));
    EXPECT_FALSE(contains(svg, "nan")) << name;
    EXPECT_FALSE(contains(svg, "inf")) << name;
    EXPECT_TRUE(contains(svg, "<polyline")) << name;
  }
}

// ---- runtime-study --scenario robot ----

TEST(RobustInputs, RuntimeStudyOfTheRobotScenarioSaysItNeedsAUrdfItCannotTake) {
  // Before: "lpctl runtime-study: --urdf FILE is required (...)", an option runtime-study refuses
  // as unrecognised, and the list of accepted scenarios named robot.
  const fs::path dir = freshTempPath("robust-study-robot");
  const auto r = runLpctl({"runtime-study", "--scenario", "robot", "--samples", "2", "--out", dir.string()});
  EXPECT_EQ(r.code, app::kExitBadInput) << r.err;
  EXPECT_TRUE(contains(r.err, "--scenario 'robot': needs --urdf FILE, which runtime-study does not take")) << r.err;
  EXPECT_FALSE(contains(r.err, ", robot,")) << r.err;
  EXPECT_TRUE(contains(r.err, "ur5-circle")) << r.err;
  EXPECT_FALSE(fs::exists(dir));
}

// ---- an output written over the input it is made from ----

TEST(RobustInputs, PlotAndCompareNeverWriteOverTheCsvTheyRead) {
  // Before: `lpctl plot run.csv --out run.csv` replaced the CSV with its SVG (exit 0), as did
  // plotting a CSV named run.svg without --out (its default SVG is itself); compare of a RUN.csv
  // that was DIR/compare.csv replaced it with the table.
  const fs::path dir = freshTempPath("robust-self");
  fs::create_directories(dir);
  const std::string csv = "t,x1,xd1,u1\n0,1,1,2\n0.001,1,1,3\n";
  writeFile(dir / "run.csv", csv);
  writeFile(dir / "run.svg", csv);
  writeFile(dir / "compare.csv", csv);
  const std::vector<std::vector<std::string>> refused{
      {"plot", (dir / "run.csv").string(), "--out", (dir / "run.csv").string()},
      {"plot", (dir / "run.csv").string(), "--out", (dir / "." / "run.csv").string(), "--png"},
      {"plot", (dir / "run.svg").string()},
      {"compare", (dir / "compare.csv").string(), (dir / "run.csv").string(), "--out", dir.string()}};
  for (const auto& args : refused) {
    const auto r = runLpctl(args);
    EXPECT_EQ(r.code, app::kExitBadInput) << args.front() << " " << args[1] << ": " << r.err;
    EXPECT_TRUE(contains(r.err, "over the CSV being plotted") || contains(r.err, "is compare's own compare.csv"))
        << r.err;
    EXPECT_EQ(r.out, "");
  }
  for (const char* name : {"run.csv", "run.svg", "compare.csv"}) EXPECT_EQ(readFile(dir / name), csv) << name;
  EXPECT_EQ(countEntries(dir), 3);
  // Another --out still plots.
  EXPECT_EQ(runLpctl({"plot", (dir / "run.svg").string(), "--out", (dir / "figure.svg").string()}).code, 0);
}
