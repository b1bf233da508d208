// Scenario `robot` (issue 19): any fixed-base robot from a URDF file (app/scenarios/RobotModel.h)
// under the LP controllers, relinearised from Simbody's M(q), c(q, q̇), G(q) at every sample, or
// open loop. References:
//   default             hold the initial posture at rest (regulation to x(0)): q_d = --x0's
//                       positions if given, else --posture
//   --joint-reference F t,q1..qn[,qd1..qdn] rows, a C² spline (trajectories/JointReference.h)
//   --path SPEC         the tip link on a task-space path (circle:..., line:..., FILE.csv), the
//                       joint reference by inverse kinematics at every sample time, seeded from
//                       the initial posture (trajectories/PathReference.h)
// Every reference passes the inverse-dynamics torque check before the run: the actuated joints'
// τ_d = M q̈_d + c + G + D q̇_d may need at most 100 times their bound (as arm-circle's circle).
// --wall LINK:NX,NY,NZ,D adds the task-space constraint n·p_LINK ≤ D (m) on every predicted state,
// linearised at every sample from Simbody's station Jacobian (as arm-wall's wall).
// Controller defaults: arm-offset's receding horizon (H = 50 at Δt_pred = 10 ms, zoh, the reference
// at the predicted states' times), weights 10 per joint position and 1 per joint speed, the URDF's
// limits as bounds. Extra CSV columns: ee_x, ee_y, ee_z (the tip link's origin, m) and with --path
// ee_x_ref, ee_y_ref, ee_z_ref.
#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/control/OpenLoopController.h"
#include "app/output/CsvColumns.h"
#include "app/scenarios/LpControllerOptions.h"
#include "app/scenarios/Registry.h"
#include "app/scenarios/RobotModel.h"
#include "trajectories/JointReference.h"
#include "trajectories/PathReference.h"
#include "trajectories/TaskPath.h"

namespace app {

namespace {

// ee_x, ee_y, ee_z of the tip link (and its path point), m.
class TipColumns final : public SampleColumns {
 public:
  TipColumns(const dynamics::MultibodyPlant& plant, int frame, const trajectories::PathReference* path)
      : plant_(plant), frame_(frame), path_(path) {}
  std::vector<std::string> names() const override {
    std::vector<std::string> n{csv::kEndEffectorX, csv::kEndEffectorY, csv::kEndEffectorZ};
    if (path_) n.insert(n.end(), {csv::kEndEffectorXRef, csv::kEndEffectorYRef, csv::kEndEffectorZRef});
    return n;
  }
  void record(const SampleContext& s, double* values) override {
    // The position alone: Simbody's station Jacobian, which the column does not need, allocates
    // (11 per sample on the UR5, 4 on the cart-pole; the position none).
    const Eigen::Vector3d p = plant_.framePosition(frame_);
    for (int i = 0; i < 3; ++i) values[i] = p[i];
    if (path_) {
      const Eigen::Vector3d r = path_->taskPoint(s.t);
      for (int i = 0; i < 3; ++i) values[3 + i] = r[i];
    }
  }

 private:
  const dynamics::MultibodyPlant& plant_;
  int frame_;
  const trajectories::PathReference* path_;
};

// n·p_LINK ≤ D, linearised at x(k): n·(p + J (q − q_k)) ≤ D.
class TaskWall final : public StateConstraints {
 public:
  TaskWall(const dynamics::MultibodyPlant& plant, int frame, Eigen::Vector3d normal, double offset, std::string text)
      : plant_(plant), frame_(frame), normal_(normal), offset_(offset), text_(std::move(text)) {}
  std::string describe() const override { return text_; }
  Eigen::SparseMatrix<double> pattern() const override {
    const int n = plant_.numJoints();
    Eigen::SparseMatrix<double> p(1, 2 * n);
    for (int j = 0; j < n; ++j) p.insert(0, j) = 1.0;
    return p;
  }
  void evaluate(double, const Eigen::VectorXd& x, Eigen::MatrixXd* G, Eigen::VectorXd* h) override {
    const int n = plant_.numJoints();
    plant_.framePositionAndJacobianInto(x, frame_, &p_, &J_);
    if (G->rows() != 1 || G->cols() != 2 * n) G->resize(1, 2 * n);
    G->setZero();
    G->leftCols(n).noalias() = normal_.transpose() * J_;  // without noalias: a temporary row
    if (h->size() != 1) h->resize(1);
    (*h)[0] = offset_ - normal_.dot(p_) + G->leftCols(n).row(0).dot(x.head(n));
  }

