// lp::TrackingLp against hand derivations: the unit mass's one-step LP has a closed-form optimum,
// the standard and compact forms must agree sample by sample, infeasibility must be reported, and
// the documented tie-break (u of least |u| among the optimal inputs) must hold for every solver.
#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "lp/simplex/Simplex.h"
#include "lp/solver/Solver.h"
#include "lp/tracking/TrackingLp.h"
#include "tests/lp/UnitMassLp.h"

namespace {

using lp::TrackingFormulation;
constexpr double kDt = 1e-3;  // s
constexpr TrackingFormulation kForms[] = {TrackingFormulation::kStandard,
                                          TrackingFormulation::kCompact};

// Unit mass, x = [position, velocity]: Δ = B dt = [0; dt].
lp::TrackingLpSpec massSpec(TrackingFormulation f, double umax, double vmax = 50.0) {
  return lp::testlp::unitMassSpec(f, kDt, umax, Eigen::Vector2d(-6.0, -vmax),
                                  Eigen::Vector2d(6.0, vmax));
}

// Free response of the unit mass: p = Φ x with Φ = I + A dt.
Eigen::VectorXd massFreeResponse(const Eigen::VectorXd& x) {
  return Eigen::Vector2d(x[0] + kDt * x[1], x[1]);
}

Eigen::VectorXd massReference(double t) { return Eigen::Vector2d(5 * std::sin(t), 5 * std::cos(t)); }

std::vector<std::string> solvers() { return lp::availableSolvers(); }

TEST(TrackingLp, ParsesFormulationNames) {
  EXPECT_EQ(lp::parseTrackingFormulation("standard"), TrackingFormulation::kStandard);
  EXPECT_EQ(lp::parseTrackingFormulation("compact"), TrackingFormulation::kCompact);
  EXPECT_STREQ(lp::toString(TrackingFormulation::kStandard), "standard");
  EXPECT_STREQ(lp::toString(TrackingFormulation::kCompact), "compact");
  try {
    lp::parseTrackingFormulation("Compact ");
    FAIL() << "accepted a bad name";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'Compact '"), std::string::npos) << e.what();
  }
}

TEST(TrackingLp, SizesMatchTheDocumentedFormulations) {
  for (const auto& name : solvers()) {
    lp::TrackingLp standard(massSpec(TrackingFormulation::kStandard, 10), lp::makeSolver(name));
    EXPECT_EQ(standard.numCols(), 4 * 2 + 2 * 1);  // N = 4n + 2r
    EXPECT_EQ(standard.numRows(), 3 * 2 + 1);      // M = 3n + r
    lp::TrackingLp compact(massSpec(TrackingFormulation::kCompact, 10), lp::makeSolver(name));
    EXPECT_EQ(compact.numCols(), 2 * 2 + 1);  // N = 2n + r
    EXPECT_EQ(compact.numRows(), 2);          // M = n
    EXPECT_EQ(lp::trackingNumCols(TrackingFormulation::kStandard, 1000, 1), 4002);
    EXPECT_EQ(lp::trackingNumRows(TrackingFormulation::kStandard, 1000, 1), 3001);
  }
}

// Unconstrained mass: only x2 depends on u, so the optimum zeroes the velocity error:
// u* = (x_t2 − p2)/dt, J* = w1 |p1 − x_t1|.
TEST(TrackingLp, MassInputIsTheAnalyticMinimiserWhenUnconstrained) {
  for (const auto& name : solvers())
    for (auto f : kForms) {
      lp::TrackingLp lpm(massSpec(f, 10), lp::makeSolver(name));
      Eigen::VectorXd u;
      for (double t : {0.0, 0.3, 1.7, 2.9, 4.4}) {
        const Eigen::VectorXd x = massReference(t) + Eigen::Vector2d(1e-3, -2e-3);
        const Eigen::VectorXd xt = massReference(t + kDt);
        const Eigen::VectorXd p = massFreeResponse(x);
        const lp::TrackingSolution s = lpm.solve(p, xt, &u);
        ASSERT_EQ(s.status, lp::Status::kOptimal) << name << " " << lp::toString(f);
        const double uStar = (xt[1] - p[1]) / kDt;
        EXPECT_NEAR(u[0], uStar, 1e-9) << name << " " << lp::toString(f) << " t=" << t;
        EXPECT_NEAR(s.objective, std::abs(p[0] - xt[0]), 1e-12) << name;
        EXPECT_GE(s.solveMicros, 0.0);
      }
    }
}

// A target out of reach saturates u exactly at the bound; J* is then the remaining error.
TEST(TrackingLp, SaturatesExactlyAtTheInputBound) {
  for (const auto& name : solvers())
    for (auto f : kForms) {
      lp::TrackingLp lpm(massSpec(f, 4.5), lp::makeSolver(name));
      Eigen::VectorXd u;
      const Eigen::VectorXd x = Eigen::Vector2d(0.0, 0.0);
      for (double sign : {1.0, -1.0}) {
        const Eigen::VectorXd xt = Eigen::Vector2d(0.0, sign * 0.02);  // needs |u| = 20 N
        const lp::TrackingSolution s = lpm.solve(massFreeResponse(x), xt, &u);
        ASSERT_EQ(s.status, lp::Status::kOptimal);
        EXPECT_EQ(u[0], sign * 4.5) << name << " " << lp::toString(f);  // exactly on the bound
        EXPECT_NEAR(s.objective, 0.02 - 4.5 * kDt, 1e-12);
      }
    }
}

// The velocity bound is active: the prediction may not exceed λ2, so u stops there although a
// larger u would track better.
TEST(TrackingLp, ActiveStateBoundLimitsTheInput) {
  for (const auto& name : solvers())
    for (auto f : kForms) {
      lp::TrackingLp lpm(massSpec(f, 10, /*vmax=*/1.0), lp::makeSolver(name));
      Eigen::VectorXd u;
      const Eigen::VectorXd p = massFreeResponse(Eigen::Vector2d(0.0, 0.998));
      const Eigen::VectorXd xt = Eigen::Vector2d(0.0, 1.005);  // needs u = 7, bound allows 2
      const lp::TrackingSolution s = lpm.solve(p, xt, &u);
      ASSERT_EQ(s.status, lp::Status::kOptimal);
      EXPECT_NEAR(u[0], 2.0, 1e-9) << name << " " << lp::toString(f);
      EXPECT_NEAR(s.objective, std::abs(p[0]) + 0.005, 1e-12);
    }
}

// Infeasible state bounds must come back as infeasible, with u held inside the box.
TEST(TrackingLp, ReportsInfeasibleStateBounds) {
  for (const auto& name : solvers())
    for (auto f : kForms) {
      lp::TrackingLp lpm(massSpec(f, 10, /*vmax=*/1.0), lp::makeSolver(name));
      Eigen::VectorXd u;
      // Position (untouched by u) already beyond its bound 6.
      lp::TrackingSolution s =
          lpm.solve(massFreeResponse(Eigen::Vector2d(6.5, 0.0)), Eigen::Vector2d(5.0, 0.0), &u);
      EXPECT_EQ(s.status, lp::Status::kInfeasible) << name << " " << lp::toString(f);
      ASSERT_EQ(u.size(), 1);
      EXPECT_LE(std::abs(u[0]), 10.0);
      // Velocity 1.5 with |u| ≤ 10 can get down to 1.49 only: bound 1 unreachable.
      s = lpm.solve(massFreeResponse(Eigen::Vector2d(0.0, 1.5)), Eigen::Vector2d(0.0, 0.0), &u);
      EXPECT_EQ(s.status, lp::Status::kInfeasible) << name << " " << lp::toString(f);
      // Recovery: a feasible sample afterwards is solved again.
      s = lpm.solve(massFreeResponse(Eigen::Vector2d(0.0, 0.5)), Eigen::Vector2d(0.0, 0.501), &u);
      EXPECT_EQ(s.status, lp::Status::kOptimal) << name << " " << lp::toString(f);
      EXPECT_NEAR(u[0], 1.0, 1e-9);
    }
}

// Closed loop on the exact zero-order-hold mass, both formulations side by side, warm: the same u
// and the same objective on every sample, at the unconstrained and the saturating bound.
TEST(TrackingLp, StandardAndCompactAgreeOverAClosedLoop) {
  for (const auto& name : solvers())
    for (double umax : {10.0, 4.5}) {
      lp::TrackingLp standard(massSpec(TrackingFormulation::kStandard, umax), lp::makeSolver(name));
      lp::TrackingLp compact(massSpec(TrackingFormulation::kCompact, umax), lp::makeSolver(name));
      Eigen::VectorXd x = massReference(0.0), us, uc;
      int saturated = 0;
      for (int k = 0; k < 2000; ++k) {
        const double t = k * kDt;
        const Eigen::VectorXd p = massFreeResponse(x), xt = massReference(t);
        const lp::TrackingSolution a = standard.solve(p, xt, &us);
        const lp::TrackingSolution b = compact.solve(p, xt, &uc);
        ASSERT_EQ(a.status, lp::Status::kOptimal) << name << " k=" << k;
        ASSERT_EQ(b.status, lp::Status::kOptimal) << name << " k=" << k;
        ASSERT_NEAR(us[0], uc[0], 1e-9) << name << " umax=" << umax << " k=" << k;
        ASSERT_NEAR(a.objective, b.objective, 1e-9) << name << " k=" << k;
        ASSERT_LE(std::abs(uc[0]), umax);
        if (std::abs(uc[0]) == umax) ++saturated;
        // Exact ZOH step of the unit mass.
        x = Eigen::Vector2d(x[0] + kDt * x[1] + 0.5 * kDt * kDt * uc[0], x[1] + kDt * uc[0]);
      }
      if (umax == 4.5) {
        EXPECT_GT(saturated, 200) << name;  // the bound is really active
      } else {
        EXPECT_EQ(saturated, 0) << name;
      }
    }
}

// spec.reportObjective = false (app::LpController's setting) leaves J* out and nothing else:
// the same pivots, inputs and primal values bit for bit over samples whose errors change sign
// (the in-house simplex's twin exchanges, where J* is an O(m) sum), and NaN for J*.
TEST(TrackingLp, AnUnreportedObjectiveChangesNothingElse) {
  // A chain-like LP of order 8 (u drives the last state only) whose free responses swing
  // through zero at different phases: the errors of the undriven states change sign from
  // sample to sample, which the warm simplex answers with twin exchanges.
  constexpr int n = 8;
  auto spec = [&](TrackingFormulation f, bool report) {
    lp::TrackingLpSpec s;
    s.formulation = f;
    s.delta.resize(n, 1);
    s.delta.insert(n - 1, 0) = kDt;
    s.delta.makeCompressed();
    s.weights = Eigen::VectorXd::LinSpaced(n, 1.0, 2.0);
    s.uLower = Eigen::VectorXd::Constant(1, -2.0);
    s.uUpper = Eigen::VectorXd::Constant(1, 3.0);
    s.xLower = Eigen::VectorXd::Constant(n, -10.0);
    s.xUpper = Eigen::VectorXd::Constant(n, 10.0);
    s.reportObjective = report;
    return s;
  };
  auto sameBits = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  for (const auto& name : solvers())
    for (auto f : kForms) {
      lp::TrackingLp reported(spec(f, true), lp::makeSolver(name));
      lp::TrackingLp unreported(spec(f, false), lp::makeSolver(name));
      EXPECT_TRUE(reported.spec().reportObjective);
      EXPECT_FALSE(unreported.spec().reportObjective);
      const auto* simplex = dynamic_cast<const lp::Simplex*>(&unreported.solver());
      Eigen::VectorXd p(n), xt(n), ua, ub;
      int exchanges = 0;
      for (int k = 0; k < 2000; ++k) {
        for (int i = 0; i < n; ++i) {
          p[i] = std::sin(0.013 * k + 0.7 * i);
          xt[i] = 0.3 * std::cos(0.005 * k + 1.1 * i);
        }
        const lp::TrackingSolution a = reported.solve(p, xt, &ua);
        const lp::TrackingSolution b = unreported.solve(p, xt, &ub);
        ASSERT_EQ(a.status, lp::Status::kOptimal) << name << " k=" << k;
        ASSERT_EQ(b.status, a.status) << name << " k=" << k;
        ASSERT_EQ(b.iterations, a.iterations) << name << " k=" << k;
        if (simplex) exchanges += simplex->stats().twinExchanges;
        ASSERT_TRUE(std::isfinite(a.objective)) << name << " k=" << k;
        ASSERT_TRUE(std::isnan(b.objective)) << name << " k=" << k;
        ASSERT_TRUE(sameBits(ua[0], ub[0])) << name << " " << lp::toString(f) << " k=" << k;
        for (int j = 0; j < reported.numCols(); ++j)
          ASSERT_TRUE(sameBits(reported.solver().primalValue(j), unreported.solver().primalValue(j)))
              << name << " k=" << k << " column " << j;
      }
      if (simplex && f == TrackingFormulation::kCompact) {
        EXPECT_GT(exchanges, 20) << "the loop must exercise the twin exchanges";  // 59 measured
      }
    }
}

// Two inputs with Δ changing every sample (an arm-like Δ = dt [0; H⁻¹]), random targets that
// often saturate: both forms agree, and u satisfies its box exactly.
TEST(TrackingLp, TimeVaryingDeltaUpdatesInPlace) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (const auto& name : solvers()) {
    lp::TrackingLpSpec spec;
    spec.delta.resize(4, 2);
    for (int j = 0; j < 2; ++j)
      for (int i = 2; i < 4; ++i) spec.delta.insert(i, j) = (i - 2 == j ? 0.5 : 0.1) * kDt;
    spec.delta.makeCompressed();
    spec.weights = Eigen::Vector4d(10, 10, 1, 1);
    spec.uLower = Eigen::Vector2d(-50, -50);
    spec.uUpper = Eigen::Vector2d(50, 50);
    spec.xLower = Eigen::Vector4d::Constant(-100);
    spec.xUpper = Eigen::Vector4d::Constant(100);
    spec.formulation = TrackingFormulation::kStandard;
    lp::TrackingLp standard(spec, lp::makeSolver(name));
    spec.formulation = TrackingFormulation::kCompact;
    lp::TrackingLp compact(spec, lp::makeSolver(name));
    Eigen::SparseMatrix<double> delta = spec.delta;
    Eigen::VectorXd us, uc;
    int unsaturated = 0;
    for (int k = 0; k < 300; ++k) {
      // H⁻¹ of a two-link arm-like SPD matrix, varying with a pseudo-angle.
      const double c = std::cos(3.0 * uni(rng));
      Eigen::Matrix2d H;
      H << 1.67 + c, 0.33 + 0.5 * c, 0.33 + 0.5 * c, 0.33;
      const Eigen::Matrix2d Hinv = H.inverse();
      delta.coeffRef(2, 0) = Hinv(0, 0) * kDt;
      delta.coeffRef(3, 0) = Hinv(1, 0) * kDt;
      delta.coeffRef(2, 1) = Hinv(0, 1) * kDt;
      delta.coeffRef(3, 1) = Hinv(1, 1) * kDt;
      standard.setDelta(delta);
      compact.setDelta(delta);
      Eigen::Vector4d p, xt;
      for (int i = 0; i < 4; ++i) p[i] = uni(rng);
      xt = p;
      xt.tail<2>() += Eigen::Vector2d(uni(rng), uni(rng)) * 0.05;  // needs up to ~150 N·m
      const lp::TrackingSolution a = standard.solve(p, xt, &us);
      const lp::TrackingSolution b = compact.solve(p, xt, &uc);
      ASSERT_EQ(a.status, lp::Status::kOptimal) << name << " k=" << k;
      ASSERT_EQ(b.status, lp::Status::kOptimal) << name << " k=" << k;
      EXPECT_NEAR(a.objective, b.objective, 1e-9) << name << " k=" << k;
      for (int j = 0; j < 2; ++j) {
        EXPECT_NEAR(us[j], uc[j], 1e-9) << name << " k=" << k << " j=" << j;
        EXPECT_LE(std::abs(uc[j]), 50.0);
        EXPECT_LE(std::abs(us[j]), 50.0);
      }
      // When the box is not active the velocity error is zero: u = H (x_t − p)_v / dt.
      const Eigen::Vector2d uFree = H * (xt.tail<2>() - p.tail<2>()) / kDt;
      if (uFree.cwiseAbs().maxCoeff() < 49.0) {
        ++unsaturated;
        for (int j = 0; j < 2; ++j) EXPECT_NEAR(uc[j], uFree[j], 1e-7) << name << " k=" << k;
      }
    }
    // Both regimes occur in the sequence.
    EXPECT_GT(unsaturated, 30) << name;
    EXPECT_LT(unsaturated, 270) << name;
  }
}

