// Scenario `ur5-circle` (issue 19): `robot` on models/ur5.urdf (the UR5's published parameters)
// with gravity on, its tool frame on a 0.15 m circle in a horizontal plane in front of the robot,
// one turn in 4 s, under the receding-horizon LP. Every `robot` option applies (--urdf too).
// Horizon: H = 10 at Δt_pred = 20 ms (0.2 s look-ahead). The reference starts on the robot, so a
// short horizon tracks (tool error 4e-6 m from t = 1 s), but the look-ahead rule of arm-offset,
// (H − 1)·w_q·Δt_pred > w_q̇ (9·10·0.02 = 1.8 > 1), must hold for an offset to be removed: at
// 10 ms (0.9 < 1) a 0.02 rad start offset stays for ever (2 cm at the tool), at 20 ms it is gone
// within 2 s (2.4e-6 m). H = 20 at 10 ms tracks to 8e-7 m at twice the LP's size and time.
#include "app/scenarios/LpControllerOptions.h"
#include "app/scenarios/Registry.h"

namespace app {

ScenarioDescriptor ur5CircleScenario() {
  ScenarioDescriptor d = robotScenario();
  d.name = "ur5-circle";
  d.summary = "receding-horizon LP on the UR5 (models/ur5.urdf, gravity on): tool on a 0.15 m circle, 4 s a turn";
  d.defaults["urdf"] = "models/ur5.urdf";
  d.defaults["path"] = "circle:-0.45,-0.11,0.35,0.15,0,0,1,4";
  d.defaults["posture"] = "0,-1.5708,1.5708,-1.5708,-1.5708,0";
  d.defaults["duration"] = "4";
  setHorizonDefaults(&d, "10", "0.02");
  return d;
}

}  // namespace app
