// Scenario `arm-circle` (the main job): a planar two-link arm (two Pin joints, no gravity), x =
// [θ1, θ2 rad, θ̇1, θ̇2 rad/s], u = joint torques N·m, whose end effector follows a circle at
// constant speed; the joint reference comes from inverse kinematics and the LP controller is
// relinearised every sample. Extra CSV columns: the end effector and its circle point.
#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/output/CsvColumns.h"
#include "app/scenarios/LpControllerOptions.h"
#include "app/scenarios/Registry.h"
#include "app/scenarios/SimulationOptions.h"
#include "dynamics/TwoLinkArm.h"
#include "trajectories/TaskCircle.h"
#include "trajectories/TwoLinkKinematics.h"

namespace app {

namespace {

// ee_x, ee_y: the end effector from Simbody; ee_x_ref, ee_y_ref: the circle point at t (m).
class EndEffectorColumns final : public SampleColumns {
 public:
  EndEffectorColumns(const dynamics::TwoLinkArm& arm, const trajectories::ArmCircleReference& ref)
      : arm_(arm), ref_(ref) {}
  std::vector<std::string> names() const override {
    return {csv::kEndEffector.begin(), csv::kEndEffector.end()};
  }
  void record(const SampleContext& s, double* values) override {
    const Eigen::Vector2d p = arm_.endEffectorPosition(), pRef = ref_.endEffector(s.t);
    values[0] = p.x();
    values[1] = p.y();
    values[2] = pRef.x();
    values[3] = pRef.y();
  }

