// Output files in a folder others can write to (app/output/OutputFiles.h): temporaries are new
// files that never follow a link, a failed write keeps the earlier pair, concurrent runs with the
// same --out/--name leave one consistent pair, and no temporary is ever left behind.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <sys/stat.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "TestCliSupport.h"
#include "app/cli/ExitCodes.h"
#include "app/output/OutputFiles.h"
#include "app/output/TemporaryFile.h"

namespace fs = std::filesystem;
using lpctl_test::countTemporaries;
using lpctl_test::freshTempPath;
using lpctl_test::readFile;
using lpctl_test::runLpctl;

namespace {

// Rows of the CSV without its header, checking that every row has the header's cell count.
long dataRowsOfConsistentCsv(const fs::path& csv) {
  const auto rows = lpctl_test::readCsv(csv);
  if (rows.empty()) return -1;
  for (const auto& row : rows)
    if (row.size() != rows.front().size()) return -2;
  return static_cast<long>(rows.size()) - 1;
}

long samplesOfJson(const fs::path& json) {
  return nlohmann::json::parse(readFile(json))["samples_recorded"].get<long>();
}

}  // namespace

TEST(SafeOutput, ALinkAtTheOldTemporaryNameIsNeverFollowed) {
  const fs::path dir = freshTempPath("symlink");
  fs::create_directories(dir);
  const fs::path victim = dir / "victim.txt";
  lpctl_test::writeFile(victim, "precious\n");
  fs::create_symlink(victim, dir / "mass.csv.tmp");
  fs::create_symlink(victim, dir / "mass.json.tmp");
  const lpctl_test::CliRun r = runLpctl({"mass", "--duration", "0.01", "--out", dir.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(readFile(victim), "precious\n");
  EXPECT_TRUE(fs::is_symlink(dir / "mass.csv.tmp"));  // not ours: left alone
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(dir / "mass.csv")));
  EXPECT_EQ(dataRowsOfConsistentCsv(dir / "mass.csv"), 11);
  fs::remove_all(dir);
}

TEST(SafeOutput, ALinkAtTheTargetIsReplacedNotWrittenThrough) {
  const fs::path dir = freshTempPath("symlink-target");
  fs::create_directories(dir);
  const fs::path victim = dir / "victim.txt";
  lpctl_test::writeFile(victim, "precious\n");
  fs::create_symlink(victim, dir / "mass.csv");
  ASSERT_EQ(runLpctl({"mass", "--duration", "0.01", "--out", dir.string()}).code, 0);
  EXPECT_EQ(readFile(victim), "precious\n");
  EXPECT_FALSE(fs::is_symlink(dir / "mass.csv"));
  fs::remove_all(dir);
}

