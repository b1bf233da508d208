// The LP-controller option group (app/control/LpController.h): the report's one-step LP.
//
//   --weights LIST      LP weights w_i >= 0, one per state                1 (every state)
//   --xmin LIST         lower state bounds on x̂(k+1), n entries or one    -inf
//   --xmax LIST         upper state bounds, n entries or one              inf
//   --formulation F     standard | compact                                compact
//   --solver S          simplex | glpk | clp (lp::availableSolvers)       simplex
//   --reference-at K    k | k+1: compare x̂(k+1) with x_d(k) or x_d(k+1)   k
//
// Scenarios set their own defaults (ScenarioDescriptor::defaults). The input bounds are ±umax
// (simulation group). A one-entry default of --weights stands for every state (the chain's n
// follows --order); a given --weights needs exactly n entries.
// A new option of this group: its OptionSpec in options(), its check and LpControllerSettings
// field in configure() (LpControllerOptions.cpp), its JSON entry in addParameters().
#pragma once

#include "app/scenarios/ControllerOptions.h"

namespace app {

const ControllerOptions& lpControllerOptions();

}  // namespace app
