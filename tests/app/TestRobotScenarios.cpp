// Issue 19's robot scenarios (robot, ur5-circle, cartpole-balance), each claim checked on the CSV
// and JSON the run writes (app::runScenario with files, read back with lpctl_test::readRunCsv),
// and their bad input through the real command line (exit 2, one stderr line naming the file, no
// output). Fixtures: tests/data/robot/ (valid models and references) and tests/data/robot/bad/.
// Durations are as short as each claim allows (the suite runs on 2 cores).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "TestCliSupport.h"
#include "TestCsv.h"
#include "app/cli/ExitCodes.h"
#include "app/run/RunScenario.h"

namespace {

namespace fs = std::filesystem;
using lpctl_test::Csv;

const std::string kData = std::string(LPCTL_TEST_DATA_DIR) + "/robot/";
const std::string kModels = std::string(LPCTL_SOURCE_DIR) + "/models/";

struct ScenarioRun {
  app::RunOutcome outcome;
  Csv csv;
  nlohmann::json json;  // the JSON summary the run wrote
  std::string log;      // what the run wrote to its error stream (LP failures)
};

// Runs scenario `name` with `options`, writing its CSV and JSON to a fresh folder, and reads both
// back (exit codes 0 and 3 write files).
ScenarioRun runWithFiles(const std::string& name, app::OptionMap options) {
  const fs::path dir = lpctl_test::freshTempPath("robot");
  options["out"] = dir.string();
  std::ostringstream log;
  app::RunRequest request;
  request.writeFiles = true;
  request.log = &log;
  ScenarioRun r;
  r.outcome = app::runScenario(name, options, request);
  r.log = log.str();
  if (!r.outcome.csvPath.empty() && fs::exists(r.outcome.csvPath)) {
    r.csv = lpctl_test::readRunCsv(r.outcome.csvPath);
    fs::path json = r.outcome.csvPath;
    json.replace_extension(".json");
    if (fs::exists(json)) r.json = lpctl_test::readJson(json);
  }
  fs::remove_all(dir);
  return r;
}

std::string xName(int i) { return "x" + std::to_string(i); }
std::string xdName(int i) { return "xd" + std::to_string(i); }
std::string uName(int i) { return "u" + std::to_string(i); }

// max over samples with t >= from of |x_i − xd_i|.
double maxStateErrorFrom(const Csv& c, int i, double from) {
  double m = 0.0;
  for (std::size_t k = 0; k < c.rows(); ++k)
    if (c["t"][k] >= from - 1e-12) m = std::max(m, std::abs(c[xName(i)][k] - c[xdName(i)][k]));
  return m;
}

// max over samples with t >= from of |column|.
double maxAbsFrom(const Csv& c, const std::string& name, double from) {
  double m = 0.0;
  for (std::size_t k = 0; k < c.rows(); ++k)
    if (c["t"][k] >= from - 1e-12) m = std::max(m, std::abs(c[name][k]));
  return m;
}

// max over samples with t >= from of |ee − ee_ref| (m).
double maxTipErrorFrom(const Csv& c, double from) {
  double m = 0.0;
  for (std::size_t k = 0; k < c.rows(); ++k) {
    if (c["t"][k] < from - 1e-12) continue;
    const double dx = c["ee_x"][k] - c["ee_x_ref"][k], dy = c["ee_y"][k] - c["ee_y_ref"][k],
                 dz = c["ee_z"][k] - c["ee_z_ref"][k];
    m = std::max(m, std::sqrt(dx * dx + dy * dy + dz * dz));
  }
  return m;
}

int countStatus(const Csv& c, const std::string& status) {
  return static_cast<int>(std::count(c.lpStatus.begin(), c.lpStatus.end(), status));
}

// The sample index of time t in a run at dt (t a multiple of dt).
std::size_t sampleAt(const Csv& c, double t) {
  for (std::size_t k = 0; k < c.rows(); ++k)
    if (std::abs(c["t"][k] - t) < 1e-9) return k;
  ADD_FAILURE() << "no sample at t = " << t;
  return 0;
}

bool hasColumn(const Csv& c, const std::string& name) {
  return std::find(c.names.begin(), c.names.end(), name) != c.names.end();
}

// The arm-circle comparison's options of `robot` (issue 19's command line).
app::OptionMap urdfArmCircleOptions() {
  return {{"urdf", "models/two-link-arm.urdf"}, {"gravity", "0,0,0"},  {"path", "circle:1,0,0,0.5"},
          {"weights", "10,10,1,1"},            {"umax", "50"},        {"xmin", "-100"},
          {"xmax", "100"},                     {"horizon", "1"},      {"reference-at", "k"}};
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// 1. The URDF arm reproduces arm-circle.

TEST(RobotArmCircle, UrdfArmReproducesArmCircleOnEverySample) {
  app::OptionMap robot = urdfArmCircleOptions();
  robot["duration"] = "1";
  const ScenarioRun a = runWithFiles("arm-circle", {{"duration", "1"}});
  const ScenarioRun b = runWithFiles("robot", robot);
  ASSERT_EQ(a.outcome.exitCode, app::kExitOk) << a.outcome.message;
  ASSERT_EQ(b.outcome.exitCode, app::kExitOk) << b.outcome.message;
  ASSERT_EQ(a.csv.rows(), 1001u);
  ASSERT_EQ(b.csv.rows(), a.csv.rows());
  double eeDiff = 0.0, uDiff = 0.0, zMax = 0.0;
  for (std::size_t k = 0; k < a.csv.rows(); ++k) {
    ASSERT_NEAR(a.csv["t"][k], b.csv["t"][k], 1e-12);
    eeDiff = std::max(eeDiff, std::hypot(a.csv["ee_x"][k] - b.csv["ee_x"][k], a.csv["ee_y"][k] - b.csv["ee_y"][k]));
    eeDiff = std::max(eeDiff, std::hypot(a.csv["ee_x_ref"][k] - b.csv["ee_x_ref"][k],
                                         a.csv["ee_y_ref"][k] - b.csv["ee_y_ref"][k]));
    zMax = std::max({zMax, std::abs(b.csv["ee_z"][k]), std::abs(b.csv["ee_z_ref"][k])});
    for (int i = 1; i <= 2; ++i) uDiff = std::max(uDiff, std::abs(a.csv[uName(i)][k] - b.csv[uName(i)][k]));
  }
  EXPECT_LT(eeDiff, 1e-9);  // m (the lead measured 1e-15 m)
  EXPECT_LT(uDiff, 1e-6);   // N m (the lead measured 1.5e-12 N m)
  EXPECT_LT(zMax, 1e-12);   // the planar arm stays in z = 0
  EXPECT_EQ(countStatus(b.csv, "optimal"), static_cast<int>(b.csv.rows()));
  // The circle was actually followed (not both at rest): the tip moved by about a radius.
  const std::size_t last = b.csv.rows() - 1;
  EXPECT_GT(std::hypot(b.csv["ee_x"][last] - b.csv["ee_x"][0], b.csv["ee_y"][last] - b.csv["ee_y"][0]), 0.3);
}

// ---------------------------------------------------------------------------------------------
// 2. ur5-circle.

TEST(RobotUr5Circle, DefaultsTrackTheCircleWithinTheLimits) {
  const ScenarioRun r = runWithFiles("ur5-circle", {});
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message << r.log;
  const Csv& c = r.csv;
  ASSERT_EQ(c.rows(), 4001u);  // 4 s at 1 ms
  EXPECT_LT(maxTipErrorFrom(c, 1.0), 1e-3);
  const double effort[6] = {150, 150, 150, 28, 28, 28};
  for (int i = 1; i <= 6; ++i) {
    EXPECT_LE(maxAbsFrom(c, uName(i), 0.0), effort[i - 1] * (1 + 1e-12)) << "u" << i;
    EXPECT_LE(maxAbsFrom(c, xName(6 + i), 0.0), M_PI * (1 + 1e-12)) << "joint speed " << i;
  }
  EXPECT_EQ(countStatus(c, "optimal"), static_cast<int>(c.rows()));
  // The reference is the claim's: a 0.15 m circle in a horizontal plane, one turn in 4 s.
  double radiusErr = 0.0, zSpread = 0.0;
  for (std::size_t k = 0; k < c.rows(); ++k) {
    radiusErr = std::max(radiusErr, std::abs(std::hypot(c["ee_x_ref"][k] + 0.45, c["ee_y_ref"][k] + 0.11) - 0.15));
    zSpread = std::max(zSpread, std::abs(c["ee_z_ref"][k] - c["ee_z_ref"][0]));
  }
  // The inverse kinematics' joint velocities (Jacobian pseudo-inverse) are the joint positions'
  // rates: central differences of q_d agree to O(dt^2).
  double rateErr = 0.0;
  for (std::size_t k = 1; k + 1 < c.rows(); ++k)
    for (int i = 1; i <= 6; ++i) {
      const double fd = (c[xdName(i)][k + 1] - c[xdName(i)][k - 1]) / (c["t"][k + 1] - c["t"][k - 1]);
      rateErr = std::max(rateErr, std::abs(fd - c[xdName(6 + i)][k]));
    }
  EXPECT_LT(rateErr, 1e-4);  // rad/s (measured 3.9e-5)
  EXPECT_LT(radiusErr, 1e-12);
  EXPECT_LT(zSpread, 1e-12);
  const std::size_t half = sampleAt(c, 2.0), end = sampleAt(c, 4.0);
  EXPECT_NEAR(c["ee_x_ref"][half], c["ee_x_ref"][0] - 0.3, 1e-9);  // half a turn: the far side
  EXPECT_NEAR(c["ee_x_ref"][end], c["ee_x_ref"][0], 1e-9);
  EXPECT_NEAR(c["ee_y_ref"][end], c["ee_y_ref"][0], 1e-9);
  EXPECT_EQ(r.json["parameters"]["horizon"], 10);
  ASSERT_TRUE(r.json["parameters"].contains("umax_per_input")) << r.json["parameters"].dump();
  EXPECT_EQ(r.json["parameters"]["umax_per_input"], nlohmann::json({150, 150, 150, 28, 28, 28}));
}

TEST(RobotUr5Circle, DefaultsTrackFromAnOffset) {
  const ScenarioRun r =
      runWithFiles("ur5-circle", {{"x0-offset", "0.02,0.02,0.02,0.02,0.02,0.02,0,0,0,0,0,0"}, {"duration", "3"}});
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message << r.log;
  EXPECT_GT(maxTipErrorFrom(r.csv, 0.0), 0.005);  // it did start off the circle
  EXPECT_LT(maxTipErrorFrom(r.csv, 2.0), 1e-3);
  for (int i = 1; i <= 6; ++i) EXPECT_LT(maxStateErrorFrom(r.csv, i, 2.0), 1e-3) << "joint " << i;
}

TEST(RobotUr5Circle, TaylorLinearizationRuns) {
  const ScenarioRun r = runWithFiles("ur5-circle", {{"linearization", "taylor"}, {"duration", "0.2"}});
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message << r.log;
  EXPECT_EQ(countStatus(r.csv, "optimal"), static_cast<int>(r.csv.rows()));
  EXPECT_LT(maxTipErrorFrom(r.csv, 0.0), 1e-3);
}

TEST(RobotUr5Circle, AVerticalCircleStartsOnTheProjectedYAxis) {
  // Normal along x: the ground x axis is normal to the plane, so the circle starts at C + R y and
  // turns counter-clockwise about +x (a quarter turn later at C + R z).
  const ScenarioRun r = runWithFiles("ur5-circle", {{"path", "circle:-0.45,-0.11,0.35,0.1,1,0,0,4"}, {"duration", "1.2"}});
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message << r.log;
  const Csv& c = r.csv;
  const std::size_t q = sampleAt(c, 1.0);
  EXPECT_NEAR(c["ee_x_ref"][0], -0.45, 1e-12);
  EXPECT_NEAR(c["ee_y_ref"][0], -0.01, 1e-12);
  EXPECT_NEAR(c["ee_z_ref"][0], 0.35, 1e-12);
  EXPECT_NEAR(c["ee_x_ref"][q], -0.45, 1e-12);
  EXPECT_NEAR(c["ee_y_ref"][q], -0.11, 1e-12);
  EXPECT_NEAR(c["ee_z_ref"][q], 0.45, 1e-12);
  EXPECT_LT(maxTipErrorFrom(c, 0.0), 1e-3);  // starts on the path (x(0) from the inverse kinematics)
  EXPECT_EQ(countStatus(c, "optimal"), static_cast<int>(c.rows()));
}

// ---------------------------------------------------------------------------------------------
// 3. cartpole-balance.

TEST(RobotCartpole, DefaultsBalanceThePoleOnTheTrack) {
  const ScenarioRun r = runWithFiles("cartpole-balance", {});
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message << r.log;
  const Csv& c = r.csv;
  ASSERT_EQ(c.rows(), 5001u);
  EXPECT_NEAR(c["x2"][0], 0.2, 1e-12);  // started 0.2 rad from upright
  EXPECT_NEAR(c["x1"][0], 0.0, 1e-12);
  EXPECT_NEAR(c["x4"][0], 0.0, 1e-12);  // at rest
  for (int i = 1; i <= 4; ++i) EXPECT_LT(maxAbsFrom(c, xName(i), 3.0), 1e-3) << "x" << i;
  EXPECT_LE(maxAbsFrom(c, "x1", 0.0), 0.5 + 1e-6);
  EXPECT_LE(maxAbsFrom(c, "u1", 0.0), 20.0 * (1 + 1e-12));
  EXPECT_EQ(countStatus(c, "optimal"), static_cast<int>(c.rows()));
  // The pole was really righted by moving the cart (not a trivial run).
  EXPECT_GT(maxAbsFrom(c, "x1", 0.0), 0.01);
  EXPECT_EQ(r.json["parameters"]["actuated"], nlohmann::json({"cart_slider"}));
}

TEST(RobotCartpole, AnotherCartpoleFromItsUrdfBalancesToo) {
  const ScenarioRun r = runWithFiles("cartpole-balance", {{"urdf", kData + "cartpole-heavy-pole.urdf"}});
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message << r.log;
  const Csv& c = r.csv;
  EXPECT_EQ(r.json["parameters"]["robot"], "cartpole-heavy-pole");
  for (int i = 1; i <= 4; ++i) EXPECT_LT(maxAbsFrom(c, xName(i), 3.0), 1e-3) << "x" << i;
  EXPECT_LE(maxAbsFrom(c, "x1", 0.0), 0.5 + 1e-6);
  EXPECT_EQ(countStatus(c, "optimal"), static_cast<int>(c.rows()));
}

TEST(RobotCartpole, TheOneStepLpCannotBalanceIt) {
  // What the CSV shows: the one-step LP keeps the pole's angle (the cart accelerates at about
  // g tan 0.2) but never rights it; the cart runs off the ±0.5 m track, and from then on every
  // LP is infeasible (the predicted cart position does not depend on u): exit 3.
  const ScenarioRun r = runWithFiles("cartpole-balance", {{"horizon", "1"}, {"duration", "1.5"}});
  ASSERT_FALSE(r.csv.names.empty()) << r.outcome.message;
  EXPECT_EQ(r.outcome.exitCode, app::kExitLpFailure) << r.outcome.message;
  const Csv& c = r.csv;
  ASSERT_EQ(c.rows(), 1501u);  // the run went on to the end
  double minPole = 1e300, firstOff = -1.0, firstFailure = -1.0;
  for (std::size_t k = 0; k < c.rows(); ++k) {
    minPole = std::min(minPole, std::abs(c["x2"][k]));
    if (firstOff < 0 && std::abs(c["x1"][k]) > 0.5 + 1e-6) firstOff = c["t"][k];
    if (firstFailure < 0 && c.lpStatus[k] != "optimal") firstFailure = c["t"][k];
  }
  EXPECT_GT(minPole, 0.1);           // never upright
  EXPECT_GT(firstOff, 0.0);          // the cart left the track
  EXPECT_GT(maxAbsFrom(c, "x1", 0.0), 1.0);
  EXPECT_GT(firstFailure, 0.0);      // and the LPs failed
  EXPECT_NEAR(firstFailure, firstOff, 0.005);
  EXPECT_EQ(countStatus(c, "infeasible"), static_cast<int>(c.rows() - sampleAt(c, firstFailure)));
  EXPECT_NE(r.log.find("LP failed at sample"), std::string::npos) << r.log;
}

// ---------------------------------------------------------------------------------------------
// 4. robot's defaults track from a start off the reference.

TEST(RobotDefaults, Ur5HoldsItsPostureFromAnOffsetUnderGravity) {
  const ScenarioRun r = runWithFiles(
      "robot", {{"urdf", "models/ur5.urdf"},
                {"x0-offset", "0.05,0.05,0.05,0.05,0.05,0.05,0,0,0,0,0,0"},
                {"duration", "3"}});
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message << r.log;
  const Csv& c = r.csv;
  for (int i = 1; i <= 6; ++i) {
    EXPECT_NEAR(c[xName(i)][0] - c[xdName(i)][0], 0.05, 1e-12) << i;
    EXPECT_LT(maxStateErrorFrom(c, i, 2.0), 1e-3) << "joint " << i;
    EXPECT_NEAR(maxAbsFrom(c, xdName(6 + i), 0.0), 0.0, 1e-15) << "held at rest";
  }
  EXPECT_EQ(countStatus(c, "optimal"), static_cast<int>(c.rows()));
  EXPECT_EQ(r.json["parameters"]["reference"], "hold the initial posture");
  EXPECT_EQ(r.json["parameters"]["gravity_m_s2"], nlohmann::json({0.0, 0.0, -9.81}));
  // Gravity on: holding needs torque on the shoulder lift.
  EXPECT_GT(maxAbsFrom(c, "u2", 2.0), 1.0);
}

TEST(RobotDefaults, Ur5HoldsItsDefaultPostureFromRest) {
  const ScenarioRun r = runWithFiles("robot", {{"urdf", "models/ur5.urdf"}, {"duration", "0.05"}});
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message << r.log;
  EXPECT_EQ(countStatus(r.csv, "optimal"), static_cast<int>(r.csv.rows()));
  for (int i = 1; i <= 6; ++i) EXPECT_LT(maxStateErrorFrom(r.csv, i, 0.0), 1e-3) << "joint " << i;
}

TEST(RobotDefaults, TwoLinkArmFollowsACirclePathFromAnOffset) {
  const ScenarioRun r = runWithFiles("robot", {{"urdf", "models/two-link-arm.urdf"},
                                               {"gravity", "0,0,0"},
                                               {"path", "circle:1,0,0,0.5"},
                                               {"umax", "50"},
                                               {"x0-offset", "0.05,0.05,0,0"},
                                               {"duration", "4"}});
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message << r.log;
  const Csv& c = r.csv;
  EXPECT_NEAR(c["x1"][0] - c["xd1"][0], 0.05, 1e-12);
  EXPECT_GT(maxTipErrorFrom(c, 0.0), 0.05);  // it did start off the path
  for (int i = 1; i <= 2; ++i) EXPECT_LT(maxStateErrorFrom(c, i, 3.0), 1e-3) << i;
  EXPECT_LT(maxTipErrorFrom(c, 3.0), 1e-3);
  EXPECT_EQ(countStatus(c, "optimal"), static_cast<int>(c.rows()));
  EXPECT_LE(maxAbsFrom(c, "u1", 0.0), 50.0 * (1 + 1e-12));
}

TEST(RobotDefaults, TwoLinkArmWithTaylorLinearizationAndTheDefaultHorizon) {
  const ScenarioRun r = runWithFiles("robot", {{"urdf", "models/two-link-arm.urdf"},
                                               {"gravity", "0,0,0"},
                                               {"path", "circle:1,0,0,0.5"},
                                               {"umax", "50"},
                                               {"linearization", "taylor"},
                                               {"duration", "0.3"}});
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message << r.log;
  EXPECT_EQ(countStatus(r.csv, "optimal"), static_cast<int>(r.csv.rows()));
  EXPECT_LT(maxTipErrorFrom(r.csv, 0.0), 1e-3);
}

TEST(RobotDefaults, TwoLinkArmFollowsAJointReferenceAndALineFromAnOffset) {
  const app::OptionMap arm{{"urdf", "models/two-link-arm.urdf"}, {"gravity", "0,0,0"}, {"umax", "50"},
                           {"x0-offset", "0.05,-0.05,0,0"}, {"duration", "2"}};
  app::OptionMap joints = arm, line = arm;
  joints["joint-reference"] = kData + "arm-joints.csv";
  line["posture"] = "0.3,0.6";
  line["path"] = "line:1.5,0.5,0,1.2,0.9,0,1";
  for (const app::OptionMap& options : {joints, line}) {
    const ScenarioRun r = runWithFiles("robot", options);
    const std::string what = options.count("path") ? "line" : "joint reference";
    ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << what << ": " << r.outcome.message << r.log;
    EXPECT_NEAR(r.csv["x1"][0] - r.csv["xd1"][0], 0.05, 1e-12) << what;
    EXPECT_NEAR(r.csv["x2"][0] - r.csv["xd2"][0], -0.05, 1e-12) << what;
    for (int i = 1; i <= 2; ++i) EXPECT_LT(maxStateErrorFrom(r.csv, i, 1.0), 1e-3) << what << " joint " << i;
    EXPECT_EQ(countStatus(r.csv, "optimal"), static_cast<int>(r.csv.rows())) << what;
  }
}

// ---------------------------------------------------------------------------------------------
// 5. References from files and paths.

TEST(RobotReferences, JointReferenceWithoutVelocitiesIsASplineThroughTheRows) {
  const ScenarioRun r = runWithFiles("robot", {{"urdf", "models/two-link-arm.urdf"},
                                               {"gravity", "0,0,0"},
                                               {"umax", "50"},
                                               {"joint-reference", kData + "arm-joints.csv"},
                                               {"duration", "2"}});
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message << r.log;
  const Csv& c = r.csv;
  // The rows: t, q1, q2.
  const double rows[4][3] = {{0, 0.3, 0.6}, {0.4, 0.35, 0.55}, {1.0, 0.45, 0.5}, {1.5, 0.5, 0.5}};
  for (const auto& row : rows) {
    const std::size_t k = sampleAt(c, row[0]);
    EXPECT_NEAR(c["xd1"][k], row[1], 1e-12) << "t = " << row[0];
    EXPECT_NEAR(c["xd2"][k], row[2], 1e-12) << "t = " << row[0];
  }
  // After the last row: its posture at rest.
  for (std::size_t k = sampleAt(c, 1.501); k < c.rows(); ++k) {
    ASSERT_NEAR(c["xd1"][k], 0.5, 1e-12);
    ASSERT_NEAR(c["xd3"][k], 0.0, 1e-12);
    ASSERT_NEAR(c["xd4"][k], 0.0, 1e-12);
  }
  // Between the rows the velocity is the spline's derivative (central differences of q_d).
  double derivErr = 0.0;
  for (std::size_t k = sampleAt(c, 0.01); k < sampleAt(c, 1.49); ++k)
    for (int i = 1; i <= 2; ++i) {
      const double fd = (c[xdName(i)][k + 1] - c[xdName(i)][k - 1]) / (c["t"][k + 1] - c["t"][k - 1]);
      derivErr = std::max(derivErr, std::abs(fd - c[xdName(2 + i)][k]));
    }
  EXPECT_LT(derivErr, 1e-5);
  EXPECT_GT(maxAbsFrom(c, "xd3", 0.0), 0.05);  // it does move
  // The arm starts on the reference and follows it.
  for (int i = 1; i <= 2; ++i) EXPECT_LT(maxStateErrorFrom(c, i, 0.0), 1e-3) << i;
  EXPECT_EQ(countStatus(c, "optimal"), static_cast<int>(c.rows()));
  EXPECT_FALSE(hasColumn(c, "ee_x_ref"));
  EXPECT_TRUE(hasColumn(c, "ee_z"));
}

TEST(RobotReferences, JointReferenceSplineIsExactOnCubicData) {
  // Rows of q1 = 0.3 + 0.2 t − 0.3 t² + 0.1 t³ and q2 = 0.6 − 0.1 t + 0.05 t³ at uneven times: the
  // not-a-knot spline through them is that cubic, and its derivative the velocity reference.
  const auto q1 = [](double t) { return 0.3 + 0.2 * t - 0.3 * t * t + 0.1 * t * t * t; };
  const auto q2 = [](double t) { return 0.6 - 0.1 * t + 0.05 * t * t * t; };
  const auto v1 = [](double t) { return 0.2 - 0.6 * t + 0.3 * t * t; };
  const auto v2 = [](double t) { return -0.1 + 0.15 * t * t; };
  std::ostringstream file;
  file.precision(17);
  file << "t,q1,q2\n";
  for (double t : {0.0, 0.3, 0.7, 1.0, 1.2}) file << t << "," << q1(t) << "," << q2(t) << "\n";
  const fs::path path = lpctl_test::freshTempPath("cubic").string() + ".csv";
  lpctl_test::writeFile(path, file.str());
  const ScenarioRun r = runWithFiles("robot", {{"urdf", "models/two-link-arm.urdf"},
                                               {"gravity", "0,0,0"},
                                               {"umax", "50"},
                                               {"joint-reference", path.string()},
                                               {"duration", "1.3"}});
  fs::remove(path);
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message << r.log;
  const Csv& c = r.csv;
  double posErr = 0.0, velErr = 0.0;
  for (std::size_t k = 0; k < c.rows(); ++k) {
    const double t = c["t"][k];
    if (t > 1.2 + 1e-9) {  // t_N itself is on the spline
      EXPECT_NEAR(c["xd1"][k], q1(1.2), 1e-12) << "held after the last row, t = " << t;
      EXPECT_EQ(c["xd3"][k], 0.0);
      continue;
    }
    posErr = std::max({posErr, std::abs(c["xd1"][k] - q1(t)), std::abs(c["xd2"][k] - q2(t))});
    velErr = std::max({velErr, std::abs(c["xd3"][k] - v1(t)), std::abs(c["xd4"][k] - v2(t))});
  }
  EXPECT_LT(posErr, 1e-12);  // rad
  EXPECT_LT(velErr, 1e-11);  // rad/s
}

TEST(RobotReferences, JointReferenceWithVelocitiesTakesThemAsGiven) {
  const ScenarioRun r = runWithFiles("robot", {{"urdf", "models/two-link-arm.urdf"},
                                               {"gravity", "0,0,0"},
                                               {"umax", "50"},
                                               {"joint-reference", kData + "arm-joints-qd.csv"},
                                               {"duration", "2.5"}});
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message << r.log;
  const Csv& c = r.csv;
  // qd1 at t = 0.5 is the file's 0.2 rad/s, not the position spline's slope (0.1 to 0.2 rad/s).
  const double rows[4][5] = {{0, 0.3, 0.6, 0, 0}, {0.5, 0.35, 0.6, 0.2, 0}, {1.0, 0.45, 0.6, 0.1, 0}, {1.5, 0.5, 0.6, 0, 0}};
  for (const auto& row : rows) {
    const std::size_t k = sampleAt(c, row[0]);
    for (int i = 1; i <= 4; ++i) EXPECT_NEAR(c[xdName(i)][k], row[i], 1e-12) << "t = " << row[0] << " xd" << i;
  }
  EXPECT_NEAR(c["xd2"][sampleAt(c, 2.0)], 0.6, 1e-12);
  for (int i = 1; i <= 2; ++i) EXPECT_LT(maxStateErrorFrom(c, i, 2.0), 1e-3) << i;
  EXPECT_EQ(countStatus(c, "optimal"), static_cast<int>(c.rows()));
}

TEST(RobotReferences, Ur5FollowsAJointReferenceUnderGravity) {
  const fs::path file = lpctl_test::freshTempPath("ur5-ref").string() + ".csv";
  lpctl_test::writeFile(file,
                        "t,q1,q2,q3,q4,q5,q6\n"
                        "0,0,-1.5708,1.5708,-1.5708,-1.5708,0\n"
                        "0.6,0.2,-1.4,1.4,-1.5,-1.5,0.1\n"
                        "1.2,0.3,-1.3,1.3,-1.5,-1.4,0.2\n");
  const ScenarioRun r = runWithFiles("robot", {{"urdf", "models/ur5.urdf"},
                                               {"joint-reference", file.string()},
                                               {"duration", "2"}});
  fs::remove(file);
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message << r.log;
  const Csv& c = r.csv;
  const std::size_t k = sampleAt(c, 0.6);
  EXPECT_NEAR(c["xd1"][k], 0.2, 1e-12);
  EXPECT_NEAR(c["xd3"][k], 1.4, 1e-12);
  for (int i = 1; i <= 6; ++i) EXPECT_LT(maxStateErrorFrom(c, i, 1.5), 1e-3) << "joint " << i;
  EXPECT_EQ(countStatus(c, "optimal"), static_cast<int>(c.rows()));
}

TEST(RobotReferences, LinePathRestToRest) {
  const ScenarioRun r = runWithFiles("robot", {{"urdf", "models/two-link-arm.urdf"},
                                               {"gravity", "0,0,0"},
                                               {"umax", "50"},
                                               {"posture", "0.3,0.6"},
                                               {"path", "line:1.5,0.5,0,1.2,0.9,0,1"},
                                               {"duration", "2"}});
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message << r.log;
  const Csv& c = r.csv;
  const std::size_t k0 = 0, kMid = sampleAt(c, 0.5), kEnd = sampleAt(c, 1.0);
  EXPECT_NEAR(c["ee_x_ref"][k0], 1.5, 1e-12);
  EXPECT_NEAR(c["ee_y_ref"][k0], 0.5, 1e-12);
  EXPECT_NEAR(c["ee_x_ref"][kMid], 1.35, 1e-12);  // s(1/2) = 1/2
  EXPECT_NEAR(c["ee_y_ref"][kMid], 0.7, 1e-12);
  for (std::size_t k = kEnd; k < c.rows(); ++k) {
    ASSERT_NEAR(c["ee_x_ref"][k], 1.2, 1e-12);
    ASSERT_NEAR(c["ee_y_ref"][k], 0.9, 1e-12);
    ASSERT_NEAR(c["xd3"][k], 0.0, 1e-9);  // at rest
  }
  // The joint reference is the inverse kinematics of the path: its tip is on the line.
  EXPECT_LT(maxTipErrorFrom(c, 1.0), 1e-3);
  EXPECT_LT(std::hypot(c["ee_x"].back() - 1.2, c["ee_y"].back() - 0.9), 1e-4);
  EXPECT_EQ(countStatus(c, "optimal"), static_cast<int>(c.rows()));
}

TEST(RobotReferences, PathFromACsvFile) {
  const ScenarioRun r = runWithFiles("robot", {{"urdf", "models/two-link-arm.urdf"},
                                               {"gravity", "0,0,0"},
                                               {"umax", "50"},
                                               {"posture", "0.3,0.6"},
                                               {"path", kData + "arm-tip-path.csv"},
                                               {"duration", "2"}});
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message << r.log;
  const Csv& c = r.csv;
  const double rows[4][3] = {{0, 1.2, 0.8}, {0.5, 1.15, 0.85}, {1.0, 1.1, 0.9}, {1.5, 1.1, 0.9}};
  for (const auto& row : rows) {
    const std::size_t k = sampleAt(c, row[0]);
    EXPECT_NEAR(c["ee_x_ref"][k], row[1], 1e-12) << "t = " << row[0];
    EXPECT_NEAR(c["ee_y_ref"][k], row[2], 1e-12) << "t = " << row[0];
    EXPECT_NEAR(c["ee_z_ref"][k], 0.0, 1e-12);
  }
  EXPECT_NEAR(c["ee_x_ref"].back(), 1.1, 1e-12);  // the last point held
  EXPECT_LT(maxTipErrorFrom(c, 1.5), 1e-3);
  EXPECT_EQ(countStatus(c, "optimal"), static_cast<int>(c.rows()));
  EXPECT_NE(r.json["parameters"]["reference"].get<std::string>().find("arm-tip-path.csv"), std::string::npos);
}

TEST(RobotReferences, FilesInTheirFormatsEdgesLateStartAndAColonInTheName) {
  // CRLF, blank lines and blanks around cells; the first row at 0.5 s: its posture held before.
  const fs::path dir = lpctl_test::freshTempPath("ref-format");
  fs::create_directories(dir);
  lpctl_test::writeFile(dir / "late.csv", "t,q1,q2\r\n\r\n 0.5 , 0.3 ,0.6\r\n1.0,0.4,0.6\r\n\r\n");
  const ScenarioRun j = runWithFiles("robot", {{"urdf", "models/two-link-arm.urdf"}, {"gravity", "0,0,0"}, {"umax", "50"},
                                               {"joint-reference", (dir / "late.csv").string()}, {"duration", "1.2"}});
  ASSERT_EQ(j.outcome.exitCode, app::kExitOk) << j.outcome.message;
  for (std::size_t k = 0; k < sampleAt(j.csv, 0.5); ++k) {
    ASSERT_EQ(j.csv["xd1"][k], 0.3);
    ASSERT_EQ(j.csv["xd3"][k], 0.0);
  }
  EXPECT_NEAR(j.csv["xd3"][sampleAt(j.csv, 0.75)], 0.2, 1e-12);  // two rows: the line between them
  EXPECT_NEAR(j.csv["xd1"][sampleAt(j.csv, 0.75)], 0.35, 1e-12);
  EXPECT_EQ(j.csv["xd3"].back(), 0.0);
  // A path file whose name holds ':' is a file, not a spec.
  fs::copy_file(kData + "arm-tip-path.csv", dir / "tip:path.csv");
  const ScenarioRun p = runWithFiles("robot", {{"urdf", "models/two-link-arm.urdf"}, {"gravity", "0,0,0"}, {"umax", "50"},
                                               {"posture", "0.3,0.6"}, {"path", (dir / "tip:path.csv").string()},
                                               {"duration", "0.6"}});
  fs::remove_all(dir);
  ASSERT_EQ(p.outcome.exitCode, app::kExitOk) << p.outcome.message;
  EXPECT_NEAR(p.csv["ee_x_ref"][sampleAt(p.csv, 0.5)], 1.15, 1e-12);
}

TEST(RobotReferences, APathBeyondAJointLimitIsRefusedBeforeTheRun) {
  // tests/data/robot/two-leaves.urdf: l2's origin is 1 m from j1 on a circle; j1 is limited to
  // ±1 rad, so a whole turn needs j1 beyond its limit, first just after t = 1 s.
  const ScenarioRun r = runWithFiles("robot", {{"urdf", kData + "two-leaves.urdf"}, {"tip-link", "l2"},
                                               {"gravity", "0,0,0"}, {"path", "circle:0,0,0,1"}, {"duration", "4"}});
  EXPECT_EQ(r.outcome.exitCode, app::kExitBadInput);
  EXPECT_NE(r.outcome.message.find("'j1'"), std::string::npos) << r.outcome.message;
  EXPECT_NE(r.outcome.message.find("t = 1"), std::string::npos) << r.outcome.message;
  EXPECT_TRUE(r.csv.names.empty());  // no output
}

TEST(RobotReferences, AJointReferenceBeyondAJointLimitIsRefusedBeforeTheRun) {
  const fs::path file = lpctl_test::freshTempPath("ur5-beyond").string() + ".csv";
  lpctl_test::writeFile(file,
                        "t,q1,q2,q3,q4,q5,q6\n"
                        "0,0,-1.5708,1.5708,-1.5708,-1.5708,0\n"
                        "1,7,-1.5708,1.5708,-1.5708,-1.5708,0\n");
  const ScenarioRun r =
      runWithFiles("robot", {{"urdf", "models/ur5.urdf"}, {"joint-reference", file.string()}, {"duration", "1.5"}});
  fs::remove(file);
  EXPECT_EQ(r.outcome.exitCode, app::kExitBadInput) << r.outcome.message;
  EXPECT_NE(r.outcome.message.find("shoulder_pan_joint"), std::string::npos) << r.outcome.message;
  EXPECT_TRUE(r.csv.names.empty());
}

TEST(RobotReferences, Ur5CircleTakesAJointReferenceInsteadOfItsPath) {
  const fs::path file = lpctl_test::freshTempPath("ur5-circle-ref").string() + ".csv";
  lpctl_test::writeFile(file,
                        "t,q1,q2,q3,q4,q5,q6\n"
                        "0,0,-1.5708,1.5708,-1.5708,-1.5708,0\n"
                        "0.5,0.1,-1.5,1.5,-1.5708,-1.5708,0\n");
  const ScenarioRun r = runWithFiles("ur5-circle", {{"joint-reference", file.string()}, {"duration", "0.2"}});
  fs::remove(file);
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message;
  EXPECT_FALSE(hasColumn(r.csv, "ee_x_ref"));
  EXPECT_NEAR(r.csv["xd1"][0], 0.0, 1e-12);
}

TEST(RobotReferences, AWallOnTheTipKeepsItBelowWhileThePathGoesAbove) {
  // arm-wall's claim on the URDF arm: the circle rises to y = 0.5 m, the wall is y <= 0.3 m.
  const ScenarioRun r = runWithFiles("robot", {{"urdf", "models/two-link-arm.urdf"},
                                               {"gravity", "0,0,0"},
                                               {"path", "circle:1,0,0,0.5"},
                                               {"umax", "50"},
                                               {"wall", "tip:0,1,0,0.3"},
                                               {"prediction-dt", "0.005"},
                                               {"duration", "2.5"}});
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message << r.log;
  const Csv& c = r.csv;
  double maxY = -1e300, maxRefY = -1e300;
  for (std::size_t k = 0; k < c.rows(); ++k) {
    maxY = std::max(maxY, c["ee_y"][k]);
    maxRefY = std::max(maxRefY, c["ee_y_ref"][k]);
  }
  EXPECT_LE(maxY, 0.3 + 1e-4);  // as arm-wall: never more than 0.1 mm above the wall
  EXPECT_GT(maxY, 0.29);         // and it did go along the wall
  EXPECT_GT(maxRefY, 0.45);
  EXPECT_EQ(countStatus(c, "optimal"), static_cast<int>(c.rows()));
  EXPECT_NE(r.json["parameters"]["wall"].get<std::string>().find("tip"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// 6. Open loop on a block of m = 2 kg on a slider (tests/data/robot/slider.urdf), gravity 0.

namespace {

// x_{k+1} = x_k + v_k dt + u_k dt²/(2m), v_{k+1} = v_k + u_k dt / m: the exact motion under the
// input u_k held over [t_k, t_k + dt].
void expectExactMotion(const Csv& c, double mass, double dt, double x0, double v0) {
  double x = x0, v = v0, worstX = 0.0, worstV = 0.0;
  for (std::size_t k = 0; k < c.rows(); ++k) {
    worstX = std::max(worstX, std::abs(c["x1"][k] - x));
    worstV = std::max(worstV, std::abs(c["x2"][k] - v));
    const double u = c["u1"][k];
    x += v * dt + u * dt * dt / (2 * mass);
    v += u * dt / mass;
  }
  EXPECT_LT(worstX, 1e-12);  // m
  EXPECT_LT(worstV, 1e-10);  // m/s
}

}  // namespace

TEST(RobotOpenLoop, InputFileRowsSwitchAtTheirSamples) {
  // Rows at 2 ms (2 N), 5 ms (−1 N), 10.5 ms (4 N): zero before the first row, each row from the
  // first sample at or after its time; 4 N is beyond the URDF's effort (1 N) and --umax 1.
  const ScenarioRun r = runWithFiles("robot", {{"urdf", kData + "slider.urdf"},
                                               {"gravity", "0,0,0"},
                                               {"controller", "open-loop"},
                                               {"input-file", kData + "slider-input.csv"},
                                               {"umax", "1"},
                                               {"duration", "0.02"}});
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message << r.log;
  const Csv& c = r.csv;
  ASSERT_EQ(c.rows(), 21u);
  for (std::size_t k = 0; k < c.rows(); ++k) {
    const double expected = k < 2 ? 0.0 : k < 5 ? 2.0 : k < 11 ? -1.0 : 4.0;
    EXPECT_EQ(c["u1"][k], expected) << "sample " << k;
  }
  expectExactMotion(c, 2.0, 1e-3, 0.0, 0.0);
  EXPECT_EQ(r.json["controller"], "open-loop");
  EXPECT_FALSE(r.json.contains("lp"));
  EXPECT_NE(r.json["parameters"]["input_file"].get<std::string>().find("slider-input.csv"), std::string::npos);
}

TEST(RobotOpenLoop, NoFileIsZeroInputAndTheLpBoundsAreNotApplied) {
  // 1 m/s (twice the URDF's 0.5 m/s) for 0.05 s: 5 cm, five times the position limit 0.01 m.
  const ScenarioRun r = runWithFiles("robot", {{"urdf", kData + "slider.urdf"},
                                               {"gravity", "0,0,0"},
                                               {"controller", "open-loop"},
                                               {"x0", "0,1"},
                                               {"duration", "0.05"}});
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message << r.log;
  const Csv& c = r.csv;
  EXPECT_EQ(maxAbsFrom(c, "u1", 0.0), 0.0);
  EXPECT_NEAR(c["x1"].back(), 0.05, 1e-12);
  EXPECT_NEAR(c["x2"].back(), 1.0, 1e-12);
  expectExactMotion(c, 2.0, 1e-3, 0.0, 1.0);
  EXPECT_TRUE(r.json["parameters"]["input_file"].is_null());
}

TEST(RobotOpenLoop, GravityOnTheSliderAxisAcceleratesTheBlock) {
  // Gravity along the slider: q'' = g_x (no input); a check of --gravity's direction and value.
  const ScenarioRun r = runWithFiles("robot", {{"urdf", kData + "slider.urdf"},
                                               {"gravity", "-3,0,-9.81"},
                                               {"controller", "open-loop"},
                                               {"duration", "0.1"}});
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message << r.log;
  const Csv& c = r.csv;
  EXPECT_NEAR(c["x1"].back(), -0.5 * 3 * 0.1 * 0.1, 1e-12);
  EXPECT_NEAR(c["x2"].back(), -3 * 0.1, 1e-12);
}

TEST(RobotOpenLoop, CartpoleFallsConservingMomentumAndEnergy) {
  // No input, no friction: the pole (0.1 kg uniform rod, centre 0.5 m up, I_c = m L^2 / 12)
  // falls from 0.2 rad while the cart (1 kg) recoils. The horizontal momentum
  // (M + m) x' + m l_c cos(theta) theta' stays 0 and the energy
  // (M + m) x'^2 / 2 + m l_c cos(theta) x' theta' + (I_c + m l_c^2) theta'^2 / 2 + m g l_c cos(theta)
  // constant: an independent check of the cart-pole model (models/cartpole.urdf).
  const ScenarioRun r = runWithFiles("cartpole-balance", {{"controller", "open-loop"}, {"duration", "0.5"}});
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message << r.log;
  const Csv& c = r.csv;
  const double M = 1.0, m = 0.1, lc = 0.5, Ic = 0.1 / 12.0, g = 9.81;
  double worstMomentum = 0.0, worstEnergy = 0.0, e0 = 0.0;
  for (std::size_t k = 0; k < c.rows(); ++k) {
    const double th = c["x2"][k], v = c["x3"][k], w = c["x4"][k];
    const double p = (M + m) * v + m * lc * std::cos(th) * w;
    const double e = 0.5 * (M + m) * v * v + m * lc * std::cos(th) * v * w + 0.5 * (Ic + m * lc * lc) * w * w +
                     m * g * lc * std::cos(th);
    if (k == 0) e0 = e;
    worstMomentum = std::max(worstMomentum, std::abs(p));
    worstEnergy = std::max(worstEnergy, std::abs(e - e0));
  }
  EXPECT_LT(worstMomentum, 1e-9);  // kg m/s
  EXPECT_LT(worstEnergy, 1e-9);    // J
  EXPECT_GT(c["x2"].back(), 0.6);  // it did fall (about 0.2 cosh(3.9 t))
  EXPECT_LT(c["x1"].back(), -0.01);  // the cart moved the other way
  EXPECT_EQ(maxAbsFrom(c, "u1", 0.0), 0.0);
}

TEST(RobotOpenLoop, NeedsNoInputBoundOnAUrdfWithoutEffortLimits) {
  const ScenarioRun r = runWithFiles("robot", {{"urdf", "models/two-link-arm.urdf"},
                                               {"gravity", "0,0,0"},
                                               {"controller", "open-loop"},
                                               {"duration", "0.01"}});
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message;
  EXPECT_EQ(maxAbsFrom(r.csv, "u1", 0.0), 0.0);
}

TEST(RobotOpenLoop, AJointAxisIsInTheJointFrameAndNormalised) {
  // slider-rotated.urdf slides along ground y from (0.1, 0.2, 0.3) m; gravity −3 m/s² along y
  // accelerates it by −3 m/s² along its axis (x in the joint frame): q = −1.5 t².
  const ScenarioRun r = runWithFiles("robot", {{"urdf", kData + "slider-rotated.urdf"},
                                               {"gravity", "0,-3,0"},
                                               {"controller", "open-loop"},
                                               {"duration", "0.1"}});
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message << r.log;
  const Csv& c = r.csv;
  for (std::size_t k = 0; k < c.rows(); ++k) {
    const double t = c["t"][k], q = -1.5 * t * t;
    ASSERT_NEAR(c["x1"][k], q, 1e-12) << "t = " << t;
    ASSERT_NEAR(c["ee_x"][k], 0.1, 1e-12) << "t = " << t;
    ASSERT_NEAR(c["ee_y"][k], 0.2 + q, 1e-12) << "t = " << t;
    ASSERT_NEAR(c["ee_z"][k], 0.3, 1e-12) << "t = " << t;
  }
}

TEST(RobotOpenLoop, AFixedChildsRotatedInertiaSwingsThePendulum) {
  // pendulum-fixed-bob.urdf, derived here: the bob's centre in the arm's frame is
  // (0, 0, −0.5) + Rx(0.3) (0.1, 0, 0) = (0.1, 0, −0.5) m, its inertia there
  // Rx(0.3) Ry(0.7) diag(0.01, 0.02, 0.025) Ry(0.7)ᵀ Rx(0.3)ᵀ; about the pivot's y axis
  // I = I_yy + m (x² + z²). Open loop from q = 0.5 rad at rest under g = 9.81 m/s² along −z, the
  // energy I q'²/2 + m g z_c(q), z_c = −0.1 sin q − 0.5 cos q, is constant; with a wrongly
  // rotated (or unmerged) inertia it would not be.
  const Eigen::Matrix3d Rx = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d Ry = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3d Ic = Rx * Ry * Eigen::Vector3d(0.01, 0.02, 0.025).asDiagonal() * Ry.transpose() * Rx.transpose();
  const double m = 2.0, g = 9.81, I = Ic(1, 1) + m * (0.1 * 0.1 + 0.5 * 0.5);
  const ScenarioRun r = runWithFiles("robot", {{"urdf", kData + "pendulum-fixed-bob.urdf"},
                                               {"controller", "open-loop"},
                                               {"x0", "0.5,0"},
                                               {"duration", "0.5"}});
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message << r.log;
  const Csv& c = r.csv;
  const auto energy = [&](std::size_t k) {
    const double q = c["x1"][k], w = c["x2"][k];
    return 0.5 * I * w * w + m * g * (-0.1 * std::sin(q) - 0.5 * std::cos(q));
  };
  double worst = 0.0;
  for (std::size_t k = 0; k < c.rows(); ++k) worst = std::max(worst, std::abs(energy(k) - energy(0)));
  EXPECT_LT(worst, 1e-9);  // J
  // The fastest sample is at the bottom, where the centre of mass is lowest: tan q = 0.1 / 0.5.
  std::size_t fastest = 0;
  for (std::size_t k = 0; k < c.rows(); ++k)
    if (std::abs(c["x2"][k]) > std::abs(c["x2"][fastest])) fastest = k;
  EXPECT_GT(fastest, 0u);
  EXPECT_LT(fastest + 1, c.rows());  // passed the bottom within the run
  EXPECT_NEAR(c["x1"][fastest], std::atan(0.2), 5e-3);
  EXPECT_EQ(r.json["parameters"]["tip_link"], "bob");
  // The bob's origin: (0, 0, −0.5) turned by q about y.
  EXPECT_NEAR(c["ee_x"][0], -0.5 * std::sin(0.5), 1e-12);
  EXPECT_NEAR(c["ee_z"][0], -0.5 * std::cos(0.5), 1e-12);
}

TEST(RobotOpenLoop, APassiveShoulderKeepsItsMomentumUnderTheElbowsTorque) {
  // The two-link arm (rods of 1 kg, 1 m, gravity 0) with only the elbow actuated: the shoulder's
  // generalised momentum p1 = M11 q1' + M12 q2' is conserved (no torque on it, and the kinetic
  // energy does not depend on q1), M11 = 5/3 + cos q2, M12 = 1/3 + cos(q2) / 2 (derived by hand
  // for uniform rods: I_c = 1/12 kg m², centres at 0.5 m).
  const fs::path input = lpctl_test::freshTempPath("elbow-input").string() + ".csv";
  lpctl_test::writeFile(input, "t,u1\n0,2\n0.1,-1\n");
  const ScenarioRun r = runWithFiles("robot", {{"urdf", "models/two-link-arm.urdf"},
                                               {"gravity", "0,0,0"},
                                               {"actuated", "elbow"},
                                               {"umax", "50"},
                                               {"controller", "open-loop"},
                                               {"input-file", input.string()},
                                               {"x0", "0.3,0.8,0,0"},
                                               {"duration", "0.3"}});
  fs::remove(input);
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message << r.log;
  const Csv& c = r.csv;
  EXPECT_FALSE(hasColumn(c, "u2"));  // one input
  EXPECT_EQ(r.json["parameters"]["actuated"], nlohmann::json({"elbow"}));
  double worst = 0.0;
  for (std::size_t k = 0; k < c.rows(); ++k) {
    const double q2 = c["x2"][k];
    worst = std::max(worst, std::abs((5.0 / 3.0 + std::cos(q2)) * c["x3"][k] + (1.0 / 3.0 + 0.5 * std::cos(q2)) * c["x4"][k]));
  }
  EXPECT_LT(worst, 1e-9);               // kg m²/s
  EXPECT_GT(maxAbsFrom(c, "x3", 0.0), 0.01);  // the passive shoulder did move (reaction)
}

TEST(RobotOpenLoop, InputColumnsFollowTheActuatedOrder) {
  // --actuated j2,j1 takes u1 for j2: the same motion as --actuated j1,j2 with the columns swapped.
  const fs::path a = lpctl_test::freshTempPath("order-a").string() + ".csv";
  const fs::path b = lpctl_test::freshTempPath("order-b").string() + ".csv";
  lpctl_test::writeFile(a, "t,u1,u2\n0,1,0.3\n0.02,-0.5,0.2\n");
  lpctl_test::writeFile(b, "t,u1,u2\n0,0.3,1\n0.02,0.2,-0.5\n");
  app::OptionMap base{{"urdf", kData + "two-leaves.urdf"}, {"tip-link", "l2"}, {"gravity", "0,0,0"},
                      {"controller", "open-loop"}, {"duration", "0.05"}};
  app::OptionMap swapped = base, plain = base, wrong = base;
  swapped["actuated"] = "j2,j1";
  swapped["input-file"] = a.string();
  plain["actuated"] = "j1,j2";
  plain["input-file"] = b.string();
  wrong["actuated"] = "j1,j2";
  wrong["input-file"] = a.string();
  const ScenarioRun s = runWithFiles("robot", swapped), p = runWithFiles("robot", plain), w = runWithFiles("robot", wrong);
  fs::remove(a);
  fs::remove(b);
  for (const ScenarioRun* r : {&s, &p, &w}) ASSERT_EQ(r->outcome.exitCode, app::kExitOk) << r->outcome.message;
  double same = 0.0, differ = 0.0;
  for (std::size_t k = 0; k < s.csv.rows(); ++k)
    for (int i = 1; i <= 4; ++i) {
      same = std::max(same, std::abs(s.csv[xName(i)][k] - p.csv[xName(i)][k]));
      differ = std::max(differ, std::abs(s.csv[xName(i)][k] - w.csv[xName(i)][k]));
    }
  EXPECT_LT(same, 1e-15);
  EXPECT_GT(differ, 1e-4);
  EXPECT_EQ(s.csv["u1"][0], 1.0);  // the CSV's u columns are the file's, in input order
  EXPECT_EQ(s.csv["u2"][0], 0.3);
}

TEST(RobotOpenLoop, JointDampingIsViscousInThePlant) {
  // slider-damped.urdf: m = 2 kg, damping b = 4 N s/m: v = v0 exp(-b t / m), x = v0 m (1 - exp(-b t / m)) / b.
  const ScenarioRun r = runWithFiles("robot", {{"urdf", kData + "slider-damped.urdf"},
                                               {"gravity", "0,0,0"},
                                               {"controller", "open-loop"},
                                               {"x0", "0,1"},
                                               {"duration", "0.5"}});
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message << r.log;
  const Csv& c = r.csv;
  double worstX = 0.0, worstV = 0.0, worstTip = 0.0;
  for (std::size_t k = 0; k < c.rows(); ++k) {
    const double t = c["t"][k];
    worstX = std::max(worstX, std::abs(c["x1"][k] - 0.5 * (1 - std::exp(-2 * t))));
    worstV = std::max(worstV, std::abs(c["x2"][k] - std::exp(-2 * t)));
    worstTip = std::max(worstTip, std::abs(c["ee_x"][k] - c["x1"][k]) + std::abs(c["ee_y"][k]) + std::abs(c["ee_z"][k]));
  }
  EXPECT_LT(worstX, 1e-9);
  EXPECT_LT(worstV, 1e-9);
  EXPECT_LT(worstTip, 1e-15);  // the block's origin moves along the ground x axis
  EXPECT_EQ(r.json["parameters"]["joints"][0]["damping"], 4.0);
}

// ---------------------------------------------------------------------------------------------
// 7. JSON and CSV columns, --umax.

TEST(RobotOutput, JsonNamesTheJointsTheirUnitsTheTipAndTheActuatedJoints) {
  const ScenarioRun r = runWithFiles("cartpole-balance", {{"duration", "0.01"}});
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message;
  const nlohmann::json& p = r.json["parameters"];
  ASSERT_EQ(p["joints"].size(), 2u) << p.dump();
  EXPECT_EQ(p["joints"][0]["name"], "cart_slider");
  EXPECT_EQ(p["joints"][0]["unit"], "m");
  EXPECT_EQ(p["joints"][0]["actuated"], true);
  EXPECT_EQ(p["joints"][1]["name"], "pole_hinge");
  EXPECT_EQ(p["joints"][1]["unit"], "rad");
  EXPECT_EQ(p["joints"][1]["actuated"], false);
  EXPECT_EQ(p["joints"][0]["lower"], -1.0);
  EXPECT_TRUE(p["joints"][1]["lower"].is_null());  // continuous: no position bound
  EXPECT_TRUE(p["joints"][1]["upper"].is_null());
  // The scenario's track bound, not the rail's ±1 m, and no bound on the pole.
  EXPECT_EQ(p["x_min"][0], -0.5);
  EXPECT_EQ(p["x_max"][0], 0.5);
  EXPECT_TRUE(p["x_min"][1].is_null());
  EXPECT_EQ(p["tip_link"], "pole_tip");
  EXPECT_EQ(p["actuated"], nlohmann::json({"cart_slider"}));
  // No path: the tip's position, no reference point.
  for (const char* name : {"ee_x", "ee_y", "ee_z", "x1", "x4", "xd4", "u1"}) EXPECT_TRUE(hasColumn(r.csv, name)) << name;
  for (const char* name : {"ee_x_ref", "ee_y_ref", "ee_z_ref", "u2", "x5"}) EXPECT_FALSE(hasColumn(r.csv, name)) << name;
  // The tip of the upright pole is 1 m above the cart.
  EXPECT_NEAR(r.csv["ee_z"][0], std::cos(0.2), 1e-12);
  EXPECT_NEAR(r.csv["ee_x"][0], std::sin(0.2), 1e-12);
}

TEST(RobotOutput, Ur5JsonAndPathColumns) {
  const ScenarioRun r = runWithFiles("ur5-circle", {{"duration", "0.01"}});
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message;
  const nlohmann::json& p = r.json["parameters"];
  const std::vector<std::string> names{"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                       "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
  ASSERT_EQ(p["joints"].size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(p["joints"][i]["name"], names[i]);
    EXPECT_EQ(p["joints"][i]["unit"], "rad");
    EXPECT_EQ(p["joints"][i]["actuated"], true);
  }
  EXPECT_EQ(p["actuated"], nlohmann::json(names));
  EXPECT_EQ(p["tip_link"], "tool0");
  for (const char* name : {"ee_x", "ee_y", "ee_z", "ee_x_ref", "ee_y_ref", "ee_z_ref", "x12", "u6"})
    EXPECT_TRUE(hasColumn(r.csv, name)) << name;
  EXPECT_EQ(p["umax_per_input"], nlohmann::json({150, 150, 150, 28, 28, 28}));
  // The URDF's limits are the LP's state bounds: ±2 pi rad, ±pi rad/s.
  ASSERT_EQ(p["x_min"].size(), 12u) << p.dump();
  ASSERT_EQ(p["x_max"].size(), 12u);
  for (std::size_t i = 0; i < 12; ++i) {
    const double bound = i < 6 ? 2 * M_PI : M_PI;
    EXPECT_NEAR(p["x_min"][i].get<double>(), -bound, 1e-15) << i;
    EXPECT_NEAR(p["x_max"][i].get<double>(), bound, 1e-15) << i;
  }
  // --xmin overrides the lower ones only.
  const ScenarioRun o = runWithFiles("ur5-circle", {{"duration", "0.002"}, {"xmin", "-7"}});
  ASSERT_EQ(o.outcome.exitCode, app::kExitOk) << o.outcome.message;
  for (std::size_t i = 0; i < 12; ++i) {
    EXPECT_EQ(o.json["parameters"]["x_min"][i], -7.0) << i;
    EXPECT_NEAR(o.json["parameters"]["x_max"][i].get<double>(), i < 6 ? 2 * M_PI : M_PI, 1e-15) << i;
  }
}

TEST(RobotOutput, UmaxOneValueOnePerInputOrWrongCount) {
  const app::OptionMap base{
      {"urdf", "models/ur5.urdf"}, {"posture", "0,-1.5708,1.5708,-1.5708,-1.5708,0"}, {"duration", "0.01"}};
  app::OptionMap one = base;
  one["umax"] = "40";
  const ScenarioRun a = runWithFiles("robot", one);
  ASSERT_EQ(a.outcome.exitCode, app::kExitOk) << a.outcome.message;
  EXPECT_EQ(a.json["parameters"]["umax"], 40.0) << a.json["parameters"].dump();
  if (a.json["parameters"].contains("umax_per_input")) {
    EXPECT_EQ(a.json["parameters"]["umax_per_input"], nlohmann::json({40, 40, 40, 40, 40, 40}));
  }

  app::OptionMap each = base;
  each["umax"] = "100,90,80,20,10,5";
  const ScenarioRun b = runWithFiles("robot", each);
  ASSERT_EQ(b.outcome.exitCode, app::kExitOk) << b.outcome.message;
  EXPECT_EQ(b.json["parameters"]["umax_per_input"], nlohmann::json({100, 90, 80, 20, 10, 5}));

  app::OptionMap wrong = base;
  wrong["umax"] = "1,2,3";
  const ScenarioRun w = runWithFiles("robot", wrong);
  EXPECT_EQ(w.outcome.exitCode, app::kExitBadInput);
  EXPECT_NE(w.outcome.message.find("--umax"), std::string::npos) << w.outcome.message;

  // The default: the URDF's effort limits.
  const ScenarioRun d = runWithFiles("robot", base);
  ASSERT_EQ(d.outcome.exitCode, app::kExitOk) << d.outcome.message;
  EXPECT_EQ(d.json["parameters"]["umax_per_input"], nlohmann::json({150, 150, 150, 28, 28, 28}));
}

TEST(RobotOutput, AnActuatedJointWithoutEffortLimitNeedsUmax) {
  // The two-link arm's joints have no <limit>: no effort bound, so --umax is required.
  const ScenarioRun r = runWithFiles("robot", {{"urdf", "models/two-link-arm.urdf"}, {"duration", "0.01"}});
  EXPECT_EQ(r.outcome.exitCode, app::kExitBadInput);
  EXPECT_NE(r.outcome.message.find("shoulder"), std::string::npos) << r.outcome.message;
  EXPECT_NE(r.outcome.message.find("--umax"), std::string::npos) << r.outcome.message;
}

TEST(RobotOutput, TipLinkAndActuatedChooseTheEndEffectorAndInputs) {
  const std::string urdf = kData + "two-leaves.urdf";
  const ScenarioRun r = runWithFiles("robot", {{"urdf", urdf}, {"gravity", "0,0,0"}, {"tip-link", "marker"},
                                               {"actuated", "j2,j1"}, {"duration", "0.01"}});
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message;
  EXPECT_EQ(r.json["parameters"]["tip_link"], "marker");
  EXPECT_EQ(r.json["parameters"]["actuated"], nlohmann::json({"j2", "j1"}));
  // marker is 1 m along l1's y axis: at q = 0, (0, 1, 0).
  EXPECT_NEAR(r.csv["ee_x"][0], 0.0, 1e-12);
  EXPECT_NEAR(r.csv["ee_y"][0], 1.0, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// 8. Bad input through the command line: exit 2, nothing on stdout, one stderr line naming the
// file (and the element or line), no output folder.

namespace {

struct BadCase {
  std::vector<std::string> args;  // after the command
  std::vector<std::string> named;  // each must be in the message
  std::string why;
};

void expectRefusedCli(const std::string& command, const BadCase& b) {
  const fs::path out = lpctl_test::freshTempPath("robot-bad");
  std::vector<std::string> args{command};
  args.insert(args.end(), b.args.begin(), b.args.end());
  args.insert(args.end(), {"--duration", "0.01", "--out", out.string()});
  const lpctl_test::CliRun r = lpctl_test::runLpctl(args);
  std::string cmd;
  for (const auto& a : args) cmd += a + " ";
  const std::string what = cmd + "(" + b.why + ")\nstderr: " + r.err;
  EXPECT_EQ(r.code, app::kExitBadInput) << what;
  EXPECT_EQ(r.out, "") << what;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << what;
  for (const std::string& n : b.named) EXPECT_NE(r.err.find(n), std::string::npos) << what << "expected to name " << n;
  EXPECT_FALSE(fs::exists(out)) << what;
  fs::remove_all(out);
}

std::string bad(const std::string& name) { return kData + "bad/" + name; }

}  // namespace

TEST(RobotBadInput, UrdfFilesAreRefusedNamingTheFileAndElement) {
  const std::vector<BadCase> cases{
      {{"--urdf", bad("not-xml.urdf")}, {bad("not-xml.urdf")}, "not XML"},
      {{"--urdf", bad("unknown-joint-type.urdf")}, {bad("unknown-joint-type.urdf"), "j1"}, "unknown joint type"},
      {{"--urdf", bad("negative-mass.urdf")}, {bad("negative-mass.urdf"), "l1"}, "negative mass"},
      {{"--urdf", bad("nan-mass.urdf")}, {bad("nan-mass.urdf"), "l1"}, "non-finite mass"},
      {{"--urdf", bad("inertia-triangle.urdf")}, {bad("inertia-triangle.urdf"), "l1"}, "triangle inequality"},
      {{"--urdf", bad("inertia-negative.urdf")}, {bad("inertia-negative.urdf"), "l1"}, "not positive definite"},
      {{"--urdf", bad("zero-axis.urdf")}, {bad("zero-axis.urdf"), "j1"}, "zero axis"},
      {{"--urdf", bad("lower-above-upper.urdf")}, {bad("lower-above-upper.urdf"), "j1"}, "lower > upper"},
      {{"--urdf", bad("floating.urdf")}, {bad("floating.urdf"), "j1"}, "floating joint"},
      {{"--urdf", bad("planar.urdf")}, {bad("planar.urdf"), "j1"}, "planar joint"},
      {{"--urdf", bad("several-roots.urdf")}, {bad("several-roots.urdf"), "stray"}, "several roots"},
      {{"--urdf", bad("massless-leaf.urdf")}, {bad("massless-leaf.urdf"), "j2"}, "massless moving leaf"},
      {{"--urdf", bad("two-parents.urdf")}, {bad("two-parents.urdf"), "l2"}, "a link with two parents (a loop)"},
      {{"--urdf", bad("nan-origin.urdf")}, {bad("nan-origin.urdf")}, "non-finite origin"},
      {{"--urdf", bad("no-such-file.urdf")}, {bad("no-such-file.urdf")}, "missing --urdf"},
      {{"--urdf", kData}, {kData}, "a folder"},
      {{"--urdf", bad("empty.urdf")}, {bad("empty.urdf")}, "empty file"},
      {{"--urdf", bad("no-movable-joint.urdf")}, {bad("no-movable-joint.urdf")}, "no movable joint"},
  };
  for (const BadCase& b : cases) expectRefusedCli("robot", b);
}

TEST(RobotBadInput, OptionsNamingWhatTheModelDoesNotHave) {
  const std::string arm = kModels + "two-link-arm.urdf";
  const std::vector<BadCase> cases{
      {{"--urdf", kModels + "ur5.urdf", "--tip-link", "flange"}, {"--tip-link", "flange"}, "unknown tip link"},
      {{"--urdf", kModels + "ur5.urdf", "--actuated", "elbow_joint,knee"}, {"--actuated", "knee"}, "unknown joint"},
      {{"--urdf", kData + "two-leaves.urdf"}, {kData + "two-leaves.urdf", "--tip-link"}, "several leaves"},
      {{}, {"--urdf"}, "no --urdf"},
      {{"--urdf", arm, "--umax", "50", "--joint-reference", bad("arm-wrong-columns.csv")},
       {bad("arm-wrong-columns.csv"), ":1"}, "reference header"},
      {{"--urdf", arm, "--umax", "50", "--joint-reference", bad("arm-times-not-increasing.csv")},
       {bad("arm-times-not-increasing.csv"), ":4"}, "non-increasing times"},
      {{"--urdf", arm, "--umax", "50", "--joint-reference", bad("arm-nonfinite.csv")},
       {bad("arm-nonfinite.csv"), ":3"}, "non-finite value"},
      {{"--urdf", arm, "--umax", "50", "--joint-reference", bad("no-such.csv")}, {bad("no-such.csv")}, "missing reference"},
      {{"--urdf", arm, "--umax", "50", "--path", bad("path-wrong-columns.csv")},
       {bad("path-wrong-columns.csv"), ":1"}, "path header"},
      {{"--urdf", arm, "--umax", "50", "--path", "circle:0,0,0,5"}, {"--path"}, "circle out of reach"},
      {{"--urdf", arm, "--umax", "50", "--path", "ellipse:1,2"}, {"--path"}, "unknown path"},
      {{"--urdf", kData + "slider.urdf", "--controller", "open-loop", "--input-file", bad("input-wrong-columns.csv")},
       {bad("input-wrong-columns.csv"), ":1"}, "input header"},
      {{"--urdf", kData + "slider.urdf", "--controller", "open-loop", "--input-file", bad("input-times-not-increasing.csv")},
       {bad("input-times-not-increasing.csv"), ":3"}, "input times"},
      {{"--urdf", kData + "slider.urdf", "--controller", "open-loop", "--input-file", bad("input-nonfinite.csv")},
       {bad("input-nonfinite.csv"), ":2"}, "input non-finite"},
      {{"--urdf", kData + "slider.urdf", "--controller", "open-loop", "--input-file", bad("input-header-only.csv")},
       {bad("input-header-only.csv")}, "input without rows"},
      {{"--urdf", kData + "slider.urdf", "--input-file", kData + "slider-input.csv"}, {"--input-file"}, "input file without open loop"},
      {{"--urdf", kModels + "ur5.urdf", "--umax", "1,2"}, {"--umax"}, "wrong --umax count"},
      {{"--urdf", kModels + "ur5.urdf", "--gravity", "0,0"}, {"--gravity"}, "two gravity entries"},
      {{"--urdf", kModels + "ur5.urdf", "--posture", "0,0,0"}, {"--posture"}, "posture length"},
      {{"--urdf", kModels + "ur5.urdf", "--posture", "7,0,0,0,0,0"}, {"--posture", "shoulder_pan_joint"}, "posture beyond limits"},
      {{"--urdf", kModels + "ur5.urdf", "--controller", "pid"}, {"--controller"}, "unknown controller"},
  };
  for (const BadCase& b : cases) expectRefusedCli("robot", b);
  // The scenarios with their own --urdf default take another one, and refuse a bad one the same way.
  expectRefusedCli("ur5-circle", {{"--urdf", bad("zero-axis.urdf")}, {bad("zero-axis.urdf")}, "ur5-circle --urdf"});
  expectRefusedCli("cartpole-balance", {{"--urdf", bad("floating.urdf")}, {bad("floating.urdf")}, "cartpole --urdf"});
}

// ---------------------------------------------------------------------------------------------
// 9. runtime-study with the scenario's own horizon.

TEST(RobotRuntimeStudy, Ur5CircleRunsWithItsOwnHorizon) {
  const fs::path out = lpctl_test::freshTempPath("robot-study");
  const lpctl_test::CliRun r = lpctl_test::runLpctl(
      {"runtime-study", "--scenario", "ur5-circle", "--samples", "50", "--solvers", "simplex", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  fs::path csvPath;
  for (const auto& e : fs::recursive_directory_iterator(out))
    if (e.path().extension() == ".csv") csvPath = e.path();
  ASSERT_FALSE(csvPath.empty()) << "no CSV under " << out;
  const auto rows = lpctl_test::readCsv(csvPath);
  ASSERT_GE(rows.size(), 2u);
  const auto h = std::find(rows[0].begin(), rows[0].end(), "horizon");
  ASSERT_NE(h, rows[0].end()) << lpctl_test::readFile(csvPath).substr(0, 300);
  const std::size_t i = static_cast<std::size_t>(h - rows[0].begin());
  for (std::size_t k = 1; k < rows.size(); ++k) {
    if (rows[k].empty()) continue;
    ASSERT_GT(rows[k].size(), i);
    EXPECT_EQ(rows[k][i], "10") << "row " << k;
  }
  fs::remove_all(out);
}
