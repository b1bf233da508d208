// Scenario `mass-lqr`: the report's LQR baseline on the `mass` plant and reference:
// u = −K (x − x_d) with K from the continuous Riccati equation, Q = diag(10, 1), R = 0.1
// (K ≈ [10, 5.477]), clipped at ±umax.
#include "app/scenarios/LqrControllerOptions.h"
#include "app/scenarios/Registry.h"

namespace app {

ScenarioDescriptor massLqrScenario() {
  ScenarioDescriptor d = massScenario();
  d.name = "mass-lqr";
  d.summary = "LQR baseline u = -K (x - x_d) on the point mass, clipped at --umax";
  d.controller = &lqrControllerOptions();
  d.defaults = {{"umax", "10"}, {"lqr-q", "10,1"}, {"lqr-r", "0.1"}};
  return d;
}

}  // namespace app