TEST(SafeOutput, TemporaryIsANewFileWithMode0644UnderTheUmask) {
  const fs::path dir = freshTempPath("tmpfile");
  fs::create_directories(dir);
  const mode_t old = ::umask(022);
  {
    app::TemporaryFile tmp((dir / "a.csv").string());
    const std::string name = fs::path(tmp.path()).filename().string();
    EXPECT_EQ(name.size(), std::string("a.csv").size() + app::kTemporarySuffixBytes) << name;
    EXPECT_EQ(name.rfind("a.csv.", 0), 0u) << name;
    tmp.stream() << "x";
    tmp.finish();
    tmp.renameOverTarget();
  }
  struct stat st;
  ASSERT_EQ(::stat((dir / "a.csv").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
  ::umask(077);
  app::writeFileAtomically((dir / "b.svg").string(), [](std::ostream& o) { o << "y"; });
  ASSERT_EQ(::stat((dir / "b.svg").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  ::umask(old);
  {
    app::TemporaryFile dropped((dir / "c.csv").string());  // never renamed: removed
    EXPECT_TRUE(fs::exists(dropped.path()));
  }
  EXPECT_EQ(countTemporaries(dir), 0);
  EXPECT_EQ(lpctl_test::countEntries(dir), 2);
  fs::remove_all(dir);
}

TEST(SafeOutput, AFailingWriterKeepsTheEarlierFileAndLeavesNoTemporary) {
  const fs::path dir = freshTempPath("writer-throws");
  fs::create_directories(dir);
  lpctl_test::writeFile(dir / "plot.svg", "old");
  EXPECT_THROW(app::writeFileAtomically((dir / "plot.svg").string(),
                                        [](std::ostream& o) {
                                          o << "half";
                                          throw std::runtime_error("writer failed");
                                        }),
               std::runtime_error);
  EXPECT_EQ(readFile(dir / "plot.svg"), "old");
  EXPECT_EQ(lpctl_test::countEntries(dir), 1);
  fs::remove_all(dir);
}

TEST(SafeOutput, AFailedRunKeepsTheEarlierPair) {
  const fs::path dir = freshTempPath("failed-run");
  ASSERT_EQ(runLpctl({"mass", "--duration", "0.01", "--out", dir.string()}).code, 0);
  const std::string oldCsv = readFile(dir / "mass.csv"), oldJson = readFile(dir / "mass.json");
  // The CSV can be written, the JSON cannot (a folder is in its place).
  fs::remove(dir / "mass.json");
  fs::create_directories(dir / "mass.json");
  lpctl_test::CliRun r = runLpctl({"mass", "--duration", "0.02", "--out", dir.string()});
  EXPECT_EQ(r.code, app::kExitRunFailure) << r.err;
  EXPECT_NE(r.err.find("mass.json"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(readFile(dir / "mass.csv"), oldCsv);
  EXPECT_TRUE(fs::is_directory(dir / "mass.json"));
  EXPECT_EQ(countTemporaries(dir), 0);
  // And the other way round: the CSV's place is a folder, the earlier JSON stays.
  fs::remove(dir / "mass.json");
  lpctl_test::writeFile(dir / "mass.json", oldJson);
  fs::remove(dir / "mass.csv");
  fs::create_directories(dir / "mass.csv");
  r = runLpctl({"mass", "--duration", "0.02", "--out", dir.string()});
  EXPECT_EQ(r.code, app::kExitRunFailure) << r.err;
  EXPECT_EQ(readFile(dir / "mass.json"), oldJson);
  EXPECT_EQ(countTemporaries(dir), 0);
  EXPECT_EQ(lpctl_test::countEntries(dir), 2);
  fs::remove_all(dir);
}

// Two real processes with the same --out and --name but different sample counts (1001, 1002), started
// together, several rounds: both end 0 and the pair left is one run's (CSV rows = the JSON's
// samples), every row complete, no temporary left.
TEST(SafeOutput, ConcurrentRunsWithTheSameNameLeaveOneConsistentPair) {
  const fs::path dir = freshTempPath("concurrent");
  fs::create_directories(dir);
  // Nearly equal run lengths, so that both reach their renames at nearly the same moment.
  const std::vector<std::string> durations{"1", "1.001"};
  std::map<long, int> winners;
  for (int round = 0; round < 4; ++round) {
    std::vector<pid_t> pids;
    for (std::size_t i = 0; i < durations.size(); ++i)
      pids.push_back(lpctl_test::spawnLpctl(
          {"chain", "--order", "20", "--duration", durations[i], "--out", dir.string(), "--name", "same"},
          dir / ("out" + std::to_string(i)), dir / ("err" + std::to_string(i))));
    for (std::size_t i = 0; i < pids.size(); ++i) {
      ASSERT_GT(pids[i], 0);
      EXPECT_EQ(lpctl_test::waitForExit(pids[i]), 0) << readFile(dir / ("err" + std::to_string(i)));
    }
    const long rows = dataRowsOfConsistentCsv(dir / "same.csv");
    EXPECT_TRUE(rows == 1001 || rows == 1002) << "round " << round << ": " << rows << " rows";
    EXPECT_EQ(rows, samplesOfJson(dir / "same.json")) << "round " << round;
    EXPECT_EQ(countTemporaries(dir), 0);
    ++winners[rows];
  }
  for (const auto& [rows, count] : winners) std::cout << "pair of the run with " << rows << " rows: " << count << " of 4\n";
  fs::remove_all(dir);
}

TEST(SafeOutput, TooLongANameIsBadInputBeforeTheRun) {
  const fs::path dir = freshTempPath("long-name");
  const std::string longest(app::kMaxOutputNameBytes, 'n');
  lpctl_test::CliRun r = runLpctl({"mass", "--duration", "0.01", "--out", dir.string(), "--name", std::string(250, 'n')});
  EXPECT_EQ(r.code, app::kExitBadInput) << r.err;
  EXPECT_NE(r.err.find("--name"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(std::to_string(app::kMaxOutputNameBytes)), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir));
  r = runLpctl({"mass", "--duration", "0.01", "--out", dir.string(), "--name", std::string(longest.size() + 1, 'n')});
  EXPECT_EQ(r.code, app::kExitBadInput) << r.err;
  // The longest accepted name works end to end.
  r = runLpctl({"mass", "--duration", "0.01", "--out", dir.string(), "--name", longest});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / (longest + ".json")));
  EXPECT_EQ(countTemporaries(dir), 0);
  fs::remove_all(dir);
}
