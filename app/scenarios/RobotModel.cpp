#include "app/scenarios/RobotModel.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "dynamics/robot/UrdfReader.h"
#include "lp/tracking/TrackingLp.h"

namespace app {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool readable(const std::string& path) { return std::ifstream(path).good(); }

// A relative --urdf that is not there from the working folder: the source tree's, then the
// installed models/ folder (by the file's path below "models/", or its name).
std::string resolveUrdfPath(const std::string& path) {
  if (path.empty() || path.front() == '/' || readable(path)) return path;
  std::string rest = path;
  const std::string prefix = "models/";
  if (rest.compare(0, prefix.size(), prefix) == 0) rest = rest.substr(prefix.size());
  for (const char* dir : {LPCTL_MODELS_DIR, LPCTL_INSTALLED_MODELS_DIR}) {
    const std::string candidate = std::string(dir) + "/" + rest;
    if (readable(candidate)) return candidate;
  }
  return path;  // the reader names it as given
}

std::vector<int> actuatedOf(const OptionValues& v, const dynamics::RobotDescription& d) {
  std::vector<int> actuated;
  if (v.has("actuated") && !v.words("actuated").empty()) {
    for (const std::string& name : v.words("actuated")) {
      const int j = d.findJoint(name);
      if (j < 0) {
        std::string known;
        for (const auto& joint : d.joints) known += (known.empty() ? "" : ", ") + joint.name;
        throw std::invalid_argument("--actuated: '" + name + "' is not a movable joint of " + d.source +
                                    " (expected some of: " + known + ")");
      }
      if (std::find(actuated.begin(), actuated.end(), j) != actuated.end())
        throw std::invalid_argument("--actuated: joint '" + name + "' is named twice");
      actuated.push_back(j);
    }
    return actuated;
  }
  for (int j = 0; j < d.numJoints(); ++j)
    if (d.joints[static_cast<size_t>(j)].limits.effort != 0.0) actuated.push_back(j);
  if (actuated.empty())
    throw std::invalid_argument("--urdf " + d.source +
                                ": every movable joint has effort limit 0 (unactuated): name the "
                                "actuated joints with --actuated");
  return actuated;
}

int tipFrameOf(const OptionValues& v, const dynamics::RobotDescription& d) {
  if (!optionalText(v, "tip-link").empty()) {
    const int f = d.findFrame(optionalText(v, "tip-link"));
    if (f < 0)
      throw std::invalid_argument("--tip-link '" + optionalText(v, "tip-link") + "' is not a link of " + d.source);
    return f;
  }
  const std::vector<int> leaves = d.leafFrames();
  if (leaves.size() == 1) return leaves.front();
  std::string names;
  for (int f : leaves) names += (names.empty() ? "" : ", ") + d.frames[static_cast<size_t>(f)].name;
  throw std::invalid_argument("--urdf " + d.source + " has " + std::to_string(leaves.size()) +
                              " leaf links (" + names + "): choose the end effector with --tip-link");
}

Eigen::VectorXd postureOf(const OptionValues& v, const dynamics::RobotDescription& d) {
  const int n = d.numJoints();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
  if (v.has("posture") && !v.numbers("posture").empty()) {
    const std::vector<double>& list = v.numbers("posture");
    if (static_cast<int>(list.size()) != n)
      throw std::invalid_argument("--posture must have " + std::to_string(n) + " entries (one per joint of " +
                                  d.source + "), got " + std::to_string(list.size()));
    for (int j = 0; j < n; ++j) {
      const dynamics::RobotJoint& joint = d.joints[static_cast<size_t>(j)];
      if (!std::isfinite(list[static_cast<size_t>(j)]))
        throw std::invalid_argument("--posture: entry " + std::to_string(j + 1) + " must be finite");
      if (list[static_cast<size_t>(j)] < joint.limits.lower || list[static_cast<size_t>(j)] > joint.limits.upper)
        throw std::invalid_argument("--posture: joint '" + joint.name + "' at " + numberText(list[static_cast<size_t>(j)]) +
                                    " " + joint.positionUnit() + " is outside its limits [" +
                                    numberText(joint.limits.lower) + ", " + numberText(joint.limits.upper) + "]");
      q[j] = list[static_cast<size_t>(j)];
    }
    return q;
  }
  for (int j = 0; j < n; ++j) {
    const dynamics::RobotJointLimits& l = d.joints[static_cast<size_t>(j)].limits;
    if (0.0 < l.lower || 0.0 > l.upper) q[j] = 0.5 * (l.lower + l.upper);
  }
  return q;
}

}  // namespace

