// Run output: the CSV header (a public interface), full-precision round trip, the JSON summary,
// temporary-name writing, summary statistics, and the SVG plot.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "TestCliSupport.h"
#include "app/output/Csv.h"
#include "app/output/CsvColumns.h"
#include "app/output/OutputFiles.h"
#include "app/output/Plot.h"
#include "app/output/RunJson.h"
#include "app/output/Summary.h"
#include "app/output/Svg.h"
#include "app/run/Recorder.h"
#include "app/run/RunScenario.h"

namespace fs = std::filesystem;

namespace {

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& c : v) s += (s.empty() ? "" : ",") + c;
  return s;
}

const std::vector<std::string> kEndEffector(app::csv::kEndEffector.begin(), app::csv::kEndEffector.end());

// p and p_ref as the arm's extra columns of sample k.
void recordEndEffector(app::Recorder* rec, int k, const Eigen::Vector2d& p, const Eigen::Vector2d& pRef) {
  double* v = rec->extraValues(k);
  v[0] = p.x();
  v[1] = p.y();
  v[2] = pRef.x();
  v[3] = pRef.y();
}

// A record with awkward values (not exactly representable in short decimal form); with `ee` the
// arm's end-effector columns.
app::Recorder makeRecord(int samples, int n, int r, bool ee, bool lpStats) {
  app::Recorder rec(samples, n, r, ee ? kEndEffector : std::vector<std::string>{}, lpStats);
  Eigen::VectorXd x(n), xd(n), u(r);
  for (int k = 0; k < samples; ++k) {
    for (int i = 0; i < n; ++i) {
      x[i] = std::sin(0.1 * k + i) / 3.0;
      xd[i] = x[i] + 1e-7 * (i + 1) * (k % 3 - 1);
    }
    for (int j = 0; j < r; ++j) u[j] = (k + 1) * (j + 1) / 7.0 * (k % 2 ? -1 : 1);
    app::ControlStats st;
    st.hasLp = lpStats;
    st.status = k == 1 ? lp::Status::kInfeasible : lp::Status::kOptimal;
    st.iterations = k;
    st.solveMicros = 10.0 + k / 3.0;
    rec.record(k, k * 1e-3, x, xd, u, st);
    if (ee) recordEndEffector(&rec, k, Eigen::Vector2d(1.5 + k * 1e-4, 0.1 / 3), Eigen::Vector2d(1.5, 0.1 / 3 + 3e-4));
  }
  return rec;
}

}  // namespace

TEST(OutputCsv, HeaderIsTheDocumentedInterface) {
  EXPECT_EQ(join(app::csv::columns(makeRecord(2, 2, 1, false, false))), "t,x1,x2,xd1,xd2,u1");
  EXPECT_EQ(join(app::csv::columns(makeRecord(2, 2, 1, false, true))),
            "t,x1,x2,xd1,xd2,u1,lp_status,lp_iterations,lp_time_us");
  EXPECT_EQ(join(app::csv::columns(makeRecord(2, 4, 2, true, true))),
            "t,x1,x2,x3,x4,xd1,xd2,xd3,xd4,u1,u2,ee_x,ee_y,ee_x_ref,ee_y_ref,lp_status,lp_iterations,lp_time_us");
  const std::vector<std::string> chain = app::csv::columns(makeRecord(2, 12, 1, false, true));
  EXPECT_EQ(chain.size(), 1u + 12 + 12 + 1 + 3);
  EXPECT_EQ(chain[12], "x12");
  EXPECT_EQ(chain[13], "xd1");
  EXPECT_EQ(chain[25], "u1");
}

