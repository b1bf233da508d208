// Scenario runner: sample timing and row count, start on the reference, the loop's record against
// the plant and controller it wired, LP statistics, end-effector columns for the arm, and the
// documented behaviour when a per-sample LP fails (input held, statuses recorded, exit code 3).
// Runs are short (tens to hundreds of samples) to keep the suite fast.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "TestCliSupport.h"
#include "app/cli/Cli.h"
#include "app/cli/ExitCodes.h"
#include "app/output/CsvColumns.h"
#include "app/output/Summary.h"
#include "app/run/RunScenario.h"

namespace fs = std::filesystem;

namespace {

// Scenario `name` with --duration `duration` and the options in `more`, checked and built.
std::unique_ptr<app::PreparedScenario> shortRun(const std::string& name, double duration,
                                                app::OptionMap more = {}) {
  more["duration"] = app::numberText(duration);
  return app::prepareScenario(name, more);
}

}  // namespace

TEST(ScenarioRun, SampleCountTimesAndStartOnTheReference) {
  const auto sc = shortRun("mass-lqr", 0.1004);  // rounds to 100 steps
  std::ostringstream err;
  const app::RunResult r = sc->run(err);
  const app::Recorder& rec = *r.record;
  ASSERT_EQ(rec.numSamples(), 101);
  for (int k = 0; k < rec.numSamples(); ++k) EXPECT_EQ(rec.time()[k], k * 1e-3);
  // x(0) = x_d(0) = [0, 5] exactly; the reference is [5 sin t, 5 cos t].
  EXPECT_EQ(rec.state()(0, 0), 0.0);
  EXPECT_EQ(rec.state()(1, 0), 5.0);
  for (int k = 0; k < rec.numSamples(); k += 10) {
    EXPECT_DOUBLE_EQ(rec.reference()(0, k), 5 * std::sin(k * 1e-3));
    EXPECT_DOUBLE_EQ(rec.reference()(1, k), 5 * std::cos(k * 1e-3));
  }
  EXPECT_FALSE(rec.hasLpStats());
  EXPECT_EQ(r.failedLps, 0);
  EXPECT_EQ(err.str(), "");
  // The split is part of the loop time.
  const app::RunTiming& t = r.timing;
  EXPECT_GT(t.plantStep, 0.0);
  EXPECT_LE(t.plantStep + t.model + t.controller + t.recording + t.reference, t.loop * 1.0001);
}

TEST(ScenarioRun, LqrBaselineUsesTheReportGainAndItsLaw) {
  const auto sc = shortRun("mass-lqr", 0.05);
  // K as the JSON parameters report it (r × n rows).
  const app::Json& gain = sc->parameters().at("lqr_gain");
  ASSERT_EQ(gain.size(), 1u);
  ASSERT_EQ(gain[0].size(), 2u);
  const Eigen::RowVector2d K(gain[0][0].get<double>(), gain[0][1].get<double>());
  EXPECT_NEAR(K(0), 10.0, 1e-9);
  EXPECT_NEAR(K(1), std::sqrt(30.0), 1e-9);
  std::ostringstream err;
  const app::RunResult r = sc->run(err);
  const app::Recorder& rec = *r.record;
  for (int k = 0; k < rec.numSamples(); ++k) {
    const Eigen::VectorXd e = rec.state().col(k) - rec.reference().col(k);
    const double u = std::clamp(-(K * e)(0), -10.0, 10.0);
    EXPECT_NEAR(rec.input()(0, k), u, 1e-12) << k;
  }
}

TEST(ScenarioRun, PlantFollowsTheRecordedInputs) {
  // For the unit mass the recorded x(k+1) must be the exact zero-order-hold response to u(k).
  const auto sc = shortRun("mass-lqr", 0.05);
  std::ostringstream err;
  const app::RunResult r = sc->run(err);
  const app::Recorder& rec = *r.record;
  const double dt = sc->simulation().dt;
  for (int k = 0; k + 1 < rec.numSamples(); ++k) {
    const double p = rec.state()(0, k), v = rec.state()(1, k), u = rec.input()(0, k);
    EXPECT_NEAR(rec.state()(0, k + 1), p + v * dt + 0.5 * u * dt * dt, 1e-10);
    EXPECT_NEAR(rec.state()(1, k + 1), v + u * dt, 1e-10);
  }
}

