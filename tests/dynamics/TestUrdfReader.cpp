// UrdfReader: the shipped models (the arm against twoLinkArmDescription, the UR5 against its DH
// forward kinematics, the cart-pole), fixed-child mass merging against values derived by hand,
// the rpy convention, the file's order, every refused input's message, and urdfdom's silence.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <ostream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "DynamicsTestSupport.h"
#include "dynamics/robot/UrdfReader.h"

namespace {

using dynamics::readUrdfFile;
using dynamics::readUrdfText;
using dynamics::RobotDescription;
using dynamics::RobotJointType;
using dyntest::thrownMessage;

const double kInf = std::numeric_limits<double>::infinity();

std::string modelPath(const std::string& file) { return std::string(LPCTL_SOURCE_DIR) + "/models/" + file; }

Eigen::Matrix3d Rx(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix(); }
Eigen::Matrix3d Ry(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix(); }
Eigen::Matrix3d Rz(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

void expectNear(const Eigen::Isometry3d& got, const Eigen::Isometry3d& want, double tol, const std::string& what) {
  EXPECT_LT((got.matrix() - want.matrix()).cwiseAbs().maxCoeff(), tol) << what << "\ngot\n"
                                                                       << got.matrix() << "\nwant\n"
                                                                       << want.matrix();
}

// Every number and name of two descriptions (but `source`), to `tol`.
void expectSameDescription(const RobotDescription& got, const RobotDescription& want, double tol) {
  EXPECT_EQ(got.name, want.name);
  EXPECT_EQ(got.rootLink, want.rootLink);
  ASSERT_EQ(got.joints.size(), want.joints.size());
  ASSERT_EQ(got.bodies.size(), want.bodies.size());
  ASSERT_EQ(got.frames.size(), want.frames.size());
  for (size_t j = 0; j < want.joints.size(); ++j) {
    const auto& g = got.joints[j];
    const auto& w = want.joints[j];
    SCOPED_TRACE("joint " + w.name);
    EXPECT_EQ(g.name, w.name);
    EXPECT_EQ(g.type, w.type);
    EXPECT_EQ(g.parentBody, w.parentBody);
    expectNear(g.X_PJ, w.X_PJ, tol, "X_PJ");
    EXPECT_LT((g.axis - w.axis).norm(), tol);
    EXPECT_EQ(g.limits.lower, w.limits.lower);
    EXPECT_EQ(g.limits.upper, w.limits.upper);
    EXPECT_EQ(g.limits.effort, w.limits.effort);
    EXPECT_EQ(g.limits.velocity, w.limits.velocity);
    EXPECT_EQ(g.damping, w.damping);
    EXPECT_EQ(g.childLink, w.childLink);
  }
  for (size_t b = 0; b < want.bodies.size(); ++b) {
    SCOPED_TRACE("body " + std::to_string(b));
    EXPECT_NEAR(got.bodies[b].mass, want.bodies[b].mass, tol);
    EXPECT_LT((got.bodies[b].com - want.bodies[b].com).norm(), tol);
    EXPECT_LT((got.bodies[b].inertiaAboutCom - want.bodies[b].inertiaAboutCom).cwiseAbs().maxCoeff(), tol);
  }
  for (size_t f = 0; f < want.frames.size(); ++f) {
    SCOPED_TRACE("frame " + want.frames[f].name);
    EXPECT_EQ(got.frames[f].name, want.frames[f].name);
    EXPECT_EQ(got.frames[f].body, want.frames[f].body);
    EXPECT_EQ(got.frames[f].parentFrame, want.frames[f].parentFrame);
    expectNear(got.frames[f].X_BF, want.frames[f].X_BF, tol, "X_BF");
  }
}

// Pose of every frame in the ground at joint positions q, from the description alone.
Eigen::Isometry3d framePose(const RobotDescription& d, const Eigen::VectorXd& q, int frame) {
  std::vector<Eigen::Isometry3d> X_GB(d.joints.size());
  std::vector<bool> done(d.joints.size(), false);
  const auto body = [&](int b, const auto& self) -> Eigen::Isometry3d {
    if (b < 0) return Eigen::Isometry3d::Identity();
    if (!done[static_cast<size_t>(b)]) {
      const auto& j = d.joints[static_cast<size_t>(b)];
      Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
      if (j.type == RobotJointType::kPrismatic)
        motion.translation() = q[b] * j.axis;
      else
        motion.linear() = Eigen::AngleAxisd(q[b], j.axis).toRotationMatrix();
      X_GB[static_cast<size_t>(b)] = self(j.parentBody, self) * j.X_PJ * motion;
      done[static_cast<size_t>(b)] = true;
    }
    return X_GB[static_cast<size_t>(b)];
  };
  const auto& f = d.frames[static_cast<size_t>(frame)];
  return body(f.body, body) * f.X_BF;
}

TEST(UrdfReader, TheArmModelIsTwoLinkArmDescription) {
  const RobotDescription fromFile = readUrdfFile(modelPath("two-link-arm.urdf"));
  EXPECT_EQ(fromFile.source, modelPath("two-link-arm.urdf"));
  expectSameDescription(fromFile, dynamics::twoLinkArmDescription(1, 1, 1, 1), 1e-15);
  ASSERT_EQ(fromFile.leafFrames().size(), 1u);
  EXPECT_EQ(fromFile.frames[static_cast<size_t>(fromFile.leafFrames()[0])].name, "tip");
}

// A fixed child with an offset, both links' inertial frames rotated: merged by hand.
//   link a (body 0): 2 kg at a's origin, inertial rpy (0, 0, π/2): diag(0.01, 0.02, 0.03) in
//     the inertial axes is diag(0.02, 0.01, 0.03) in a's axes (x and y swap).
//   link b, welded at (1, 0, 0) with rpy (0, 0, π/2): b's x is a's y. Its inertial: 1 kg at
//     (0.5, 0, 0) in b, i.e. at (1, 0.5, 0) in a; a slender rod along the inertial z axis,
//     diag(k, k, 0) with k = 1/12, and inertial rpy (π/2, 0, π/2): R = Rz(π/2)·Rx(π/2) takes
//     z onto b's x, so the rod lies along a's y: diag(k, 0, k) in a's axes. (Rᵀ, or the
//     product in the other order, would put it along a's z.)
//   merged: m = 3, c = (2·0 + 1·(1, 0.5, 0)) / 3 = (1/3, 1/6, 0);
//     a about c: d = (−1/3, −1/6, 0), m(|d|²1 − ddᵀ) = 2·[5/36 − 1/9, −1/18; −1/18, 5/36 − 1/36; 5/36]
//     b about c: d = (2/3, 1/3, 0),  m(|d|²1 − ddᵀ) = 1·[5/9 − 4/9, −2/9; −2/9, 5/9 − 1/9; 5/9]
const char* kMergeUrdf = R"(<?xml version="1.0"?>
<robot name="merge">
  <link name="base"/>
  <joint name="hinge" type="continuous">
    <parent link="base"/><child link="a"/><axis xyz="0 0 2"/>
  </joint>
  <link name="a">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 1.5707963267948966"/>
      <mass value="2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/>
    </inertial>
  </link>
  <joint name="weld" type="fixed">
    <parent link="a"/><child link="b"/>
    <origin xyz="1 0 0" rpy="0 0 1.5707963267948966"/>
  </joint>
  <link name="b">
    <inertial>
      <origin xyz="0.5 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
      <mass value="1"/>
      <inertia ixx="0.083333333333333333" ixy="0" ixz="0" iyy="0.083333333333333333" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="wrist" type="revolute">
    <parent link="b"/><child link="c"/>
    <origin xyz="0 1 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="2" effort="3" velocity="4"/>
    <dynamics damping="0.5" friction="0.1"/>
  </joint>
  <link name="c">
    <inertial><mass value="0.5"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
  </link>
  <joint name="plate_weld" type="fixed">
    <parent link="base"/><child link="plate"/><origin xyz="0 0 -1"/>
  </joint>
  <link name="plate">
    <inertial><mass value="50"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
  </link>
</robot>
)";

TEST(UrdfReader, AFixedChildIsMergedIntoItsParentBodyWithRotatedInertialFrames) {
  const RobotDescription d = readUrdfText(kMergeUrdf, "merge.urdf");
  ASSERT_EQ(d.numJoints(), 2);
  const double k = 1.0 / 12;
  const dynamics::RobotBody& a = d.bodies[0];
  EXPECT_NEAR(a.mass, 3.0, 1e-15);
  EXPECT_LT((a.com - Eigen::Vector3d(1.0 / 3, 1.0 / 6, 0)).norm(), 1e-15);
  Eigen::Matrix3d want;
  want << 0.02 + 2 * (5.0 / 36 - 1.0 / 9) + k + (5.0 / 9 - 4.0 / 9), -2 * (1.0 / 18) - 2.0 / 9, 0,  //
      -2 * (1.0 / 18) - 2.0 / 9, 0.01 + 2 * (5.0 / 36 - 1.0 / 36) + (5.0 / 9 - 1.0 / 9), 0,          //
      0, 0, 0.03 + 2 * (5.0 / 36) + k + 5.0 / 9;
  EXPECT_LT((a.inertiaAboutCom - want).cwiseAbs().maxCoeff(), 1e-14) << a.inertiaAboutCom;

  // b is a frame on body 0; the wrist joint's frame goes through the weld: (1, 0, 0) + Rz(π/2)(0, 1, 0).
  const auto& b = d.frames[static_cast<size_t>(d.findFrame("b"))];
  EXPECT_EQ(b.body, 0);
  expectNear(b.X_BF, Eigen::Translation3d(1, 0, 0) * Eigen::Isometry3d(Rz(M_PI / 2)), 1e-15, "b in a");
  const auto& wrist = d.joints[1];
  EXPECT_EQ(wrist.name, "wrist");
  EXPECT_EQ(wrist.parentBody, 0);
  expectNear(wrist.X_PJ, Eigen::Isometry3d(Rz(M_PI / 2)), 1e-15, "wrist in a");
  EXPECT_EQ(wrist.limits.lower, -1);
  EXPECT_EQ(wrist.limits.upper, 2);
  EXPECT_EQ(wrist.limits.effort, 3);
  EXPECT_EQ(wrist.limits.velocity, 4);
  EXPECT_EQ(wrist.damping, 0.5);
  EXPECT_EQ(d.bodies[1].mass, 0.5);
  EXPECT_LT((d.bodies[1].inertiaAboutCom - Eigen::Matrix3d::Identity()).norm(), 1e-15);

  // The hinge's axis (0, 0, 2) is normalised; a continuous joint without <limit> has no bounds.
  EXPECT_EQ(d.joints[0].axis, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(d.joints[0].limits.lower, -kInf);
  EXPECT_EQ(d.joints[0].limits.upper, kInf);
  EXPECT_FALSE(d.joints[0].limits.hasEffort());
  EXPECT_EQ(d.joints[0].limits.velocity, kInf);

  // The plate is welded to the root: on the ground, its 50 kg in no body.
  const auto& plate = d.frames[static_cast<size_t>(d.findFrame("plate"))];
  EXPECT_EQ(plate.body, -1);
  expectNear(plate.X_BF, Eigen::Isometry3d(Eigen::Translation3d(0, 0, -1)), 1e-15, "plate");
  EXPECT_EQ(d.rootLink, "base");
}

TEST(UrdfReader, RpyIsRzTimesRyTimesRx) {
  const double r = 0.3, p = -0.4, y = 1.1;
  const std::string xml = R"(<robot name="rpy"><link name="base"/>
    <joint name="j" type="continuous"><parent link="base"/><child link="l"/>
      <origin xyz="0.1 0.2 0.3" rpy="0.3 -0.4 1.1"/></joint>
    <link name="l"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    </robot>)";
  const RobotDescription d = readUrdfText(xml, "rpy.urdf");
  const Eigen::Matrix3d want = Rz(y) * Ry(p) * Rx(r);
  EXPECT_LT((d.joints[0].X_PJ.linear() - want).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((d.joints[0].X_PJ.translation() - Eigen::Vector3d(0.1, 0.2, 0.3)).norm(), 1e-15);
  // The test tells the conventions apart: the other order is far from it.
  EXPECT_GT((Rx(r) * Ry(p) * Rz(y) - want).norm(), 0.1);
}

TEST(UrdfReader, JointsAndFramesKeepTheFilesOrderNotTheAlphabets) {
  // Links listed leaf first; joints named against the alphabet.
  const std::string xml = R"(<robot name="order">
    <link name="z_tip"/>
    <link name="m_link"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    <link name="a_base"/>
    <link name="b_link"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    <joint name="zeta" type="continuous"><parent link="a_base"/><child link="b_link"/></joint>
    <joint name="tip_weld" type="fixed"><parent link="m_link"/><child link="z_tip"/></joint>
    <joint name="alpha" type="prismatic"><parent link="b_link"/><child link="m_link"/>
      <limit lower="-1" upper="1" effort="0" velocity="0"/></joint>
    </robot>)";
  const RobotDescription d = readUrdfText(xml, "order.urdf");
  ASSERT_EQ(d.numJoints(), 2);
  EXPECT_EQ(d.joints[0].name, "zeta");
  EXPECT_EQ(d.joints[1].name, "alpha");
  EXPECT_EQ(d.joints[1].parentBody, 0);
  EXPECT_EQ(d.joints[1].childLink, "m_link");
  EXPECT_EQ(d.joints[1].axis, Eigen::Vector3d::UnitX());  // URDF's default axis
  EXPECT_EQ(d.joints[1].limits.effort, 0);                 // 0 kept: unactuated
  EXPECT_EQ(d.joints[1].limits.velocity, kInf);            // 0: no speed bound
  const std::vector<std::string> names{"z_tip", "m_link", "a_base", "b_link"};
  ASSERT_EQ(d.frames.size(), names.size());
  for (size_t f = 0; f < names.size(); ++f) EXPECT_EQ(d.frames[f].name, names[f]);
  EXPECT_EQ(d.frames[0].parentFrame, 1);  // z_tip hangs from m_link
  EXPECT_EQ(d.frames[0].body, 1);
  EXPECT_EQ(d.frames[1].parentFrame, 3);
  EXPECT_EQ(d.frames[2].parentFrame, -1);
  EXPECT_EQ(d.frames[3].parentFrame, 2);
  EXPECT_EQ(d.rootLink, "a_base");
  EXPECT_EQ(d.leafFrames(), std::vector<int>{0});
}

TEST(UrdfReader, RevoluteLimitsOfZeroAndZeroMeanNoPositionBound) {
  const std::string xml = R"(<robot name="r"><link name="base"/>
    <joint name="j" type="revolute"><parent link="base"/><child link="l"/><axis xyz="0 1 0"/>
      <limit effort="5" velocity="2"/></joint>
    <link name="l"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    </robot>)";
  const RobotDescription d = readUrdfText(xml, "r.urdf");
  EXPECT_EQ(d.joints[0].type, RobotJointType::kRevolute);
  EXPECT_EQ(d.joints[0].limits.lower, -kInf);
  EXPECT_EQ(d.joints[0].limits.upper, kInf);
  EXPECT_EQ(d.joints[0].limits.effort, 5);
  EXPECT_EQ(d.joints[0].limits.velocity, 2);
}

