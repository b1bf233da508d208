// Shared by the horizon benchmarks: closed loops of issue 10's scenarios under the receding-
// horizon controller (lp::HorizonLp, in-house simplex), recorded once as the sequence of per-sample
// LP data, so that every solver (and every replay) solves identical LPs.
//
// - mass-offset: the unit mass (exact discrete double integrator at dt = 1 ms, no Simbody) started
//   at x_d(0) + [1, 0] on x_d = [5 sin t, 5 cos t], |u| ≤ 10, |position| ≤ 6.
// - arm-offset: dynamics::TwoLinkArm (Simbody) on the report's circle, started 0.05 rad off in both
//   joints, |τ| ≤ 50 N·m, joint bounds ±1e3, relinearised every sample (Δ and c change).
// - arm-wall: arm-offset's set-up started on the circle, with the task-space wall y ≤ wallY
//   linearised every sample from the analytic end-effector position and Jacobian: G = [J_y(q) 0 0],
//   h = wallY − y(q) + J_y(q) q (G and h change every sample).
// Targets: t(j) = x_d(t_k + j·Δt_pred), j = 1..H (the reference at the predicted states' times).
#pragma once

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include "bench/LpTraces.h"
#include "dynamics/TwoLinkArm.h"
#include "lp/simplex/Simplex.h"
#include "lp/solver/Solver.h"
#include "lp/tracking/Discretization.h"
#include "lp/tracking/HorizonLp.h"
#include "trajectories/Sinusoid.h"
#include "trajectories/TaskCircle.h"
#include "trajectories/TwoLinkKinematics.h"

