// dynamics::RobotDescription — a fixed-base robot as plain, validated, immutable data (issue 19):
// the movable joints in the order they appear in the URDF file, one rigid body per movable joint
// (its child link with every link welded to it by fixed joints merged in), and every link as a
// named frame on one of those bodies (or on the ground). It knows nothing of Simbody or of XML:
// dynamics/robot/UrdfReader.h makes one from a URDF file, dynamics/MultibodyPlant.h builds the
// Simbody system from one, and code can write one by hand (twoLinkArmDescription()).
//
// Conventions (SI units throughout: m, kg, kg·m², rad, N, N·m, s)
// - Body b (0 ≤ b < joints.size()) is the child of joint b; body index -1 is the ground (the root
//   link and every link welded to it).
// - A joint's frame J is given in its parent body's frame P by X_PJ (for a URDF joint: the
//   chain of fixed-joint origins from the parent body's link to the joint's parent link, then the
//   joint's <origin>). At q = 0 the child body's frame coincides with J. `axis` is a unit vector
//   in J: a revolute/continuous joint rotates the child about it by q (rad, right-handed), a
//   prismatic joint translates the child along it by q (m).
// - A body's mass properties are about its centre of mass `com` (in the body frame), with the
//   central inertia `inertiaAboutCom` expressed in the body frame's axes (already rotated from
//   URDF's <inertial><origin rpy>). Mass 0 with zero inertia is a massless body (tool frames).
// - Viscous damping: the generalized force −damping·q̇ on the joint (N·m·s/rad or N·s/m).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Geometry>

namespace dynamics {

enum class RobotJointType { kRevolute, kContinuous, kPrismatic };

// "revolute", "continuous", "prismatic".
const char* robotJointTypeName(RobotJointType type);

// From the URDF <limit> (and <dynamics>): what is absent is ±infinity (no bound).
struct RobotJointLimits {
  double lower = -std::numeric_limits<double>::infinity();   // rad or m
  double upper = std::numeric_limits<double>::infinity();    // rad or m
  double effort = std::numeric_limits<double>::infinity();   // N·m or N (|τ| ≤ effort)
  double velocity = std::numeric_limits<double>::infinity(); // rad/s or m/s (|q̇| ≤ velocity)
  bool hasEffort() const { return effort < std::numeric_limits<double>::infinity(); }
};

struct RobotJoint {
  std::string name;
  RobotJointType type = RobotJointType::kRevolute;
  int parentBody = -1;                                   // -1: the ground
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  // joint frame in the parent body's frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();       // unit, in the joint frame
  RobotJointLimits limits;  // continuous joints: no position bound
  double damping = 0.0;     // ≥ 0, viscous
  std::string childLink;    // the URDF link whose frame is this body's frame
  // "rad" (revolute, continuous) or "m" (prismatic); "rad/s" or "m/s" for speeds.
  const char* positionUnit() const;
  const char* speedUnit() const;
  const char* effortUnit() const;  // "N·m" or "N"
};

struct RobotBody {
  double mass = 0.0;                                         // kg, ≥ 0, merged over fixed joints
  Eigen::Vector3d com = Eigen::Vector3d::Zero();             // m, in the body frame
  Eigen::Matrix3d inertiaAboutCom = Eigen::Matrix3d::Zero(); // kg·m², central, body axes
};

// A URDF link: a frame fixed on a body (or on the ground: body -1).
struct RobotFrame {
  std::string name;
  int body = -1;
  Eigen::Isometry3d X_BF = Eigen::Isometry3d::Identity();  // the link frame in the body frame
  int parentFrame = -1;  // the URDF parent link (index into frames), -1 for the root link
};

struct RobotDescription {
  std::string name;      // the URDF <robot name>, or the model's name
  std::string source;    // where it came from (file path), for messages
  std::string rootLink;  // the ground's link
  std::vector<RobotJoint> joints;  // movable joints, file order; joints[b] moves bodies[b]
  std::vector<RobotBody> bodies;   // same size as joints
  std::vector<RobotFrame> frames;  // every link, file order

  int numJoints() const { return static_cast<int>(joints.size()); }
  // Index into frames of the link `name`, or -1.
  int findFrame(const std::string& name) const;
  // Index into joints of the joint `name`, or -1.
  int findJoint(const std::string& name) const;
  // The links no other link hangs from (frames no frame names as parentFrame; file order): a
  // serial chain has one, the default tip link.
  std::vector<int> leafFrames() const;
};

// The report's planar two-link arm (dynamics/TwoLinkArm.h) as a description: two revolute
// joints about z, uniform slender rods along each link's +x, no gravity implied, no limits, and
// a massless frame "tip" at (l2, 0, 0) on link 2. models/two-link-arm.urdf is the same robot.
RobotDescription twoLinkArmDescription(double l1, double l2, double m1, double m2);

}  // namespace dynamics