// The UR5's tool0 at random joint angles against UR's standard DH chain
//   T = Π Rz(q_i) Tz(d_i) Tx(a_i) Rx(α_i).
TEST(UrdfReader, TheUr5ModelMatchesUrsDhParameters) {
  const RobotDescription d = readUrdfFile(modelPath("ur5.urdf"));
  ASSERT_EQ(d.numJoints(), 6);
  const double dh_d[6] = {0.089159, 0, 0, 0.10915, 0.09465, 0.0823};
  const double dh_a[6] = {0, -0.425, -0.39225, 0, 0, 0};
  const double dh_alpha[6] = {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
  const int tool = d.findFrame("tool0");
  ASSERT_GE(tool, 0);
  EXPECT_EQ(d.leafFrames(), std::vector<int>{tool});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
    if (trial > 0)
      for (int i = 0; i < 6; ++i) q[i] = angle(rng);
    Eigen::Isometry3d dh = Eigen::Isometry3d::Identity();
    for (int i = 0; i < 6; ++i)
      dh = dh * Eigen::Isometry3d(Rz(q[i])) * Eigen::Translation3d(dh_a[i], 0, dh_d[i]) * Eigen::Isometry3d(Rx(dh_alpha[i]));
    expectNear(framePose(d, q, tool), dh, 1e-12, "tool0, trial " + std::to_string(trial));
  }
  const double effort[6] = {150, 150, 150, 28, 28, 28};
  double mass = 0;
  for (int i = 0; i < 6; ++i) {
    const auto& j = d.joints[static_cast<size_t>(i)];
    EXPECT_EQ(j.type, RobotJointType::kRevolute);
    EXPECT_EQ(j.limits.effort, effort[i]);
    EXPECT_NEAR(j.limits.velocity, M_PI, 1e-15);
    EXPECT_NEAR(j.limits.lower, -2 * M_PI, 1e-15);
    EXPECT_NEAR(j.limits.upper, 2 * M_PI, 1e-15);
    EXPECT_EQ(j.damping, 0);
    mass += d.bodies[static_cast<size_t>(i)].mass;
  }
  EXPECT_NEAR(mass, 3.7 + 8.393 + 2.33 + 1.219 + 1.219 + 0.1879, 1e-12);  // the base's 4 kg on the ground
  EXPECT_EQ(d.frames[static_cast<size_t>(d.findFrame("base_link"))].body, -1);
  // The upper arm's cylinder lies along its link's x (inertial rpy 0 π/2 0): the small moment is about x.
  const Eigen::Matrix3d& I2 = d.bodies[1].inertiaAboutCom;
  EXPECT_NEAR(I2(0, 0), 0.0151074, 1e-15);
  EXPECT_NEAR(I2(2, 2), 0.13388583541666665, 1e-15);
}

