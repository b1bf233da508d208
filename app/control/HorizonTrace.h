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

}  // namespace app