TEST(ScenarioRun, MassLpRecordsOptimalSolves) {
  const auto sc = shortRun("mass", 0.2);
  const app::SimulationSettings& s = sc->simulation();
  std::ostringstream err;
  const app::RunResult r = sc->run(err);
  const app::Recorder& rec = *r.record;
  ASSERT_TRUE(rec.hasLpStats());
  EXPECT_EQ(r.failedLps, 0) << err.str();
  for (int k = 0; k < rec.numSamples(); ++k) {
    EXPECT_EQ(rec.lpStatus()[k], lp::Status::kOptimal) << k;
    EXPECT_GE(rec.lpMicros()[k], 0.0);
    EXPECT_LE(std::fabs(rec.input()(0, k)), s.umax + 1e-9);
  }
  const app::RunSummary sum = app::summarize(rec, s.dt, s.umax);
  EXPECT_LT(sum.stateError[0].max, 0.011);   // issue 4's bound over a full turn
  EXPECT_LT(sum.stateError[1].max, 0.0055);
}

TEST(ScenarioRun, ChainAndArmRecordTheirSizes) {
  {
    const auto sc = shortRun("chain", 0.02, {{"order", "7"}});
    std::ostringstream err;
    const app::RunResult r = sc->run(err);
    EXPECT_EQ(r.record->numStates(), 7);
    EXPECT_EQ(r.record->numInputs(), 1);
    EXPECT_EQ(r.failedLps, 0) << err.str();
    // x_d,i = (i−1)-th derivative of 5 sin t at t = 0: 0, 5, 0, −5, 0, 5, 0.
    const double d0[7] = {0, 5, 0, -5, 0, 5, 0};
    for (int i = 0; i < 7; ++i) EXPECT_NEAR(r.record->state()(i, 0), d0[i], 1e-15);
  }
  {
    const auto sc = shortRun("arm-circle", 0.05);
    const app::SimulationSettings& s = sc->simulation();
    std::ostringstream err;
    const app::RunResult r = sc->run(err);
    const app::Recorder& rec = *r.record;
    ASSERT_EQ(rec.extraColumns(),
              std::vector<std::string>(app::csv::kEndEffector.begin(), app::csv::kEndEffector.end()));
    EXPECT_EQ(rec.numStates(), 4);
    EXPECT_EQ(rec.numInputs(), 2);
    EXPECT_EQ(r.failedLps, 0) << err.str();
    // At t = 0 the arm is on the reference: its end effector is at the circle's start (1.5, 0) m.
    EXPECT_NEAR(rec.extras()(0, 0), 1.5, 1e-12);
    EXPECT_NEAR(rec.extras()(1, 0), 0.0, 1e-12);
    EXPECT_NEAR(rec.extras()(2, 0), 1.5, 1e-15);
    const app::RunSummary sum = app::summarize(rec, s.dt, s.umax);
    EXPECT_LT(sum.endEffectorError.max, 7e-4);
    EXPECT_LE(sum.maxAbsU, 50.0 + 1e-9);
  }
}