// spec() returns what was given, with Δ's current values: a TrackingLp built from it poses the same
// LP, sample for sample (what the benchmarks rely on to replay a controller's LPs).
TEST(TrackingLp, SpecPosesTheSameLp) {
  lp::TrackingLpSpec spec;
  spec.formulation = TrackingFormulation::kStandard;
  spec.delta.resize(4, 2);
  for (int j = 0; j < 2; ++j)
    for (int i = 2; i < 4; ++i) spec.delta.insert(i, j) = (i - 2 == j ? 0.5 : 0.1) * kDt;
  spec.delta.makeCompressed();
  spec.weights = Eigen::Vector4d(10, 10, 1, 1);
  spec.uLower = Eigen::Vector2d(-50, -40);
  spec.uUpper = Eigen::Vector2d(50, 30);
  spec.xLower = Eigen::Vector4d(-1, -2, -3, -4);
  spec.xUpper = Eigen::Vector4d(1, 2, 3, 4);
  lp::TrackingLp original(spec, lp::makeSolver("simplex"));
  Eigen::SparseMatrix<double> delta = spec.delta;
  delta.coeffRef(3, 1) = 0.7 * kDt;
  original.setDelta(delta);
  const lp::TrackingLpSpec back = original.spec();
  EXPECT_EQ(back.formulation, spec.formulation);
  EXPECT_EQ(back.weights, spec.weights);
  EXPECT_EQ(back.uLower, spec.uLower);
  EXPECT_EQ(back.uUpper, spec.uUpper);
  EXPECT_EQ(back.xLower, spec.xLower);
  EXPECT_EQ(back.xUpper, spec.xUpper);
  ASSERT_EQ(back.delta.nonZeros(), delta.nonZeros());
  EXPECT_EQ(back.delta.coeff(3, 1), 0.7 * kDt);
  EXPECT_EQ(back.delta.coeff(2, 0), 0.5 * kDt);
  lp::TrackingLp copy(back, lp::makeSolver("simplex"));
  const Eigen::Vector4d p(0.1, -0.2, 0.3, -0.4), xt(0.2, -0.1, 0.5, 0.0);
  Eigen::VectorXd u1, u2;
  const lp::TrackingSolution a = original.solve(p, xt, &u1);
  const lp::TrackingSolution b = copy.solve(p, xt, &u2);
  ASSERT_EQ(a.status, lp::Status::kOptimal);
  ASSERT_EQ(b.status, lp::Status::kOptimal);
  EXPECT_EQ(a.objective, b.objective);
  EXPECT_EQ(u1, u2);
}