 private:
  const dynamics::TwoLinkArm& arm_;
  const trajectories::ArmCircleReference& ref_;
};

OptionSpec positive(const char* name, const char* defaultText, const char* unit, const char* help) {
  OptionSpec o{name, OptionKind::kNumber, defaultText, unit, help};
  o.rule = NumberRule::kPositive;
  return o;
}

// A physical plant parameter: the plant's accepted range (dynamics::Plant::requirePlantParameter),
// checked with the option's name before the plant exists.
OptionSpec plantParameter(const char* name, const char* unit, const char* help) {
  OptionSpec o = positive(name, "1", unit, help);
  o.minNumber = dynamics::kMinPlantParameter;
  o.maxNumber = dynamics::kMaxPlantParameter;
  return o;
}

Eigen::Vector2d centerOf(const OptionValues& v) {
  const std::vector<double>& c = v.numbers("center");
  if (c.size() != 2)
    throw std::invalid_argument("--center must be two numbers x,y (m), got '" + v.text("center") + "'");
  if (!std::isfinite(c[0]) || !std::isfinite(c[1]))
    throw std::invalid_argument("--center must be two finite numbers x,y (m)");
  return {c[0], c[1]};
}

trajectories::ElbowBranch elbowOf(const OptionValues& v) {
  try {
    return trajectories::parseElbowBranch(v.text("elbow"));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--elbow: ") + e.what());
  }
}

// Uniform samples per turn of the torque check (plus the reference's extreme-reach times, where
// the needed torque peaks next to the workspace boundary); ~0.1 ms per sample at set-up.
constexpr int kTorqueCheckSamplesPerTurn = 1000;
// A circle whose joint reference needs more than this times --umax is refused. Below it the arm
// saturates and falls behind, like the mass at 4.5 N, and the run shows by how much: a sweep over
// --umax (the report's suggested study) must be able to go below the circle's need. Beyond it the
// circle runs next to a singularity, where the needed torque grows without bound (3e-6 m from the
// base: 3300 times the default 50 N·m), and the reference itself is meaningless for the arm.
constexpr double kUnfollowableTorqueFactor = 100.0;

// Rejects a circle whose joint reference needs far more torque than the bound: the inverse
// dynamics τ_d(t) = H(q_d) q̈_d + c(q_d, q̇_d) (Simbody's H and c at the reference state) must
// satisfy |τ_d,i| <= kUnfollowableTorqueFactor · umax at every sampled t of the run (one turn at
// most: the torque repeats with the turn). The reach check (1e-6 (l1+l2) from the singular
// circles) only keeps the inverse kinematics defined. Near the inner boundary
// the joint rates grow like v/d (d: the circle's distance from it), near the outer one the elbow
// must bend from straight, so the torque grows without bound there. Throws
// std::invalid_argument naming --center and --radius, the worst time, distance and torque.
void requireFollowableTorque(const dynamics::TwoLinkArm& arm, const trajectories::ArmCircleReference& ref,
                             const OptionValues& v, double umax) {
  const double period = ref.circle().spec().period;
  const double span = std::min(ref.duration(), period);
  std::vector<double> times = ref.extremeTimes();
  const int samples = static_cast<int>(std::ceil(kTorqueCheckSamplesPerTurn * span / period));
  for (int i = 0; i <= samples; ++i) times.push_back(span * i / std::max(samples, 1));
  double worst = 0.0, tWorst = 0.0;
  Eigen::VectorXd xd(4);
  for (double t : times) {
    if (t > ref.duration()) continue;
    ref.evaluate(t, &xd);
    const Eigen::Vector2d tau = arm.massMatrixAt(xd) * ref.jointAcceleration(t) + arm.coriolisAt(xd);
    const double m = tau.cwiseAbs().maxCoeff();
    if (!(m <= worst)) {  // also catches a non-finite torque
      worst = m;
      tWorst = t;
    }
    if (!std::isfinite(m)) break;
  }
  if (worst <= kUnfollowableTorqueFactor * umax) return;
  // The circle's nearest approach to either boundary circle of the workspace (at an extreme time).
  const trajectories::ArmGeometry& g = ref.geometry();
  const double inner = std::abs(g.l1 - g.l2), outer = g.l1 + g.l2;
  double gapInner = outer, gapOuter = outer;
  for (double t : ref.extremeTimes()) {
    const double d = ref.endEffector(t).norm();
    gapInner = std::min(gapInner, d - inner);
    gapOuter = std::min(gapOuter, outer - d);
  }
  // The boundary the worst torque is next to (the circle may come as close to the other one).
  const double dWorst = ref.endEffector(tWorst).norm();
  const bool nearInner = dWorst - inner <= outer - dWorst;
  std::ostringstream os;
  os.precision(6);
  os << "--center " << v.text("center") << " --radius " << numberText(v.number("radius"))
     << ": the arm cannot follow this circle: it comes within " << (nearInner ? gapInner : gapOuter)
     << " m of the workspace's " << (nearInner ? "inner" : "outer") << " boundary (|p| = "
     << (nearInner ? "|l1-l2| = " : "l1+l2 = ") << (nearInner ? inner : outer)
     << " m, where the joint rates grow without bound) and its joint reference needs a torque of "
     << worst << " N·m at t = " << tWorst << " s, more than " << numberText(kUnfollowableTorqueFactor)
     << " times --umax " << numberText(umax) << " N·m (period " << numberText(period) << " s; README \"The circle's torque check\")";
  throw std::invalid_argument(os.str());
}

}  // namespace

ScenarioDescriptor armCircleScenario() {
  ScenarioDescriptor d(
      "arm-circle", "LP controller on the two-link arm following a task-space circle (the main job)",
      "x = [theta1, theta2 (rad), theta1', theta2' (rad/s)], u = joint torques (N m); "
      "end effector on a circle, joint reference by inverse kinematics",
      "N m", lpControllerOptions());
  // Joint bounds loose enough never to be active on the circle, yet finite so that the report's
  // standard form (where bounds are equality right-hand sides) stays well defined.
  d.defaults = {{"umax", "50"}, {"weights", "10,10,1,1"}, {"xmin", "-100"}, {"xmax", "100"}};

  OptionSpec elbow{"elbow", OptionKind::kText, "positive", "",
                   "inverse-kinematics branch: positive (elbow angle in (0, pi)) or negative"};
  OptionSpec center{"center", OptionKind::kNumberList, "1,0", "m", "circle centre x,y"};
  center.valueName = "X,Y";
  OptionSpec period =
      positive("period", numberText(kTwoPi).c_str(), "s", "time for one counter-clockwise turn");
  period.note = "the default is 2 pi";
  d.options = {plantParameter("l1", "m", "link 1 length"),
               plantParameter("l2", "m", "link 2 length"),
               plantParameter("m1", "kg", "link 1 mass, uniform slender rod"),
               plantParameter("m2", "kg", "link 2 mass, uniform slender rod"),
               elbow,
               center,
               positive("radius", "0.5", "m", "circle radius"),
               period};

  d.shape = [](const OptionValues&) {
    // B = [0; H(q)⁻¹]: the horizon controller predicts with a = H⁻¹ u (factored inputs).
    PlantShape shape;
    shape.numStates = 4;
    shape.numInputs = 2;
    shape.stateUnits = {"rad", "rad", "rad/s", "rad/s"};
    shape.inputUnits = {"N·m", "N·m"};
    shape.factoredInputs = true;
    shape.numPositions = 2;
    return shape;
  };
  d.build = [](const OptionValues& v, const dynamics::IntegratorSettings& integrator, double duration) {
    const Eigen::Vector2d center = centerOf(v);
    const trajectories::ElbowBranch elbow = elbowOf(v);
    const double l1 = v.number("l1"), l2 = v.number("l2");
    ScenarioParts parts;
    std::unique_ptr<dynamics::TwoLinkArm> arm;
    try {  // each value is in range already; the inertia products m1 l1^2, m2 l2^2, m2 l1^2 may not be
      arm = std::make_unique<dynamics::TwoLinkArm>(
          dynamics::TwoLinkArmParameters{l1, l2, v.number("m1"), v.number("m2")}, integrator);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("--l1, --l2, --m1, --m2: ") + e.what());
    }
    trajectories::CircleSpec circle;
    circle.center = center;
    circle.radius = v.number("radius");
    circle.period = v.number("period");
    circle.phase = 0.0;
    std::unique_ptr<trajectories::ArmCircleReference> ref;
    try {
      ref = std::make_unique<trajectories::ArmCircleReference>(
          circle, trajectories::ArmGeometry{l1, l2}, elbow, duration);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(
          std::string("the circle (--center, --radius, --period, --duration) cannot be followed "
                      "by the arm (--l1, --l2): ") + e.what());
    }
    requireFollowableTorque(*arm, *ref, v, v.number("umax"));
    parts.columns.push_back(std::make_unique<EndEffectorColumns>(*arm, *ref));
    parts.plant = std::move(arm);
    parts.reference = std::move(ref);
    return parts;
  };
  d.parameters = [](const OptionValues& v) {
    Json j;
    j["l1_m"] = v.number("l1");
    j["l2_m"] = v.number("l2");
    j["m1_kg"] = v.number("m1");
    j["m2_kg"] = v.number("m2");
    j["elbow"] = v.text("elbow");
    j["center_m"] = v.numbers("center");
    j["radius_m"] = v.number("radius");
    j["period_s"] = v.number("period");
    j["reference"] = "circle at constant speed, joint reference by inverse kinematics";
    return j;
  };
  return d;
}

}  // namespace app
