// app::HorizonController — the receding-horizon L1 tracking controller (issue 10) on lp::HorizonLp.
//
// Each sample k, from the plant's continuous model at x(k) (ẋ ≈ A x + B u + g, held over the
// horizon: the arm is relinearised every sample) it forms the prediction model over one
// prediction step Δt_pred (--prediction-dt, default the sample time dt) with --discretization
// (euler | zoh: lp::discretize), x̂(j+1) = Φ x̂(j) + Δ u(j) + c, with Φ and Γ = ∫₀^Δt_pred e^{Aτ} dτ
// computed once (A is constant for the relinearised models; a changed A, a robot's Taylor
// model, is re-discretised every sample in held storage: lp::Discretizer) and Δ = Γ B, c = Γ g
// per sample. The targets are the reference at the predicted
// states' times, t(j) = x_d(t_k + (j − 1 + δ)·Δt_pred), j = 1..H (δ = 0 for --reference-at k,
// 1 for k+1), read through a memo keyed by the exact time (trajectories::ReferenceMemo: most
// of the H times were evaluated bit for bit at an earlier sample; before it, the last
// Δt_pred / dt samples' targets are kept and column j taken from column j + 1 of the sample that
// many before when its time is bitwise this one: issue 20, fifth round, arm-wall's memo 5.7 k ->
// 3.6 k instructions a sample with its misses' evaluations), and G x̂(j) ≤ h (StateConstraints, e.g. the arm's wall) is evaluated at x(k). The
// LP's first input u(0) is applied; its tie-break is HorizonLp's (least |u(0)| among optima).
//
// Factored inputs (factoredInputs, the arm): B = [0; K⁻¹] with K = H(q) the mass matrix changing
// every sample; the LP then carries a = K⁻¹ u with the fixed input basis Γ [0; I] and the torque
// box as rows α ≤ K a ≤ β, so only rows whose logical is basic change (lp::HorizonLpSpec). Needs
// inputWeight = rateWeight = 0 (else Δ = Γ B is used directly).
// K for r = 2 (the arm) comes from app::inverse2x2AsPartialPivLu, Eigen's PartialPivLU and
// solve(I) operations for that size without its dynamic-size LU (bitwise: TestSmallInverse;
// 2.0 k -> ~0.1 k instructions a sample); r > 2 (the UR5) takes Eigen's held LU.
//
// With horizon = 1, euler, Δt_pred = dt and no constraints the LP is the report's one-step LP
// (lp::TrackingLp's compact form with the same tie-break): the tests check that both controllers
// apply the same u. A failed LP is reported in ControlStats (status), u then holds the previous
// input (lp::HorizonLp's policy; the closed loop holds it too).
#pragma once

#include <memory>
#include <string>

#include <Eigen/Dense>

#include "app/control/Controller.h"
#include "app/control/HorizonTrace.h"
#include "app/control/LpController.h"
#include "app/control/StateConstraints.h"
#include "lp/tracking/Discretization.h"
#include "lp/tracking/HorizonLp.h"
#include "trajectories/Reference.h"

namespace app {

struct HorizonControllerSettings {
  // Weights, input and state bounds, solver, reference-at, warm start (formulation: unused).
  LpControllerSettings base;
  int horizon = 1;                  // H, 1..lp::kMaxHorizon
  Eigen::VectorXd terminalWeights;  // n, on x̂(H) (empty: none)
  double inputWeight = 0.0;         // R, on Σ|u(j)|
  double rateWeight = 0.0;          // S, on Σ|u(j) − u(j−1)|
  double predictionDt = 0.0;        // s; 0 = the sample time
  lp::Discretization discretization = lp::Discretization::kEuler;
  double softStateBoundWeight = 0.0;  // W > 0: state bounds and G rows L1-penalised
  bool factoredInputs = false;        // see the header
  // A changes with the state in its values (a robot's model: damping, the Taylor model): Φ's
  // pattern in the LP is then the structural one of e^{A Δt} for A's sparsity pattern (the
  // reachability closure of I + pattern(A)), since an entry of Φ that is zero at the first sample
  // (e.g. a joint at rest that nothing depends on yet) may not be later. Off: Φ's pattern is
  // that of its first sample's values (every existing scenario's LP, unchanged).
  bool structuralPhiPattern = false;
};

class HorizonController final : public Controller {
 public:
  // `reference` and `constraints` (may be null) must outlive the controller. Throws
  // std::invalid_argument on sizes < 1, H outside 1..lp::kMaxHorizon, a negative or non-finite
  // prediction step, an unknown solver; the LP's own checks (lp::HorizonLp) run at the first
  // control() call.
  HorizonController(const HorizonControllerSettings& settings, int numStates, int numInputs,
                    const trajectories::Reference& reference, StateConstraints* constraints);
  ~HorizonController() override;
  std::string name() const override { return "lp-horizon"; }
  // ControlStats::solveMicros: the solver's solve (plus the reload in cold mode), µs.
  ControlStats control(const ControlInput& in, Eigen::VectorXd* u) override;
  void interruptSolvesWith(const volatile std::sig_atomic_t* flag) override;

  // Records every later sample's LP data into *trace (null: stop); allocates per sample.
  void recordTrace(HorizonTrace* trace);

  // After the first control() call (null / default before).
  const lp::HorizonLp* horizonLp() const;
  const lp::HorizonSolution& lastSolution() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace app