TEST(UrdfReader, TheCartPoleModelHasAnActuatedCartAndAnUprightPassivePole) {
  const RobotDescription d = readUrdfFile(modelPath("cartpole.urdf"));
  ASSERT_EQ(d.numJoints(), 2);
  const auto& cart = d.joints[0];
  const auto& pole = d.joints[1];
  EXPECT_EQ(cart.type, RobotJointType::kPrismatic);
  EXPECT_EQ(cart.axis, Eigen::Vector3d::UnitX());
  EXPECT_EQ(cart.limits.effort, 20);
  EXPECT_LE(cart.limits.lower, -0.5);  // wider than the scenario's track bound
  EXPECT_GE(cart.limits.upper, 0.5);
  EXPECT_EQ(pole.parentBody, 0);
  EXPECT_EQ(pole.axis, Eigen::Vector3d::UnitY());
  EXPECT_EQ(pole.limits.effort, 0);
  EXPECT_EQ(pole.limits.lower, -kInf);
  EXPECT_EQ(pole.limits.velocity, kInf);
  EXPECT_EQ(d.bodies[0].mass, 1.0);
  EXPECT_EQ(d.bodies[1].mass, 0.1);
  EXPECT_LT((d.bodies[1].com - Eigen::Vector3d(0, 0, 0.5)).norm(), 1e-15);  // above the pivot at angle 0
  const int tip = d.findFrame("pole_tip");
  EXPECT_EQ(d.leafFrames(), std::vector<int>{tip});
  // A positive angle tips the top towards +x (right-handed about +y).
  const Eigen::Vector3d top = framePose(d, dyntest::vec({0.0, 0.1}), tip).translation();
  EXPECT_NEAR(top.x(), std::sin(0.1), 1e-15);
  EXPECT_NEAR(top.z(), std::cos(0.1), 1e-15);
}

