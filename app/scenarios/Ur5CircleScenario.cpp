// Scenario `ur5-circle` (issue 19): `robot` on models/ur5.urdf (the UR5's published parameters)
// with gravity on, its tool frame on a 0.15 m circle in a horizontal plane in front of the robot,
// one turn in 4 s, under the receding-horizon LP. Every `robot` option applies (--urdf too).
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
  setHorizonDefaults(&d, "10", "0.01");
  return d;
}

}  // namespace app
