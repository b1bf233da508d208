// Huge bounds (issue 14): one reading of bounds for every solver (lp::solverBound: magnitudes from
// 1e20 on are infinite), and the tracking LP's bound policy (lp/tracking/TrackingLp.h): a huge
// but valid bound behaves like an inactive one in every solver and form, or is rejected up front.
#include <cfloat>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "lp/model/Model.h"
#include "lp/solver/Solver.h"
#include "lp/tracking/TrackingLp.h"
#include "tests/lp/UnitMassLp.h"

namespace {

using lp::kInf;
using lp::Status;
using lp::TrackingFormulation;

std::string invalidArgumentMessage(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no std::invalid_argument)";
}

TEST(HugeBounds, SolverBoundReadsMagnitudesFrom1e20AsInfinite) {
  EXPECT_EQ(lp::solverBound(1e20), kInf);
  EXPECT_EQ(lp::solverBound(-1e20), -kInf);
  EXPECT_EQ(lp::solverBound(1e300), kInf);
  EXPECT_EQ(lp::solverBound(-DBL_MAX), -kInf);
  EXPECT_EQ(lp::solverBound(9.999999999999999e19), 9.999999999999999e19);
  EXPECT_EQ(lp::solverBound(-3.5), -3.5);
  EXPECT_TRUE(std::isnan(lp::solverBound(std::nan(""))));
  // The pair check on those values.
  EXPECT_FALSE(lp::badSolverBoundPair(-1e300, 1e300));  // free
  EXPECT_FALSE(lp::badSolverBoundPair(0.0, 1e25));      // [0, +inf)
  EXPECT_TRUE(lp::badSolverBoundPair(1e25, kInf));      // lower reads as +inf
  EXPECT_TRUE(lp::badSolverBoundPair(-kInf, -1e20));    // upper reads as -inf
  EXPECT_TRUE(lp::badSolverBoundPair(1.0, 0.0));
  EXPECT_TRUE(lp::badSolverBoundPair(std::nan(""), 0.0));
}

// min −x − y, 0 ≤ x ≤ B, 0 ≤ y ≤ 1, x − y ≥ −1: bounded by B only, so unbounded exactly when B
// reads as infinite.
lp::Model rayModel(double bound) {
  lp::Model m;
  m.addRow(-1.0, kInf, "r");
  m.addColumn(-1.0, 0.0, bound, {0}, {1.0}, "x");
  m.addColumn(-1.0, 0.0, 1.0, {0}, {-1.0}, "y");
  return m;
}

TEST(HugeBounds, EverySolverReadsHugeColumnBoundsAsInfinite) {
  for (const std::string& name : lp::availableSolvers()) {
    for (double bound : {1e20, 1e50, 1e101, 1e300, DBL_MAX, kInf}) {
      auto s = lp::makeSolver(name);
      s->load(rayModel(bound));
      EXPECT_EQ(s->solve().status, Status::kUnbounded) << name << " with x <= " << bound;
    }
    auto s = lp::makeSolver(name);
    s->load(rayModel(1e6));
    const lp::Result r = s->solve();
    ASSERT_EQ(r.status, Status::kOptimal) << name;
    EXPECT_NEAR(r.objective, -1e6 - 1.0, 1e-9 * 1e6) << name;
    // The setters read them the same way: x <= 1e300 after the load of a bounded model.
    s->setColBounds(0, 0.0, 1e300);
    EXPECT_EQ(s->solve().status, Status::kUnbounded) << name << " after setColBounds(0, 0, 1e300)";
    s->setColBounds(0, 0.0, 2.0);
    const lp::Result back = s->solve();
    ASSERT_EQ(back.status, Status::kOptimal) << name;
    EXPECT_NEAR(back.objective, -3.0, 1e-9) << name;
  }
}

// min x + y, x + y ≥ 1 and a row R with huge bounds on both sides: R is free, optimum 1. The CLP
// adapter used to pass 1e300 through (CLP asserted "fabs(lowerValue) < 1.0e100").
TEST(HugeBounds, HugeRowBoundsAreFreeRowsInEverySolver) {
  for (const std::string& name : lp::availableSolvers())
    for (double big : {1e20, 1e101, 1e300, DBL_MAX}) {
      lp::Model m;
      m.addRow(1.0, kInf, "cover");
      m.addRow(-big, big, "huge");
      m.addColumn(1.0, 0.0, kInf, {0, 1}, {1.0, 1.0}, "x");
      m.addColumn(1.0, 0.0, kInf, {0, 1}, {1.0, -1.0}, "y");
      auto s = lp::makeSolver(name);
      s->load(m);
      lp::Result r = s->solve();
      ASSERT_EQ(r.status, Status::kOptimal) << name << " " << big;
      EXPECT_NEAR(r.objective, 1.0, 1e-9) << name << " " << big;
      s->setRowBounds(1, -big, 0.5);  // a one-sided row through the setter: x − y ≤ 0.5
      r = s->solve();
      ASSERT_EQ(r.status, Status::kOptimal) << name << " " << big;
      EXPECT_NEAR(r.objective, 1.0, 1e-9) << name << " " << big;
    }
}

