// app::ScenarioDescriptor — everything that makes one simulation scenario, in one place: its
// name and help, the defaults it gives the shared option groups, its own options (plant and
// reference) with defaults, units and help, how it builds the plant, the reference and its extra
// CSV columns, and its JSON parameters. The CLI, the help text, the JSON `parameters`, the CSV
// header and runScenario() all read the descriptor; nothing else names a scenario.
//
// A run's options are the simulation group (app/scenarios/SimulationOptions.h), the controller
// group the descriptor names (LP: app/scenarios/LpControllerOptions.h, LQR:
// app/scenarios/LqrControllerOptions.h), then the descriptor's own `options`. How to add a
// scenario, an option or a column: app/scenarios/Registry.h.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "app/cli/Options.h"
#include "app/control/Controller.h"
#include "app/control/StateConstraints.h"
#include "app/output/RunJson.h"
#include "app/run/SampleColumns.h"
#include "dynamics/Plant.h"
#include "trajectories/Reference.h"

namespace app {

class ControllerOptions;

// Sizes and units of a scenario's plant for given option values (the chain's n is --order).
struct PlantShape {
  int numStates = 0;                     // n
  int numInputs = 0;                     // r
  std::vector<std::string> stateUnits;   // n units for the JSON and the summary line ("m", "rad/s")
  std::vector<std::string> inputUnits;   // r units ("N", "N·m")
  // B = [0; K⁻¹] with K changing every sample (the arm's mass matrix): the horizon controller
  // then predicts with factored inputs (app/control/HorizonController.h).
  bool factoredInputs = false;
  // The position states, x_1..x_p (p = numPositions): what `--measure positions` measures (x1
  // for the mass and the chain, q = [θ1, θ2] for the arm).
  int numPositions = 1;
  // The model (A, B, g) changes with the state (the arm, robots): a Kalman filter then
  // propagates its covariance with the model at x̂ every sample (time-varying gain).
  bool stateDependentModel = false;
  // Bounds that come with the plant's model (a URDF's limits, issue 19), used where the option
  // is not given: the input bound per input (|u_i| <= inputBounds[i]; +inf: none) for --umax of
  // a descriptor with umaxPerInput, and the state bounds for --xmin / --xmax (n entries each, or
  // empty: the option's default). `inputBoundSource[i]` names where input i's bound comes from
  // (e.g. "joint 'shoulder' effort limit"), for the message when it is missing.
  std::vector<double> inputBounds;
  std::vector<std::string> inputBoundSource;
  std::vector<double> stateLower, stateUpper;
  // The LP weights where --weights is not given (n entries; empty: the option's default), e.g.
  // a robot's 10 per joint position and 1 per joint speed whatever its joint count.
  std::vector<double> defaultWeights;
};

// What build() makes for one run. The columns may refer to the plant and the reference (they are
// destroyed first).
struct ScenarioParts {
  std::unique_ptr<dynamics::Plant> plant;
  std::unique_ptr<trajectories::Reference> reference;
  std::vector<std::unique_ptr<SampleColumns>> columns;  // extra CSV columns, in CSV order
  // Linear constraints G x̂ ≤ h on predicted states (the arm's wall), or null. They make the LP
  // controller a horizon controller (also at --horizon 1, where they show as infeasible LPs).
  std::unique_ptr<StateConstraints> constraints;
  // A controller that replaces the descriptor's controller group for this run (`robot
  // --controller open-loop`), or null; `controllerKind` is then the JSON's "controller".
  std::unique_ptr<Controller> controller;
  std::string controllerKind;
};

struct ScenarioDescriptor {
  ScenarioDescriptor() = default;
  ScenarioDescriptor(std::string name_, std::string summary_, std::string states_,
                     std::string inputUnit_, const ControllerOptions& controller_)
      : name(std::move(name_)), summary(std::move(summary_)), states(std::move(states_)),
        inputUnit(std::move(inputUnit_)), controller(&controller_) {}

  std::string name;     // the command (lpctl NAME) and the default output name
  std::string summary;  // one line: lpctl --help and the head of lpctl NAME --help
  std::string states;   // one line for the help: what x and u are, with units
  std::string inputUnit;  // the unit of u and --umax as the help shows it (ASCII: "N m")
  // The controller group: &lpControllerOptions() or &lqrControllerOptions().
  const ControllerOptions* controller = nullptr;
  // This scenario's defaults for options of the groups (or of its own), by option name, as the
  // text a user would give: {"umax", "50"}, {"weights", "10,10,1,1"}. The help shows them.
  std::map<std::string, std::string> defaults;
  std::vector<OptionSpec> options;  // the scenario's own options (plant, reference), help order
  // --umax takes one value or one per input, and its default is the model's (PlantShape::
  // inputBounds); otherwise --umax is one number for every input.
  bool umaxPerInput = false;

  // n, r and units for the parsed values (all options of the scenario, defaults filled in).
  std::function<PlantShape(const OptionValues&)> shape;
  // Plant (integrated with `integrator`), reference over [0, duration] s, extra columns. Throws
  // std::invalid_argument naming the options when the values cannot make a run (e.g. a circle
  // the arm cannot follow).
  std::function<ScenarioParts(const OptionValues&, const dynamics::IntegratorSettings& integrator,
                              double duration)>
      build;
  // The plant's and the reference's entries of the JSON `parameters` (after the simulation
  // group's, before the controller's), in order, e.g. {"mass_kg": 1, "reference": "..."}.
  std::function<Json(const OptionValues&)> parameters;
};

}  // namespace app
