// Issue 11: input disturbances, measurement noise and the Kalman filter, checked on the CSV each
// run writes (app::runScenario with files, read back with lpctl_test::readRunCsv): offset-free
// tracking with the disturbance estimate, the arm under a sinusoidal disturbance and noisy joint
// angles, LP against LQR under noise, reproducibility from the seed, the CSV columns, the filter's
// Riccati solution, and zero heap allocations per sample in the estimator and the controller.
// Durations are as short as each claim allows (the suite runs on 2 cores).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "TestCliSupport.h"
#include "TestCsv.h"
#include "app/cli/ExitCodes.h"
#include "app/control/KalmanFilter.h"
#include "app/control/LpController.h"
#include "app/run/Measurement.h"
#include "app/run/RunScenario.h"
#include "dynamics/PointMass.h"
#include "dynamics/TwoLinkArm.h"
#include "tests/app/AppAllocations.h"  // app_tests' one counting hook (CountingMallocHook.cpp)

namespace {

namespace fs = std::filesystem;
using lpctl_test::Csv;

struct EstimationRun {
  app::RunOutcome outcome;
  Csv csv;
  std::string csvText;  // the file as written
};

EstimationRun runWithFiles(const std::string& name, app::OptionMap options) {
  const fs::path dir = lpctl_test::freshTempPath("estimation");
  options["out"] = dir.string();
  app::RunRequest request;
  request.writeFiles = true;
  EstimationRun r;
  r.outcome = app::runScenario(name, options, request);
  if (!r.outcome.csvPath.empty() && fs::exists(r.outcome.csvPath)) {
    r.csv = lpctl_test::readRunCsv(r.outcome.csvPath);
    std::ifstream f(r.outcome.csvPath, std::ios::binary);
    std::stringstream all;
    all << f.rdbuf();
    r.csvText = all.str();
  }
  fs::remove_all(dir);
  return r;
}

// |x_i − x_d,i| over the samples with t >= from: max, min.
double maxErrorFrom(const Csv& c, int i, double from) {
  double m = 0.0;
  for (std::size_t k = 0; k < c.rows(); ++k)
    if (c["t"][k] >= from) m = std::max(m, std::abs(c["x" + std::to_string(i)][k] - c["xd" + std::to_string(i)][k]));
  return m;
}
double minErrorFrom(const Csv& c, int i, double from) {
  double m = 1e300;
  for (std::size_t k = 0; k < c.rows(); ++k)
    if (c["t"][k] >= from) m = std::min(m, std::abs(c["x" + std::to_string(i)][k] - c["xd" + std::to_string(i)][k]));
  return m;
}
double maxEndEffectorError(const Csv& c) {
  double m = 0.0;
  for (std::size_t k = 0; k < c.rows(); ++k)
    m = std::max(m, std::hypot(c["ee_x"][k] - c["ee_x_ref"][k], c["ee_y"][k] - c["ee_y_ref"][k]));
  return m;
}

// The CSV without its lp_time_us column (the only one that depends on the machine).
std::string withoutSolveTimes(const std::string& text) {
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + '\n';
  return out;
}

const app::OptionMap kMassOffsetDisturbed{{"x0-offset", "0,0"}, {"disturbance", "const:1"}, {"duration", "10"}};

}  // namespace

// The regression: a constant 1 N force the controller does not know; the augmented filter
// estimates it and the LP's prediction Φ x̂ + Δ (u + d̂) compensates it.
TEST(Estimation, MassOffsetEstimatedDisturbanceIsOffsetFree) {
  app::OptionMap o = kMassOffsetDisturbed;
  o["estimate-disturbance"] = "true";
  const EstimationRun r = runWithFiles("mass-offset", o);
  ASSERT_EQ(r.outcome.exitCode, app::kExitOk) << r.outcome.message;
  EXPECT_LT(maxErrorFrom(r.csv, 1, 3.0), 1e-3);  // measured 1.44e-6 m
  EXPECT_NEAR(r.csv["dhat1"].back(), 1.0, 1e-6);
  EXPECT_EQ(r.csv["d1"].back(), 1.0);
  EXPECT_EQ(r.outcome.report["parameters"]["estimator"], "kalman");  // the default with the flag
}