// A lower bound from 1e20 on reads as +inf: rejected by load and by the setters of every solver,
// naming the row or column (no solver gets to see it).
TEST(HugeBounds, LowerBoundsFrom1e20AreRejectedLikePlusInfinity) {
  for (const std::string& name : lp::availableSolvers()) {
    lp::Model m = rayModel(5.0);
    m.colLower[1] = 1e25;
    m.colUpper[1] = kInf;
    auto s = lp::makeSolver(name);
    const std::string load = invalidArgumentMessage([&] { s->load(m); });
    EXPECT_NE(load.find("column y"), std::string::npos) << name << ": " << load;
    EXPECT_NE(load.find("1e20"), std::string::npos) << name << ": " << load;
    s->load(rayModel(5.0));
    const std::string col = invalidArgumentMessage([&] { s->setColBounds(1, 1e20, kInf); });
    EXPECT_NE(col.find("y"), std::string::npos) << name << ": " << col;
    const std::string row = invalidArgumentMessage([&] { s->setRowBounds(0, -kInf, -1e300); });
    EXPECT_NE(row.find("r"), std::string::npos) << name << ": " << row;
    const std::string range = invalidArgumentMessage([&] {
      const double lo[] = {1e30}, up[] = {kInf};
      s->setRowBoundsRange(0, 1, lo, up);
    });
    EXPECT_EQ(range, invalidArgumentMessage([&] { s->setRowBounds(0, 1e30, kInf); })) << name;
  }
}

// ---- The tracking LP: the unit mass (x = [position, velocity], Δ = [0; dt]) in closed loop with
// its exact discrete model, 50 samples from the reference [5 sin t, 5 cos t], as `lpctl mass`.
constexpr double kDt = 1e-3;
constexpr int kSamples = 50;
// Guaranteed agreement of u (N) with the run whose bounds are inactive at their default values,
// per sample, for every finite bound within the policy (measured ≤ 3.1e-10 N at U = 1e6).
constexpr double kInputTolerance = 1e-9;

struct MassBounds {
  double umax = 10.0;
  Eigen::Vector2d xLower{-6.0, -50.0}, xUpper{6.0, 50.0};
};

lp::TrackingLpSpec massSpec(TrackingFormulation f, const MassBounds& b) {
  return lp::testlp::unitMassSpec(f, kDt, b.umax, b.xLower, b.xUpper);
}

// u(k) of the closed loop; the plant is the exact zero-order-hold double integrator.
std::vector<double> massInputs(const std::string& solver, TrackingFormulation f, const MassBounds& b) {
  lp::TrackingLp lpm(massSpec(f, b), lp::makeSolver(solver));
  Eigen::Vector2d x(0.0, 5.0);
  Eigen::VectorXd u;
  std::vector<double> out;
  for (int k = 0; k < kSamples; ++k) {
    const double t = k * kDt;
    const Eigen::VectorXd p = Eigen::Vector2d(x[0] + kDt * x[1], x[1]);
    const Eigen::VectorXd target = Eigen::Vector2d(5 * std::sin(t), 5 * std::cos(t));
    const lp::TrackingSolution sol = lpm.solve(p, target, &u);
    EXPECT_EQ(sol.status, Status::kOptimal) << solver << " " << lp::toString(f) << " sample " << k;
    out.push_back(u[0]);
    x = Eigen::Vector2d(x[0] + kDt * x[1] + 0.5 * kDt * kDt * u[0], x[1] + kDt * u[0]);
  }
  return out;
}

void expectSameInputs(const std::vector<double>& got, const std::vector<double>& expected,
                      const std::string& what) {
  ASSERT_EQ(got.size(), expected.size()) << what;
  for (std::size_t k = 0; k < got.size(); ++k)
    ASSERT_NEAR(got[k], expected[k], kInputTolerance) << what << ", sample " << k;
}

const double kUmaxSweep[] = {10, 1e3, 1e6, 1e9, 1e12, 1e16, 1e20, 1e50, 1e100, 1e300};