std::string optionalText(const OptionValues& v, const std::string& name) {
  return v.has(name) ? v.text(name) : std::string();
}

void refuseEmptyText(const OptionValues& v, const std::string& name, const std::string& what) {
  if (v.given(name) && v.text(name).empty())
    throw std::invalid_argument("--" + name + ": empty value (expected " + what + ")");
}

OptionSpec robotOption(const char* name, OptionKind kind, const char* defaultText, const char* unit,
                       const char* valueName, const char* help) {
  OptionSpec o{name, kind, defaultText, unit, help};
  if (*valueName) o.valueName = valueName;
  return o;
}

std::vector<OptionSpec> robotModelOptions(const std::string& urdfDefault) {
  return {
      robotOption("urdf", OptionKind::kText, urdfDefault.c_str(), "", "FILE", "the robot: a URDF file (fixed base)"),
      robotOption("gravity", OptionKind::kNumberList, "0,0,-9.81", "m/s^2", "GX,GY,GZ",
                  "gravity in the ground frame, GX,GY,GZ (URDF convention: z up)"),
      robotOption("actuated", OptionKind::kTextList, "", "", "NAMES",
                  "the actuated joints, in input order (default: every movable joint whose effort "
                  "limit is not 0); the others are passive"),
      robotOption("tip-link", OptionKind::kText, "", "", "NAME",
                  "the end-effector link (default: the one leaf link of the model)"),
      robotOption("posture", OptionKind::kNumberList, "", "rad or m", "Q",
                  "the posture held without a reference, and the inverse kinematics' seed (one per "
                  "joint; default 0, or mid-limits where 0 is outside them)"),
      robotOption("linearization", OptionKind::kText, "relinearized", "", "",
                  "the controller's model: relinearized (the report's A = [0 I; 0 -M^-1 D] with the "
                  "affine term at x(k)) or taylor (the forward dynamics' first-order Taylor expansion "
                  "at x(k) and u(k-1): A holds d(q'')/dq, e.g. gravity's stiffness)"),
  };
}

RobotModel robotModelOf(const OptionValues& v) {
  refuseEmptyText(v, "tip-link", "a link of the URDF");
  RobotModel m;
  const std::string given = optionalText(v, "urdf");
  if (given.empty())
    throw std::invalid_argument("--urdf FILE is required (a URDF file of a fixed-base robot, e.g. models/ur5.urdf)");
  m.urdfPath = resolveUrdfPath(given);
  m.description = dynamics::readUrdfFile(m.urdfPath);  // its errors name the file and element
  const std::vector<double>& g = v.numbers("gravity");
  if (g.size() != 3) throw std::invalid_argument("--gravity must be three numbers GX,GY,GZ (m/s^2), got " +
                                                 std::to_string(g.size()));
  for (double x : g)
    if (!std::isfinite(x) || std::abs(x) > 1e6)
      throw std::invalid_argument("--gravity entries must be finite and at most 1e6 m/s^2 in magnitude, got " +
                                  numberText(x));
  m.plantOptions.gravity = Eigen::Vector3d(g[0], g[1], g[2]);
  m.plantOptions.actuatedJoints = actuatedOf(v, m.description);
  m.plantOptions.name = m.description.name.empty() ? "robot" : m.description.name;
  const std::string& lin = v.text("linearization");
  if (lin == "relinearized") m.plantOptions.linearization = dynamics::ModelLinearization::kRelinearized;
  else if (lin == "taylor") m.plantOptions.linearization = dynamics::ModelLinearization::kTaylor;
  else throw std::invalid_argument("--linearization '" + lin + "': expected relinearized or taylor");
  m.tipFrame = tipFrameOf(v, m.description);
  m.posture = postureOf(v, m.description);
  return m;
}

