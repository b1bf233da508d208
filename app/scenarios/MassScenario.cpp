// Scenario `mass`: the report's first experiment. A point mass (Simbody Slider), x = [position m,
// velocity m/s], u = force N, tracks [5 sin t, 5 cos t] under the LP controller with |u| <= 10 N
// and -6 <= x1 <= 6 m, -50 <= x2 <= 50 m/s.
#include <memory>

#include "app/scenarios/LpControllerOptions.h"
#include "app/scenarios/Registry.h"
#include "dynamics/PointMass.h"
#include "trajectories/Sinusoid.h"

namespace app {

ScenarioDescriptor massScenario() {
  ScenarioDescriptor d("mass", "LP controller on the point mass (the report's double integrator)",
                       "x = [position (m), velocity (m/s)], u = force (N); reference [5 sin t, 5 cos t]",
                       "N", lpControllerOptions());
  d.defaults = {{"umax", "10"}, {"weights", "1,1"}, {"xmin", "-6,-50"}, {"xmax", "6,50"}};

  OptionSpec mass{"mass", OptionKind::kNumber, "1", "kg", "point mass"};
  mass.rule = NumberRule::kPositive;
  mass.minNumber = dynamics::kMinPlantParameter;  // the plant's range, checked before it exists
  mass.maxNumber = dynamics::kMaxPlantParameter;
  d.options = {mass};

  d.shape = [](const OptionValues&) {
    PlantShape shape;
    shape.numStates = 2;
    shape.numInputs = 1;
    shape.stateUnits = {"m", "m/s"};
    shape.inputUnits = {"N"};
    return shape;
  };
  d.build = [](const OptionValues& v, const dynamics::IntegratorSettings& integrator, double) {
    ScenarioParts parts;
    parts.plant = std::make_unique<dynamics::PointMass>(v.number("mass"), integrator);
    parts.reference = std::make_unique<trajectories::SinusoidStack>(trajectories::Sinusoid(5.0, 1.0), 2);
    return parts;
  };
  d.parameters = [](const OptionValues& v) {
    return Json{{"mass_kg", v.number("mass")}, {"reference", "x_d = [5 sin t, 5 cos t] (m, m/s)"}};
  };
  return d;
}

}  // namespace app
