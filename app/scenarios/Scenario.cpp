#include "app/scenarios/Scenario.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "app/control/LpController.h"
#include "app/control/Lqr.h"
#include "app/control/LqrController.h"
#include "dynamics/IntegratorChain.h"
#include "dynamics/PointMass.h"
#include "dynamics/TwoLinkArm.h"
#include "lp/solver/Solver.h"
#include "trajectories/Sinusoid.h"
#include "trajectories/TaskCircle.h"
#include "trajectories/TwoLinkKinematics.h"

namespace app {

namespace {

using Clock = std::chrono::steady_clock;

double secondsBetween(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// Samples × states above which the in-memory record (x and x_d) would exceed ~3 GB.
constexpr double kMaxRecordedValues = 2e8;

// The report's reference amplitude and frequency: 5 sin t (mass, chain).
constexpr double kReferenceAmplitude = 5.0;
constexpr double kReferenceOmega = 1.0;

// Joint bounds loose enough never to be active on the circle, yet finite so that the report's
// standard form (where bounds are equality right-hand sides) stays well defined.
constexpr double kArmLooseAngle = 100.0;     // rad
constexpr double kArmLooseRate = 100.0;      // rad/s
constexpr double kChainLooseBound = 1e6;     // state units

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

void requirePositiveFinite(double v, const char* option, const char* unit) {
  if (!(std::isfinite(v) && v > 0.0))
    throw std::invalid_argument(std::string(option) + " must be a finite number > 0 (" + unit +
                                "), got " + fmt(v));
}

void requireLength(const Eigen::VectorXd& v, int n, const char* option, const char* what) {
  if (v.size() != n)
    throw std::invalid_argument(std::string(option) + " must have " + std::to_string(n) +
                                " entries (" + what + "), got " + std::to_string(v.size()));
}

trajectories::CircleSpec circleSpecOf(const ScenarioSettings& s) {
  trajectories::CircleSpec c;
  c.center = s.center;
  c.radius = s.radius;
  c.period = s.period;
  c.phase = 0.0;
  return c;
}

}  // namespace

const char* toString(ScenarioKind kind) {
  switch (kind) {
    case ScenarioKind::kMass: return "mass";
    case ScenarioKind::kMassLqr: return "mass-lqr";
    case ScenarioKind::kChain: return "chain";
    case ScenarioKind::kArmCircle: return "arm-circle";
  }
  return "unknown";
}

ScenarioKind parseScenarioKind(const std::string& text) {
  for (ScenarioKind k : {ScenarioKind::kMass, ScenarioKind::kMassLqr, ScenarioKind::kChain,
                         ScenarioKind::kArmCircle})
    if (text == toString(k)) return k;
  throw std::invalid_argument("unknown scenario '" + text +
                              "' (expected mass, mass-lqr, chain or arm-circle)");
}

ScenarioSettings defaultsFor(ScenarioKind kind, int order) {
  ScenarioSettings s;
  s.kind = kind;
  s.order = order;
  s.name = toString(kind);
  switch (kind) {
    case ScenarioKind::kMass:
    case ScenarioKind::kMassLqr:
      s.umax = 10.0;
      s.weights = Eigen::Vector2d(1.0, 1.0);
      s.xLower = Eigen::Vector2d(-6.0, -50.0);
      s.xUpper = Eigen::Vector2d(6.0, 50.0);
      break;
    case ScenarioKind::kChain:
      s.umax = 10.0;
      // An invalid order gives empty vectors here; validate() reports the order itself.
      s.weights = Eigen::VectorXd::Ones(std::max(order, 0));
      s.xLower = Eigen::VectorXd::Constant(std::max(order, 0), -kChainLooseBound);
      s.xUpper = Eigen::VectorXd::Constant(std::max(order, 0), kChainLooseBound);
      break;
    case ScenarioKind::kArmCircle:
      s.umax = 50.0;
      s.weights = Eigen::Vector4d(10.0, 10.0, 1.0, 1.0);
      s.xLower = Eigen::Vector4d(-kArmLooseAngle, -kArmLooseAngle, -kArmLooseRate, -kArmLooseRate);
      s.xUpper = -s.xLower;
      break;
  }
  s.lqrQ = Eigen::Vector2d(10.0, 1.0);
  return s;
}

int numStatesOf(const ScenarioSettings& s) {
  switch (s.kind) {
    case ScenarioKind::kMass:
    case ScenarioKind::kMassLqr: return 2;
    case ScenarioKind::kChain: return s.order;
    case ScenarioKind::kArmCircle: return 4;
  }
  return 0;
}

int numInputsOf(const ScenarioSettings& s) { return s.kind == ScenarioKind::kArmCircle ? 2 : 1; }

int numSamplesOf(const ScenarioSettings& s) {
  return static_cast<int>(std::llround(s.duration / s.dt)) + 1;
}

std::vector<std::string> stateUnits(const ScenarioSettings& s) {
  switch (s.kind) {
    case ScenarioKind::kMass:
    case ScenarioKind::kMassLqr: return {"m", "m/s"};
    case ScenarioKind::kChain: return std::vector<std::string>(s.order, "state units");
    case ScenarioKind::kArmCircle: return {"rad", "rad", "rad/s", "rad/s"};
  }
  return {};
}

std::vector<std::string> inputUnits(const ScenarioSettings& s) {
  switch (s.kind) {
    case ScenarioKind::kMass:
    case ScenarioKind::kMassLqr: return {"N"};
    case ScenarioKind::kChain: return {"input units"};
    case ScenarioKind::kArmCircle: return {"N·m", "N·m"};
  }
  return {};
}

void requireKnownSolver(const std::string& name, const std::string& option) {
  const std::vector<std::string> solvers = lp::availableSolvers();
  if (std::find(solvers.begin(), solvers.end(), name) != solvers.end()) return;
  std::string list;
  for (const auto& known : solvers) list += (list.empty() ? "" : ", ") + known;
  throw std::invalid_argument(option + ": unknown solver '" + name + "' (expected one of " + list + ")");
}

void requireKnownFormulation(const std::string& name, const std::string& option) {
  if (name != "standard" && name != "compact")
    throw std::invalid_argument(option + " '" + name + "': expected standard or compact");
}

void validate(const ScenarioSettings& s) {
  requirePositiveFinite(s.dt, "--dt", "s");
  requirePositiveFinite(s.duration, "--duration", "s");
  if (s.kind == ScenarioKind::kChain && (s.order < 1 || s.order > 1000))
    throw std::invalid_argument("--order must be an integer in 1..1000, got " +
                                std::to_string(s.order));
  const double samples = std::round(s.duration / s.dt);
  if (samples < 1.0)
    throw std::invalid_argument("--duration " + fmt(s.duration) + " s is shorter than half a sample (--dt " +
                                fmt(s.dt) + " s): expected at least one sample step");
  const int n = numStatesOf(s);
  if ((samples + 1.0) * n > kMaxRecordedValues || samples > 1e8)
    throw std::invalid_argument("--duration / --dt gives " + fmt(samples) + " samples of " +
                                std::to_string(n) + " states: more than the recorder can hold (" +
                                fmt(kMaxRecordedValues) + " values); expected a shorter run");
  requirePositiveFinite(s.umax, "--umax", s.kind == ScenarioKind::kArmCircle ? "N·m" : "N");
  requirePositiveFinite(s.accuracy, "--accuracy", "integrator accuracy, relative");
  if (s.name.find('/') != std::string::npos || s.name == "." || s.name == "..")
    throw std::invalid_argument("--name '" + s.name +
                                "' must be a plain file name (no '/'), used as NAME.csv and NAME.json");
  if (s.outDir.empty())
    throw std::invalid_argument("--out must name a folder, got an empty string");

  if (s.kind == ScenarioKind::kMassLqr) {
    requireLength(s.lqrQ, 2, "--lqr-q", "diagonal of Q, one per state");
    for (int i = 0; i < 2; ++i)
      if (!(std::isfinite(s.lqrQ[i]) && s.lqrQ[i] >= 0.0))
        throw std::invalid_argument("--lqr-q entry " + std::to_string(i + 1) +
                                    " must be finite and >= 0, got " + fmt(s.lqrQ[i]));
    requirePositiveFinite(s.lqrR, "--lqr-r", "input weight");
  } else {
    requireLength(s.weights, n, "--weights", "one weight per state");
    for (int i = 0; i < n; ++i)
      if (!(std::isfinite(s.weights[i]) && s.weights[i] >= 0.0))
        throw std::invalid_argument("--weights entry " + std::to_string(i + 1) +
                                    " must be finite and >= 0, got " + fmt(s.weights[i]));
    requireLength(s.xLower, n, "--xmin", "one lower state bound per state, or one for all");
    requireLength(s.xUpper, n, "--xmax", "one upper state bound per state, or one for all");
    for (int i = 0; i < n; ++i) {
      if (std::isnan(s.xLower[i]) || std::isnan(s.xUpper[i]) || s.xLower[i] > s.xUpper[i])
        throw std::invalid_argument("state bound for x" + std::to_string(i + 1) + ": --xmin " +
                                    fmt(s.xLower[i]) + " is above --xmax " + fmt(s.xUpper[i]) +
                                    " (expected lower <= upper)");
      if (s.xLower[i] == lp::kInf || s.xUpper[i] == -lp::kInf)
        throw std::invalid_argument("state bound for x" + std::to_string(i + 1) +
                                    ": expected --xmin < +inf and --xmax > -inf");
    }
    requireKnownFormulation(s.formulation, "--formulation");
    requireKnownSolver(s.solver, "--solver");
  }

  switch (s.kind) {
    case ScenarioKind::kMass:
    case ScenarioKind::kMassLqr: requirePositiveFinite(s.mass, "--mass", "kg"); break;
    case ScenarioKind::kChain: break;
    case ScenarioKind::kArmCircle:
      requirePositiveFinite(s.l1, "--l1", "m");
      requirePositiveFinite(s.l2, "--l2", "m");
      requirePositiveFinite(s.m1, "--m1", "kg");
      requirePositiveFinite(s.m2, "--m2", "kg");
      requirePositiveFinite(s.radius, "--radius", "m");
      requirePositiveFinite(s.period, "--period", "s");
      if (!s.center.allFinite())
        throw std::invalid_argument("--center must be two finite numbers x,y (m)");
      trajectories::parseElbowBranch(s.elbow);  // throws naming the input and accepted values
      break;
  }
}

Scenario::Scenario(const ScenarioSettings& s) : settings_(s) {
  const auto start = Clock::now();
  if (settings_.name.empty()) settings_.name = toString(settings_.kind);
  validate(settings_);
  const dynamics::IntegratorSettings integrator{settings_.dt, settings_.accuracy};
  const int n = numStatesOf(settings_);
  const int r = numInputsOf(settings_);

  switch (settings_.kind) {
    case ScenarioKind::kMass:
    case ScenarioKind::kMassLqr:
      plant_ = std::make_unique<dynamics::PointMass>(settings_.mass, integrator);
      reference_ = std::make_unique<trajectories::SinusoidStack>(
          trajectories::Sinusoid(kReferenceAmplitude, kReferenceOmega), 2);
      break;
    case ScenarioKind::kChain:
      plant_ = std::make_unique<dynamics::IntegratorChain>(settings_.order, integrator);
      reference_ = std::make_unique<trajectories::SinusoidStack>(
          trajectories::Sinusoid(kReferenceAmplitude, kReferenceOmega), settings_.order);
      break;
    case ScenarioKind::kArmCircle: {
      auto arm = std::make_unique<dynamics::TwoLinkArm>(
          dynamics::TwoLinkArmParameters{settings_.l1, settings_.l2, settings_.m1, settings_.m2},
          integrator);
      arm_ = arm.get();
      plant_ = std::move(arm);
      try {
        auto ref = std::make_unique<trajectories::ArmCircleReference>(
            circleSpecOf(settings_), trajectories::ArmGeometry{settings_.l1, settings_.l2},
            trajectories::parseElbowBranch(settings_.elbow), settings_.duration);
        armReference_ = ref.get();
        reference_ = std::move(ref);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(
            std::string("the circle (--center, --radius, --period, --duration) cannot be followed "
                        "by the arm (--l1, --l2): ") + e.what());
      }
      break;
    }
  }

  if (settings_.kind == ScenarioKind::kMassLqr) {
    // The LQR gain comes from the plant's own continuous model (exact for the mass).
    Eigen::VectorXd x0;
    reference_->evaluate(0.0, &x0);
    plant_->reset(x0, 0.0);
    dynamics::LinearModel m;
    plant_->model(&m);
    const Eigen::MatrixXd A = Eigen::MatrixXd(m.A);
    const Eigen::MatrixXd Q = settings_.lqrQ.asDiagonal();
    const Eigen::MatrixXd R = Eigen::MatrixXd::Constant(1, 1, settings_.lqrR);
    lqrGain_ = solveContinuousLqr(A, m.B, Q, R);
    controller_ = std::make_unique<LqrController>(lqrGain_, Eigen::VectorXd::Constant(r, -settings_.umax),
                                                  Eigen::VectorXd::Constant(r, settings_.umax),
                                                  settings_.clip);
  } else {
    LpControllerSettings c;
    c.weights = settings_.weights;
    c.uLower = Eigen::VectorXd::Constant(r, -settings_.umax);
    c.uUpper = Eigen::VectorXd::Constant(r, settings_.umax);
    c.xLower = settings_.xLower;
    c.xUpper = settings_.xUpper;
    c.formulation = settings_.formulation == "standard" ? lp::TrackingFormulation::kStandard
                                                        : lp::TrackingFormulation::kCompact;
    c.referenceAtNextSample = settings_.referenceAtNextSample;
    c.solver = settings_.solver;
    controller_ = std::make_unique<LpController>(c, n, r);
  }
  setupSeconds_ = secondsBetween(start, Clock::now());
}

Scenario::~Scenario() = default;

RunResult Scenario::run(std::ostream& err) {
  const ScenarioSettings& s = settings_;
  const int numSamples = numSamplesOf(s);
  const int lastStep = numSamples - 1;
  const int n = numStatesOf(s);
  const int r = numInputsOf(s);
  constexpr int kMaxReportedFailures = 20;

  RunResult result;
  result.timing.setup = setupSeconds_;
  result.record = std::make_unique<Recorder>(numSamples, n, r, isArm(), usesLp());
  Recorder& rec = *result.record;

  Eigen::VectorXd xd(n), xdNext(n), u = Eigen::VectorXd::Zero(r), uHeld = Eigen::VectorXd::Zero(r);
  dynamics::LinearModel model;
  reference_->evaluate(0.0, &xd);
  plant_->reset(xd, 0.0);  // every run starts on the reference

  RunTiming& tm = result.timing;
  const auto loopStart = Clock::now();
  for (int k = 0; k <= lastStep; ++k) {
    const double t = plant_->time();  // exactly k·dt
    const Eigen::VectorXd& x = plant_->state();
    const auto t0 = Clock::now();
    reference_->evaluate(t, &xd);
    reference_->evaluate(static_cast<double>(k + 1) * s.dt, &xdNext);
    Eigen::Vector2d pRef = Eigen::Vector2d::Zero();
    if (armReference_ != nullptr) pRef = armReference_->endEffector(t);
    const auto t1 = Clock::now();
    plant_->model(&model);
    const auto t2 = Clock::now();
    ControlInput in;
    in.t = t;
    in.x = &x;
    in.xd = &xd;
    in.xdNext = &xdNext;
    in.model = &model;
    in.dt = s.dt;
    const ControlStats stats = controller_->control(in, &u);
    const auto t3 = Clock::now();
    if (stats.hasLp && stats.status != lp::Status::kOptimal) {
      // Keep going with the previous sample's input; the status is recorded and the caller
      // turns any failure into a non-zero exit code.
      ++result.failedLps;
      u = uHeld;
      if (result.failedLps <= kMaxReportedFailures)
        err << "lpctl: LP failed at sample " << k << " (t = " << t << " s): status "
            << lp::toString(stats.status) << "; holding the previous input\n";
    }
    uHeld = u;
    rec.record(k, t, x, xd, u, stats);
    if (arm_ != nullptr) rec.recordEndEffector(k, arm_->endEffectorPosition(), pRef);
    const auto t4 = Clock::now();
    if (k < lastStep) plant_->step(u);
    const auto t5 = Clock::now();
    tm.reference += secondsBetween(t0, t1);
    tm.model += secondsBetween(t1, t2);
    tm.controller += secondsBetween(t2, t3);
    tm.recording += secondsBetween(t3, t4);
    tm.plantStep += secondsBetween(t4, t5);
  }
  tm.loop = secondsBetween(loopStart, Clock::now());
  result.integrator = plant_->integratorStats();
  if (result.failedLps > kMaxReportedFailures)
    err << "lpctl: " << result.failedLps << " LP failures in total (only the first "
        << kMaxReportedFailures << " were listed)\n";
  return result;
}

}  // namespace app
