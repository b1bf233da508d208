// The LQR option group (app/control/LqrController.h): the report's baseline u = −K (x − x_d),
// K from the continuous Riccati equation of the plant's model at x_d(0), clipped at ±umax.
//
//   --lqr-q LIST   diagonal of Q, one entry >= 0 per state       1 (every state)
//   --lqr-r R      R (R = r I for r inputs), > 0                   1
//   --no-clip      do not clip u at ±umax                         clip on
//
// JSON parameters: lqr_q_diagonal, lqr_r, clip, lqr_gain (K, r × n rows).
#pragma once

#include "app/scenarios/ControllerOptions.h"

namespace app {

// Scenarios set their own defaults (ScenarioDescriptor::defaults); a one-entry default of --lqr-q
// stands for every state, a given --lqr-q needs exactly n entries.
const ControllerOptions& lqrControllerOptions();

}  // namespace app
