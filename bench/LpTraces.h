// Shared by the benchmarks: the chain closed loop recorded once as a trace of per-sample LP data,
// so that every solver (and every replay) sees identical LPs.
//
// The trace is the LP controller (in-house simplex, compact form, x_d(k) target, |u| ≤ 10,
// unit weights, state bounds ±1e6) on the n-th order integrator chain following the stack of
// 5 sin/cos references, dt = 1 ms, for samples 0..samples.
#pragma once

#include <vector>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include "app/LpController.h"
#include "dynamics/IntegratorChain.h"
#include "lp/TrackingLp.h"
#include "trajectories/Sinusoid.h"

namespace bench {

inline constexpr double kChainDt = 1e-3;    // s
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

// The tracking LP of the chain's controller (Δ = e_n dt), for replays through lp::TrackingLp.
inline lp::TrackingLpSpec chainSpec(int n, lp::TrackingFormulation form) {
  lp::TrackingLpSpec spec;
  spec.formulation = form;
  spec.delta.resize(n, 1);
  spec.delta.insert(n - 1, 0) = kChainDt;
  spec.delta.makeCompressed();
  spec.weights = Eigen::VectorXd::Ones(n);
  spec.uLower = Eigen::VectorXd::Constant(1, -kChainUmax);
  spec.uUpper = Eigen::VectorXd::Constant(1, kChainUmax);
  spec.xLower = Eigen::VectorXd::Constant(n, -1e6);
  spec.xUpper = Eigen::VectorXd::Constant(n, 1e6);
  return spec;
}

struct ChainTrace {
  std::vector<Eigen::VectorXd> p, target;  // free response and target, samples 0..S
};

inline ChainTrace recordChainTrace(int n, int samples) {
  dynamics::IntegratorChain plant(n);
  trajectories::SinusoidStack ref(trajectories::Sinusoid(5.0, 1.0), n);
  app::LpController c(chainSettings(n, "simplex", lp::TrackingFormulation::kCompact), n, 1);
  ChainTrace tr;
  tr.p.reserve(samples + 1);
  tr.target.reserve(samples + 1);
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
    tr.p.push_back(c.lastFreeResponse());
    tr.target.push_back(c.lastTarget());
    plant.step(u);
  }
  return tr;
}

}  // namespace bench
