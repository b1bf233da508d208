// app::LpController in closed loop with the Simbody plants, driven directly (no CLI): the report's
// experiments, checked against the bounds of the controller issue, for each solver.
#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app/control/LpController.h"
#include "dynamics/IntegratorChain.h"
#include "dynamics/PointMass.h"
#include "dynamics/TwoLinkArm.h"
#include "lp/solver/Solver.h"
#include "trajectories/Sinusoid.h"
#include "trajectories/TaskCircle.h"

namespace {

constexpr double kDt = 1e-3;                  // s
constexpr double kTwoPi = 6.283185307179586;  // s, one period of the references

struct Loop {
  std::vector<Eigen::VectorXd> x, xd, u;  // per sample k = 0..K
  std::vector<app::ControlStats> stats;
};

// The scenario loop of app/scenarios/Scenario.h: x(k), x_d(k), x_d(k+1), model at x(k), u(k), step.
// onSample(k) runs after u(k) is known and before the step (for end-effector readouts).
Loop runClosedLoop(dynamics::Plant& plant, const trajectories::Reference& ref,
                   app::Controller& controller, int K,
                   const std::function<void(int)>& onSample = {}) {
  Loop rec;
  Eigen::VectorXd xd, xdNext, u;
  ref.evaluate(0.0, &xd);
  plant.reset(xd, 0.0);
  dynamics::LinearModel model;
  for (int k = 0; k <= K; ++k) {
    const double t = plant.time();
    ref.evaluate(t, &xd);
    ref.evaluate(t + kDt, &xdNext);
    plant.model(&model);
    app::ControlInput in;
    in.t = t;
    in.x = &plant.state();
    in.xd = &xd;
    in.xdNext = &xdNext;
    in.model = &model;
    in.dt = kDt;
    const app::ControlStats s = controller.control(in, &u);
    rec.x.push_back(plant.state());
    rec.xd.push_back(xd);
    rec.u.push_back(u);
    rec.stats.push_back(s);
    if (onSample) onSample(k);
    if (k < K) plant.step(u);
  }
  return rec;
}

double maxAbsError(const Loop& r, int state) {
  double e = 0.0;
  for (std::size_t k = 0; k < r.x.size(); ++k) e = std::max(e, std::abs(r.x[k][state] - r.xd[k][state]));
  return e;
}

double maxAbsInput(const Loop& r) {
  double m = 0.0;
  for (const auto& u : r.u) m = std::max(m, u.cwiseAbs().maxCoeff());
  return m;
}

int samplesAtBound(const Loop& r, double umax) {
  int c = 0;
  for (const auto& u : r.u) c += (u.cwiseAbs().maxCoeff() >= umax - 1e-12) ? 1 : 0;
  return c;
}

void expectAllOptimal(const Loop& r, const std::string& what) {
  for (std::size_t k = 0; k < r.stats.size(); ++k) {
    ASSERT_TRUE(r.stats[k].hasLp);
    ASSERT_EQ(r.stats[k].status, lp::Status::kOptimal) << what << " sample " << k;
  }
}

app::LpControllerSettings massSettings(double umax, const std::string& solver,
                                       lp::TrackingFormulation f) {
  app::LpControllerSettings s;
  s.weights = Eigen::Vector2d(1.0, 1.0);
  s.uLower = Eigen::VectorXd::Constant(1, -umax);
  s.uUpper = Eigen::VectorXd::Constant(1, umax);
  s.xLower = Eigen::Vector2d(-6.0, -50.0);
  s.xUpper = Eigen::Vector2d(6.0, 50.0);
  s.formulation = f;
  s.solver = solver;
  return s;
}

Loop runMass(double umax, const std::string& solver, lp::TrackingFormulation f) {
  dynamics::PointMass plant(1.0);
  trajectories::SinusoidStack ref(trajectories::Sinusoid(5.0, 1.0), 2);
  app::LpController c(massSettings(umax, solver, f), 2, 1);
  return runClosedLoop(plant, ref, c, static_cast<int>(std::lround(kTwoPi / kDt)));
}

// Solvers every closed-loop experiment runs with (all compiled in; the mass runs are cheap).
std::vector<std::string> solvers() { return lp::availableSolvers(); }

// The report's first experiment, u_max = 10 N: the bound never binds; bounds from issue 4.
TEST(LpController, MassTracksTheSineWithinTheReportsBounds) {
  for (const auto& name : solvers()) {
    const Loop r = runMass(10.0, name, lp::TrackingFormulation::kCompact);
    expectAllOptimal(r, name);
    EXPECT_LE(maxAbsError(r, 0), 0.011) << name;   // m
    EXPECT_LE(maxAbsError(r, 1), 0.0055) << name;  // m/s
    EXPECT_LE(maxAbsInput(r), 5.01) << name;       // N
    EXPECT_EQ(samplesAtBound(r, 10.0), 0) << name;
  }
}

// u_max = 4.5 N: the input saturates on a substantial share of samples and the position error
// grows to the report's level.
TEST(LpController, MassSaturatesAtTheTightBound) {
  for (const auto& name : solvers()) {
    const Loop r = runMass(4.5, name, lp::TrackingFormulation::kCompact);
    expectAllOptimal(r, name);
    EXPECT_LE(maxAbsInput(r), 4.5) << name;  // exactly inside the box
    const int atBound = samplesAtBound(r, 4.5);
    EXPECT_GT(atBound, static_cast<int>(r.u.size()) / 10) << name;
    const double e1 = maxAbsError(r, 0);
    EXPECT_GE(e1, 0.2) << name;
    EXPECT_LE(e1, 0.3) << name;
  }
}

TEST(LpController, MassStandardAndCompactAgreeOnEverySample) {
  for (const auto& name : solvers())
    for (double umax : {10.0, 4.5}) {
      const Loop a = runMass(umax, name, lp::TrackingFormulation::kStandard);
      const Loop b = runMass(umax, name, lp::TrackingFormulation::kCompact);
      expectAllOptimal(a, name + " standard");
      ASSERT_EQ(a.u.size(), b.u.size());
      double worst = 0.0;
      for (std::size_t k = 0; k < a.u.size(); ++k) worst = std::max(worst, std::abs(a.u[k][0] - b.u[k][0]));
      EXPECT_LE(worst, 1e-9) << name << " umax " << umax;
    }
}

// Integrator chain x^(n) = u tracking 5 sin t with the loose ±1e6 state bounds. An accurate plant
// keeps x1 on its Taylor polynomial (method.md); only the last derivative is steered, and the
// u_max = 4 bound does not change that.
TEST(LpController, ChainKeepsTheFirstStateOnTheReference) {
  for (int order : {50, 400}) {
    for (double umax : {10.0, 4.0}) {
      dynamics::IntegratorChain plant(order);
      trajectories::SinusoidStack ref(trajectories::Sinusoid(5.0, 1.0), order);
      app::LpControllerSettings s;
      s.weights = Eigen::VectorXd::Ones(order);
      s.uLower = Eigen::VectorXd::Constant(1, -umax);
      s.uUpper = Eigen::VectorXd::Constant(1, umax);
      s.xLower = Eigen::VectorXd::Constant(order, -1e6);
      s.xUpper = Eigen::VectorXd::Constant(order, 1e6);
      s.solver = "simplex";
      app::LpController c(s, order, 1);
      const Loop r = runClosedLoop(plant, ref, c, 2000);
      expectAllOptimal(r, "chain " + std::to_string(order));
      EXPECT_LE(maxAbsError(r, 0), 1e-9) << order << " umax " << umax;
      EXPECT_LE(maxAbsInput(r), umax);
      for (const auto& x : r.x) ASSERT_LE(x.cwiseAbs().maxCoeff(), 1e6);
      EXPECT_EQ(c.structureRebuilds(), 0);
      ASSERT_NE(c.trackingLp(), nullptr);
      EXPECT_EQ(c.trackingLp()->numRows(), order);
      EXPECT_EQ(c.trackingLp()->numCols(), 2 * order + 1);
    }
  }
}

// The worst case of the warm-started simplex (performance issue): at t = π/2 + kπ the errors of
// the n/2 states that follow ±5 cos t all change sign in one sample, and the first warm sample
// follows a cold solve whose zero errors left equality logicals basic. Both used to cost ~n/2 dual
// pivots; now they are split-twin exchanges and a clean-up inside the cold solve. Pivot counts are
// deterministic, so this is asserted on counts, not times (timings live in bench/).
TEST(LpController, ChainWarmSamplesNeverPivotInBursts) {
  const int order = 200;
  for (auto form : {lp::TrackingFormulation::kCompact, lp::TrackingFormulation::kStandard}) {
    dynamics::IntegratorChain plant(order);
    trajectories::SinusoidStack ref(trajectories::Sinusoid(5.0, 1.0), order);
    app::LpControllerSettings s;
    s.weights = Eigen::VectorXd::Ones(order);
    s.uLower = Eigen::VectorXd::Constant(1, -10.0);
    s.uUpper = Eigen::VectorXd::Constant(1, 10.0);
    s.xLower = Eigen::VectorXd::Constant(order, -1e6);
    s.xUpper = Eigen::VectorXd::Constant(order, 1e6);
    s.formulation = form;
    s.solver = "simplex";
    app::LpController c(s, order, 1);
    const Loop r = runClosedLoop(plant, ref, c, 1600);  // through t = π/2 (sample 1571)
    expectAllOptimal(r, "chain 200");
    int worst = 0, worstSample = 0;
    for (std::size_t k = 1; k < r.stats.size(); ++k)
      if (r.stats[k].iterations > worst) {
        worst = r.stats[k].iterations;
        worstSample = static_cast<int>(k);
      }
    EXPECT_LE(worst, 2) << lp::toString(form) << ": sample " << worstSample << " pivoted "
                        << worst << " times (the burst was ~" << order / 2 << ")";
    EXPECT_LE(maxAbsError(r, 0), 1e-9);
  }
}

// Two-link arm following the circle, H and c from Simbody relinearised every sample, weights
// [10 10 1 1], torques ±50 N·m, loose joint bounds, reference x_d(k) as the report does.
struct ArmRun {
  Loop loop;
  double maxEndEffectorError = 0.0;  // m
  int structureRebuilds = 0;
};

ArmRun runArm(const std::string& solver, lp::TrackingFormulation f, bool nextSample, int K) {
  dynamics::TwoLinkArm plant;
  trajectories::ArmCircleReference ref(trajectories::CircleSpec{}, trajectories::ArmGeometry{},
                                       trajectories::ElbowBranch::kPositive, kTwoPi);
  app::LpControllerSettings s;
  s.weights = Eigen::Vector4d(10, 10, 1, 1);
  s.uLower = Eigen::Vector2d(-50, -50);
  s.uUpper = Eigen::Vector2d(50, 50);
  s.xLower = Eigen::Vector4d::Constant(-1e3);
  s.xUpper = Eigen::Vector4d::Constant(1e3);
  s.formulation = f;
  s.solver = solver;
  s.referenceAtNextSample = nextSample;
  app::LpController c(s, 4, 2);
  ArmRun out;
  out.loop = runClosedLoop(plant, ref, c, K, [&](int) {
    const double e = (plant.endEffectorPosition() - ref.endEffector(plant.time())).norm();
    out.maxEndEffectorError = std::max(out.maxEndEffectorError, e);
  });
  out.structureRebuilds = c.structureRebuilds();
  return out;
}

TEST(LpController, ArmFollowsTheCircleWithinTheReportsError) {
  const int K = static_cast<int>(std::lround(kTwoPi / kDt));
  const ArmRun a = runArm("simplex", lp::TrackingFormulation::kCompact, false, K);
  expectAllOptimal(a.loop, "arm");
  EXPECT_LE(a.maxEndEffectorError, 7.0e-4);  // m
  EXPECT_LE(maxAbsInput(a.loop), 50.0);      // N·m
  EXPECT_EQ(a.structureRebuilds, 0);         // Δ = dt [0; H⁻¹] keeps its pattern
  // Comparing with x_d(k+1) removes the one-sample lag (method.md): measured 9.6e-7 m against
  // 6.7e-4 m with x_d(k).
  const ArmRun b = runArm("simplex", lp::TrackingFormulation::kCompact, true, K);
  expectAllOptimal(b.loop, "arm next");
  EXPECT_LE(b.maxEndEffectorError, 2e-6);  // m
  EXPECT_LT(b.maxEndEffectorError, a.maxEndEffectorError / 100);
}

TEST(LpController, ArmStandardAndCompactAgree) {
  for (const auto& name : solvers()) {
    const ArmRun a = runArm(name, lp::TrackingFormulation::kStandard, false, 1500);
    const ArmRun b = runArm(name, lp::TrackingFormulation::kCompact, false, 1500);
    expectAllOptimal(a.loop, name);
    expectAllOptimal(b.loop, name);
    double worst = 0.0;
    for (std::size_t k = 0; k < a.loop.u.size(); ++k)
      worst = std::max(worst, (a.loop.u[k] - b.loop.u[k]).cwiseAbs().maxCoeff());
    EXPECT_LE(worst, 1e-9) << name;
  }
}

TEST(LpController, RejectsBadSettings) {
  auto s = massSettings(10.0, "simplex", lp::TrackingFormulation::kCompact);
  auto expectThrowNaming = [](auto&& fn, const std::string& needle) {
    try {
      fn();
      ADD_FAILURE() << "no exception, expected one naming " << needle;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  // The settings are lp::TrackingLp's preconditions, checked when the LP is built at the first
  // sample: a well-formed sample of n states with a double-integrator-like B.
  auto firstSample = [](const app::LpControllerSettings& settings, int n) {
    app::LpController c(settings, n, 1);
    const Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    dynamics::LinearModel model;
    model.A.resize(n, n);
    model.B = Eigen::MatrixXd::Zero(n, 1);
    model.B(n - 1, 0) = 1.0;
    app::ControlInput in;
    in.x = &x;
    in.xd = &x;
    in.xdNext = &x;
    in.model = &model;
    in.dt = kDt;
    Eigen::VectorXd u;
    c.control(in, &u);
  };
  firstSample(s, 2);  // the good settings pass
  expectThrowNaming([&] { firstSample(s, 3); }, "weights");
  auto bad = s;
  bad.uLower[0] = 20.0;
  expectThrowNaming([&] { firstSample(bad, 2); }, "uLower");
  bad = s;
  bad.solver = "cplex";
  expectThrowNaming([&] { app::LpController c(bad, 2, 1); }, "cplex");
  app::LpController c(s, 2, 1);
  Eigen::VectorXd u;
  app::ControlInput in;
  expectThrowNaming([&] { c.control(in, &u); }, "must be given");
}

}  // namespace