TEST(OutputCsv, RowsRoundTripAtFullPrecision) {
  const app::Recorder rec = makeRecord(5, 4, 2, true, true);
  std::ostringstream os;
  app::writeCsv(os, rec);
  std::istringstream is(os.str());
  std::string line;
  std::getline(is, line);
  EXPECT_EQ(line, join(app::csv::columns(rec)));
  for (int k = 0; k < rec.numSamples(); ++k) {
    ASSERT_TRUE(std::getline(is, line));
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    ASSERT_EQ(cells.size(), app::csv::columns(rec).size());
    EXPECT_EQ(std::strtod(cells[0].c_str(), nullptr), rec.time()[k]);
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(std::strtod(cells[1 + i].c_str(), nullptr), rec.state()(i, k));
      EXPECT_EQ(std::strtod(cells[5 + i].c_str(), nullptr), rec.reference()(i, k));
    }
    for (int j = 0; j < 2; ++j) EXPECT_EQ(std::strtod(cells[9 + j].c_str(), nullptr), rec.input()(j, k));
    for (int e = 0; e < 4; ++e)
      EXPECT_EQ(std::strtod(cells[11 + e].c_str(), nullptr), rec.extras()(e, k));
    EXPECT_EQ(cells[15], k == 1 ? "infeasible" : "optimal");
    EXPECT_EQ(cells[16], std::to_string(k));
    EXPECT_EQ(std::strtod(cells[17].c_str(), nullptr), rec.lpMicros()[k]);
  }
  EXPECT_FALSE(std::getline(is, line));
}

TEST(OutputSummary, ErrorsInputsAndLpStatistics) {
  app::Recorder rec(4, 2, 1, kEndEffector, true);
  const double xs[4][2] = {{0, 0}, {1, -2}, {0, 3}, {-4, 0}};
  const double us[4] = {1, -5, 2, 9};
  const double st[4] = {4, 1, 3, 2};
  for (int k = 0; k < 4; ++k) {
    app::ControlStats s;
    s.hasLp = true;
    s.status = k == 2 ? lp::Status::kIterationLimit : lp::Status::kOptimal;
    s.iterations = k + 1;
    s.solveMicros = st[k];
    rec.record(k, k * 0.5, Eigen::Vector2d(xs[k][0], xs[k][1]), Eigen::Vector2d::Zero(),
               Eigen::VectorXd::Constant(1, us[k]), s);
    recordEndEffector(&rec, k, Eigen::Vector2d(3.0 * k, 4.0 * k), Eigen::Vector2d::Zero());
  }
  const app::RunSummary s = app::summarize(rec, 0.5, 5.0);
  EXPECT_EQ(s.numSamples, 4);
  EXPECT_DOUBLE_EQ(s.stateError[0].max, 4.0);
  EXPECT_DOUBLE_EQ(s.stateError[0].rms, std::sqrt((1.0 + 16.0) / 4));
  EXPECT_DOUBLE_EQ(s.stateError[1].max, 3.0);
  EXPECT_EQ(s.worstState, 0);  // x1's 4 at sample 3 beats x2's 3
  EXPECT_EQ(s.worstStateSample, 3);
  EXPECT_DOUBLE_EQ(s.worstStateTime, 1.5);
  EXPECT_DOUBLE_EQ(s.endEffectorError.max, 15.0);  // |(9, 12)|
  EXPECT_DOUBLE_EQ(s.endEffectorError.rms, std::sqrt((25.0 + 100.0 + 225.0) / 4));
  EXPECT_DOUBLE_EQ(s.maxAbsU, 9.0);
  EXPECT_DOUBLE_EQ(s.inputEffort[0], (1 + 5 + 2) * 0.5);  // the last row's u is not applied
  EXPECT_EQ(s.samplesAtInputBound, 2);                    // |-5| and |9| reach umax = 5
  EXPECT_DOUBLE_EQ(s.lpMedianMicros, 2.5);
  EXPECT_DOUBLE_EQ(s.lpP99Micros, 4.0);
  EXPECT_DOUBLE_EQ(s.lpMaxMicros, 4.0);
  EXPECT_EQ(s.lpTotalIterations, 10);
  // After sample 0 (times 1, 3, 2): worst is sample 2 with 3 pivots, 1.5x their median 2.
  EXPECT_DOUBLE_EQ(s.lpWarmMaxMicros, 3.0);
  EXPECT_EQ(s.lpWarmMaxSample, 2);
  EXPECT_EQ(s.lpWarmMaxIterations, 3);
  EXPECT_DOUBLE_EQ(s.lpWarmMaxOverMedian, 1.5);
  EXPECT_EQ(s.lpNonOptimal, 1);
  EXPECT_EQ(s.lpStatusCounts.at("optimal"), 3);
  EXPECT_EQ(s.lpStatusCounts.at("iteration_limit"), 1);
}