TEST(HugeBounds, TrackingInputBoundsAreInactiveOrRejectedInEverySolverAndForm) {
  for (const std::string& name : lp::availableSolvers())
    for (auto f : {TrackingFormulation::kStandard, TrackingFormulation::kCompact}) {
      const std::vector<double> reference = massInputs(name, f, MassBounds{});
      ASSERT_GT(std::fabs(reference[1]), 1e-3) << "the run must apply a non-zero input";
      for (double umax : kUmaxSweep) {
        const std::string what = name + " " + lp::toString(f) + " umax " + std::to_string(umax);
        MassBounds b;
        b.umax = umax;
        if (!lp::inputBoundCarried(umax)) {
          const std::string message = invalidArgumentMessage(
              [&] { lp::TrackingLp(massSpec(f, b), lp::makeSolver(name)); });
          EXPECT_NE(message.find("uLower entry 0"), std::string::npos) << what << ": " << message;
          EXPECT_NE(message.find("1e+06"), std::string::npos) << what << ": " << message;
          continue;
        }
        expectSameInputs(massInputs(name, f, b), reference, what);
      }
      MassBounds unbounded;
      unbounded.umax = kInf;
      expectSameInputs(massInputs(name, f, unbounded), reference, name + " umax inf");
    }
}

TEST(HugeBounds, InputBoundPolicyAcceptsUpTo1e6AndFrom1e20) {
  EXPECT_TRUE(lp::inputBoundCarried(1e6));
  EXPECT_TRUE(lp::inputBoundCarried(-1e6));
  EXPECT_FALSE(lp::inputBoundCarried(1.0000000000000002e6));
  EXPECT_FALSE(lp::inputBoundCarried(-9.99e19));
  EXPECT_TRUE(lp::inputBoundCarried(1e20));
  EXPECT_TRUE(lp::inputBoundCarried(-kInf));
  EXPECT_FALSE(lp::inputBoundCarried(std::nan("")));
}

// State bounds have no limit below 1e20 (they never carry u; see the bound policy), and from 1e20
// on they are no bound at all.
TEST(HugeBounds, HugeStateBoundsChangeNoInputInEverySolverAndForm) {
  for (const std::string& name : lp::availableSolvers())
    for (auto f : {TrackingFormulation::kStandard, TrackingFormulation::kCompact}) {
      const std::vector<double> reference = massInputs(name, f, MassBounds{});
      for (double bound : {1e3, 1e6, 1e9, 1e12, 1e16, 1e19, 1e20, 1e50, 1e100, 1e300, kInf}) {
        MassBounds b;
        b.xLower = Eigen::Vector2d::Constant(-bound);
        b.xUpper = Eigen::Vector2d::Constant(bound);
        expectSameInputs(massInputs(name, f, b), reference,
                         name + " " + lp::toString(f) + " state bounds +-" + std::to_string(bound));
        // One side huge, the other the default.
        b.xLower = MassBounds{}.xLower;
        expectSameInputs(massInputs(name, f, b), reference,
                         name + " " + lp::toString(f) + " upper state bounds " + std::to_string(bound));
      }
    }
}

// An active input bound at the policy's limit is exact: the saturated input is the bound itself,
// also with the other side unbounded (the standard form then leaves ũ = u unshifted and free).
TEST(HugeBounds, SaturatedInputAtTheLimitIsTheBound) {
  for (const std::string& name : lp::availableSolvers())
    for (auto f : {TrackingFormulation::kStandard, TrackingFormulation::kCompact})
      for (double lower : {-lp::kMaxFiniteInputBound, -1e300, -kInf}) {
        MassBounds b;
        b.umax = lp::kMaxFiniteInputBound;
        b.xLower = Eigen::Vector2d::Constant(-kInf);
        b.xUpper = Eigen::Vector2d::Constant(kInf);
        lp::TrackingLpSpec spec = massSpec(f, b);
        spec.uLower[0] = lower;
        lp::TrackingLp lpm(spec, lp::makeSolver(name));
        Eigen::VectorXd u;
        const std::string what = name + " " + lp::toString(f) + " lower " + std::to_string(lower);
        // The velocity target is 1e4 m/s away: u* = 1e7 N, beyond the bound.
        lpm.solve(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.0, 1e4), &u);
        EXPECT_EQ(u[0], lp::kMaxFiniteInputBound) << what;
        // And 1e4 m/s the other way: u* = −1e7 N, which only the finite lower bound stops.
        const lp::TrackingSolution down = lpm.solve(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.0, -1e4), &u);
        ASSERT_EQ(down.status, Status::kOptimal) << what;
        EXPECT_EQ(u[0], std::isfinite(lp::solverBound(lower)) ? lower : -1e7) << what;
      }
}

}  // namespace
