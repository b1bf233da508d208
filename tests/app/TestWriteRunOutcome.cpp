// app::writeRunOutcome (a run made in memory, written afterwards: the Python module's
// Run.write) and app::recordHorizonTrace (the Python benchmark's recorded LPs).
#include <filesystem>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "TestCliSupport.h"
#include "app/run/RecordHorizonTrace.h"
#include "app/run/RunScenario.h"

namespace fs = std::filesystem;
using lpctl_test::freshTempPath;
using lpctl_test::readFile;
using lpctl_test::readJson;

namespace {

// The CSV without its last column (lp_time_us: the one column two runs differ in).
std::string withoutLastColumn(const std::string& csv) {
  std::string out, line;
  for (std::size_t start = 0; start < csv.size();) {
    const std::size_t end = csv.find('\n', start);
    line = csv.substr(start, end - start);
    out += line.substr(0, line.rfind(',')) + "\n";
    start = end == std::string::npos ? csv.size() : end + 1;
  }
  return out;
}

TEST(WriteRunOutcome, WritesTheFilesTheRunWouldHaveWritten) {
  const fs::path dir = freshTempPath("write-outcome");
  const app::OptionMap options{{"duration", "0.05"}, {"out", (dir / "direct").string()}};
  app::RunRequest direct;
  direct.writeFiles = true;
  const app::RunOutcome written = app::runScenario("mass", options, direct);
  ASSERT_EQ(written.exitCode, 0) << written.message;

  app::RunRequest kept;
  kept.keepRecord = true;
  app::RunOutcome o = app::runScenario("mass", options, kept);
  ASSERT_EQ(o.exitCode, 0) << o.message;
  EXPECT_TRUE(o.csvPath.empty());
  EXPECT_TRUE(o.jsonPath.empty());  // nothing written yet
  app::writeRunOutcome(o, (dir / "later").string(), "again");
  EXPECT_EQ(o.csvPath, (dir / "later" / "again.csv").string());
  EXPECT_EQ(withoutLastColumn(readFile(o.csvPath)), withoutLastColumn(readFile(written.csvPath)));
  const nlohmann::json j = readJson(o.jsonPath), w = readJson(written.jsonPath);
  EXPECT_EQ(j["name"], "again");
  EXPECT_EQ(j["parameters"]["out"], (dir / "later").string());
  EXPECT_GT(j["run_time_s"]["csv_write"].get<double>(), 0.0);
  EXPECT_EQ(j["tracking_error"], w["tracking_error"]);
  EXPECT_EQ(j["samples_recorded"], w["samples_recorded"]);
  EXPECT_EQ(o.report["name"], "again");
}

TEST(WriteRunOutcome, RejectsWhatTheCommandLineRejects) {
  const fs::path dir = freshTempPath("write-outcome-bad");
  app::RunRequest kept;
  kept.keepRecord = true;
  app::RunOutcome o = app::runScenario("mass", {{"duration", "0.01"}}, kept);
  ASSERT_EQ(o.exitCode, 0);
  EXPECT_THROW(app::writeRunOutcome(o, dir.string(), "a/b"), std::invalid_argument);
  EXPECT_THROW(app::writeRunOutcome(o, dir.string(), ""), std::invalid_argument);
  EXPECT_THROW(app::writeRunOutcome(o, "", "m"), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir / "a"));
  app::RunOutcome noRecord = app::runScenario("mass", {{"duration", "0.01"}});
  EXPECT_THROW(app::writeRunOutcome(noRecord, dir.string(), "m"), std::logic_error);
}

TEST(RecordHorizonTrace, RecordsEverySampleOfAHorizonRun) {
  const app::HorizonTrace tr = app::recordHorizonTrace("mass-offset", {{"horizon", "10"}, {"duration", "0.02"}});
  ASSERT_EQ(tr.x.size(), 21u);
  EXPECT_EQ(tr.spec.horizon, 10);
  EXPECT_EQ(tr.targets.front().cols(), 10);
  EXPECT_FALSE(tr.factored);
  try {
    app::recordHorizonTrace("mass", {{"duration", "0.02"}});
    FAIL() << "no horizon controller, no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--horizon"), std::string::npos) << e.what();
  }
  EXPECT_THROW(app::recordHorizonTrace("nope", {}), std::invalid_argument);
}

}  // namespace
