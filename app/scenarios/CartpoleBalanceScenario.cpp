// Scenario `cartpole-balance` (issue 19): `robot` on models/cartpole.urdf, the cart on a
// prismatic joint (actuated, |F| <= 20 N), the pole on a passive revolute joint (angle 0 upright)
// started 0.2 rad from upright at rest; the LP holds the upright posture with the cart within
// ±0.5 m (a state bound). The one-step LP (--horizon 1) cannot balance it: its prediction of the
// positions does not depend on u.
#include "app/scenarios/LpControllerOptions.h"
#include "app/scenarios/Registry.h"

namespace app {

ScenarioDescriptor cartpoleBalanceScenario() {
  ScenarioDescriptor d = robotScenario();
  d.name = "cartpole-balance";
  d.summary = "receding-horizon LP balancing the cart-pole (models/cartpole.urdf) from 0.2 rad, cart within +-0.5 m";
  d.defaults["urdf"] = "models/cartpole.urdf";
  d.defaults["x0-offset"] = "0,0.2,0,0";
  d.defaults["xmin"] = "-0.5,-inf,-inf,-inf";
  d.defaults["xmax"] = "0.5,inf,inf,inf";
  d.defaults["duration"] = "5";
  // The report's relinearised model has no d(q'')/dq: its cart-pole is not controllable (cart and
  // pole accelerations are both proportional to the one force), so the LP can right the pole but
  // not stop the cart. The Taylor model carries gravity's stiffness of the pole.
  d.defaults["linearization"] = "taylor";
  setHorizonDefaults(&d, "20", "0.05");
  return d;
}

}  // namespace app