// Without the estimate the disturbance leaves a steady offset. With the full state measured the
// horizon LP re-plans from the true state every sample and the offset is 1.0e-4 m (the issue's
// "> 1e-2 m" does not hold there: measured, README "Disturbances and estimation"); measuring
// the position only, the filter's model misses the force and the error exceeds 1e-2 m.
TEST(Estimation, MassOffsetWithoutTheEstimateKeepsAnOffset) {
  const EstimationRun full = runWithFiles("mass-offset", kMassOffsetDisturbed);
  ASSERT_EQ(full.outcome.exitCode, app::kExitOk) << full.outcome.message;
  EXPECT_GT(minErrorFrom(full.csv, 1, 3.0), 5e-5);  // steady: measured 1.00e-4 .. 1.07e-4 m
  EXPECT_EQ(full.outcome.report["parameters"]["estimator"], "none");
  app::OptionMap o = kMassOffsetDisturbed;
  o["measure"] = "positions";
  const EstimationRun positions = runWithFiles("mass-offset", o);
  ASSERT_EQ(positions.outcome.exitCode, app::kExitOk) << positions.outcome.message;
  EXPECT_GT(maxErrorFrom(positions.csv, 1, 3.0), 1e-2);  // measured 0.108 m
}

// arm-circle under A sin(OMEGA t) = 0.5 sin(3 t) N·m on both joints, measuring the joint angles
// with 1e-4 rad noise: measured end-effector error 1.0e-3 m over the run with the disturbance
// estimate (the undisturbed, exactly measured run: 6.7e-4 m), 0.52 m without it.
constexpr double kArmDisturbedBound = 1.5e-3;  // m
TEST(Estimation, ArmCircleSinusoidalDisturbanceWithNoisyAngles) {
  const app::OptionMap base{{"disturbance", "sin:0.5:3"}, {"measure", "positions"}, {"noise-std", "1e-4"}};
  app::OptionMap o = base;
  o["estimate-disturbance"] = "true";
  const EstimationRun est = runWithFiles("arm-circle", o);
  ASSERT_EQ(est.outcome.exitCode, app::kExitOk) << est.outcome.message;
  const EstimationRun plain = runWithFiles("arm-circle", base);
  ASSERT_EQ(plain.outcome.exitCode, app::kExitOk) << plain.outcome.message;
  const double withEstimate = maxEndEffectorError(est.csv), without = maxEndEffectorError(plain.csv);
  EXPECT_LT(withEstimate, kArmDisturbedBound);
  EXPECT_LT(withEstimate, without);
  EXPECT_EQ(est.outcome.report["parameters"]["kalman_gain"], "time-varying");
}

// LP and LQR under the same filter and noise (1e-3 m on the position and velocity): the LP's
// position error stays below the LQR's at both input bounds (README table).
TEST(Estimation, LpAndLqrCompareUnderTheSameNoise) {
  for (const char* umax : {"10", "4.5"}) {
    const app::OptionMap o{{"noise-std", "1e-3"}, {"umax", umax}};
    const EstimationRun lp = runWithFiles("mass", o), lqr = runWithFiles("mass-lqr", o);
    ASSERT_EQ(lp.outcome.exitCode, app::kExitOk) << lp.outcome.message;
    ASSERT_EQ(lqr.outcome.exitCode, app::kExitOk) << lqr.outcome.message;
    EXPECT_EQ(lqr.outcome.report["parameters"]["estimator"], "kalman");
    const double lpMax = lp.outcome.summary.stateError[0].max, lqrMax = lqr.outcome.summary.stateError[0].max;
    EXPECT_LT(lpMax, lqrMax) << "umax " << umax;
    EXPECT_LE(lp.outcome.summary.maxAbsU, std::stod(umax) * (1 + 1e-9));
    EXPECT_LE(lqr.outcome.summary.maxAbsU, std::stod(umax) * (1 + 1e-9));
    std::printf("[ table ] umax %s N: LP max %.4g m rms %.4g m effort %.4g N s; LQR max %.4g m rms %.4g m effort %.4g N s\n",
                umax, lpMax, lp.outcome.summary.stateError[0].rms, lp.outcome.summary.inputEffort[0], lqrMax,
                lqr.outcome.summary.stateError[0].rms, lqr.outcome.summary.inputEffort[0]);
  }
}

