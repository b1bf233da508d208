// app::LpController — the report's one-step LP tracking controller (shared/method.md).
//
// Each sample: from the plant's continuous model at x(k) (ẋ ≈ A x + B u + g) it forms
// Φ = I + A dt, Δ = B dt and the free response p = Φ x(k) + g dt, updates the TrackingLp in place
// and solves it warm from the previous sample's basis with the configured solver (in-house simplex
// by default). u(k) is the LP's input, chosen among several optimal inputs by TrackingLp's
// documented tie-break (least |u|). A failed LP is reported in ControlStats, never hidden; u then
// holds the previous sample's input and the next sample starts from the slack basis.
#pragma once

#include <memory>
#include <string>

#include <Eigen/Dense>

#include "app/control/Controller.h"
#include "lp/tracking/TrackingLp.h"

namespace app {

// --lp-time-limit's default (s): far above any solve of the shipped scenarios' defaults (all
// below 1 s; chain --order 1000 --horizon 50's cold first sample takes 16 s), far below "hangs".
inline constexpr double kDefaultLpTimeLimitSeconds = 60.0;

struct LpControllerSettings {
  Eigen::VectorXd weights;          // n, w_i ≥ 0
  Eigen::VectorXd uLower, uUpper;   // r, input bounds α ≤ u ≤ β
  Eigen::VectorXd xLower, xUpper;   // n, state bounds θ ≤ x̂(k+1) ≤ λ (may be ±inf)
  lp::TrackingFormulation formulation = lp::TrackingFormulation::kCompact;
  // false: compare the prediction with x_d(k) as the report does; true: with x_d(k+1).
  bool referenceAtNextSample = false;
  std::string solver = "simplex";   // lp::makeSolver name
  // true: warm start from the solver's held basis (default). false: a fresh problem loaded and
  // solved from the slack basis every sample, as the report did (runtime study, benchmarks).
  bool warmStart = true;
  // Wall-clock bound on one sample's LP solve (s, > 0). A solve that reaches it ends with
  // lp::Status::kTimeLimit, and the closed loop ends the run there (exit 4): no setting hangs in
  // one sample (a cold chain --order 1000 --horizon 200 LP takes minutes).
  double lpTimeLimitSeconds = kDefaultLpTimeLimitSeconds;
};

class LpController final : public Controller {
 public:
  // Throws std::invalid_argument on numStates or numInputs < 1 and on an unknown solver name. The
  // settings themselves (sizes, weights, bound order) are lp::TrackingLp's preconditions: it
  // checks them, naming the field, when the LP is built at the first control() call.
  LpController(const LpControllerSettings& settings, int numStates, int numInputs);
  ~LpController() override;
  std::string name() const override { return "lp"; }
  // Each sample: p = x + dt (A x + g) (sparse A, no allocation), Δ = B dt on the pattern of B's
  // rows that were non-zero at the first sample (the LP is built then); Δ is pushed to the LP
  // only when B changed (LTI plants: never after the first sample). A later non-zero of B outside
  // that pattern rebuilds the LP (counted by structureRebuilds()). Target: x_d(k), or x_d(k+1)
  // with referenceAtNextSample. Throws std::invalid_argument on missing or mis-sized inputs (x,
  // the model, dt here; p and the target in lp::TrackingLp) and, at the first call, on settings
  // lp::TrackingLp rejects.
  // ControlStats::solveMicros is the solve time; in cold mode (warmStart = false) it includes
  // loading the fresh problem.
  ControlStats control(const ControlInput& in, Eigen::VectorXd* u) override;
  void interruptSolvesWith(const volatile std::sig_atomic_t* flag) override;

  // Introspection for reports and benchmarks (valid after the first control() call; before it
  // trackingLp() is null and the vectors are zero).
  const lp::TrackingLp* trackingLp() const;
  const lp::TrackingSolution& lastSolution() const;
  const Eigen::VectorXd& lastFreeResponse() const;  // p of the last sample (n)
  const Eigen::VectorXd& lastTarget() const;        // x_t of the last sample (n)
  int structureRebuilds() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace app
