// app scenario registry — the list of simulation scenarios, and how to grow it.
//
// HOW TO ADD A SCENARIO (one new file plus one line in LPCTL_SCENARIOS below):
//   1. Write app/scenarios/FooScenario.cpp defining `ScenarioDescriptor fooScenario()` (see
//      app/scenarios/ScenarioDescriptor.h; MassScenario.cpp is the smallest example). A variant
//      of an existing plant starts from that descriptor and changes what differs, e.g.
//        ScenarioDescriptor massOffsetScenario() {
//          ScenarioDescriptor d = massScenario();
//          d.name = "mass-offset";
//          d.summary = "...";
//          d.defaults["x0-offset"] = "1,0";   // any group option's default, by name
//          return d;
//        }
//      (MassLqrScenario.cpp does this with another controller.) Its help, JSON `parameters` and
//      CSV columns follow from the descriptor; nothing else names the scenario.
//   2. Add X(fooScenario) to LPCTL_SCENARIOS (the order is `lpctl --help`'s).
//   The test ScenarioRegistry.EveryScenarioRunsAndDocumentsItsOptions then runs it briefly.
//
// HOW TO ADD AN OPTION
//   - Of one scenario (its plant or reference): an OptionSpec in the descriptor's `options`
//     (kind, default as text, unit, help, rule: app/cli/Options.h), read with
//     values.number("name") etc. in its build/parameters functions, and a JSON parameter there.
//   - Shared by many scenarios: add it to its group: the simulation group
//     (app/scenarios/SimulationOptions.h), the LP controller (LpControllerOptions.h) or the LQR
//     (LqrControllerOptions.h); each header says which four places. A scenario changes a group
//     option's default with `defaults["name"] = "text"`.
//   - A new group (e.g. estimation: --disturbance, --measure, --noise-std, ...): a file pair like
//     SimulationOptions with its OptionSpecs, settings, checks and JSON entries, listed by
//     scenarioOptionSections() below and read in app/run/RunScenario.cpp.
//   The help text is generated from the OptionSpecs, so every default shown is the one used.
//
// HOW TO ADD A CSV COLUMN
//   Name it in app/output/CsvColumns.h and record it with an app::SampleColumns
//   (app/run/SampleColumns.h) that the descriptor's build() returns in ScenarioParts::columns (or
//   a group adds); the header, the rows and the plot reader follow. See EndEffectorColumns in
//   ArmCircleScenario.cpp.
#pragma once

#include <string>
#include <vector>

#include "app/cli/Options.h"
#include "app/scenarios/ScenarioDescriptor.h"

// Every scenario, one line each, in `lpctl --help` order: X(function defining its descriptor).
#define LPCTL_SCENARIOS(X) \
  X(massScenario)          \
  X(massLqrScenario)       \
  X(chainScenario)         \
  X(armCircleScenario)     \
  X(massOffsetScenario)    \
  X(armOffsetScenario)     \
  X(armWallScenario)       \
  X(chainLongScenario)     \
  X(robotScenario)         \
  X(ur5CircleScenario)     \
  X(cartpoleBalanceScenario) \
  /* add scenarios above this line */

namespace app {

#define LPCTL_DECLARE_SCENARIO(function) ScenarioDescriptor function();
LPCTL_SCENARIOS(LPCTL_DECLARE_SCENARIO)
#undef LPCTL_DECLARE_SCENARIO

// The registered scenarios, in help order (built once).
const std::vector<ScenarioDescriptor>& scenarios();
// The scenario named `name`, or nullptr.
const ScenarioDescriptor* findScenario(const std::string& name);
// "mass, mass-lqr, chain, arm-circle".
std::string scenarioNames();

// A scenario's options as the help lists them: the simulation group, the controller group, the
// scenario's own; group defaults replaced by the descriptor's `defaults`. Throws std::logic_error
// if `defaults` names an option the scenario does not have.
std::vector<OptionSection> scenarioOptionSections(const ScenarioDescriptor& scenario);
// The same, flattened: every option with its kind, default, unit (what a sweep lists).
std::vector<OptionSpec> scenarioOptions(const ScenarioDescriptor& scenario);

}  // namespace app