TEST(Estimation, SameSeedSameCsvOtherSeedOtherNoise) {
  const app::OptionMap o{{"noise-std", "1e-3"}, {"disturbance", "random:0.5"}, {"duration", "0.3"}};
  const EstimationRun a = runWithFiles("mass", o), b = runWithFiles("mass", o);
  app::OptionMap other = o;
  other["seed"] = "2";
  const EstimationRun c = runWithFiles("mass", other);
  ASSERT_EQ(a.outcome.exitCode, app::kExitOk) << a.outcome.message;
  ASSERT_EQ(c.outcome.exitCode, app::kExitOk) << c.outcome.message;
  EXPECT_EQ(withoutSolveTimes(a.csvText), withoutSolveTimes(b.csvText));
  EXPECT_NE(a.csv["y1"], c.csv["y1"]);
  EXPECT_NE(a.csv["d1"], c.csv["d1"]);
  int same = 0;  // the noise itself differs at (almost) every sample
  for (std::size_t k = 0; k < a.csv.rows(); ++k)
    same += (a.csv["y1"][k] - a.csv["x1"][k]) == (c.csv["y1"][k] - c.csv["x1"][k]);
  EXPECT_LT(same, 3);
}

TEST(Estimation, ColumnsAppearOnlyWithTheirOptions) {
  const EstimationRun plain = runWithFiles("mass", {{"duration", "0.01"}});
  ASSERT_EQ(plain.outcome.exitCode, app::kExitOk);
  EXPECT_EQ(plain.csv.names, (std::vector<std::string>{"t", "x1", "x2", "xd1", "xd2", "u1", "lp_status",
                                                       "lp_iterations", "lp_time_us"}));
  const EstimationRun dist = runWithFiles("mass", {{"duration", "0.01"}, {"disturbance", "step:0.005:2"}});
  EXPECT_EQ(dist.csv.names, (std::vector<std::string>{"t", "x1", "x2", "xd1", "xd2", "u1", "d1", "lp_status",
                                                      "lp_iterations", "lp_time_us"}));
  EXPECT_EQ(dist.csv["d1"].front(), 0.0);
  EXPECT_EQ(dist.csv["d1"].back(), 2.0);
  const EstimationRun all = runWithFiles("arm-circle", {{"duration", "0.01"}, {"disturbance", "const:1,-1"},
                                              {"measure", "positions"}, {"estimate-disturbance", "true"}});
  ASSERT_EQ(all.outcome.exitCode, app::kExitOk) << all.outcome.message;
  const std::vector<std::string> tail(all.csv.names.begin() + 11, all.csv.names.end());
  EXPECT_EQ(tail, (std::vector<std::string>{"ee_x", "ee_y", "ee_x_ref", "ee_y_ref", "d1", "d2", "y1", "y2", "xhat1",
                                            "xhat2", "xhat3", "xhat4", "dhat1", "dhat2", "lp_status",
                                            "lp_iterations", "lp_time_us"}));
  // Without noise the measurement is the state: y = x exactly.
  EXPECT_EQ(all.csv["y2"], all.csv["x2"]);
}

TEST(Estimation, ContradictoryOptionsAreBadInput) {
  const app::RunOutcome a = app::runScenario("mass", {{"measure", "positions"}, {"estimator", "none"}});
  EXPECT_EQ(a.exitCode, app::kExitBadInput);
  EXPECT_NE(a.message.find("--estimator none"), std::string::npos) << a.message;
  const app::RunOutcome b = app::runScenario("mass-lqr", {{"estimate-disturbance", "true"}, {"estimator", "none"}});
  EXPECT_EQ(b.exitCode, app::kExitBadInput);
  EXPECT_NE(b.message.find("--estimate-disturbance"), std::string::npos) << b.message;
  const app::RunOutcome c = app::runScenario("arm-circle", {{"disturbance", "const:1,2,3"}});
  EXPECT_EQ(c.exitCode, app::kExitBadInput);
  EXPECT_NE(c.message.find("--disturbance 'const:1,2,3'"), std::string::npos) << c.message;
}

