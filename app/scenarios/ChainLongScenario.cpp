// Scenario `chain-long` (issue 10): the integrator chain at order 10 over 60 s. The report's
// one-step LP steers only x_n (the top derivative); the lower states are its integrals,
// uncontrolled, and drift polynomially: `lpctl chain --order 10 --duration 60` ends with an x1
// error of ~2e7 and infeasible LPs from t ~ 41 s. The receding-horizon defaults keep every state
// within 1e-2 of its reference for the whole run (bench_horizon_tuning: max 1.7e-3): H = 20
// steps of Δt_pred = 50 ms (1 s look-ahead: the lower states need time to respond to u), zoh
// (Euler's Δ = B Δt_pred has no path from u to the lower states within one step), weight 1 on
// every state and terminal weights 1e9, 1e8, 1e7, 1e6 on x̂1..x̂4(H) and 1e5 on the others.
//
// Why graded terminal weights (the drift fixed in session 6): the LP is homogeneous in a
// deviation from the reference, so for each lower state it either corrects a deviation or leaves
// it, whatever its size. Removing a deviation δ of x1 within 1 s through ten integrators needs an
// input excursion of roughly 1e6·δ (a rest-to-rest estimate for ten integrators), whose cost in the
// upper states' errors exceeded the 1e5·δ terminal + 20·δ stage cost of keeping δ: with a flat
// terminal weight 1e5 the plan left x1 and x2 uncorrected, the small mean residual of x3
// (~3e-7, the 50 ms hold's mismatch) integrated twice, and the x1 error grew ~t² (2.6e-4 at 50 s,
// 1.4e-3 at 100 s, 2.8e-2 at 400 s). A flat 1e7 corrects x1 but makes the plan chatter (x10
// error 1.1, |u| at its bound); 1e7 on x1 alone or 1e7, 1e6 still drift. The grading below keeps
// every state flat (x1 1.4e-10 from 1 s to 400 s; README "The chain over a long run").
#include "app/scenarios/LpControllerOptions.h"
#include "app/scenarios/Registry.h"

namespace app {

ScenarioDescriptor chainLongScenario() {
  ScenarioDescriptor d = chainScenario();
  d.name = "chain-long";
  d.summary = "receding-horizon LP on the order-10 integrator chain over 60 s";
  d.defaults["order"] = "10";
  d.defaults["duration"] = "60";
  setHorizonDefaults(&d, "20", "0.05");
  d.defaults["terminal-weight"] = "1e9,1e8,1e7,1e6,1e5";
  return d;
}

}  // namespace app