// Integrator chain of order n with weight only on x1: x̂1 = p1 whatever u is, so every u in the box
// is optimal. The documented choice is the optimal u of least |u|: 0, or the bound nearest 0.
lp::TrackingLpSpec chainSpec(TrackingFormulation f, int n, double lo, double hi) {
  lp::TrackingLpSpec s;
  s.formulation = f;
  s.delta.resize(n, 1);
  s.delta.insert(n - 1, 0) = kDt;
  s.delta.makeCompressed();
  s.weights = Eigen::VectorXd::Zero(n);
  s.weights[0] = 1.0;
  s.uLower = Eigen::VectorXd::Constant(1, lo);
  s.uUpper = Eigen::VectorXd::Constant(1, hi);
  s.xLower = Eigen::VectorXd::Constant(n, -1e6);
  s.xUpper = Eigen::VectorXd::Constant(n, 1e6);
  return s;
}

TEST(TrackingLp, TieBreakPicksTheOptimalInputOfLeastMagnitude) {
  const int n = 20;
  Eigen::VectorXd p(n), xt(n), u;
  for (int i = 0; i < n; ++i) {
    p[i] = 5 * std::sin(0.3 + i);
    xt[i] = 5 * std::sin(0.31 + i);
  }
  for (const auto& name : solvers())
    for (auto f : kForms) {
      {
        lp::TrackingLp lpm(chainSpec(f, n, -10, 10), lp::makeSolver(name));
        const lp::TrackingSolution s = lpm.solve(p, xt, &u);
        ASSERT_EQ(s.status, lp::Status::kOptimal);
        EXPECT_EQ(u[0], 0.0) << name << " " << lp::toString(f);
        EXPECT_NEAR(s.objective, std::abs(p[0] - xt[0]), 1e-12);
      }
      {
        lp::TrackingLp lpm(chainSpec(f, n, 1.0, 5.0), lp::makeSolver(name));
        ASSERT_EQ(lpm.solve(p, xt, &u).status, lp::Status::kOptimal);
        EXPECT_EQ(u[0], 1.0) << name << " " << lp::toString(f);
      }
      {
        lp::TrackingLp lpm(chainSpec(f, n, -5.0, -2.0), lp::makeSolver(name));
        ASSERT_EQ(lpm.solve(p, xt, &u).status, lp::Status::kOptimal);
        EXPECT_EQ(u[0], -2.0) << name << " " << lp::toString(f);
      }
      {
        // A state bound on x_n cuts the optimal set to u ≤ −3: the choice is its end −3.
        lp::TrackingLpSpec spec = chainSpec(f, n, -10, 10);
        spec.xUpper[n - 1] = p[n - 1] - 3 * kDt;
        lp::TrackingLp lpm(spec, lp::makeSolver(name));
        ASSERT_EQ(lpm.solve(p, xt, &u).status, lp::Status::kOptimal);
        EXPECT_NEAR(u[0], -3.0, 1e-9) << name << " " << lp::toString(f);
      }
    }
}