// The chain's worst-tracked state is its last one (x400), far beyond the x1..x4 the summary
// line lists: the line and the JSON name it with its error and unit.
TEST(OutputSummary, WorstTrackedStateIsNamedInTheLineAndTheJson) {
  const fs::path dir = lpctl_test::freshTempPath("worst");
  const lpctl_test::CliRun r = lpctl_test::runLpctl({"chain", "--duration", "0.05", "--out", dir.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(lpctl_test::readFile(dir / "chain.json"));
  std::size_t worst = 0;
  for (std::size_t i = 0; i < j["tracking_error"].size(); ++i)
    if (j["tracking_error"][i]["max"] > j["tracking_error"][worst]["max"]) worst = i;
  const nlohmann::json& w = j["worst_tracked_state"];
  EXPECT_EQ(w["state"], "x" + std::to_string(worst + 1));
  EXPECT_EQ(w["state"], "x400");
  EXPECT_EQ(w["max"], j["tracking_error"][worst]["max"]);
  EXPECT_EQ(w["unit"], j["tracking_error"][worst]["unit"]);
  EXPECT_GE(w["sample"].get<int>(), 0);
  EXPECT_NE(r.out.find("worst state x400: max error "), std::string::npos) << r.out;
  fs::remove_all(dir);
}

TEST(OutputSummary, PercentileIsNearestRank) {
  std::vector<double> v;
  for (int i = 100; i >= 1; --i) v.push_back(i);
  EXPECT_EQ(app::percentile(v, 99.0), 99.0);
  EXPECT_EQ(app::percentile(v, 100.0), 100.0);
  v.push_back(1000.0);  // 101 values: rank ceil(99.99) = 100
  EXPECT_EQ(app::percentile(v, 99.0), 100.0);
  EXPECT_EQ(app::median({3, 1, 2}), 2.0);
  EXPECT_EQ(app::median({}), 0.0);
}

TEST(OutputFiles, RunFilesAppearOnlyComplete) {
  const fs::path dir = lpctl_test::freshTempPath("files");
  const auto mass = app::prepareScenario("mass", {{"out", dir.string()}, {"name", "unit"}});
  const app::Recorder rec = makeRecord(3, 2, 1, false, true);
  const app::RunSummary sum = app::summarize(rec, mass->simulation().dt, mass->simulation().umax);
  app::RunReport report = mass->report(sum, 0);
  const std::string csv = app::csvPathOf(dir.string(), "unit"), json = app::jsonPathOf(dir.string(), "unit");
  const auto writeJson = [&](std::ostream& o, double csvSeconds) {
    report.csvWriteSeconds = csvSeconds;
    app::writeJson(o, report);
  };
  // The folder does not exist: writing fails and leaves nothing behind.
  EXPECT_THROW(app::writeRunFiles(csv, json, rec, writeJson), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir));

  app::prepareOutputFolder(dir.string());
  EXPECT_EQ(lpctl_test::countEntries(dir), 0) << "the writability probe must not stay";
  app::writeRunFiles(csv, json, rec, writeJson);
  EXPECT_EQ(lpctl_test::countEntries(dir), 2);
  EXPECT_TRUE(fs::exists(dir / "unit.csv"));
  const std::string text = lpctl_test::readFile(dir / "unit.json");
  const nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_EQ(j["scenario"], "mass");
  EXPECT_EQ(j["parameters"]["dt_s"], 0.001);
  for (const char* key : {"weights", "x_min"}) EXPECT_TRUE(j["parameters"].contains(key)) << key;
  ASSERT_EQ(j["tracking_error"].size(), 2u);
  EXPECT_EQ(j["tracking_error"][0]["unit"], "m");
  EXPECT_EQ(j["tracking_error"][1]["unit"], "m/s");
  EXPECT_TRUE(j.contains("max_abs_u"));
  for (const char* key : {"solve_time_median_us", "solve_time_p99_us", "solve_time_max_us"})
    EXPECT_TRUE(j["lp"].contains(key)) << key;
  EXPECT_EQ(j["lp"]["total_iterations"], 3);
  EXPECT_EQ(j["lp"]["non_optimal"], 1);
  for (const char* key : {"plant_step", "csv_write"}) EXPECT_TRUE(j["run_time_s"].contains(key)) << key;
  for (const char* bad : {": inf", "-inf", "[inf", " inf,", "nan", "Infinity"})
    EXPECT_EQ(text.find(bad), std::string::npos) << bad;
  fs::remove_all(dir);
}

TEST(OutputFiles, NonFiniteNumbersBecomeNullInJson) {
  const auto mass = app::prepareScenario("mass", {{"xmax", "inf,50"}});
  const app::Recorder rec = makeRecord(2, 2, 1, false, true);
  const app::RunSummary sum = app::summarize(rec, mass->simulation().dt, mass->simulation().umax);
  std::ostringstream os;
  app::writeJson(os, mass->report(sum, 0));
  const nlohmann::json j = nlohmann::json::parse(os.str());
  const nlohmann::json& xMax = j["parameters"]["x_max"];
  ASSERT_EQ(xMax.size(), 2u) << os.str();
  EXPECT_TRUE(xMax[0].is_null()) << os.str();
  EXPECT_EQ(xMax[1], 50.0);
}

TEST(OutputPlot, SvgOfAnArmRunHasEveryPanel) {
  const fs::path dir = lpctl_test::freshTempPath("plot");
  fs::create_directories(dir);
  const app::Recorder rec = makeRecord(5000, 4, 2, true, true);  // long enough to be thinned
  {
    std::ofstream f(dir / "arm.csv");
    app::writeCsv(f, rec);
  }
  app::plotCsvToSvg((dir / "arm.csv").string(), (dir / "arm.svg").string());
  const std::string svg = lpctl_test::readFile(dir / "arm.svg");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  for (const char* t : {"Tracking: x1", "Tracking error", "Input u", "End effector path",
                        "End-effector position error", "LP solve time"})
    EXPECT_NE(svg.find(t), std::string::npos) << t;
  std::size_t polylines = 0;
  for (std::size_t p = svg.find("<polyline"); p != std::string::npos; p = svg.find("<polyline", p + 1)) ++polylines;
  EXPECT_EQ(polylines, 2u + 1 + 4 + 2 + 2 + 1 + 1);  // four states: the worst-tracked panel too
  EXPECT_FALSE(fs::exists(dir / "arm.svg.tmp"));

  // Through the command line, default output name.
  const lpctl_test::CliRun r = lpctl_test::runLpctl({"plot", (dir / "arm.csv").string()});
  EXPECT_EQ(r.code, 0) << r.err;
  fs::remove_all(dir);
}

TEST(OutputPlot, BadCsvIsBadInput) {
  const fs::path dir = lpctl_test::freshTempPath("plot-bad");
  fs::create_directories(dir);
  lpctl_test::writeFile(dir / "nocols.csv", "a,b\n1,2\n");
  lpctl_test::writeFile(dir / "badnum.csv", "t,x1,xd1,u1\n0,1,2,3\n0.001,zz,2,3\n");
  lpctl_test::writeFile(dir / "short.csv", "t,x1,xd1,u1\n0,1\n");
  EXPECT_THROW(app::readTrajectoryCsv((dir / "missing.csv").string()), std::invalid_argument);
  EXPECT_THROW(app::readTrajectoryCsv((dir / "nocols.csv").string()), std::invalid_argument);
  try {
    app::readTrajectoryCsv((dir / "badnum.csv").string());
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("badnum.csv:3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(app::readTrajectoryCsv((dir / "short.csv").string()), std::invalid_argument);
  const lpctl_test::CliRun r = lpctl_test::runLpctl({"plot", (dir / "nocols.csv").string()});
  EXPECT_EQ(r.code, app::kExitBadInput);
  EXPECT_FALSE(fs::exists(dir / "nocols.svg"));
  fs::remove_all(dir);
}

TEST(OutputSvg, NiceTicks) {
  const std::vector<double> unit = app::niceTicks(0.0, 1.0, 5);
  ASSERT_EQ(unit.size(), 6u);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(unit[i], 0.2 * i, 1e-15);
  const std::vector<double> t = app::niceTicks(-5.3, 5.3, 6);
  ASSERT_FALSE(t.empty());
  EXPECT_GE(t.front(), -5.3);
  EXPECT_LE(t.back(), 5.3);
  EXPECT_EQ(t[1] - t[0], 2.0);
  EXPECT_FALSE(app::niceTicks(3.0, 3.0).empty());
  EXPECT_TRUE(app::niceTicks(0.0, std::numeric_limits<double>::infinity()).empty());
}