PlantShape robotShapeOf(const RobotModel& m, const OptionValues& v) {
  const dynamics::RobotDescription& d = m.description;
  const int n = d.numJoints();
  PlantShape s;
  s.numStates = 2 * n;
  s.numInputs = m.numInputs();
  s.numPositions = n;
  s.stateDependentModel = true;
  // Factored inputs (the LP carries a = M⁻¹ u and the torque box as rows α ≤ M a ≤ β) when
  // every joint is actuated and none is damped. The UR5's M has exact zeros that come back as
  // 1e-20 from the inversion of M⁻¹; lp::HorizonLp takes them as 0 (lp::kInputMapNoise), without
  // which the in-house simplex cycled on ur5-circle's first LP from H = 2 on. Measured
  // (runtime-study --scenario ur5-circle --samples 300, H = 10, warm, in-house median / p99 per
  // sample, load average 9 on 2 cores): plain 17.4–18.2 / 37–51 µs, factored 2.6 / 21–23 µs.
  bool damped = false;
  for (const auto& j : d.joints) damped = damped || j.damping > 0.0;
  s.factoredInputs = s.numInputs == n && !damped;
  for (const auto& j : d.joints) s.stateUnits.push_back(j.positionUnit());
  for (const auto& j : d.joints) s.stateUnits.push_back(j.speedUnit());
  s.stateLower.resize(static_cast<size_t>(2 * n));
  s.stateUpper.resize(static_cast<size_t>(2 * n));
  for (int i = 0; i < n; ++i) {
    const dynamics::RobotJointLimits& l = d.joints[static_cast<size_t>(i)].limits;
    s.stateLower[static_cast<size_t>(i)] = l.lower;
    s.stateUpper[static_cast<size_t>(i)] = l.upper;
    s.stateLower[static_cast<size_t>(n + i)] = -l.velocity;
    s.stateUpper[static_cast<size_t>(n + i)] = l.velocity;
  }
  // A scenario's own --xmin / --xmax default (cartpole-balance's track) is kept: the model's
  // limits stand only for the group's "no bound" default.
  if (v.given("xmin") || v.text("xmin") != "-inf") s.stateLower.clear();
  if (v.given("xmax") || v.text("xmax") != "inf") s.stateUpper.clear();
  s.defaultWeights.assign(static_cast<size_t>(n), 10.0);
  s.defaultWeights.resize(static_cast<size_t>(2 * n), 1.0);
  // Open loop applies no bound: its inputs need none (lp::kInfiniteBound is "no bound").
  const bool openLoop = v.has("controller") && v.text("controller") == "open-loop";
  for (int j : m.plantOptions.actuatedJoints) {
    const dynamics::RobotJoint& joint = d.joints[static_cast<size_t>(j)];
    s.inputUnits.push_back(joint.effortUnit());
    s.inputBounds.push_back(openLoop ? lp::kInfiniteBound : joint.limits.effort);
    s.inputBoundSource.push_back("the effort limit of joint '" + joint.name + "' (--urdf " + m.urdfPath + ")");
  }
  return s;
}

RobotStateBounds robotStateBounds(const RobotModel& m, const OptionValues& v) {
  const PlantShape shape = robotShapeOf(m, v);
  const size_t n2 = static_cast<size_t>(shape.numStates);
  const auto fromOption = [&](const char* name, const std::vector<double>& model) {
    if (!model.empty()) return model;  // the option keeps its no-bound default: the limits
    const std::vector<double>& list = v.numbers(name);
    if (list.size() == 1) return std::vector<double>(n2, list[0]);
    if (list.size() == n2) return list;
    throw std::invalid_argument(std::string("--") + name + " must have " + std::to_string(n2) +
                                " entries (one per state) or one for all, got " + std::to_string(list.size()));
  };
  return {fromOption("xmin", shape.stateLower), fromOption("xmax", shape.stateUpper)};
}