// ---- Refused input ----------------------------------------------------------------------------

const char* kInertia = R"(<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>)";

// A robot base -> j1 (JOINT) -> l1 (LINK1 body) with the given pieces.
std::string robot(const std::string& joint1, const std::string& link1, const std::string& extra = "") {
  return "<?xml version=\"1.0\"?>\n<robot name=\"bad\">\n<link name=\"base\"/>\n" + joint1 + "\n<link name=\"l1\">" + link1 +
         "</link>\n" + extra + "\n</robot>\n";
}
std::string joint(const std::string& type, const std::string& inner) {
  return "<joint name=\"j1\" type=\"" + type + "\"><parent link=\"base\"/><child link=\"l1\"/>" + inner + "</joint>";
}
std::string inertial(const std::string& mass, const std::string& inertia, const std::string& origin = "") {
  return "<inertial>" + origin + "<mass value=\"" + mass + "\"/>" + inertia + "</inertial>";
}
const std::string kLimit = R"(<limit lower="-1" upper="1" effort="1" velocity="1"/>)";
std::string goodLink() { return inertial("1", kInertia); }

// <robot> with `depth` nested elements inside (TinyXML's parser recurses once per level: 100000
// levels overflow an 8 MB stack).
std::string nested(int depth) {
  std::string xml = "<robot name=\"deep\">";
  for (int i = 0; i < depth; ++i) xml += "<a>";
  for (int i = 0; i < depth; ++i) xml += "</a>";
  return xml + "</robot>";
}

