// Scenario `arm-offset` (issue 10): the `arm-circle` arm and circle started 0.05 rad off the
// reference in both joints, under the receding-horizon LP (relinearised every sample, factored
// inputs: app/control/HorizonController.h). Defaults (bench_horizon_tuning): H = 50 at
// Δt_pred = 10 ms (0.5 s look-ahead; the look-ahead rule (H − 1)·w_q·Δt_pred > w_q̇ gives 4.9 > 1),
// zoh, weights [10, 10, 1, 1]: joint errors below 1e-3 rad well within 3 s.
#include "app/scenarios/LpControllerOptions.h"
#include "app/scenarios/Registry.h"

namespace app {

ScenarioDescriptor armOffsetScenario() {
  ScenarioDescriptor d = armCircleScenario();
  d.name = "arm-offset";
  d.summary = "receding-horizon LP on the two-link arm started 0.05 rad off the circle's joints";
  d.defaults["x0-offset"] = "0.05,0.05,0,0";
  setHorizonDefaults(&d, "50", "0.01");
  return d;
}

}  // namespace app
