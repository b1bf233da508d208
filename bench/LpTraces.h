// Shared by the benchmarks: closed loops recorded once as traces of per-sample LP data, so that
// every solver (and every replay) sees identical LPs.
//
// - Chain: the LP controller (in-house simplex, compact form, x_d(k) target, |u| ≤ 10, unit
//   weights, state bounds ±1e6) on the n-th order integrator chain following the stack of
//   5 sin/cos references, dt = 1 ms. Δ = e_n dt is constant.
// - Arm: lpctl arm-circle's defaults (weights 10, 10, 1, 1, |τ| ≤ 50 N·m, joint bounds ±1e3,
//   x_d(k)), relinearised from Simbody at every sample, so Δ = B(q) dt is recorded per sample.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include "app/LpController.h"
#include "dynamics/IntegratorChain.h"
#include "dynamics/TwoLinkArm.h"
#include "lp/TrackingLp.h"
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

// The controller's LP data as LpController builds it: Δ = B dt on the whole rows of B that are
// non-zero (see app/LpController.cpp).
inline lp::TrackingLpSpec specOf(const app::LpControllerSettings& s, const Eigen::MatrixXd& B,
                                 double dt) {
  std::vector<Eigen::Triplet<double>> entries;
  for (int j = 0; j < B.cols(); ++j)
    for (int i = 0; i < B.rows(); ++i)
      if (B.row(i).cwiseAbs().maxCoeff() != 0.0) entries.emplace_back(i, j, B(i, j) * dt);
  lp::TrackingLpSpec spec;
  spec.formulation = lp::TrackingFormulation::kCompact;
  spec.delta.resize(B.rows(), B.cols());
  spec.delta.setFromTriplets(entries.begin(), entries.end());
  spec.delta.makeCompressed();
  spec.weights = s.weights;
  spec.uLower = s.uLower;
  spec.uUpper = s.uUpper;
  spec.xLower = s.xLower;
  spec.xUpper = s.xUpper;
  return spec;
}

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
    if (k == 0) t.spec = specOf(settings, model.B, kChainDt);
    t.p.push_back(c.lastFreeResponse());
    t.target.push_back(c.lastTarget());
    if (timeVarying) {
      std::vector<double> values;
      values.reserve(t.spec.delta.nonZeros());
      for (int j = 0; j < t.spec.delta.outerSize(); ++j)
        for (Eigen::SparseMatrix<double>::InnerIterator it(t.spec.delta, j); it; ++it)
          values.push_back(model.B(it.row(), j) * kChainDt);
      t.deltaValues.push_back(std::move(values));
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

}  // namespace bench