struct BadCase {
  const char* label;
  std::string xml;
  std::vector<std::string> expected;  // substrings of the message besides "bad.urdf: "
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.label; }

class UrdfReaderRefuses : public testing::TestWithParam<BadCase> {};

TEST_P(UrdfReaderRefuses, WithOneLineNamingTheFileAndTheElement) {
  const BadCase& c = GetParam();
  const std::string msg = thrownMessage([&] { readUrdfText(c.xml, "bad.urdf"); });
  EXPECT_EQ(msg.rfind("bad.urdf: ", 0), 0u) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  for (const std::string& s : c.expected) EXPECT_NE(msg.find(s), std::string::npos) << "'" << s << "' not in: " << msg;
}

std::vector<BadCase> badCases() {
  const std::string rev = joint("revolute", kLimit);
  std::vector<BadCase> cases = {
      {"Empty", "", {"file", "empty"}},
      {"NotXml", "this is not xml", {"file", "not well-formed XML"}},
      {"BrokenTag", "<robot name=\"x\">\n<link name=\"a\" <\n</robot>", {"line 2", "not well-formed XML"}},
      {"UnclosedElement", "<robot name=\"x\">\n<link name=\"a\">\n</robot>", {"not well-formed XML"}},
      {"NoRobot", "<model name=\"x\"/>", {"no <robot> element"}},
      {"NulByte", std::string("<robot name=\"x\">\0</robot>", 25), {"NUL byte"}},
      {"DeepNesting", nested(300), {"line 1", "nested deeper than 256"}},
      // urdfdom would pass it to printf as a format (fuzz_urdf's crash; UrdfReader.cpp).
      {"PercentSign", robot(joint("revolute", R"(<limit lower="% s" upper="1" effort="1" velocity="1"/>)"), goodLink()),
       {"line 4", "contains '%'"}},
      {"PercentSignAfterAComment", robot(joint("revolute", kLimit), goodLink(), "<!-- 5 % -->\n<link name=\"a%s\"/>"),
       {"line 7", "contains '%'"}},
      {"NestingThatOverflowsTinyXmlsStack", nested(100000), {"nested deeper than 256"}},
      {"UnknownJointType", robot(joint("helical", kLimit), goodLink()), {"joint 'j1' (line 4)", "unknown type 'helical'"}},
      {"NoJointType", robot(R"(<joint name="j1"><parent link="base"/><child link="l1"/></joint>)", goodLink()),
       {"joint 'j1'", "no type attribute"}},
      {"FloatingJoint", robot(joint("floating", ""), goodLink()), {"joint 'j1'", "'floating' is not supported", "fixed-base"}},
      {"PlanarJoint", robot(joint("planar", kLimit), goodLink()), {"joint 'j1'", "'planar' is not supported"}},
      {"MimicJoint", robot(joint("revolute", kLimit + R"(<mimic joint="j0"/>)"), goodLink()), {"joint 'j1'", "mimic"}},
      {"RevoluteWithoutLimit", robot(joint("revolute", ""), goodLink()), {"joint 'j1'", "<limit>"}},
      {"NegativeMass", robot(rev, inertial("-1", kInertia)), {"link 'l1' (line 5)", "mass -1 kg is negative"}},
      {"NotANumberMass", robot(rev, inertial("nan", kInertia)), {"robot", "rejected by urdfdom", "mass [nan] is not a float", "Link [l1]"}},
      {"HugeMassOverflows", robot(rev, inertial("1e999", kInertia)), {"rejected by urdfdom", "[1e999]"}},
      {"InertiaNotPositive",
       robot(rev, inertial("1", R"(<inertia ixx="1" ixy="2" ixz="0" iyy="1" iyz="0" izz="1"/>)")),
       {"link 'l1'", "not positive semidefinite"}},
      {"InertiaBreaksTriangle",
       robot(rev, inertial("1", R"(<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="2.1"/>)")),
       {"link 'l1'", "triangle inequality"}},
      {"NanInOrigin", robot(joint("revolute", kLimit + R"(<origin xyz="0 nan 0"/>)"), goodLink()),
       {"rejected by urdfdom", "j1"}},
      {"InfInLimit", robot(joint("revolute", R"(<limit lower="-inf" upper="1" effort="1" velocity="1"/>)"), goodLink()),
       {"rejected by urdfdom"}},
      {"ZeroAxis", robot(joint("revolute", kLimit + R"(<axis xyz="0 0 0"/>)"), goodLink()), {"joint 'j1'", "<axis> is zero"}},
      {"LowerAboveUpper", robot(joint("revolute", R"(<limit lower="1" upper="-1" effort="1" velocity="1"/>)"), goodLink()),
       {"joint 'j1'", "lower limit 1 is above upper limit -1"}},
      {"LowerEqualsUpper", robot(joint("prismatic", R"(<limit lower="0.5" upper="0.5" effort="1" velocity="1"/>)"), goodLink()),
       {"joint 'j1'", "lower == upper"}},
      {"NegativeEffort", robot(joint("revolute", R"(<limit lower="-1" upper="1" effort="-1" velocity="1"/>)"), goodLink()),
       {"joint 'j1'", "effort limit -1 is negative"}},
      {"NegativeVelocity", robot(joint("continuous", R"(<limit effort="1" velocity="-2"/>)"), goodLink()),
       {"joint 'j1'", "velocity limit -2 is negative"}},
      {"NegativeDamping", robot(joint("revolute", kLimit + R"(<dynamics damping="-0.1"/>)"), goodLink()),
       {"joint 'j1'", "damping -0.1 is negative"}},
      {"SeveralRoots", robot(rev, goodLink(), R"(<link name="other"/>)"), {"link 'other'", "second root beside 'base'"}},
      {"TwoParents",
       robot(rev, goodLink(), R"(<joint name="j2" type="fixed"><parent link="base"/><child link="l1"/></joint>)"),
       {"link 'l1'", "two parents", "'j1' and 'j2'"}},
      {"LoopAwayFromTheRoot",
       robot(rev, goodLink(),
             R"(<link name="p"/><link name="q"/>
                <joint name="pq" type="fixed"><parent link="p"/><child link="q"/></joint>
                <joint name="qp" type="fixed"><parent link="q"/><child link="p"/></joint>)"),
       {"link 'p'", "loop"}},
      {"SelfLoop", robot(rev, goodLink(), R"(<joint name="self" type="fixed"><parent link="l1"/><child link="l1"/></joint>)"),
       {"joint 'self'", "to itself"}},
      {"EveryLinkHasAParent",
       robot(rev, goodLink(), R"(<joint name="back" type="fixed"><parent link="l1"/><child link="base"/></joint>)"),
       {"robot", "loop"}},
      {"MissingChildLink", robot(rev, goodLink(), R"(<joint name="j2" type="fixed"><parent link="l1"/><child link="ghost"/></joint>)"),
       {"joint 'j2'", "child link 'ghost' is not defined"}},
      {"DuplicateLink", robot(rev, goodLink(), R"(<link name="l1"/>)"), {"link 'l1'", "defined twice"}},
      {"DuplicateJoint",
       robot(rev, goodLink(), R"(<link name="l2"/><joint name="j1" type="fixed"><parent link="l1"/><child link="l2"/></joint>)"),
       {"joint 'j1'", "defined twice"}},
      {"MasslessMovingLeaf", robot(rev, ""), {"joint 'j1'", "massless", "singular"}},
      {"MasslessSubtree",
       robot(rev, inertial("0", kInertia),
             R"(<link name="l2"/><joint name="j2" type="fixed"><parent link="l1"/><child link="l2"/></joint>)"),
       {"joint 'j1'", "massless"}},
      {"NoMovableJoint", robot(joint("fixed", ""), goodLink()), {"robot", "no movable joint"}},
  };
  return cases;
}

