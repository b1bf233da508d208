// Scenario `chain`: the n-th order integrator chain x^(n) = u, x = [x, x', ..., x^(n-1)], tracking
// x_d,i = (i-1)-th derivative of 5 sin t under the LP controller; weights 1, bounds ±1e6 (loose),
// |u| <= 10. The order n (--order, 400) is the report's runtime parameter.
#include <memory>
#include <string>
#include <vector>

#include "app/scenarios/LpControllerOptions.h"
#include "app/scenarios/Registry.h"
#include "dynamics/IntegratorChain.h"
#include "trajectories/Sinusoid.h"

namespace app {

ScenarioDescriptor chainScenario() {
  ScenarioDescriptor d("chain", "LP controller on the n-th order integrator chain x^(n) = u",
                       "x = [x, x', ..., x^(n-1)] (state units), u = x^(n) (input units); "
                       "reference x_d,i = (i-1)-th derivative of 5 sin t",
                       "input units", lpControllerOptions());
  d.defaults = {{"umax", "10"}, {"xmin", "-1e6"}, {"xmax", "1e6"}};

  OptionSpec order{"order", OptionKind::kInteger, "400", "", "chain order n (number of states)"};
  order.min = 1;
  order.max = dynamics::IntegratorChain::kMaxOrder;
  order.valueName = "N";
  d.options = {order};

  d.shape = [](const OptionValues& v) {
    const int n = static_cast<int>(v.integer("order"));
    PlantShape shape;
    shape.numStates = n;
    shape.numInputs = 1;
    shape.stateUnits.assign(static_cast<size_t>(n), "state units");
    shape.inputUnits = {"input units"};
    return shape;
  };
  d.build = [](const OptionValues& v, const dynamics::IntegratorSettings& integrator, double) {
    const int n = static_cast<int>(v.integer("order"));
    ScenarioParts parts;
    parts.reference = std::make_unique<trajectories::SinusoidStack>(trajectories::Sinusoid(5.0, 1.0), n);
    parts.plant = std::make_unique<dynamics::IntegratorChain>(n, integrator);
    return parts;
  };
  d.parameters = [](const OptionValues& v) {
    return Json{{"order", v.integer("order")}, {"reference", "x_d,i = (i-1)-th derivative of 5 sin t"}};
  };
  return d;
}

}  // namespace app