// With w2 > 0 the mass's optimum is unique (a kink of |x̂2 − x_t2|): the tie-break must leave the
// LP's u untouched.
TEST(TrackingLp, TieBreakLeavesAUniqueOptimumAlone) {
  for (const auto& name : solvers())
    for (auto f : kForms) {
      lp::TrackingLp lpm(massSpec(f, 10), lp::makeSolver(name));
      Eigen::VectorXd u;
      const lp::TrackingSolution s =
          lpm.solve(Eigen::Vector2d(1.0, 2.0), Eigen::Vector2d(1.0, 2.003), &u);
      ASSERT_EQ(s.status, lp::Status::kOptimal);
      EXPECT_NEAR(u[0], 3.0, 1e-9);
      EXPECT_LE(s.tieBreakShift, 1e-9) << name;
    }
}

TEST(TrackingLp, ColdStartGivesTheSameInputs) {
  for (const auto& name : solvers()) {
    lp::TrackingLp warm(massSpec(TrackingFormulation::kCompact, 4.5), lp::makeSolver(name));
    lp::TrackingLp cold(massSpec(TrackingFormulation::kCompact, 4.5), lp::makeSolver(name));
    cold.setWarmStart(false);
    EXPECT_FALSE(cold.warmStart());
    Eigen::VectorXd x = massReference(0.0), uw, uc;
    for (int k = 0; k < 200; ++k) {
      const Eigen::VectorXd p = massFreeResponse(x), xt = massReference(k * kDt);
      ASSERT_EQ(warm.solve(p, xt, &uw).status, lp::Status::kOptimal);
      const lp::TrackingSolution c = cold.solve(p, xt, &uc);
      ASSERT_EQ(c.status, lp::Status::kOptimal);
      EXPECT_GE(c.loadMicros, 0.0);
      ASSERT_NEAR(uw[0], uc[0], 1e-9) << name << " k=" << k;
      x = Eigen::Vector2d(x[0] + kDt * x[1] + 0.5 * kDt * kDt * uw[0], x[1] + kDt * uw[0]);
    }
  }
}