INSTANTIATE_TEST_SUITE_P(BadInput, UrdfReaderRefuses, testing::ValuesIn(badCases()),
                         [](const testing::TestParamInfo<BadCase>& info) { return std::string(info.param.label); });

TEST(UrdfReader, EveryBadInputIsRefusedAsAnotherValidOneIsRead) {
  // The fixtures' base shape is itself valid: the refusals above come from what each case adds.
  EXPECT_NO_THROW(readUrdfText(robot(joint("revolute", kLimit), goodLink()), "good.urdf"));
}

TEST(UrdfReader, RefusesFilesItCannotRead) {
  const std::string missing = std::string(LPCTL_BINARY_DIR) + "/no-such-robot.urdf";
  std::string msg = thrownMessage([&] { readUrdfFile(missing); });
  EXPECT_EQ(msg.rfind(missing + ": file: cannot be opened", 0), 0u) << msg;
  msg = thrownMessage([&] { readUrdfFile(LPCTL_BINARY_DIR); });
  EXPECT_EQ(msg.rfind(std::string(LPCTL_BINARY_DIR) + ": file: is a directory", 0), 0u) << msg;
  const std::string empty = std::string(LPCTL_BINARY_DIR) + "/empty-robot.urdf";
  std::ofstream(empty).close();
  msg = thrownMessage([&] { readUrdfFile(empty); });
  std::remove(empty.c_str());
  EXPECT_EQ(msg.rfind(empty + ": file: empty", 0), 0u) << msg;
}