 private:
  const dynamics::MultibodyPlant& plant_;
  int frame_;
  Eigen::Vector3d normal_;
  double offset_;
  std::string text_;
  Eigen::Vector3d p_;
  Eigen::MatrixXd J_;
};

std::unique_ptr<TaskWall> wallOf(const std::string& spec, const dynamics::MultibodyPlant& plant) {
  const std::string what = "--wall '" + spec + "'";
  const size_t colon = spec.rfind(':');
  if (colon == std::string::npos || colon == 0)
    throw std::invalid_argument(what + ": expected LINK:NX,NY,NZ,D (the plane n.p <= D for the link's origin, m)");
  const std::string link = spec.substr(0, colon);
  const int frame = plant.description().findFrame(link);
  if (frame < 0) throw std::invalid_argument(what + ": '" + link + "' is not a link of " + plant.description().source);
  std::vector<double> v;
  try {
    v = parseNumberList(spec.substr(colon + 1), "--wall");
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(what + ": " + e.what());
  }
  if (v.size() != 4) throw std::invalid_argument(what + ": expected 4 numbers NX,NY,NZ,D after the link, got " + std::to_string(v.size()));
  for (double x : v)
    if (!std::isfinite(x)) throw std::invalid_argument(what + ": expected finite numbers");
  Eigen::Vector3d nrm(v[0], v[1], v[2]);
  if (!(nrm.norm() > 0.0)) throw std::invalid_argument(what + ": the normal NX,NY,NZ must not be zero");
  const double scale = nrm.norm();
  return std::make_unique<TaskWall>(plant, frame, nrm / scale, v[3] / scale,
                                    "wall n.p_" + link + " <= " + numberText(v[3] / scale) + " m, n = (" +
                                        numberText(nrm.x() / scale) + ", " + numberText(nrm.y() / scale) + ", " +
                                        numberText(nrm.z() / scale) + ")");
}

// A reference whose actuated joints need more than this times their bound is refused (as
// arm-circle's, app/scenarios/ArmCircleScenario.cpp).
constexpr double kUnfollowableTorqueFactor = 100.0;
constexpr int kMaxTorqueChecks = 5000;  // evaluations of M, c, G over the run (~10 µs each: 50 ms)

// The inverse dynamics of the reference over [0, duration] at (up to kMaxTorqueChecks) sample
// times: throws naming the joint, the time and the torque when an actuated joint needs more than
// kUnfollowableTorqueFactor times its bound.
void requireFollowableTorque(const dynamics::MultibodyPlant& plant, const trajectories::JointSpaceReference& ref,
                             const std::vector<double>& bounds, double dt, double duration,
                             const std::string& what) {
  const int n = plant.numJoints();
  const long samples = std::llround(duration / dt);
  const long stride = std::max<long>(1, samples / kMaxTorqueChecks);
  Eigen::VectorXd xd(2 * n), qdd(n);
  const std::vector<int>& act = plant.actuatedJoints();
  Eigen::VectorXd damping(n);
  for (int j = 0; j < n; ++j) damping[j] = plant.description().joints[static_cast<size_t>(j)].damping;
  for (long k = 0; k <= samples; k += stride) {
    const double t = static_cast<double>(k) * dt;
    ref.evaluate(t, &xd);
    ref.jointAcceleration(t, &qdd);
    const Eigen::VectorXd tau = plant.massMatrixAt(xd) * qdd + plant.coriolisAt(xd) + plant.gravityForcesAt(xd) +
                                damping.cwiseProduct(xd.tail(n));
    for (size_t i = 0; i < act.size(); ++i) {
      const double need = std::abs(tau[act[i]]);
      if (need <= kUnfollowableTorqueFactor * bounds[i]) continue;
      const dynamics::RobotJoint& joint = plant.description().joints[static_cast<size_t>(act[i])];
      std::ostringstream os;
      os.precision(6);
      os << what << ": the robot cannot follow it: joint '" << joint.name << "' needs " << need << " "
         << joint.effortUnit() << " at t = " << t << " s (inverse dynamics of the reference), more than "
         << kUnfollowableTorqueFactor << " times its bound " << bounds[i] << " " << joint.effortUnit()
         << " (--umax or the URDF's effort limit)";
      throw std::invalid_argument(os.str());
    }
  }
}

// The reference's positions and speeds within the LP's state bounds (the joint limits, or
// --xmin/--xmax) at the same sample times as the torque check (a bound may be missed by 1e-9 of
// its magnitude, for rounding in a file's digits). A reference outside them makes every later
// LP infeasible: refused before the run, naming the joint, the time and the value.
void requireWithinStateBounds(const trajectories::JointSpaceReference& ref, const RobotStateBounds& b,
                              const dynamics::RobotDescription& d, double dt, double duration,
                              const std::string& what) {
  const int n = d.numJoints();
  const long samples = std::llround(duration / dt);
  const long stride = std::max<long>(1, samples / kMaxTorqueChecks);
  Eigen::VectorXd xd(2 * n);
  for (long k = 0; k <= samples; k += stride) {
    const double t = static_cast<double>(k) * dt;
    ref.evaluate(t, &xd);
    for (int i = 0; i < 2 * n; ++i) {
      const double lo = b.lower[static_cast<size_t>(i)], hi = b.upper[static_cast<size_t>(i)];
      const double slack = 1e-9 * std::max(1.0, std::max(std::abs(lo), std::abs(hi)));
      if (xd[i] >= lo - slack && xd[i] <= hi + slack) continue;
      const dynamics::RobotJoint& joint = d.joints[static_cast<size_t>(i % n)];
      std::ostringstream os;
      os.precision(10);
      os << what << ": the reference needs joint '" << joint.name << "' " << (i < n ? "at " : "moving at ")
         << xd[i] << " " << (i < n ? joint.positionUnit() : joint.speedUnit()) << " at t = " << t
         << " s, outside its " << (i < n ? "position" : "speed") << " bounds [" << lo << ", " << hi
         << "] (x" << i + 1 << ": the URDF's limits, or --xmin/--xmax)";
      throw std::invalid_argument(os.str());
    }
  }
}

constexpr long kMaxPathGridPoints = 10000;

double lookAhead(const OptionValues& v) {
  const double predictionDt = v.has("prediction-dt") ? v.number("prediction-dt") : v.number("dt");
  return static_cast<double>(v.integer("horizon")) * predictionDt + 2.0 * v.number("dt");
}

// The --path in force: a --joint-reference given replaces a scenario's default --path
// (ur5-circle's circle); "" for none.
std::string pathSpecOf(const OptionValues& v) {
  return v.given("joint-reference") && !v.given("path") ? std::string() : optionalText(v, "path");
}

std::vector<std::string> jointNames(const dynamics::RobotDescription& d) {
  std::vector<std::string> names;
  for (const auto& j : d.joints) names.push_back(j.name);
  return names;
}

}  // namespace

ScenarioDescriptor robotScenario() {
  ScenarioDescriptor d("robot", "LP controller on a fixed-base robot from a URDF file (--urdf)",
                       "x = [q (rad or m per joint), q' (rad/s or m/s)], u = the actuated joints' "
                       "forces (N m or N); joints in the file's order",
                       "N m or N", lpControllerOptions());
  d.umaxPerInput = true;
  setHorizonDefaults(&d, "50", "0.01");
  d.options = robotModelOptions("");
  d.options.insert(
      d.options.end(),
      {robotOption("joint-reference", OptionKind::kText, "", "", "FILE",
                   "joint reference: a CSV file t,q1..qn[,qd1..qdn] (a C2 spline through the rows)"),
       robotOption("path", OptionKind::kText, "", "m", "SPEC",
                   "task-space path of the tip link: circle:CX,CY,CZ,R[,NX,NY,NZ[,PERIOD]], "
                   "line:X0,Y0,Z0,X1,Y1,Z1,T or FILE.csv (t,x,y,z); joints by inverse kinematics"),
       robotOption("wall", OptionKind::kText, "", "m", "SPEC",
                   "task-space wall LINK:NX,NY,NZ,D: the link's origin p stays at n.p <= D on every "
                   "predicted state (linearised every sample)"),
       robotOption("controller", OptionKind::kText, "lp", "", "",
                   "lp (the LP controller) or open-loop (apply --input-file; no bounds)"),
       robotOption("input-file", OptionKind::kText, "", "", "FILE",
                   "open loop: a CSV file t,u1..ur, each row held from its t (no file: zero input)")});

  d.shape = [](const OptionValues& v) { return robotShapeOf(robotModelOf(v), v); };
  d.build = [](const OptionValues& v, const dynamics::IntegratorSettings& integrator, double duration) {
    RobotModel model = robotModelOf(v);
    refuseEmptyText(v, "wall", "LINK:NX,NY,NZ,D");
    refuseEmptyText(v, "joint-reference", "a CSV file t,q1..qn");
    refuseEmptyText(v, "input-file", "a CSV file t,u1..ur");
    const std::string& controller = v.text("controller");
    if (controller != "lp" && controller != "open-loop")
      throw std::invalid_argument("--controller '" + controller + "': expected lp or open-loop");
    if (v.given("input-file") && controller != "open-loop")
      throw std::invalid_argument("--input-file is for --controller open-loop");
    const std::string pathSpec = pathSpecOf(v);
    if (!optionalText(v, "joint-reference").empty() && !pathSpec.empty())
      throw std::invalid_argument("--joint-reference and --path both given: expected one reference");
    const std::vector<double> bounds = robotInputBounds(model, v);
    auto plant = std::make_unique<dynamics::MultibodyPlant>(model.description, model.plantOptions, integrator);
    const int n = model.numJoints();
    Eigen::VectorXd start = model.posture;  // the posture held, and the IK's seed
    if (v.has("x0")) {
      const std::vector<double>& x0 = v.numbers("x0");
      if (static_cast<int>(x0.size()) == 2 * n) start = Eigen::Map<const Eigen::VectorXd>(x0.data(), n);
    }
    ScenarioParts parts;
    const trajectories::PathReference* pathRef = nullptr;
    std::unique_ptr<trajectories::JointSpaceReference> reference;
    std::string what;
    if (!optionalText(v, "joint-reference").empty()) {
      reference = std::make_unique<trajectories::JointReference>(
          trajectories::JointReference::fromFile(optionalText(v, "joint-reference"), n));
      what = "--joint-reference " + optionalText(v, "joint-reference");
    } else if (!pathSpec.empty()) {
      PlantTipKinematics kinematics(*plant, model.tipFrame);
      trajectories::PathGrid grid;
      grid.dt = integrator.sampleTime;
      grid.endTime = duration + lookAhead(v);
      // Inverse kinematics at every sample time up to kMaxPathGridPoints points (~70 µs each on
      // the UR5: 0.7 s of set-up); a longer run solves it every m-th sample and interpolates
      // between (cubic Hermite in q and q̇: error O((m dt)⁴), exact at the grid points).
      grid.samplesPerPoint = static_cast<int>(
          std::max(1.0, std::ceil(grid.endTime / grid.dt / static_cast<double>(kMaxPathGridPoints))));
      std::unique_ptr<trajectories::TaskPath> taskPath;
      try {
        taskPath = trajectories::parseTaskPath(pathSpec);
      } catch (const std::invalid_argument& e) {
        const std::string m = e.what();
        throw std::invalid_argument(m.rfind("--path", 0) == 0 ? m : "--path " + pathSpec + ": " + m);
      }
      // The seed may be a singular posture from which Newton's method cannot leave (a stretched
      // arm: J's rows vanish along the arm), e.g. the default 0: then the seed moved by +0.1 and
      // by −0.1 (rad or m) on every joint is tried, in that order (the first that reaches the
      // path's first point is used; its branch is followed).
      std::unique_ptr<trajectories::PathReference> ref;
      const std::string& spec = pathSpec;
      for (double nudge : {0.0, 0.1, -0.1}) {
        try {
          ref = std::make_unique<trajectories::PathReference>(
              nudge == 0.0 ? std::move(taskPath) : trajectories::parseTaskPath(spec), kinematics,
              jointNames(model.description), start + Eigen::VectorXd::Constant(n, nudge), grid);
          break;
        } catch (const std::invalid_argument& e) {
          if (nudge == -0.1 || std::string(e.what()).find("at t = 0 s") == std::string::npos) throw;
        }
      }
      pathRef = ref.get();
      what = "--path " + pathSpec;
      reference = std::move(ref);
    } else {
      reference = std::make_unique<trajectories::JointReference>(trajectories::JointReference::hold(start));
      what = "the held posture (--posture or --x0)";
    }
    if (controller == "lp") {
      requireWithinStateBounds(*reference, robotStateBounds(model, v), model.description, integrator.sampleTime,
                               duration, what);
      requireFollowableTorque(*plant, *reference, bounds, integrator.sampleTime, duration, what);
    }
    parts.reference = std::move(reference);
    parts.columns.push_back(std::make_unique<TipColumns>(*plant, model.tipFrame, pathRef));
    if (!optionalText(v, "wall").empty()) parts.constraints = wallOf(optionalText(v, "wall"), *plant);
    if (controller == "open-loop") {
      InputSchedule schedule;
      if (!optionalText(v, "input-file").empty()) schedule = readInputSchedule(optionalText(v, "input-file"), model.numInputs());
      parts.controller = std::make_unique<OpenLoopController>(std::move(schedule), model.numInputs());
      parts.controllerKind = "open-loop";
    }
    parts.plant = std::move(plant);
    return parts;
  };
  d.parameters = [](const OptionValues& v) {
    Json j = robotModelParameters(robotModelOf(v));
    const std::string pathSpec = pathSpecOf(v);
    j["reference"] = !optionalText(v, "joint-reference").empty() ? "joint reference " + optionalText(v, "joint-reference")
                     : !pathSpec.empty() ? "task-space path " + pathSpec + ", joint reference by inverse kinematics"
                                         : "hold the initial posture";
    if (!optionalText(v, "wall").empty()) j["wall"] = optionalText(v, "wall");
    if (v.text("controller") == "open-loop")
      j["input_file"] = optionalText(v, "input-file").empty() ? Json(nullptr) : Json(optionalText(v, "input-file"));
    return j;
  };
  return d;
}

}  // namespace app