TEST(TrackingLp, RejectsBadInput) {
  const std::string name = solvers().front();
  auto expectThrowNaming = [](auto&& fn, const std::string& needle) {
    try {
      fn();
      ADD_FAILURE() << "no exception, expected one naming " << needle;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  lp::TrackingLpSpec spec = massSpec(TrackingFormulation::kCompact, 10);
  spec.weights = Eigen::VectorXd::Ones(3);
  expectThrowNaming([&] { lp::TrackingLp x(spec, lp::makeSolver(name)); }, "weights");
  spec = massSpec(TrackingFormulation::kCompact, 10);
  spec.weights[1] = -1;
  expectThrowNaming([&] { lp::TrackingLp x(spec, lp::makeSolver(name)); }, "weights");
  spec = massSpec(TrackingFormulation::kCompact, 10);
  spec.uLower[0] = 11;
  expectThrowNaming([&] { lp::TrackingLp x(spec, lp::makeSolver(name)); }, "input bounds");
  spec = massSpec(TrackingFormulation::kCompact, 10);
  spec.xUpper[0] = -7;
  expectThrowNaming([&] { lp::TrackingLp x(spec, lp::makeSolver(name)); }, "state bounds");
  spec = massSpec(TrackingFormulation::kCompact, 10);
  expectThrowNaming([&] { lp::TrackingLp x(spec, nullptr); }, "solver");

  lp::TrackingLp ok(massSpec(TrackingFormulation::kCompact, 10), lp::makeSolver(name));
  Eigen::VectorXd u;
  expectThrowNaming([&] { ok.solve(Eigen::Vector3d(0, 0, 0), Eigen::Vector2d(0, 0), &u); },
                    "free response");
  expectThrowNaming(
      [&] { ok.solve(Eigen::Vector2d(0, std::nan("")), Eigen::Vector2d(0, 0), &u); }, "finite");
  Eigen::SparseMatrix<double> other(2, 1);
  other.insert(0, 0) = kDt;
  other.makeCompressed();
  expectThrowNaming([&] { ok.setDelta(other); }, "pattern");
}

// Infinite state bounds keep the structure (free rows in the standard form, infinite column
// bounds in the compact form) and behave as no bound.
TEST(TrackingLp, InfiniteStateBoundsAreNoBounds) {
  for (const auto& name : solvers())
    for (auto f : kForms) {
      lp::TrackingLpSpec spec = massSpec(f, 10);
      spec.xLower = Eigen::Vector2d(-lp::kInf, -lp::kInf);
      spec.xUpper = Eigen::Vector2d(lp::kInf, lp::kInf);
      lp::TrackingLp lpm(spec, lp::makeSolver(name));
      EXPECT_EQ(lpm.numRows(), lp::trackingNumRows(f, 2, 1));
      Eigen::VectorXd u;
      const Eigen::VectorXd p = massFreeResponse(Eigen::Vector2d(100.0, -70.0));
      const lp::TrackingSolution s = lpm.solve(p, Eigen::Vector2d(100.0, -70.005), &u);
      ASSERT_EQ(s.status, lp::Status::kOptimal) << name << " " << lp::toString(f);
      EXPECT_NEAR(u[0], -5.0, 1e-9);
    }
}

}  // namespace