TEST(UrdfReader, UrdfdomPrintsNothing) {
  testing::internal::CaptureStderr();
  testing::internal::CaptureStdout();
  // Rejected by urdfdom itself (it logs several lines per error), then a valid file.
  const std::string msg = thrownMessage([&] { readUrdfText(robot(joint("revolute", kLimit + R"(<origin xyz="0 nan 0"/>)"), goodLink()), "bad.urdf"); });
  EXPECT_NO_THROW(readUrdfFile(modelPath("ur5.urdf")));
  const std::string out = testing::internal::GetCapturedStdout();
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(msg.find("rejected by urdfdom"), std::string::npos) << msg;
  EXPECT_EQ(err, "");
  EXPECT_EQ(out, "");
}

}  // namespace

// The '%' refusal (urdfdom's printf formats, UrdfReaderRefuses.PercentSign) leaves comments alone:
// urdfdom never quotes them, and real files write "5 %" or "100%" there.
TEST(UrdfReaderPercent, APercentSignInsideACommentIsRead) {
  const std::string xml = robot(joint("revolute", kLimit), goodLink(), "<!-- masses within 5 % (100% measured) -->");
  const dynamics::RobotDescription d = dynamics::readUrdfText(xml, "ok.urdf");
  EXPECT_EQ(d.bodies.size(), 1u);
  EXPECT_THROW(dynamics::readUrdfText("<!-- 5 % --><robot name=\"r%\"/>", "bad.urdf"), std::invalid_argument);
}

// fuzz_urdf found TinyXML reading past the text on a truncated UTF-8 sequence at its end: text
// that is not UTF-8 is refused before TinyXML or urdfdom see it.
TEST(UrdfReaderUtf8, TextThatIsNotUtf8IsRefusedNamingTheOffset) {
  const std::string truncated = std::string("<robot name=\"r\"><link name=\"lin") + "\xf1\xf1";
  try {
    dynamics::readUrdfText(truncated, "bad.urdf");
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bad.urdf"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not valid UTF-8 at offset 31"), std::string::npos) << e.what();
  }
  // Well-formed UTF-8 (a name with 'é' and '→') still reaches the parser and its own checks.
  EXPECT_THROW(dynamics::readUrdfText("<robot name=\"r\xc3\xa9\xe2\x86\x92\"/>", "ok.urdf"), std::invalid_argument);
  try {
    dynamics::readUrdfText("<robot name=\"r\xc3\xa9\xe2\x86\x92\"/>", "ok.urdf");
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).find("UTF-8"), std::string::npos) << e.what();
  }
}
