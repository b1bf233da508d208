#include "app/scenarios/Registry.h"

#include <stdexcept>

#include "app/scenarios/ControllerOptions.h"
#include "app/scenarios/EstimationOptions.h"
#include "app/scenarios/RunModeOptions.h"
#include "app/scenarios/SimulationOptions.h"

namespace app {

const std::vector<ScenarioDescriptor>& scenarios() {
#define LPCTL_LIST_SCENARIO(function) function(),
  static const std::vector<ScenarioDescriptor> all{LPCTL_SCENARIOS(LPCTL_LIST_SCENARIO)};
#undef LPCTL_LIST_SCENARIO
  return all;
}

const ScenarioDescriptor* findScenario(const std::string& name) {
  return findByName(scenarios(), name);
}

std::string scenarioNames() { return joinNames(scenarios()); }

std::vector<OptionSection> scenarioOptionSections(const ScenarioDescriptor& d) {
  std::vector<OptionSection> sections{{"Simulation options", simulationOptions(d)},
                                      {d.controller->title(), d.controller->options()},
                                      {"Disturbance, measurement and estimation options", estimationOptions()},
                                      {d.name + " options", d.options},
                                      {"Run mode options", runModeOptions()}};
  for (const auto& [name, text] : d.defaults) {
    bool found = false;
    for (OptionSection& s : sections)
      for (OptionSpec& o : s.options)
        if (o.name == name) {
          o.defaultText = text;
          found = true;
        }
    if (!found)
      throw std::logic_error("scenario " + d.name + ": default for --" + name +
                             ", which it does not have");
  }
  return sections;
}

std::vector<OptionSpec> scenarioOptions(const ScenarioDescriptor& d) {
  std::vector<OptionSpec> all;
  for (const OptionSection& s : scenarioOptionSections(d))
    all.insert(all.end(), s.options.begin(), s.options.end());
  return all;
}

}  // namespace app
