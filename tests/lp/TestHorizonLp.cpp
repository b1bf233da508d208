// lp::HorizonLp, the receding-horizon L1 tracking LP, against what it must reproduce and what it
// promises: at H = 1 with the Euler model it is lp::TrackingLp (same u on every sample of closed
// loops of the mass, a chain and an arm-like time-varying plant); every solver applies the same u
// after the tie-break; the plan obeys the prediction model,
// the state bounds and G x̂ ≤ h; soft bounds return the least-violating input where hard bounds are
// infeasible; input and rate weights do what their closed forms say; and the per-sample update and
// warm solve allocate nothing.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "lp/simplex/Simplex.h"
#include "lp/solver/Solver.h"
#include "lp/tracking/TrackingLp.h"
#include "lp/tracking/HorizonLp.h"
#include "tests/lp/AllocationCounter.h"
#include "tests/lp/HorizonPlants.h"

namespace {

using horizon_test::ArmLike;
using horizon_test::chainModel;
using horizon_test::kDt;
using horizon_test::sineStack;
using horizon_test::sparse;
using lp::Discretization;
using lp::Status;

// Chain (n = 2: the mass) horizon spec with the model discretised over dtPred.
lp::HorizonLpSpec chainSpec(int n, int H, double dtPred, Discretization d, Eigen::VectorXd weights,
                            double umax, Eigen::VectorXd xmax) {
  const lp::DiscreteModel m = chainModel(n, dtPred, d);
  lp::HorizonLpSpec s;
  s.horizon = H;
  s.phi = sparse(m.phi);
  s.delta = sparse(m.delta);
  s.weights = std::move(weights);
  s.uLower = Eigen::VectorXd::Constant(1, -umax);
  s.uUpper = Eigen::VectorXd::Constant(1, umax);
  s.xUpper = std::move(xmax);
  s.xLower = -s.xUpper;
  return s;
}

// The mass-offset set-up of issue 10 (u_max = 10, |position| ≤ 6, weights [10, 1]) with a 5 ms
// prediction step, long enough a look-ahead (49 · 10 · 5 ms > 1) to correct the offset.
lp::HorizonLpSpec massOffsetSpec(int H) {
  return chainSpec(2, H, 5e-3, Discretization::kZeroOrderHold, Eigen::Vector2d(10, 1), 10.0,
                   Eigen::Vector2d(6.0, lp::kInf));
}

// Targets t(j) = x_d(t + j·dtPred), j = 1..H (the reference at the predicted states' times).
template <class Ref>
void fillTargets(const Ref& ref, double t, double dtPred, Eigen::MatrixXd* targets) {
  for (int j = 0; j < targets->cols(); ++j) targets->col(j) = ref(t + (j + 1) * dtPred);
}

double maxAbs(const Eigen::VectorXd& v) { return v.cwiseAbs().maxCoeff(); }

// ---- H = 1 with Euler and Δt_pred = dt is the one-step TrackingLp ----

struct OneStepCase {
  std::string name;
  int n, r;
  Eigen::VectorXd weights, umax, xmax, x0;
};

// Runs TrackingLp (compact, the report's x_d(k) target) and HorizonLp (H = 1, Euler) side by side
// on the closed loop driven by TrackingLp's input; the arm-like plant relinearises every sample.
void expectSameInputsAsTrackingLp(const OneStepCase& c, bool armLike, bool factored, int samples,
                                  int* nonOptimal) {
  const int n = c.n, r = c.r;
  Eigen::MatrixXd phi, delta;
  Eigen::VectorXd cv = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd x = c.x0;
  auto refAt = [&](double t) { return armLike ? ArmLike::reference(t) : sineStack(n, t); };
  if (armLike) {
    ArmLike::model(x, kDt, &phi, &delta, &cv);
  } else {
    const lp::DiscreteModel m = chainModel(n, kDt, Discretization::kEuler);
    phi = m.phi;
    delta = m.delta;
  }
  lp::TrackingLpSpec ts;
  ts.delta = sparse(delta);
  if (armLike) {  // the whole 2 × 2 block is the pattern (as LpController stores whole rows)
    Eigen::MatrixXd pattern = Eigen::MatrixXd::Zero(n, r);
    pattern.bottomRows(2).setOnes();
    ts.delta = sparse(pattern);
    ts.delta.coeffs() *= 0.0;
    for (int l = 0; l < r; ++l)
      for (Eigen::SparseMatrix<double>::InnerIterator it(ts.delta, l); it; ++it)
        it.valueRef() = delta(it.row(), l);
  }
  ts.weights = c.weights;
  ts.uLower = -c.umax;
  ts.uUpper = c.umax;
  ts.xLower = -c.xmax;
  ts.xUpper = c.xmax;
  lp::TrackingLp one(ts, lp::makeSolver("simplex"));

  lp::HorizonLpSpec hs;
  hs.horizon = 1;
  hs.phi = sparse(phi);
  hs.delta = ts.delta;
  hs.weights = c.weights;
  hs.uLower = -c.umax;
  hs.uUpper = c.umax;
  hs.xLower = -c.xmax;
  hs.xUpper = c.xmax;
  if (factored) {  // Δ = [0; dt I] K⁻¹ with K = H(q)
    Eigen::MatrixXd basis = Eigen::MatrixXd::Zero(n, r);
    basis.bottomRows(2) = Eigen::Matrix2d::Identity() * kDt;
    hs.inputBasis = sparse(basis);
    hs.inputMap = ArmLike::massMatrix(x[1]);
    hs.delta = Eigen::SparseMatrix<double>();
  }
  lp::HorizonLp hz(hs, lp::makeSolver("simplex"));

  Eigen::VectorXd u1, u2, p;
  Eigen::MatrixXd targets(n, 1);
  std::vector<double> deltaValues(ts.delta.nonZeros());
  *nonOptimal = 0;
  for (int k = 0; k < samples; ++k) {
    const double t = k * kDt;
    if (armLike && k > 0) {
      ArmLike::model(x, kDt, &phi, &delta, &cv);
      int q = 0;
      for (int l = 0; l < r; ++l)
        for (Eigen::SparseMatrix<double>::InnerIterator it(ts.delta, l); it; ++it)
          deltaValues[q++] = delta(it.row(), l);
      one.setDeltaValues(deltaValues.data());
      if (factored) hz.setInputMap(ArmLike::massMatrix(x[1]));
      else hz.setDeltaValues(deltaValues.data());
    }
    p = phi * x + cv;
    targets.col(0) = refAt(t);
    const lp::TrackingSolution a = one.solve(p, targets.col(0), &u1);
    lp::HorizonSample sm;
    sm.x = &x;
    sm.targets = &targets;
    sm.c = &cv;
    const lp::HorizonSolution b = hz.solve(sm, &u2);
    ASSERT_EQ(a.status, b.status) << c.name << " sample " << k;
    if (a.status != Status::kOptimal) ++*nonOptimal;
    for (int l = 0; l < r; ++l)
      ASSERT_NEAR(u1[l], u2[l], 1e-9 * std::max(1.0, std::abs(u1[l])))
          << c.name << " sample " << k << " input " << l;
    if (a.status == Status::kOptimal) {
      ASSERT_NEAR(a.objective, b.objective, 1e-9 * std::max(1.0, a.objective)) << c.name << " " << k;
    }
    x = phi * x + delta * u1 + cv;  // the model is the plant (exact for this comparison)
  }
}

TEST(HorizonLp, OneStepEqualsTrackingLpOnClosedLoops) {
  const std::vector<std::pair<OneStepCase, bool>> cases = {
      // The mass 1 m off its reference: the one-step LP predicts x1 > 6 near t = π/2 and is
      // infeasible there (both hold the last input).
      {{"mass-offset", 2, 1, Eigen::Vector2d(1, 1), Eigen::VectorXd::Constant(1, 10),
        Eigen::Vector2d(6, 50), sineStack(2, 0) + Eigen::Vector2d(1, 0)},
       false},
      {{"chain5", 5, 1, Eigen::VectorXd::Ones(5), Eigen::VectorXd::Constant(1, 10),
        Eigen::VectorXd::Constant(5, 1e6), sineStack(5, 0)},
       false},
      // Weight on x1 only: every u in the box is optimal, the tie-break decides every sample.
      {{"chain5-x1-only", 5, 1, (Eigen::VectorXd(5) << 1, 0, 0, 0, 0).finished(),
        Eigen::VectorXd::Constant(1, 10), Eigen::VectorXd::Constant(5, 1e6),
        sineStack(5, 0) + Eigen::VectorXd::Constant(5, 0.01)},
       false},
      {{"arm-like", 4, 2, Eigen::Vector4d(10, 10, 1, 1), Eigen::Vector2d(50, 50),
        Eigen::Vector4d::Constant(1e3), ArmLike::reference(0) + Eigen::Vector4d(0.05, 0.05, 0, 0)},
       true},
  };
  for (const auto& [c, arm] : cases)
    for (bool factored : {false, true}) {
      if (factored && !arm) continue;
      int nonOptimal = 0;
      expectSameInputsAsTrackingLp(c, arm, factored, 2500, &nonOptimal);
      if (c.name == "mass-offset") EXPECT_GT(nonOptimal, 0) << "the infeasible samples were expected";
      else EXPECT_EQ(nonOptimal, 0) << c.name << (factored ? " factored" : "");
    }
}

TEST(HorizonLp, TerminalWeightAtHorizonOneAddsToTheWeights) {
  const Eigen::Vector2d w(1, 3), wT(4, 0.5);
  lp::HorizonLpSpec a = chainSpec(2, 1, kDt, Discretization::kEuler, w, 10, Eigen::Vector2d(6, 50));
  lp::HorizonLpSpec b = a;
  a.terminalWeights = wT;
  b.weights = w + wT;
  lp::HorizonLp la(a, lp::makeSolver("simplex")), lb(b, lp::makeSolver("simplex"));
  Eigen::VectorXd x(2), ua, ub;
  x << 0.3, -0.2;
  Eigen::MatrixXd t(2, 1);
  t << 0.31, 0.1;
  lp::HorizonSample sm;
  sm.x = &x;
  sm.targets = &t;
  const lp::HorizonSolution sa = la.solve(sm, &ua), sb = lb.solve(sm, &ub);
  ASSERT_EQ(sa.status, Status::kOptimal);
  EXPECT_NEAR(ua[0], ub[0], 1e-12);
  EXPECT_NEAR(sa.objective, sb.objective, 1e-12);
}

// ---- the plan obeys the model; solvers agree ----

struct LoopResult {
  std::vector<Eigen::VectorXd> u;
  std::vector<double> objective;
  std::vector<Status> status;
  double finalError = 0.0;
};

// A HorizonLp on the named solver; "simplex/ft" is the in-house simplex with Forrest–Tomlin
// updates (SolverOptions::forrestTomlinUpdates), "simplex/refactor" the one that refactorises
// after every pivoting solve (SolverOptions::refactorAfterPivots = 1): the new factor paths that
// must agree with GLPK.
std::unique_ptr<lp::HorizonLp> makeHorizonLp(const lp::HorizonLpSpec& spec, const std::string& name) {
  if (name != "simplex/ft" && name != "simplex/refactor")
    return std::make_unique<lp::HorizonLp>(spec, lp::makeSolver(name));
  lp::HorizonLpSpec variant = spec;
  if (name == "simplex/ft") variant.solverOptions.forrestTomlinUpdates = true;
  else variant.solverOptions.refactorAfterPivots = 1;
  return std::make_unique<lp::HorizonLp>(variant, lp::makeSolver("simplex"));
}

// The available solvers and the in-house simplex's other update paths.
std::vector<std::string> solversAndUpdatePaths() {
  std::vector<std::string> names = lp::availableSolvers();
  names.push_back("simplex/ft");
  names.push_back("simplex/refactor");
  return names;
}

// Closed loop of the mass (exact plant at dt) under a horizon controller; the lockstep solvers
// see the states of the first one (so their LPs are identical) and must return its inputs.
std::vector<LoopResult> massOffsetLoops(const lp::HorizonLpSpec& spec,
                                        const std::vector<std::string>& solvers, int samples,
                                        double dtPred) {
  const lp::DiscreteModel plant = chainModel(2, kDt, Discretization::kZeroOrderHold);
  std::vector<std::unique_ptr<lp::HorizonLp>> lps;
  for (const auto& name : solvers) lps.push_back(makeHorizonLp(spec, name));
  std::vector<LoopResult> out(solvers.size());
  Eigen::VectorXd x = sineStack(2, 0) + Eigen::Vector2d(1, 0), u;
  Eigen::MatrixXd targets(2, spec.horizon);
  for (int k = 0; k < samples; ++k) {
    fillTargets([](double t) { return sineStack(2, t); }, k * kDt, dtPred, &targets);
    lp::HorizonSample sm;
    sm.x = &x;
    sm.targets = &targets;
    Eigen::VectorXd applied;
    for (std::size_t s = 0; s < lps.size(); ++s) {
      const lp::HorizonSolution r = lps[s]->solve(sm, &u);
      out[s].u.push_back(u);
      out[s].objective.push_back(r.objective);
      out[s].status.push_back(r.status);
      if (s == 0) applied = u;
    }
    x = plant.phi * x + plant.delta * applied;
  }
  out[0].finalError = std::abs(x[0] - 5 * std::sin(samples * kDt));
  return out;
}

// The same closed loop on one LP object, H = hz's horizon, Δt_pred = 5 ms: per sample k the
// targets, before(k), hz.solve, after(k, r), then the plant's step; it stops at a fatal failure.
void massOffsetClosedLoop(lp::HorizonLp* hz, int samples, const std::function<void(int)>& before,
                          const std::function<void(int, const lp::HorizonSolution&)>& after) {
  const lp::DiscreteModel plant = chainModel(2, kDt, Discretization::kZeroOrderHold);
  Eigen::VectorXd x = sineStack(2, 0) + Eigen::Vector2d(1, 0), u;
  Eigen::MatrixXd targets(2, hz->spec().horizon);
  lp::HorizonSample sm;
  sm.x = &x;
  sm.targets = &targets;
  for (int k = 0; k < samples; ++k) {
    fillTargets([](double t) { return sineStack(2, t); }, k * kDt, 5e-3, &targets);
    before(k);
    const lp::HorizonSolution r = hz->solve(sm, &u);
    after(k, r);
    if (::testing::Test::HasFatalFailure()) return;
    x = plant.phi * x + plant.delta * u;
  }
}

TEST(HorizonLp, EverySolverAppliesTheSameInput) {
  const int samples = 1200;  // the correction of the 1 m offset and the start of exact tracking
  const std::vector<std::string> solvers = solversAndUpdatePaths();
  const std::vector<LoopResult> loops = massOffsetLoops(massOffsetSpec(50), solvers, samples, 5e-3);
  EXPECT_LT(loops[0].finalError, 1e-3);  // the offset is gone: the samples had pivots to do
  for (std::size_t s = 1; s < loops.size(); ++s)
    for (int k = 0; k < samples; ++k) {
      ASSERT_EQ(loops[s].status[k], Status::kOptimal) << solvers[s] << " " << k;
      ASSERT_NEAR(loops[s].u[k][0], loops[0].u[k][0], 1e-6) << solvers[s] << " sample " << k;
      ASSERT_NEAR(loops[s].objective[k], loops[0].objective[k], 1e-7 * (1 + loops[0].objective[k]));
    }
  // The Forrest–Tomlin and refactorising paths against GLPK directly, sample by sample.
  const auto glpk = std::find(solvers.begin(), solvers.end(), "glpk");
  if (glpk != solvers.end()) {
    const std::size_t g = glpk - solvers.begin();
    for (const char* path : {"simplex/ft", "simplex/refactor"}) {
      const std::size_t f = std::find(solvers.begin(), solvers.end(), path) - solvers.begin();
      for (int k = 0; k < samples; ++k)
        ASSERT_NEAR(loops[f].u[k][0], loops[g].u[k][0], 1e-6) << path << " vs glpk, sample " << k;
    }
  }
}

// SolverOptions::refactorAfterPivots: every optimal solve with at least that many pivots ends
// on a fresh factor (no pivot eta left for the zero-pivot samples after it) when its update file
// is above the fill, and only then; the default leaves the etas in place.
TEST(HorizonLp, RefactorAfterPivotsLeavesNoEtas) {
  struct Variant {
    int pivots;
    double fill;
  };
  for (const Variant v : {Variant{0, 0.0}, Variant{1, 0.0}, Variant{3, 0.0}, Variant{1, 1.0}}) {
    lp::HorizonLpSpec spec = massOffsetSpec(50);
    spec.solverOptions.refactorAfterPivots = v.pivots;
    spec.solverOptions.refactorAfterPivotsFill = v.fill;
    lp::HorizonLp hz(spec, lp::makeSolver("simplex"));
    int pivoting = 0, refactored = 0, etasLeft = 0;
    massOffsetClosedLoop(&hz, 800, [](int) {}, [&](int k, const lp::HorizonSolution& r) {
      ASSERT_EQ(r.status, Status::kOptimal);
      if (k == 0 || r.iterations == 0) return;
      const auto& simplex = dynamic_cast<const lp::Simplex&>(hz.solver());
      const lp::FactorSize f = simplex.factorSize();
      ++pivoting;
      if (f.pivotEtas == 0) ++refactored;
      else ++etasLeft;
      const bool due = v.pivots > 0 && r.iterations >= v.pivots;
      if (due && v.fill == 0.0) {
        EXPECT_EQ(f.pivotEtas, 0) << "sample " << k;
      }
      if (due) {
        EXPECT_LE(f.entries, v.fill * (f.factorNonzeros + f.rows)) << "sample " << k;
      }
    });
    ASSERT_FALSE(HasFatalFailure());
    EXPECT_GT(pivoting, 20);
    if (v.pivots == 0) {
      EXPECT_GT(etasLeft, pivoting / 2);  // the default keeps them
    }
    if (v.pivots == 1 && v.fill == 0.0) {
      EXPECT_EQ(refactored, pivoting);
    }
    if (v.pivots == 3) {
      EXPECT_GT(etasLeft, 0);  // the 1- and 2-pivot samples keep theirs
    }
  }
  lp::Simplex s;
  lp::SolverOptions bad;
  bad.refactorAfterPivots = -1;
  EXPECT_THROW(s.setOptions(bad), std::invalid_argument);
  bad.refactorAfterPivots = 1;
  bad.refactorAfterPivotsFill = -0.5;
  EXPECT_THROW(s.setOptions(bad), std::invalid_argument);
}

// The arm-like plant's horizon LPs at x (arm-circle's weights, torque box and loose joint bounds;
// G: the constraint pattern and values, may have 0 rows), for every solver, plain and with
// factored inputs (Euler: Δ = [0; Δt_pred I] K⁻¹ with K = H(q)); names[i] says which.
void armLikeLps(int H, double dtPred, const Eigen::VectorXd& x, const Eigen::MatrixXd& G,
                std::vector<std::unique_ptr<lp::HorizonLp>>* lps, std::vector<std::string>* names) {
  Eigen::MatrixXd phi, delta;
  Eigen::VectorXd c;
  ArmLike::model(x, dtPred, &phi, &delta, &c);
  lp::HorizonLpSpec spec;
  spec.horizon = H;
  spec.phi = sparse(phi);
  spec.delta = sparse(delta);
  spec.weights = Eigen::Vector4d(10, 10, 1, 1);
  spec.uLower = Eigen::Vector2d(-50, -50);
  spec.uUpper = Eigen::Vector2d(50, 50);
  spec.xLower = Eigen::Vector4d::Constant(-1e3);
  spec.xUpper = Eigen::Vector4d::Constant(1e3);
  if (G.rows() > 0) spec.constraints = sparse(G);
  lp::HorizonLpSpec factored = spec;
  factored.delta = Eigen::SparseMatrix<double>();
  Eigen::MatrixXd basis = Eigen::MatrixXd::Zero(4, 2);
  basis.bottomRows(2) = Eigen::Matrix2d::Identity() * dtPred;
  factored.inputBasis = sparse(basis);
  factored.inputMap = ArmLike::massMatrix(x[1]);
  for (const auto& name : solversAndUpdatePaths()) {
    lps->push_back(makeHorizonLp(spec, name));
    names->push_back(name);
    lps->push_back(makeHorizonLp(factored, name));
    names->push_back(name + "/factored");
  }
}

// The arm-like plant with Δ and c relinearised every sample, H = 10: all solvers, with Δ given and
// with factored inputs (accelerations a, u = H(q) a), return the same input, and each plan
// satisfies its prediction model step by step.
TEST(HorizonLp, TimeVaryingModelPlansObeyThePrediction) {
  const int H = 10, samples = 400;
  const double dtPred = 2e-2;  // (H − 1) · 10 · Δt_pred > 1: the look-ahead corrects offsets
  Eigen::VectorXd x = ArmLike::reference(0) + Eigen::Vector4d(0.05, 0.05, 0, 0), c, u;
  Eigen::MatrixXd phi, delta;
  std::vector<std::unique_ptr<lp::HorizonLp>> lps;
  std::vector<std::string> names;
  armLikeLps(H, dtPred, x, Eigen::MatrixXd(0, 4), &lps, &names);
  Eigen::MatrixXd targets(4, H), states, inputs;
  for (int k = 0; k < samples; ++k) {
    ArmLike::model(x, dtPred, &phi, &delta, &c);
    fillTargets(ArmLike::reference, k * kDt, dtPred, &targets);
    lp::HorizonSample sm;
    sm.x = &x;
    sm.targets = &targets;
    sm.c = &c;
    Eigen::VectorXd first;
    for (std::size_t s = 0; s < lps.size(); ++s) {
      if (lps[s]->factoredInputs()) lps[s]->setInputMap(ArmLike::massMatrix(x[1]));
      else lps[s]->setDelta(delta);
      ASSERT_EQ(lps[s]->solve(sm, &u).status, Status::kOptimal) << names[s] << " sample " << k;
      if (s == 0) first = u;
      if (s > 0) {
        ASSERT_LE((u - first).cwiseAbs().maxCoeff(), 1e-6) << names[s] << " sample " << k;
      }
      if (k % 50 == 0) {
        lps[s]->plan(&states, &inputs);
        Eigen::VectorXd prev = x;
        for (int j = 0; j < H; ++j) {
          const Eigen::VectorXd predicted = phi * prev + delta * inputs.col(j) + c;
          EXPECT_LE(maxAbs(predicted - states.col(j)), 1e-8) << names[s] << " k " << k << " j " << j;
          prev = states.col(j);
        }
        EXPECT_NEAR(inputs.col(0)(0), u[0], 1e-9);
      }
    }
    // The plant moves on its own 1 ms model with the applied input.
    Eigen::MatrixXd p1, d1;
    Eigen::VectorXd c1;
    ArmLike::model(x, kDt, &p1, &d1, &c1);
    x = p1 * x + d1 * first + c1;
  }
  EXPECT_LT(maxAbs((x - ArmLike::reference(samples * kDt)).head(2)), 1e-3)
      << "the 0.05 rad offsets are corrected within 0.4 s";
}

// The arm-like plant under a task-space wall y(q) ≤ wall, linearised every sample (G = [∇y 0 0],
// h = wall − y(q_k) + ∇y q_k), Δ relinearised too: with Δ given and with factored inputs, every
// solver returns the same input, every plan keeps its linearised G x̂ ≤ h, the sampled arm stays
// within the linearisation's error of the wall, and it reaches the wall.
TEST(HorizonLp, TimeVaryingWallHoldsWithBothInputForms) {
  const int H = 20, samples = 1500;
  const double dtPred = 5e-3;
  double yMin = lp::kInf, yMax = -lp::kInf;
  for (int k = 0; k < 629; ++k) {
    const double y = ArmLike::endEffectorY(ArmLike::reference(0.01 * k));
    yMin = std::min(yMin, y);
    yMax = std::max(yMax, y);
  }
  const double wall = 0.5 * (yMin + yMax);  // the reference is above it about half the time
  Eigen::VectorXd x = ArmLike::reference(0), c, u, h(1);
  ASSERT_LT(ArmLike::endEffectorY(x), wall) << "the test starts below the wall";
  Eigen::MatrixXd phi, delta, G = Eigen::MatrixXd::Zero(1, 4);
  G.leftCols(2) = ArmLike::endEffectorYGradient(x);
  std::vector<std::unique_ptr<lp::HorizonLp>> lps;
  std::vector<std::string> names;
  armLikeLps(H, dtPred, x, G, &lps, &names);
  Eigen::MatrixXd targets(4, H), states, inputs;
  double worst = -lp::kInf;  // max over the samples of y(q) − wall
  for (int k = 0; k < samples; ++k) {
    ArmLike::model(x, dtPred, &phi, &delta, &c);
    G.leftCols(2) = ArmLike::endEffectorYGradient(x);
    h[0] = wall - ArmLike::endEffectorY(x) + (G.leftCols(2) * x.head(2))(0);
    fillTargets(ArmLike::reference, k * kDt, dtPred, &targets);
    lp::HorizonSample sm;
    sm.x = &x;
    sm.targets = &targets;
    sm.c = &c;
    sm.h = &h;
    Eigen::VectorXd first;
    for (std::size_t s = 0; s < lps.size(); ++s) {
      if (lps[s]->factoredInputs()) lps[s]->setInputMap(ArmLike::massMatrix(x[1]));
      else lps[s]->setDelta(delta);
      lps[s]->setConstraintMatrix(G);
      ASSERT_EQ(lps[s]->solve(sm, &u).status, Status::kOptimal) << names[s] << " sample " << k;
      if (s == 0) first = u;
      if (s > 0) {
        ASSERT_LE((u - first).cwiseAbs().maxCoeff(), 1e-6) << names[s] << " sample " << k;
      }
      if (k % 100 == 0) {
        lps[s]->plan(&states, &inputs);
        for (int j = 0; j < H; ++j)
          ASSERT_LE((G * states.col(j))(0), h[0] + 1e-8) << names[s] << " k " << k << " j " << j;
      }
    }
    Eigen::MatrixXd p1, d1;
    Eigen::VectorXd c1;
    ArmLike::model(x, kDt, &p1, &d1, &c1);
    x = p1 * x + d1 * first + c1;
    worst = std::max(worst, ArmLike::endEffectorY(x) - wall);
  }
  EXPECT_LE(worst, 1e-4) << "the sampled arm keeps to the wall within 0.1 mm";
  EXPECT_GT(worst, -1e-4) << "the arm reaches the wall";
}

// ---- tie-break, bounds, constraints, weights ----

// A chain of order 3 with weight on x1 only and H = 2: u(0) moves x3(1) and x2(2) but no weighted
// state, so every u(0) in the box is optimal and the tie-break picks the one of least |u(0)|.
TEST(HorizonLp, TieBreakPicksTheOptimalFirstInputOfLeastMagnitude) {
  const Eigen::Vector3d w(1, 0, 0);
  const Eigen::VectorXd x = sineStack(3, 0.4);
  Eigen::MatrixXd targets(3, 2);
  fillTargets([](double t) { return sineStack(3, t); }, 0.4, kDt, &targets);
  struct Case {
    double lo, hi, x3max, expected;
  };
  const double free3 = x[2];  // x̂3(1) = x3 + dt u(0)
  const std::vector<Case> cases = {{-10, 10, 1e6, 0.0},
                                   {1, 5, 1e6, 1.0},
                                   {-5, -2, 1e6, -2.0},
                                   {-10, 10, free3 - 3 * kDt, -3.0}};  // x3 bound: u(0) ≤ −3
  for (const auto& name : lp::availableSolvers())
      for (const Case& c : cases) {
        lp::HorizonLpSpec s = chainSpec(3, 2, kDt, Discretization::kEuler, w, 10,
                                        Eigen::Vector3d(1e6, 1e6, 1e6));
        s.uLower[0] = c.lo;
        s.uUpper[0] = c.hi;
        s.xUpper[2] = c.x3max;
        lp::HorizonLp hz(s, lp::makeSolver(name));
        lp::HorizonSample sm;
        sm.x = &x;
        sm.targets = &targets;
        Eigen::VectorXd u;
        ASSERT_EQ(hz.solve(sm, &u).status, Status::kOptimal) << name;
        EXPECT_NEAR(u[0], c.expected, 1e-9) << name << " box [" << c.lo << ", " << c.hi << "]";
      }
}

// The mass 0.1 m below its bound of 6 m, moving up at 5 m/s: with |u| ≤ 10 it needs 1.25 m to
// stop, so every plan of 0.5 s crosses the bound. Hard bounds: infeasible (reported, last input
// held); soft bounds: optimal, and the least-violating input is full braking.
TEST(HorizonLp, SoftBoundsReturnTheLeastViolatingInputWhereHardBoundsAreInfeasible) {
  const Eigen::Vector2d x(5.9, 5.0);
  Eigen::MatrixXd targets(2, 50);
  fillTargets([](double t) { return sineStack(2, t); }, 1.0, 1e-2, &targets);
  for (const auto& name : lp::availableSolvers()) {
    lp::HorizonLpSpec s = chainSpec(2, 50, 1e-2, Discretization::kZeroOrderHold,
                                    Eigen::Vector2d(1, 1), 10, Eigen::Vector2d(6, lp::kInf));
    lp::HorizonSample sm;
    const Eigen::VectorXd xv = x;
    sm.x = &xv;
    sm.targets = &targets;
    Eigen::VectorXd u;
    {
      lp::HorizonLp hard(s, lp::makeSolver(name));
      const lp::HorizonSolution r = hard.solve(sm, &u);
      EXPECT_EQ(r.status, Status::kInfeasible) << name;
      EXPECT_EQ(u[0], 0.0) << name << ": no input applied before, so the held input is 0";
    }
    s.softStateBoundWeight = 1e4;
    lp::HorizonLp soft(s, lp::makeSolver(name));
    const lp::HorizonSolution r = soft.solve(sm, &u);
    ASSERT_EQ(r.status, Status::kOptimal) << name;
    EXPECT_NEAR(u[0], -10.0, 1e-9) << name;
    // Full braking from 5 m/s at 10 m/s² peaks at 5.9 + 1.25 m, at the step nearest 0.5 s.
    EXPECT_NEAR(r.plannedViolation, 1.15, 0.01) << name;
    Eigen::MatrixXd states, inputs;
    soft.plan(&states, &inputs);
    EXPECT_NEAR(states.row(0).maxCoeff() - 6.0, r.plannedViolation, 1e-9) << name;
  }
}

// Where the hard-bounded LP is feasible, an exact penalty (W above the bound's multipliers) gives
// the same inputs: soft bounds change nothing then.
TEST(HorizonLp, SoftBoundsMatchHardBoundsWhenFeasible) {
  const int samples = 800;
  lp::HorizonLpSpec hard = massOffsetSpec(50);
  lp::HorizonLpSpec soft = hard;
  soft.softStateBoundWeight = 1e5;
  const LoopResult a = massOffsetLoops(hard, {"simplex"}, samples, 5e-3)[0];
  const LoopResult b = massOffsetLoops(soft, {"simplex"}, samples, 5e-3)[0];
  for (int k = 0; k < samples; ++k) ASSERT_NEAR(a.u[k][0], b.u[k][0], 1e-7) << "sample " << k;
}

// A wall G x̂ ≤ h below the reference's peak (position + 0.05 · velocity ≤ 4.9, rescaled every
// sample by a changing factor, and with a moving h in a second run): every LP is feasible, the
// closed loop and every plan stay behind the wall, and the mass reaches it (slides along it).
// Δt_pred = dt on purpose: with a coarser prediction step (10 ms, H = 40 or 60) the L1 plan brakes
// at the input limit at the last moment, and the next sample's LP, whose nodes are shifted by dt,
// cannot continue that plan: infeasible at t = 0.77 s (measured). Coarse steps need soft bounds or
// a margin for such walls.
TEST(HorizonLp, GeneralConstraintsHoldOnEveryPlanAndSample) {
  const int H = 100, samples = 2000;
  const double dtPred = 1e-3;
  const lp::DiscreteModel plant = chainModel(2, kDt, Discretization::kZeroOrderHold);
  for (bool movingWall : {false, true}) {
    lp::HorizonLpSpec s = massOffsetSpec(H);
    s.phi = sparse(chainModel(2, dtPred, Discretization::kZeroOrderHold).phi);
    s.delta = sparse(chainModel(2, dtPred, Discretization::kZeroOrderHold).delta);
    s.constraints = sparse(Eigen::RowVector2d(1.0, 0.05));
    lp::HorizonLp hz(s, lp::makeSolver("simplex"));
    Eigen::VectorXd x = sineStack(2, 0), u, h(1);
    Eigen::MatrixXd targets(2, H), states, inputs, G(1, 2);
    double worst = -lp::kInf;  // max over the samples of x + 0.05 v − wall
    for (int k = 0; k < samples; ++k) {
      const double t = k * kDt, scale = 1.0 + 0.5 * std::sin(3 * t);
      const double wall = movingWall ? 4.9 + 0.05 * std::sin(t) : 4.9;
      G << scale, 0.05 * scale;
      h[0] = wall * scale;
      hz.setConstraintMatrix(G);
      fillTargets([](double tt) { return sineStack(2, tt); }, t, dtPred, &targets);
      lp::HorizonSample sm;
      sm.x = &x;
      sm.targets = &targets;
      sm.h = &h;
      ASSERT_EQ(hz.solve(sm, &u).status, Status::kOptimal) << "sample " << k;
      if (k % 25 == 0) {
        hz.plan(&states, &inputs);
        for (int j = 0; j < H; ++j)
          ASSERT_LE(states(0, j) + 0.05 * states(1, j), wall + 1e-7) << "plan step " << j;
      }
      x = plant.phi * x + plant.delta * u;
      const double g = x[0] + 0.05 * x[1] - (movingWall ? 4.9 + 0.05 * std::sin(t + kDt) : 4.9);
      worst = std::max(worst, g);
    }
    // Only the first prediction step lies between samples: the sampled state keeps within the
    // plan's tolerance of the wall.
    EXPECT_LE(worst, 1e-3) << (movingWall ? "moving" : "fixed") << " wall";
    EXPECT_GT(worst, -1e-3) << "the mass reaches the wall";
  }
}

TEST(HorizonLp, InputAndRateWeightsPullTowardsZeroAndThePreviousInput) {
  const Eigen::VectorXd x = sineStack(2, 0.3) + Eigen::Vector2d(0.2, 0);
  Eigen::MatrixXd targets(2, 20), states, inputs;
  fillTargets([](double t) { return sineStack(2, t); }, 0.3, 1e-2, &targets);
  {
    lp::HorizonLpSpec s = chainSpec(2, 20, 1e-2, Discretization::kZeroOrderHold,
                                    Eigen::Vector2d(1, 1), 10, Eigen::Vector2d(1e3, 1e3));
    lp::HorizonSample sm;
    sm.x = &x;
    sm.targets = &targets;
    Eigen::VectorXd u;
    {
      lp::HorizonLpSpec r = s;
      r.inputWeight = 1e6;  // any input costs more than every tracking error can save
      lp::HorizonLp hz(r, lp::makeSolver("simplex"));
      ASSERT_EQ(hz.solve(sm, &u).status, Status::kOptimal);
      hz.plan(&states, &inputs);
      EXPECT_LE(inputs.cwiseAbs().maxCoeff(), 1e-9);
    }
    {
      lp::HorizonLpSpec r = s;
      r.rateWeight = 1e6;  // any change of input likewise: the plan holds u(k − 1)
      lp::HorizonLp hz(r, lp::makeSolver("simplex"));
      const Eigen::VectorXd uPrev = Eigen::VectorXd::Constant(1, -3.5);
      sm.uPrev = &uPrev;
      ASSERT_EQ(hz.solve(sm, &u).status, Status::kOptimal);
      hz.plan(&states, &inputs);
      EXPECT_LE((inputs.array() + 3.5).abs().maxCoeff(), 1e-9);
      sm.uPrev = nullptr;
    }
    {
      // A moderate rate weight: the plan's total variation is what the objective charges.
      lp::HorizonLpSpec r = s;
      r.rateWeight = 0.01;
      lp::HorizonLp hz(r, lp::makeSolver("simplex")), plain(s, lp::makeSolver("simplex"));
      const Eigen::VectorXd uPrev = Eigen::VectorXd::Constant(1, 0.0);
      sm.uPrev = &uPrev;
      const lp::HorizonSolution a = hz.solve(sm, &u);
      ASSERT_EQ(a.status, Status::kOptimal);
      hz.plan(&states, &inputs);
      double tv = std::abs(inputs(0, 0) - uPrev[0]), track = 0;
      for (int j = 1; j < 20; ++j) tv += std::abs(inputs(0, j) - inputs(0, j - 1));
      for (int j = 0; j < 20; ++j) track += (states.col(j) - targets.col(j)).cwiseAbs().sum();
      EXPECT_NEAR(a.objective, track + 0.01 * tv, 1e-9);
      const lp::HorizonSolution b = plain.solve(sm, &u);
      EXPECT_LE(b.objective, a.objective + 1e-12) << "a penalty can only add";
    }
  }
}

TEST(HorizonLp, RejectsBadSpecsAndSamplesNamingTheField) {
  auto expectMessage = [](auto call, const std::string& part) {
    try {
      call();
      FAIL() << "accepted bad input (" << part << ")";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  const lp::HorizonLpSpec good = massOffsetSpec(5);
  auto make = [](lp::HorizonLpSpec s) { lp::HorizonLp hz(s, lp::makeSolver("simplex")); };
  expectMessage([&] { lp::HorizonLpSpec s = good; s.horizon = 0; make(s); }, "horizon");
  expectMessage([&] { lp::HorizonLpSpec s = good; s.horizon = 201; make(s); }, "horizon");
  expectMessage([&] { lp::HorizonLpSpec s = good; s.weights[1] = -1; make(s); }, "weights");
  expectMessage([&] { lp::HorizonLpSpec s = good; s.terminalWeights = Eigen::Vector3d::Ones(); make(s); },
                "terminalWeights");
  expectMessage([&] { lp::HorizonLpSpec s = good; s.rateWeight = NAN; make(s); }, "rateWeight");
  expectMessage([&] { lp::HorizonLpSpec s = good; s.uLower[0] = 11; make(s); }, "input bounds");
  expectMessage([&] { lp::HorizonLpSpec s = good; s.phi.resize(3, 3); make(s); }, "phi");
  expectMessage([&] { lp::HorizonLpSpec s = good; s.constraints.resize(1, 3); make(s); }, "constraints");
  lp::HorizonLp hz(good, lp::makeSolver("simplex"));
  Eigen::VectorXd x = Eigen::Vector2d(0, 0), u;
  Eigen::MatrixXd targets = Eigen::MatrixXd::Zero(2, 4);
  lp::HorizonSample sm;
  sm.x = &x;
  sm.targets = &targets;
  expectMessage([&] { hz.solve(sm, &u); }, "targets must be 2 x 5");
  targets = Eigen::MatrixXd::Zero(2, 5);
  x[1] = NAN;
  expectMessage([&] { hz.solve(sm, &u); }, "x entry (1, 0)");
  x[1] = 0;
  expectMessage([&] { hz.setDelta(Eigen::MatrixXd::Ones(3, 1)); }, "delta must be 2 x 1");
  expectMessage([&] { hz.setPhi(Eigen::MatrixXd::Ones(2, 2)); },
                "phi entry (1, 0) is non-zero but outside the construction pattern");
}

// ---- no heap allocation per sample ----

TEST(HorizonLp, WarmSamplesDoNotAllocate) {
  for (const int path : {0, 1, 2}) {  // product form, Forrest–Tomlin, refactor after pivots
    const bool forrestTomlin = path == 1;
    lp::HorizonLpSpec spec = massOffsetSpec(50);
    spec.solverOptions.forrestTomlinUpdates = forrestTomlin;
    spec.solverOptions.refactorAfterPivots = path == 2 ? 1 : 0;
    lp::HorizonLp hz(spec, lp::makeSolver("simplex"));
    long allocations = 0, pivots = 0;
    auto counting = [](int k) { return k >= 200; };  // after the first pivoting samples sized the work
    massOffsetClosedLoop(
        &hz, 1500,
        [&](int k) {
          lptest::gAllocations = 0;
          lptest::gCountAllocations = counting(k);
        },
        [&](int k, const lp::HorizonSolution& r) {
          lptest::gCountAllocations = false;
          ASSERT_EQ(r.status, Status::kOptimal);
          if (counting(k)) {
            allocations += lptest::gAllocations.load();
            pivots += r.iterations;
          }
        });
    ASSERT_FALSE(HasFatalFailure());
    std::printf("[no-alloc] horizon (%s): 1300 warm samples, %ld pivots, %ld allocations\n",
                forrestTomlin ? "Forrest-Tomlin" : path == 2 ? "refactor after pivots" : "product form",
                pivots, allocations);
    EXPECT_GT(pivots, 0);
    EXPECT_EQ(allocations, 0);
  }
}

}  // namespace