namespace bench {

// What a horizon controller is configured with (the scenario's defaults, horizon overridable).
struct HorizonSettings {
  int horizon = 50;
  double dtPred = 1e-2;  // s
  lp::Discretization discretization = lp::Discretization::kZeroOrderHold;
  Eigen::VectorXd weights, terminalWeights;
  double softStateBoundWeight = 0.0;
  double wallY = 0.3;  // m, arm-wall only
  // Arm: factored inputs (lp::HorizonLpSpec::inputBasis = the discretisation of [0; I],
  // K = H(q) = (lower block of B)⁻¹ per sample) instead of Δ = B Δt_pred per sample.
  bool factoredInputs = true;
};

// One recorded sequence of horizon LPs (sample k = 0..S).
struct HorizonTrace {
  std::string scenario;
  lp::HorizonLpSpec spec;  // construction data (Φ, Δ and G initial values)
  bool timeVarying = false, constrained = false;
  std::vector<Eigen::VectorXd> x, c, h;
  std::vector<Eigen::MatrixXd> targets, delta, G;  // delta (or K), G only when they vary
  double finalError = 0.0;  // max |position error| over the last second of the recorded loop
  double maxWallExcess = -1e300;  // arm-wall: max over samples of y_EE − wallY (m, from Simbody)
  // arm-wall: longest time (s) from the circle's return below the wall to the end effector's
  // return within 1e-3 m of the circle (for good: the last sample off by 1e-3 m or more, + dt).
  double maxRecovery = 0.0;
};

inline lp::HorizonLpSpec horizonSpec(const HorizonSettings& s, const lp::DiscreteModel& m,
                                     double umax, const Eigen::VectorXd& xmax) {
  lp::HorizonLpSpec spec;
  spec.horizon = s.horizon;
  spec.phi = m.phi.sparseView(0.0, 0.0);
  spec.delta = m.delta.sparseView(0.0, 0.0);
  spec.weights = s.weights;
  spec.terminalWeights = s.terminalWeights;
  spec.uLower = Eigen::VectorXd::Constant(m.delta.cols(), -umax);
  spec.uUpper = -spec.uLower;
  spec.xUpper = xmax;
  spec.xLower = -xmax;
  spec.softStateBoundWeight = s.softStateBoundWeight;
  return spec;
}

template <class Ref>
void horizonTargets(const Ref& ref, double t, double dtPred, Eigen::MatrixXd* targets) {
  Eigen::VectorXd xd;
  for (int j = 0; j < targets->cols(); ++j) {
    ref.evaluate(t + (j + 1) * dtPred, &xd);
    targets->col(j) = xd;
  }
}

inline HorizonTrace recordMassOffset(const HorizonSettings& s, int samples) {
  lp::DiscreteModel plant, m;
  Eigen::SparseMatrix<double> A(2, 2);
  A.insert(0, 1) = 1.0;
  const Eigen::MatrixXd B = Eigen::Vector2d(0.0, 1.0);
  lp::discretize(lp::Discretization::kZeroOrderHold, A, B, {}, kChainDt, &plant);
  lp::discretize(s.discretization, A, B, {}, s.dtPred, &m);
  HorizonTrace tr;
  tr.scenario = "mass-offset";
  tr.spec = horizonSpec(s, m, 10.0, Eigen::Vector2d(6.0, lp::kInf));
  lp::HorizonLp controller(tr.spec, lp::makeSolver("simplex"));
  const trajectories::SinusoidStack ref(trajectories::Sinusoid(5.0, 1.0), 2);
  Eigen::VectorXd x = Eigen::Vector2d(1.0, 5.0), u, xd;
  Eigen::MatrixXd targets(2, s.horizon);
  for (int k = 0; k <= samples; ++k) {
    const double t = k * kChainDt;
    horizonTargets(ref, t, s.dtPred, &targets);
    tr.x.push_back(x);
    tr.targets.push_back(targets);
    lp::HorizonSample sm;
    sm.x = &x;
    sm.targets = &targets;
    controller.solve(sm, &u);
    x = plant.phi * x + plant.delta * u;
    ref.evaluate(t + kChainDt, &xd);
    if (t + kChainDt > samples * kChainDt - 1.0) tr.finalError = std::max(tr.finalError, std::abs(x[0] - xd[0]));
  }
  return tr;
}

// The arm on the report's circle (arm-circle's weights and bounds), relinearised every sample.
inline HorizonTrace recordArm(const HorizonSettings& s, bool wall, int samples) {
  dynamics::TwoLinkArm plant;
  const trajectories::ArmGeometry geometry;
  trajectories::ArmCircleReference ref(trajectories::CircleSpec{}, geometry,
                                       trajectories::ElbowBranch::kPositive, 1e3);
  Eigen::VectorXd xd;
  ref.evaluate(0.0, &xd);
  const Eigen::Vector4d offset = wall ? Eigen::Vector4d::Zero() : Eigen::Vector4d(0.05, 0.05, 0, 0);
  plant.reset(xd + offset, 0.0);
  dynamics::LinearModel lm;
  plant.model(&lm);
  lp::DiscreteModel m;
  lp::discretize(s.discretization, lm.A, lm.B, lm.g, s.dtPred, &m);
  HorizonTrace tr;
  tr.scenario = wall ? "arm-wall" : "arm-offset";
  tr.timeVarying = true;
  tr.constrained = wall;
  tr.spec = horizonSpec(s, m, 50.0, Eigen::Vector4d::Constant(1e3));
  // Factored: Δ = Δ0 K⁻¹ with Δ0 the discretisation of B0 = [0; I] and K = (lower block of B)⁻¹.
  auto inputMap = [](const dynamics::LinearModel& l) -> Eigen::MatrixXd {
    return l.B.bottomRows(2).inverse();
  };
  if (s.factoredInputs) {
    lp::DiscreteModel basis;
    Eigen::MatrixXd B0 = Eigen::MatrixXd::Zero(4, 2);
    B0.bottomRows(2).setIdentity();
    lp::discretize(s.discretization, lm.A, B0, {}, s.dtPred, &basis);
    tr.spec.inputBasis = basis.delta.sparseView(0.0, 0.0);
    tr.spec.inputMap = inputMap(lm);
    tr.spec.delta = Eigen::SparseMatrix<double>();
  }
  Eigen::Matrix<double, 1, 4> gRow = Eigen::Matrix<double, 1, 4>::Zero();
  auto wallRow = [&](const Eigen::VectorXd& x, Eigen::VectorXd* h) {
    const Eigen::Vector2d q = x.head(2);
    const Eigen::Matrix2d J = trajectories::jacobian(geometry, q);
    gRow.head(2) = J.row(1);
    (*h)[0] = s.wallY - trajectories::forwardKinematics(geometry, q)[1] + J.row(1).dot(q);
  };
  Eigen::VectorXd h(1), u;
  if (wall) {
    wallRow(plant.state(), &h);
    tr.spec.constraints = Eigen::MatrixXd(gRow).sparseView(0.0, 0.0);
  }
  lp::HorizonLp controller(tr.spec, lp::makeSolver("simplex"));
  Eigen::MatrixXd targets(4, s.horizon);
  bool circleAbove = false;
  double exitTime = -1.0;
  for (int k = 0; k <= samples; ++k) {
    const double t = plant.time();
    const Eigen::VectorXd x = plant.state();
    plant.model(&lm);
    lp::discretize(s.discretization, lm.A, lm.B, lm.g, s.dtPred, &m);
    horizonTargets(ref, t, s.dtPred, &targets);
    controller.setPhi(m.phi);  // constant for the arm (A = [0 I; 0 0]); checked by setPhi
    if (s.factoredInputs) controller.setInputMap(inputMap(lm));
    else controller.setDelta(m.delta);
    tr.x.push_back(x);
    tr.targets.push_back(targets);
    tr.c.push_back(m.c);
    tr.delta.push_back(s.factoredInputs ? inputMap(lm) : m.delta);
    lp::HorizonSample sm;
    sm.x = &x;
    sm.targets = &targets;
    sm.c = &m.c;
    if (wall) {
      wallRow(x, &h);
      controller.setConstraintMatrix(gRow);
      tr.G.push_back(gRow);
      tr.h.push_back(h);
      sm.h = &h;
    }
    controller.solve(sm, &u);
    plant.step(u);
    if (wall) {
      const Eigen::Vector2d p = plant.endEffectorPosition(), pd = ref.endEffector(plant.time());
      tr.maxWallExcess = std::max(tr.maxWallExcess, p[1] - s.wallY);
      const bool above = pd[1] > s.wallY;
      if (!above && circleAbove) exitTime = plant.time();  // the circle comes back below
      circleAbove = above;
      if (!above && exitTime >= 0 && (p - pd).norm() >= 1e-3)
        tr.maxRecovery = std::max(tr.maxRecovery, plant.time() + kChainDt - exitTime);
    }
    ref.evaluate(plant.time(), &xd);
    if (plant.time() > samples * kChainDt - 1.0)
      tr.finalError = std::max(tr.finalError, (plant.state() - xd).head(2).cwiseAbs().maxCoeff());
  }
  return tr;
}

// Replays samples 1..S of tr `replays` times through fresh HorizonLps of the given solver
// (sample 0, the solve from the slack basis, untimed first), as bench::replayTrace does for the
// one-step LPs: per-sample minimum over the replays as the solver's cost.
inline ReplayCosts replayHorizon(const HorizonTrace& tr, const std::string& solver,
                                 int replays,
                                 const std::function<long()>& allocationCount = {}) {
  Eigen::VectorXd u;
  // LPCTL_BENCH_HORIZON_FT=1: the in-house simplex replays with Forrest–Tomlin updates (the trace
  // itself is recorded with the defaults, so both update methods solve the same LPs).
  lp::HorizonLpSpec spec = tr.spec;
  if (const char* v = std::getenv("LPCTL_BENCH_HORIZON_FT"))
    spec.solverOptions.forrestTomlinUpdates = std::atoi(v) != 0;
  return replayLoop(
      static_cast<int>(tr.x.size()) - 1, replays,
      [&] {
        return std::make_unique<lp::HorizonLp>(spec, lp::makeSolver(solver));
      },
      [&](lp::HorizonLp& lpm, int k) {
        if (tr.timeVarying) {
          if (lpm.factoredInputs()) lpm.setInputMap(tr.delta[k]);
          else lpm.setDelta(tr.delta[k]);
        }
        if (tr.constrained) lpm.setConstraintMatrix(tr.G[k]);
      },
      [&](lp::HorizonLp& lpm, int k) {
        lp::HorizonSample sm;
        sm.x = &tr.x[k];
        sm.targets = &tr.targets[k];
        sm.c = tr.c.empty() ? nullptr : &tr.c[k];
        sm.h = tr.h.empty() ? nullptr : &tr.h[k];
        const lp::HorizonSolution s = lpm.solve(sm, &u);
        return SampleCost{s.solveMicros, s.updateMicros, s.iterations, s.status};
      },
      allocationCount);
}

}  // namespace bench