// The steady-state covariance solves the filter Riccati equation and equals the limit of the
// plain covariance recursion (the mass with its disturbance state, the position measured).
TEST(Estimation, FilterRiccatiMatchesTheCovarianceRecursion) {
  const double dt = 1e-3;
  Eigen::MatrixXd F(3, 3);
  F << 1, dt, dt * dt / 2, 0, 1, dt, 0, 0, 1;
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(1, 3);
  C(0, 0) = 1;
  Eigen::MatrixXd Q = Eigen::Vector3d(1e-10, 1e-10, 1e-3).asDiagonal();
  Eigen::MatrixXd R = Eigen::MatrixXd::Constant(1, 1, 1e-6);
  const Eigen::MatrixXd P = app::solveFilterRiccati(F, C, Q, R);
  Eigen::MatrixXd Pk = Q;
  for (int k = 0; k < 200000; ++k) {
    const Eigen::MatrixXd S = C * Pk * C.transpose() + R;
    Pk = F * (Pk - Pk * C.transpose() * S.inverse() * C * Pk) * F.transpose() + Q;
  }
  EXPECT_LT((P - Pk).cwiseAbs().maxCoeff(), 1e-9 * P.cwiseAbs().maxCoeff());
  // Unobservable and unstable: a second integrator chain not seen by y.
  Eigen::MatrixXd F2 = Eigen::MatrixXd::Identity(2, 2) * 1.01;
  Eigen::MatrixXd C2 = Eigen::MatrixXd::Zero(1, 2);
  C2(0, 0) = 1;
  EXPECT_THROW(app::solveFilterRiccati(F2, C2, Eigen::MatrixXd::Identity(2, 2), R), std::invalid_argument);
}

// Measurement, correction, the model hand-over, the LP controller and the prediction allocate
// nothing per sample (the plant's step and the arm's model at x̂ are Simbody's and not counted).
TEST(Estimation, EstimatorAndControllerAllocateNothingPerSample) {
  for (const bool arm : {false, true}) {
    const int n = arm ? 4 : 2, r = arm ? 2 : 1, p = arm ? 2 : 1;
    std::unique_ptr<dynamics::Plant> plant;
    if (arm) plant = std::make_unique<dynamics::TwoLinkArm>();
    else plant = std::make_unique<dynamics::PointMass>();
    Eigen::VectorXd x0 = Eigen::VectorXd::Zero(n);
    if (arm) x0 << 0.3, 1.2, 0.1, -0.1;
    plant->reset(x0, 0.0);
    plant->setDisturbance(dynamics::InputDisturbance::sine(Eigen::VectorXd::Constant(r, 0.5), Eigen::VectorXd::Constant(r, 3)));
    dynamics::LinearModel model;
    plant->modelAt(x0, &model);
    app::KalmanSettings ks;
    ks.numStates = n;
    ks.numInputs = r;
    ks.numMeasured = p;
    ks.estimateDisturbance = true;
    ks.processNoise = 1e-10;
    ks.disturbanceNoise = 1e-3;
    ks.measurementNoise = 1e-8;
    ks.timeVarying = arm;
    ks.dt = 1e-3;
    app::KalmanFilter filter(ks, model);
    filter.reset(x0);
    const app::Measurement measurement(p, 1e-4, 1);
    app::LpControllerSettings ls;
    ls.weights = Eigen::VectorXd::Ones(n);
    ls.uLower = Eigen::VectorXd::Constant(r, -50);
    ls.uUpper = Eigen::VectorXd::Constant(r, 50);
    ls.xLower = Eigen::VectorXd::Constant(n, -100);
    ls.xUpper = Eigen::VectorXd::Constant(n, 100);
    app::LpController controller(ls, n, r);
    Eigen::VectorXd y(p), u = Eigen::VectorXd::Zero(r), xd = x0, xdNext = x0;
    long counted = 0;
    for (int k = 0; k < 200; ++k) {
      const long before = lpctl_test::appAllocations();
      measurement.measure(k, plant->state(), &y);
      filter.correct(y);
      const long mid = lpctl_test::appAllocations();
      plant->modelAt(filter.state(), &model);  // Simbody's (the arm: 20 inside calcM and the residual)
      const long resumed = lpctl_test::appAllocations();
      filter.useModel(&model);
      app::ControlInput in;
      in.t = k * 1e-3;
      in.x = &filter.state();
      in.xd = &xd;
      in.xdNext = &xdNext;
      in.model = &model;
      in.dt = 1e-3;
      in.disturbance = &filter.disturbance();
      controller.control(in, &u);
      filter.predict(u);
      if (k >= 2) counted += (mid - before) + (lpctl_test::appAllocations() - resumed);
      plant->step(u);
    }
    EXPECT_EQ(counted, 0) << (arm ? "arm" : "mass");
  }
}