TEST(ScenarioRun, FailedLpHoldsTheInputRecordsStatusAndExitsWith3) {
  // x1 ≤ 0.05 m while the reference climbs to 5 m: once x1 + dt·x2 passes the bound no input can
  // keep the predicted position inside it (u only moves the velocity), so the LP is infeasible.
  const fs::path out = lpctl_test::freshTempPath("lpfail");
  const lpctl_test::CliRun r = lpctl_test::runLpctl(
      {"mass", "--duration", "0.1", "--xmax", "0.05,50", "--out", out.string(), "--name", "fail"});
  EXPECT_EQ(r.code, app::kExitLpFailure) << r.err;
  EXPECT_NE(r.err.find("LP failed at sample"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("infeasible"), std::string::npos) << r.err;
  ASSERT_TRUE(fs::exists(out / "fail.csv"));
  ASSERT_TRUE(fs::exists(out / "fail.json"));
  const auto rows = lpctl_test::readCsv(out / "fail.csv");
  ASSERT_EQ(rows.size(), 102u);
  const std::size_t statusCol = rows[0].size() - 3, uCol = 5;
  ASSERT_EQ(rows[0][statusCol], "lp_status");
  ASSERT_EQ(rows[0][uCol], "u1");
  int failed = 0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    if (rows[k][statusCol] == "optimal") continue;
    ++failed;
    const std::string held = k == 1 ? std::string("0") : rows[k - 1][uCol];
    EXPECT_EQ(std::strtod(rows[k][uCol].c_str(), nullptr), std::strtod(held.c_str(), nullptr)) << "row " << k;
  }
  EXPECT_GT(failed, 0);
  const nlohmann::json json = nlohmann::json::parse(lpctl_test::readFile(out / "fail.json"));
  EXPECT_EQ(json["lp"]["non_optimal"], failed) << json;
  EXPECT_EQ(json["exit_code"], 3);
  fs::remove_all(out);
}

