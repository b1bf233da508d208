// Scenario `mass-offset` (issue 10): the `mass` plant, reference and bounds (|u| <= 10 N,
// |x1| <= 6 m) started 1 m off the reference, x(0) = x_d(0) + [1, 0], under the receding-horizon
// LP. Why these defaults (bench_horizon_tuning, README "Receding horizon"): a pure L1 cost moves
// the offset only when the look-ahead sees that the velocity it costs pays back in position,
// roughly (H − 1)·w1·Δt_pred > w2; H = 50 at Δt_pred = dt = 1 ms with weights [10, 1] gives 0.49
// and leaves the offset untouched. Δt_pred = 10 ms makes the same 50 steps look 0.5 s ahead
// (4.9 > 1): the error is below 1e-3 m after 0.6 s; zoh because Euler's prediction of the
// position is off by Δt_pred²/2·u per step at that step. --horizon 1 is the report's one-step LP
// (the offset stays, and its prediction leaves |x1| <= 6 near t = pi/2: infeasible samples,
// reported).
#include "app/scenarios/LpControllerOptions.h"
#include "app/scenarios/Registry.h"

namespace app {

ScenarioDescriptor massOffsetScenario() {
  ScenarioDescriptor d = massScenario();
  d.name = "mass-offset";
  d.summary = "receding-horizon LP on the point mass started 1 m off the reference";
  d.defaults["x0-offset"] = "1,0";
  d.defaults["weights"] = "10,1";
  setHorizonDefaults(&d, "50", "0.01");
  return d;
}

}  // namespace app
