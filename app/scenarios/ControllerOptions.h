// app::ControllerOptions — the controller option group of a scenario: its options (with the
// scenario's defaults), the check of their values against the plant's sizes, and the controller
// they build. Two exist: the LP controller (app/scenarios/LpControllerOptions.h) and the LQR
// baseline (app/scenarios/LqrControllerOptions.h); a descriptor names one.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "app/cli/Options.h"
#include "app/control/Controller.h"
#include "app/output/RunJson.h"
#include "app/run/ClosedLoop.h"
#include "app/scenarios/ScenarioDescriptor.h"

namespace app {

// A checked controller configuration, built once the plant exists.
class ControllerBuilder {
 public:
  virtual ~ControllerBuilder() = default;
  // Builds the controller for `plant` following `reference` under `constraints` (may be null;
  // kept by the caller for the run) (the LQR linearises the plant at x_d(0) and rejects
  // constraints). Throws std::invalid_argument when no controller exists for these settings.
  virtual std::unique_ptr<Controller> build(dynamics::Plant& plant,
                                            const trajectories::Reference& reference,
                                            StateConstraints* constraints) = 0;
  // The controller's JSON `parameters` entries (after build()).
  virtual void addParameters(Json* parameters) const = 0;
  // What the closed loop does after a sample whose LP did not end optimal (--on-infeasible).
  virtual LpFailurePolicy lpFailurePolicy() const { return LpFailurePolicy::kHold; }
};

class ControllerOptions {
 public:
  ControllerOptions(std::string kind, bool solvesLp, std::string title)
      : kind_(std::move(kind)), solvesLp_(solvesLp), title_(std::move(title)) {}
  virtual ~ControllerOptions() = default;
  const std::string& kind() const { return kind_; }    // JSON "controller": "lp" | "lqr"
  bool solvesLp() const { return solvesLp_; }          // lp_* CSV columns, the JSON "lp" block
  const std::string& title() const { return title_; }  // the help section's title
  virtual std::vector<OptionSpec> options() const = 0;
  // Checks the values that depend on the plant (list lengths, bound order) and returns the
  // configuration. Throws std::invalid_argument naming the option and what was expected.
  virtual std::unique_ptr<ControllerBuilder> configure(const OptionValues& values,
                                                       const PlantShape& shape,
                                                       const std::vector<double>& inputBounds) const = 0;

 private:
  std::string kind_;
  bool solvesLp_;
  std::string title_;
};

// The spec of a per-state number list (--weights, --lqr-q): entries >= 0, one per state; a
// one-entry default stands for every state (see perStateOption).
OptionSpec perStateListSpec(const std::string& name, const std::string& defaultText, const std::string& help);

// The number list `option` as n entries, for the groups' per-state lists: a given list must have
// n entries (or one, if oneForAll); a one-entry default stands for every state, a default of
// another length gives its first n entries and repeats its last entry for the states past it
// (chain-long's "1e9,1e8,1e7,1e6,1e5" at any --order). Throws
// std::invalid_argument "--option must have n entries (what), got m".
Eigen::VectorXd perStateOption(const OptionValues& values, const std::string& option, int n,
                               bool oneForAll, const char* what);

}  // namespace app