TEST(ScenarioRun, CommandLineRunWritesCsvAndJson) {
  const fs::path out = lpctl_test::freshTempPath("cli-run");
  const lpctl_test::CliRun r = lpctl_test::runLpctl({"mass", "--duration", "0.01", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(lpctl_test::countEntries(out), 2);
  const auto rows = lpctl_test::readCsv(out / "mass.csv");
  ASSERT_EQ(rows.size(), 12u);
  EXPECT_EQ(rows[0].size(), 9u);
  EXPECT_EQ(rows[1][0], "0");
  EXPECT_EQ(rows[11][0], "0.01");
  const nlohmann::json json = nlohmann::json::parse(lpctl_test::readFile(out / "mass.json"));
  EXPECT_EQ(json["scenario"], "mass");
  EXPECT_EQ(json["parameters"]["formulation"], "compact");
  EXPECT_EQ(json["parameters"]["reference_at"], "k");
  // The Simbody integrator took at least one step per sample.
  ASSERT_TRUE(json["integrator"]["steps_taken"].is_number_integer()) << json;
  EXPECT_GE(json["integrator"]["steps_taken"].get<long>(), 10);
  fs::remove_all(out);
}

TEST(ScenarioRun, FormulationSolverAndReferenceOptionsReachTheController) {
  // Same run through both formulations and two solvers: the documented tie-break makes u agree.
  std::ostringstream err;
  const auto compact = shortRun("mass", 0.05);
  const app::SimulationSettings& base = compact->simulation();
  const app::RunResult a = compact->run(err);
  const app::RunResult b = shortRun("mass", 0.05, {{"formulation", "standard"}, {"solver", "glpk"}})->run(err);
  ASSERT_EQ(a.failedLps + b.failedLps, 0) << err.str();
  EXPECT_LT((a.record->input() - b.record->input()).cwiseAbs().maxCoeff(), 1e-9);

  // Comparing with x_d(k+1) changes the inputs (the prediction no longer lags one sample).
  const app::RunResult c = shortRun("mass", 0.05, {{"reference-at", "k+1"}})->run(err);
  EXPECT_GT((a.record->input() - c.record->input()).cwiseAbs().maxCoeff(), 1e-6);
  const app::RunSummary sa = app::summarize(*a.record, base.dt, base.umax);
  const app::RunSummary sc = app::summarize(*c.record, base.dt, base.umax);
  EXPECT_LT(sc.stateError[1].max, sa.stateError[1].max);
}

// The circle's torque check (ArmCircleScenario.cpp): a circle whose joint reference needs more
// torque than --umax is bad input, exit 2, one line naming --center/--radius, the boundary the
// circle comes near, its distance and the torque; one just inside the bound runs and tracks.
TEST(ArmCircleTorqueCheck, RefusesCirclesTheArmCannotFollow) {
  // Refused: the joint reference needs more than 100 times --umax (next to a singularity).
  const std::vector<std::pair<app::OptionMap, std::vector<std::string>>> cases{
      // 3e-6 m from the base: the tester's 4.0 m end-effector error, exit 0 before.
      {{{"center", "1,0"}, {"radius", "0.999997"}},
       {"--center 1,0 --radius 0.999997", "within 3e-06 m of the workspace's inner boundary", "166664 N·m",
        "more than 100 times --umax 50 N·m"}},
      // 0.001 m from the base.
      {{{"center", "0.5,0"}, {"radius", "0.499"}}, {"--radius 0.499", "within 0.001 m", "inner boundary"}},
      // A circle that needs 1.3 N·m with a bound 100 times smaller.
      {{{"umax", "0.01"}}, {"more than 100 times --umax 0.01 N·m"}},
      // arm-offset and arm-wall share the check.
      {{{"scenario", "arm-offset"}, {"center", "1,0"}, {"radius", "0.999997"}}, {"--radius 0.999997", "inner boundary"}}};
  for (const auto& [given, needles] : cases) {
    app::OptionMap options = given;
    const std::string name = options.count("scenario") ? options.at("scenario") : "arm-circle";
    options.erase("scenario");
    options["duration"] = app::numberText(2 * 3.141592653589793);
    const app::RunOutcome o = app::runScenario(name, options, app::RunRequest{});
    EXPECT_EQ(o.exitCode, app::kExitBadInput) << o.message;
    EXPECT_EQ(o.message.find('\n'), std::string::npos) << o.message;
    for (const std::string& n : needles) EXPECT_NE(o.message.find(n), std::string::npos) << n << " in " << o.message;
  }
}

TEST(ArmCircleTorqueCheck, AcceptsANearBoundaryCircleWithinTheTorqueBound) {
  // 0.1 m from the base (needs 42 N·m of the 50) and 0.01 m from the outer boundary: both run,
  // every LP optimal, end effector within 1e-3 m of the circle (default circle: 6.7e-4 m).
  for (const app::OptionMap& options :
       {app::OptionMap{{"center", "1,0"}, {"radius", "0.9"}}, app::OptionMap{{"center", "0.5,0"}, {"radius", "1.49"}}}) {
    const auto sc = shortRun("arm-circle", 2 * 3.141592653589793, options);
    std::ostringstream err;
    const app::RunResult r = sc->run(err);
    EXPECT_EQ(r.failedLps, 0);
    const app::Recorder& rec = *r.record;
    double worst = 0.0;
    const Eigen::MatrixXd& e = rec.extras();  // rows ee_x, ee_y, ee_x_ref, ee_y_ref
    ASSERT_EQ(rec.extraIndex("ee_x"), 0);
    for (int k = 0; k < rec.numSamples(); ++k)
      worst = std::max(worst, std::hypot(e(0, k) - e(2, k), e(1, k) - e(3, k)));
    EXPECT_LT(worst, 1e-3) << options.at("radius");
  }
}

TEST(ArmCircleTorqueCheck, ACircleNeedingMoreThanUmaxRunsSaturated) {
  // 0.01 m from the base needs 1064 N·m (21 times the 50): the arm saturates and falls behind,
  // which the run shows (a sweep over --umax must get there), instead of being refused.
  const auto sc = shortRun("arm-circle", 2 * 3.141592653589793, {{"center", "0.5,0"}, {"radius", "0.49"}});
  std::ostringstream err;
  const app::RunResult r = sc->run(err);
  EXPECT_EQ(r.end, app::RunEnd::kCompleted);
  const Eigen::MatrixXd& u = r.record->input();
  EXPECT_DOUBLE_EQ(u.cwiseAbs().maxCoeff(), 50.0);  // at the bound
  const Eigen::MatrixXd& e = r.record->extras();
  double worst = 0.0;
  for (int k = 0; k < r.record->numSamples(); ++k)
    worst = std::max(worst, std::hypot(e(0, k) - e(2, k), e(1, k) - e(3, k)));
  EXPECT_GT(worst, 0.1) << "the saturated arm is expected to fall well behind";
}
