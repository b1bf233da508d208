// app::HorizonTrace — the per-sample data a HorizonController hands to its lp::HorizonLp over a
// run (recorded on request: HorizonController::recordTrace), so that other solvers can solve the
// same sequence of LPs (replayHorizonTrace, app/studies/RuntimeStudy.h). Recording allocates;
// it is for studies, not for the timed control loop of a normal run.
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "lp/tracking/HorizonLp.h"

namespace app {

struct HorizonTrace {
  lp::HorizonLpSpec spec;    // construction data (initial Φ, Δ or K, G)
  bool factored = false;     // model[k] is K (setInputMap) rather than Δ (setDelta)
  bool constrained = false;  // G[k], h[k] given
  // Per sample k: Φ (set when it changed: empty otherwise), the input model, the sample data.
  std::vector<Eigen::MatrixXd> phi, model, G, targets;
  std::vector<Eigen::VectorXd> x, c, h;
};

// Sends sample k's model data to lpm as HorizonController::control() did before its solve: Φ
// when it changed, then K (factored inputs) or Δ, then G when constrained. 0 <= k < x.size().
inline void applyTraceModel(const HorizonTrace& tr, int k, lp::HorizonLp* lpm) {
  if (tr.phi[k].size() > 0) lpm->setPhi(tr.phi[k]);
  if (tr.factored) lpm->setInputMap(tr.model[k]);
  else lpm->setDelta(tr.model[k]);
  if (tr.constrained) lpm->setConstraintMatrix(tr.G[k]);
}

// Sample k's per-sample data (x, targets, c, h) as the HorizonSample control() solved; its
// pointers point into tr, so it is valid while tr lives unchanged.
inline lp::HorizonSample traceSample(const HorizonTrace& tr, int k) {
  lp::HorizonSample sample;
  sample.x = &tr.x[k];
  sample.targets = &tr.targets[k];
  sample.c = &tr.c[k];
  if (tr.constrained) sample.h = &tr.h[k];
  return sample;
}

}  // namespace app
