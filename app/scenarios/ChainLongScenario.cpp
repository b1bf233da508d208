// Scenario `chain-long` (issue 10): the integrator chain at order 10 over 60 s. The report's
// one-step LP steers only x_n (the top derivative); the lower states are its integrals,
// uncontrolled, and drift polynomially: `lpctl chain --order 10 --duration 60` ends with an x1
// error of ~2e7 and infeasible LPs from t ~ 41 s. The receding-horizon defaults keep every state
// within 1e-2 of its reference for the whole run (bench_horizon_tuning: max 1.7e-3): H = 20
// steps of Δt_pred = 50 ms (1 s look-ahead: the lower states need time to respond to u), zoh
// (Euler's Δ = B Δt_pred has no path from u to the lower states within one step), weight 1 on
// every state and a terminal weight 1e5 on x̂(H) (it pins the plan's end to the reference, so the
// plan never defers a correction past the horizon).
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
  d.defaults["terminal-weight"] = "1e5";
  return d;
}

}  // namespace app
