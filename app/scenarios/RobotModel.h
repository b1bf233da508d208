// app::RobotModel — what the `robot` scenarios (issue 19: robot, ur5-circle, cartpole-balance)
// make of their model options, shared by their shape, build and parameters functions:
//
//   --urdf FILE        the robot (dynamics::readUrdfFile); a relative path that does not exist
//                      from the working folder is looked up in the source tree's models/ folder,
//                      so `--urdf models/ur5.urdf` works from any folder
//   --gravity GX,GY,GZ m/s², ground frame (default 0,0,-9.81, the URDF convention)
//   --actuated NAMES   the actuated joints, in input order (default: every movable joint whose
//                      effort limit is not 0); the others are passive
//   --tip-link NAME    the link whose origin is the end effector (default: the one leaf link)
//   --posture Q        the posture held by default and the inverse kinematics' seed (n entries;
//                      default: 0, or the middle of a joint's limits where 0 is outside them)
//   --linearization L  relinearized (the report's model, default) or taylor (the forward
//                      dynamics' Taylor expansion: dynamics::ModelLinearization)
//
// Limits become the LP's bounds (PlantShape): effort → |u_i| ≤ effort (--umax overrides), the
// joint speed limits → |q̇_i| ≤ velocity, the position limits → lower ≤ q_i ≤ upper (continuous
// joints: none); --xmin / --xmax override. The plant model (A, B, g) is Simbody's at every sample
// (dynamics::MultibodyPlant).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "app/cli/Options.h"
#include "app/scenarios/ScenarioDescriptor.h"
#include "dynamics/MultibodyPlant.h"
#include "dynamics/robot/RobotDescription.h"
#include "trajectories/TipKinematics.h"

namespace app {

struct RobotModel {
  std::string urdfPath;  // as resolved (see above)
  dynamics::RobotDescription description;
  dynamics::MultibodyPlantOptions plantOptions;  // gravity, actuated joints, name
  int tipFrame = -1;     // index into description.frames
  Eigen::VectorXd posture;  // n
  int numJoints() const { return description.numJoints(); }
  int numInputs() const { return static_cast<int>(plantOptions.actuatedJoints.size()); }
  const std::string& tipLink() const { return description.frames[static_cast<size_t>(tipFrame)].name; }
};

// Reads and checks the model options. Throws std::invalid_argument naming the option (and the
// file's element, from the reader): a missing --urdf, an unknown --actuated or --tip-link name,
// no actuated joint, a tip link that must be chosen (several leaves), --gravity or --posture of
// the wrong length or not finite, a posture outside the joint limits.
RobotModel robotModelOf(const OptionValues& values);

// The text of an option that may have no value (an empty default): "" then.
std::string optionalText(const OptionValues& values, const std::string& name);

// Throws std::invalid_argument "--NAME: empty value (expected WHAT)" when NAME was given as ''.
// An empty --tip-link, --wall, --joint-reference or --input-file was taken as not given (the
// default tip, no wall, no reference file, zero input), while every other option refuses it.
void refuseEmptyText(const OptionValues& values, const std::string& name, const std::string& what);

// One option of a robot scenario (an empty valueName keeps the default VALUE).
OptionSpec robotOption(const char* name, OptionKind kind, const char* defaultText, const char* unit,
                       const char* valueName, const char* help);

// The robots' options (above), for a descriptor's `options`; `urdfDefault` is --urdf's default.
std::vector<OptionSpec> robotModelOptions(const std::string& urdfDefault);

// The shape: x = [q; q̇], u = the actuated joints' forces, the units of each joint, the limits as
// bounds, default weights 10 per position and 1 per speed, a state-dependent model; factored
// inputs (B = [0; M⁻¹]) when every joint is actuated and none is damped. The limits stand for
// --xmin / --xmax only where those keep the LP group's "no bound" default (not given, and no
// scenario default of their own).
PlantShape robotShapeOf(const RobotModel& model, const OptionValues& values);

// The input bound of each actuated joint after --umax (one value or one per input) over the
// effort limits: what the controller will use (simulation group's resolveInputBounds).
std::vector<double> robotInputBounds(const RobotModel& model, const OptionValues& values);

// The LP's state bounds for this model and these options (2n each): --xmin / --xmax where given
// (or a scenario's own default), the URDF's limits otherwise (±inf where none).
struct RobotStateBounds {
  std::vector<double> lower, upper;
};
RobotStateBounds robotStateBounds(const RobotModel& model, const OptionValues& values);

// The robot's tip kinematics on the plant's scratch state (for inverse kinematics).
class PlantTipKinematics final : public trajectories::TipKinematics {
 public:
  PlantTipKinematics(const dynamics::MultibodyPlant& plant, int frame);
  int numJoints() const override { return plant_.numJoints(); }
  void evaluate(const Eigen::VectorXd& q, Eigen::Vector3d* p, Eigen::MatrixXd* J) const override;
  Eigen::VectorXd lowerLimits() const override;
  Eigen::VectorXd upperLimits() const override;

 private:
  const dynamics::MultibodyPlant& plant_;
  int frame_;
  mutable Eigen::VectorXd x_;
  mutable Eigen::MatrixXd J_;
};

// JSON parameters of the model: urdf, robot, joints (name, type, units, actuated, limits),
// actuated, tip_link, gravity_m_s2.
Json robotModelParameters(const RobotModel& model);

}  // namespace app
