// Shared by the benchmarks: closed loops recorded once as traces of per-sample LP data, so that
// every solver (and every replay) sees identical LPs.
//
// - Chain: the LP controller (in-house simplex, compact form, x_d(k) target, |u| ≤ 10, unit
//   weights, state bounds ±1e6) on the n-th order integrator chain following the stack of
//   5 sin/cos references, dt = 1 ms. Δ = e_n dt is constant.
// - Arm: lpctl arm-circle's defaults (weights 10, 10, 1, 1, |τ| ≤ 50 N·m, joint bounds ±1e3,
//   x_d(k)), relinearised from Simbody at every sample, so Δ = B(q) dt is recorded per sample.
#pragma once

#include <algorithm>
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include "app/control/LpController.h"
#include "app/studies/TraceReplay.h"
#include "dynamics/IntegratorChain.h"
#include "dynamics/TwoLinkArm.h"
#include "lp/simplex/Simplex.h"
#include "lp/solver/Solver.h"
#include "lp/tracking/TrackingLp.h"
#include "trajectories/Sinusoid.h"
#include "trajectories/TaskCircle.h"

namespace bench {

inline constexpr double kChainDt = 1e-3;    // s (every trace's sample time)
inline constexpr double kChainUmax = 10.0;  // input units

inline app::LpControllerSettings chainSettings(int n, const std::string& solver,
                                               lp::TrackingFormulation f) {
  app::LpControllerSettings s;
  s.weights = Eigen::VectorXd::Ones(n);
  s.uLower = Eigen::VectorXd::Constant(1, -kChainUmax);
  s.uUpper = Eigen::VectorXd::Constant(1, kChainUmax);
  s.xLower = Eigen::VectorXd::Constant(n, -1e6);
  s.xUpper = Eigen::VectorXd::Constant(n, 1e6);
  s.formulation = f;
  s.solver = solver;
  return s;
}

inline app::LpControllerSettings armSettings(const std::string& solver) {
  app::LpControllerSettings s;
  s.weights = Eigen::Vector4d(10, 10, 1, 1);
  s.uLower = Eigen::Vector2d(-50, -50);
  s.uUpper = Eigen::Vector2d(50, 50);
  s.xLower = Eigen::Vector4d::Constant(-1e3);
  s.xUpper = Eigen::Vector4d::Constant(1e3);
  s.solver = solver;
  return s;
}

// One plant's recorded sequence of tracking LPs: the fixed spec (Δ pattern and initial values,
// weights, bounds; compact form, callers may change it) and, per sample k = 0..S, p, the target
// and (time-varying plants) the Δ values in the pattern's storage order.
struct LpTrace {
  std::string plant;  // "chain" or "arm"
  int n = 0;
  lp::TrackingLpSpec spec;
  std::vector<Eigen::VectorXd> p, target;
  std::vector<std::vector<double>> deltaValues;  // empty for an LTI plant
};

// Runs plant + reference + an in-house LP controller for samples 0..samples and records the LPs.
template <class PlantT, class RefT>
LpTrace recordTrace(const std::string& name, PlantT& plant, const RefT& ref,
                    const app::LpControllerSettings& settings, bool timeVarying, int samples) {
  const int n = plant.numStates(), r = plant.numInputs();
  app::LpController c(settings, n, r);
  LpTrace t;
  t.plant = name;
  t.n = n;
  t.p.reserve(samples + 1);
  t.target.reserve(samples + 1);
  Eigen::VectorXd xd, u;
  ref.evaluate(0.0, &xd);
  plant.reset(xd, 0.0);
  dynamics::LinearModel model;
  for (int k = 0; k <= samples; ++k) {
    ref.evaluate(plant.time(), &xd);
    plant.model(&model);
    app::ControlInput in;
    in.t = plant.time();
    in.x = &plant.state();
    in.xd = &xd;
    in.xdNext = &xd;
    in.model = &model;
    in.dt = kChainDt;
    c.control(in, &u);
    if (k == 0) t.spec = c.trackingLp()->spec();  // the controller's own LP and Δ pattern
    t.p.push_back(c.lastFreeResponse());
    t.target.push_back(c.lastTarget());
    if (timeVarying) {  // the Δ values the controller wrote this sample, in storage order
      const Eigen::SparseMatrix<double> delta = c.trackingLp()->spec().delta;
      t.deltaValues.emplace_back(delta.valuePtr(), delta.valuePtr() + delta.nonZeros());
    }
    plant.step(u);
  }
  return t;
}

inline LpTrace recordChainTrace(int n, int samples) {
  dynamics::IntegratorChain plant(n);
  trajectories::SinusoidStack ref(trajectories::Sinusoid(5.0, 1.0), n);
  return recordTrace("chain", plant, ref,
                     chainSettings(n, "simplex", lp::TrackingFormulation::kCompact),
                     /*timeVarying=*/false, samples);
}

inline LpTrace recordArmTrace(int samples) {
  dynamics::TwoLinkArm plant;
  trajectories::ArmCircleReference ref(trajectories::CircleSpec{}, trajectories::ArmGeometry{},
                                       trajectories::ElbowBranch::kPositive, 6.283185307179586);
  return recordTrace("arm", plant, ref, armSettings("simplex"), /*timeVarying=*/true, samples);
}

// The replay loop and its costs: app/studies/TraceReplay.h (one implementation, shared with
// lpctl runtime-study and bench_horizon).
using app::ReplayCosts;
using app::SampleCost;
using app::replayLoop;

// Replays samples 1..S of tr `replays` times, each through a fresh lp::TrackingLp of the given
// solver and form (warm: from the held basis; cold: reload per sample). The LPs and the pivots
// are identical in every replay, so a sample's minimum over them is the solver's cost without
// what the operating system adds (on this VM a timer tick costs ~20 µs and lands in ~1 % of
// 10 µs windows). allocationCount, when given, is read around each timed call.
inline ReplayCosts replayTrace(const LpTrace& tr, const std::string& solver,
                               lp::TrackingFormulation form, bool warm, int samples, int replays,
                               const std::function<long()>& allocationCount = {}) {
  const int S = std::min(samples, static_cast<int>(tr.p.size()) - 1);
  lp::TrackingLpSpec spec = tr.spec;
  spec.formulation = form;
  Eigen::VectorXd u(spec.delta.cols());
  return replayLoop(
      S, replays,
      [&] {
        auto lpm = std::make_unique<lp::TrackingLp>(spec, lp::makeSolver(solver));
        lpm->setWarmStart(warm);
        return lpm;
      },
      [&](lp::TrackingLp& lpm, int k) {
        if (!tr.deltaValues.empty()) lpm.setDeltaValues(tr.deltaValues[k].data());
      },
      [&](lp::TrackingLp& lpm, int k) {
        const lp::TrackingSolution s = lpm.solve(tr.p[k], tr.target[k], &u);
        return SampleCost{s.solveMicros + s.loadMicros, s.updateMicros, s.iterations, s.status};
      },
      allocationCount);
}

}  // namespace bench
