// The LP-controller option group (app/control/LpController.h): the report's one-step LP.
//
//   --weights LIST      LP weights w_i >= 0, one per state                1 (every state)
//   --xmin LIST         lower state bounds on x̂(k+1), n entries or one    -inf
//   --xmax LIST         upper state bounds, n entries or one              inf
//   --formulation F     standard | compact                                compact
//   --solver S          simplex | glpk | clp (lp::availableSolvers)       simplex
//   --reference-at K    k | k+1: compare x̂(k+1) with x_d(k) or x_d(k+1)   k
//   --horizon H         prediction horizon, 1..200                         1
//   --terminal-weight L extra weights on x̂(H), per state                  0
//   --input-weight R    L1 weight on |u(k+j)|                              0
//   --rate-weight S     L1 weight on |u(k+j) − u(k+j−1)|                   0
//   --prediction-dt S   prediction step, s                                 --dt
//   --discretization D  euler | zoh                                        euler
//   --soft-state-bounds W  0 = hard state bounds; W > 0 = L1-penalised     0
//   --on-infeasible P   hold | stop | soft: a sample whose LP is not       hold
//                       optimal holds the previous input and goes on, or ends the run
//                       (app/run/ClosedLoop.h); soft (fall back to the soft-bounded LP's input)
//                       is refused with exit 2 until that fallback is wired (the horizon LP's
//                       soft bounds, --soft-state-bounds W > 0, are available as its own mode)
//
// Which LP (issue 10): --horizon 1 with none of the six horizon options given and no state
// constraints in the scenario runs the report's one-step LP (app/control/LpController.h, every
// existing CSV unchanged); H > 1, a horizon option given on the command line (its scenario
// default does not count) or a scenario with constraints (arm-wall) runs the receding-horizon
// LP (app/control/HorizonController.h), at H = 1 too. At H = 1 a horizon option not given takes
// the one-step value (weights 0, Δt_pred = dt, euler, hard bounds), whatever the scenario's
// default for its own horizon: `arm-wall --horizon 1` predicts as the report does, which cannot
// see the wall coming. The JSON parameters gain the horizon entries only with the horizon LP.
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

// The receding-horizon defaults of issue 10's scenarios: --horizon H, --prediction-dt
// predictionDt (s, as text), --discretization zoh and --reference-at k+1 (the targets are the
// reference at the predicted states' times).
void setHorizonDefaults(ScenarioDescriptor* d, const char* horizon, const char* predictionDt);

}  // namespace app