std::vector<double> robotInputBounds(const RobotModel& m, const OptionValues& v) {
  std::vector<double> bounds;
  const std::vector<double> none;
  const std::vector<double>& list = v.has("umax") ? v.numbers("umax") : none;
  for (size_t i = 0; i < m.plantOptions.actuatedJoints.size(); ++i) {
    if (list.size() == 1) bounds.push_back(list[0]);
    else if (list.size() > i) bounds.push_back(list[i]);
    else bounds.push_back(m.description.joints[static_cast<size_t>(m.plantOptions.actuatedJoints[i])].limits.effort);
  }
  return bounds;
}

PlantTipKinematics::PlantTipKinematics(const dynamics::MultibodyPlant& plant, int frame)
    : plant_(plant), frame_(frame), x_(Eigen::VectorXd::Zero(plant.numStates())) {}

void PlantTipKinematics::evaluate(const Eigen::VectorXd& q, Eigen::Vector3d* p, Eigen::MatrixXd* J) const {
  x_.head(plant_.numJoints()) = q;
  Eigen::Vector3d position;
  plant_.framePositionAndJacobianInto(x_, frame_, &position, &J_);
  if (p) *p = position;
  if (J) *J = J_;
}

Eigen::VectorXd PlantTipKinematics::lowerLimits() const {
  Eigen::VectorXd l(plant_.numJoints());
  for (int j = 0; j < l.size(); ++j) l[j] = plant_.description().joints[static_cast<size_t>(j)].limits.lower;
  return l;
}

Eigen::VectorXd PlantTipKinematics::upperLimits() const {
  Eigen::VectorXd u(plant_.numJoints());
  for (int j = 0; j < u.size(); ++j) u[j] = plant_.description().joints[static_cast<size_t>(j)].limits.upper;
  return u;
}

Json robotModelParameters(const RobotModel& m) {
  const dynamics::RobotDescription& d = m.description;
  Json j;
  j["urdf"] = m.urdfPath;
  j["robot"] = d.name;
  j["joints"] = Json::array();
  for (int i = 0; i < d.numJoints(); ++i) {
    const dynamics::RobotJoint& joint = d.joints[static_cast<size_t>(i)];
    Json o;
    o["name"] = joint.name;
    o["type"] = dynamics::robotJointTypeName(joint.type);
    o["unit"] = joint.positionUnit();
    o["speed_unit"] = joint.speedUnit();
    const auto& act = m.plantOptions.actuatedJoints;
    o["actuated"] = std::find(act.begin(), act.end(), i) != act.end();
    // JSON has no infinity: an absent limit is null.
    const auto limit = [](double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); };
    o["lower"] = limit(joint.limits.lower);
    o["upper"] = limit(joint.limits.upper);
    o["velocity_limit"] = limit(joint.limits.velocity);
    o["effort_limit"] = limit(joint.limits.effort);
    o["damping"] = joint.damping;
    j["joints"].push_back(o);
  }
  j["actuated"] = Json::array();
  for (int a : m.plantOptions.actuatedJoints) j["actuated"].push_back(d.joints[static_cast<size_t>(a)].name);
  j["tip_link"] = m.tipLink();
  j["gravity_m_s2"] = std::vector<double>{m.plantOptions.gravity.x(), m.plantOptions.gravity.y(),
                                          m.plantOptions.gravity.z()};
  j["linearization"] = m.plantOptions.linearization == dynamics::ModelLinearization::kTaylor ? "taylor" : "relinearized";
  j["posture"] = std::vector<double>(m.posture.data(), m.posture.data() + m.posture.size());
  return j;
}

}  // namespace app
