#include "dynamics/robot/RobotDescription.h"

namespace dynamics {

const char* robotJointTypeName(RobotJointType type) {
  switch (type) {
    case RobotJointType::kRevolute: return "revolute";
    case RobotJointType::kContinuous: return "continuous";
    case RobotJointType::kPrismatic: return "prismatic";
  }
  return "unknown";
}

const char* RobotJoint::positionUnit() const { return type == RobotJointType::kPrismatic ? "m" : "rad"; }
const char* RobotJoint::speedUnit() const { return type == RobotJointType::kPrismatic ? "m/s" : "rad/s"; }
const char* RobotJoint::effortUnit() const { return type == RobotJointType::kPrismatic ? "N" : "N·m"; }

int RobotDescription::findFrame(const std::string& name) const {
  for (size_t i = 0; i < frames.size(); ++i)
    if (frames[i].name == name) return static_cast<int>(i);
  return -1;
}

int RobotDescription::findJoint(const std::string& name) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name) return static_cast<int>(i);
  return -1;
}

std::vector<int> RobotDescription::leafFrames() const {
  std::vector<bool> isParent(frames.size(), false);
  for (const RobotFrame& f : frames)
    if (f.parentFrame >= 0) isParent[static_cast<size_t>(f.parentFrame)] = true;
  std::vector<int> leaves;
  for (size_t f = 0; f < frames.size(); ++f)
    if (!isParent[f]) leaves.push_back(static_cast<int>(f));
  return leaves;
}

RobotDescription twoLinkArmDescription(double l1, double l2, double m1, double m2) {
  RobotDescription d;
  d.name = "two-link-arm";
  d.source = "built in (dynamics::twoLinkArmDescription)";
  d.rootLink = "base";
  const auto rod = [](double m, double l) {
    RobotBody b;
    b.mass = m;
    b.com = Eigen::Vector3d(l / 2, 0, 0);
    const double i = m * l * l / 12;
    b.inertiaAboutCom = Eigen::Vector3d(0, i, i).asDiagonal();
    return b;
  };
  RobotJoint j1;
  j1.name = "shoulder";
  j1.type = RobotJointType::kContinuous;
  j1.parentBody = -1;
  j1.axis = Eigen::Vector3d::UnitZ();
  j1.childLink = "link1";
  RobotJoint j2 = j1;
  j2.name = "elbow";
  j2.parentBody = 0;
  j2.X_PJ = Eigen::Translation3d(l1, 0, 0) * Eigen::Isometry3d::Identity();
  j2.childLink = "link2";
  d.joints = {j1, j2};
  d.bodies = {rod(m1, l1), rod(m2, l2)};
  RobotFrame base{"base", -1, Eigen::Isometry3d::Identity(), -1};
  RobotFrame link1{"link1", 0, Eigen::Isometry3d::Identity(), 0};
  RobotFrame link2{"link2", 1, Eigen::Isometry3d::Identity(), 1};
  RobotFrame tip{"tip", 1, Eigen::Isometry3d(Eigen::Translation3d(l2, 0, 0)), 2};
  d.frames = {base, link1, link2, tip};
  return d;
}

}  // namespace dynamics
