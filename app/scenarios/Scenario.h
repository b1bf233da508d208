// app::Scenario — one closed-loop experiment: plant (Simbody), reference, controller, the sample
// loop and its in-memory record.
//
// Loop (k = 0..K, K = round(duration / dt), so K + 1 recorded samples at t_k = k·dt):
//   read x(k), t_k; evaluate x_d(k), x_d(k+1); plant model at x(k); controller -> u(k);
//   record; if k < K: plant.step(u(k)).
// The last sample's u(K) is the input the controller would apply next; it is recorded (so every
// row has an input) but never applied. Every run starts on the reference: x(0) = x_d(0).
//
// A failed LP (status other than optimal) does not stop the run: the sample index, time and
// status go to the error stream, the input is held at the previous sample's u (zero at k = 0),
// the status is recorded, and the caller turns failedLps > 0 into exit code 3.
#pragma once

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "app/control/Controller.h"
#include "app/run/Recorder.h"
#include "dynamics/Plant.h"
#include "trajectories/Reference.h"

namespace dynamics {
class TwoLinkArm;
}
namespace trajectories {
class ArmCircleReference;
}

namespace app {

enum class ScenarioKind { kMass, kMassLqr, kChain, kArmCircle };
const char* toString(ScenarioKind kind);  // "mass", "mass-lqr", "chain", "arm-circle"
// Throws std::invalid_argument naming the input and the accepted names.
ScenarioKind parseScenarioKind(const std::string& text);

inline constexpr double kTwoPi = 6.283185307179586;

// Every parameter of a run. Defaults are the report's (shared/method.md); the vectors left empty
// take the scenario's default (see defaultsFor()).
struct ScenarioSettings {
  ScenarioKind kind = ScenarioKind::kMass;
  std::string name;                  // output base name; empty -> the scenario's name
  std::string outDir = "output";     // folder for NAME.csv and NAME.json
  double dt = 1e-3;                  // s, sample time
  double duration = kTwoPi;          // s, t runs from 0 to duration inclusive
  double umax = 10.0;                // input bound |u_i| ≤ umax (N, N·m, or input units)
  Eigen::VectorXd weights;           // n, LP objective weights w_i ≥ 0
  Eigen::VectorXd xLower, xUpper;    // n, state bounds on the predicted state
  std::string formulation = "compact";  // "standard" | "compact"
  std::string solver = "simplex";       // lp::makeSolver name
  bool referenceAtNextSample = false;   // LP compares x̂(k+1) with x_d(k+1) instead of x_d(k)
  double accuracy = 1e-10;           // Simbody integrator accuracy
  // Plants
  double mass = 1.0;                 // kg (mass, mass-lqr)
  int order = 400;                   // chain order n, 1..1000
  double l1 = 1.0, l2 = 1.0;         // m, arm link lengths
  double m1 = 1.0, m2 = 1.0;         // kg, arm link masses
  std::string elbow = "positive";    // arm inverse-kinematics branch
  Eigen::Vector2d center{1.0, 0.0};  // m, circle centre
  double radius = 0.5;               // m
  double period = kTwoPi;            // s per turn
  // LQR baseline (mass-lqr)
  Eigen::VectorXd lqrQ;              // diagonal of Q (2 entries), default [10, 1]
  double lqrR = 0.1;                 // R (1×1)
  bool clip = true;                  // clip the LQR input at ±umax
};

// The scenario's default settings (umax, weights, bounds, name, Q) filled in; for the chain the
// vectors have `order` entries (order itself is not checked here, see validate()).
ScenarioSettings defaultsFor(ScenarioKind kind, int order = 400);

int numStatesOf(const ScenarioSettings& s);  // 2, order, or 4
int numInputsOf(const ScenarioSettings& s);  // 1 or 2
// Number of recorded samples K + 1 with K = round(duration / dt).
int numSamplesOf(const ScenarioSettings& s);

// Throws std::invalid_argument naming the option (as on the command line) and what was expected:
// dt, duration > 0 and finite; at least 1 and at most 10 000 000 samples; order in 1..1000;
// weights/bounds of length n; weights ≥ 0 and finite; lower ≤ upper (no NaN); umax > 0; plant
// parameters > 0; a known formulation, solver and elbow branch; a name without '/' (empty means
// the scenario's name). x(0) = x_d(0) outside the state bounds is not rejected: the LP then
// reports infeasible samples, which the run records (exit code 3).
void validate(const ScenarioSettings& s);

// Throw std::invalid_argument naming `option` and the accepted names unless `name` is one of
// lp::availableSolvers() / "standard" or "compact" (the LP formulations).
void requireKnownSolver(const std::string& name, const std::string& option);
void requireKnownFormulation(const std::string& name, const std::string& option);

// Units for tracking-error and input summaries ("m", "m/s", "rad", "rad/s", "N", "N·m", or
// "state units" / "input units" for the chain).
std::vector<std::string> stateUnits(const ScenarioSettings& s);
std::vector<std::string> inputUnits(const ScenarioSettings& s);

// Wall-clock split of a run (steady clock), s.
struct RunTiming {
  double setup = 0.0;       // building plant, reference, controller
  double loop = 0.0;        // whole sample loop
  double plantStep = 0.0;   // plant.step (Simbody integration)
  double model = 0.0;       // plant.model (A, B, g at x(k))
  double reference = 0.0;   // x_d(k), x_d(k+1), end-effector reference
  double controller = 0.0;  // controller.control (LP update + solve, or LQR)
  double recording = 0.0;   // Recorder::record (+ end-effector readout)
};

struct RunResult {
  std::unique_ptr<Recorder> record;
  RunTiming timing;
  int failedLps = 0;  // samples whose LP did not end optimal
  dynamics::IntegratorStats integrator;  // Simbody integrator work over the run
};

// A built experiment. Owns plant, reference and controller.
class Scenario {
 public:
  // Validates s, then builds the plant, reference and controller. Throws std::invalid_argument on
  // bad settings (including a circle the arm cannot follow), before anything runs.
  explicit Scenario(const ScenarioSettings& s);
  ~Scenario();
  Scenario(const Scenario&) = delete;
  Scenario& operator=(const Scenario&) = delete;

  const ScenarioSettings& settings() const { return settings_; }
  bool usesLp() const { return settings_.kind != ScenarioKind::kMassLqr; }
  bool isArm() const { return settings_.kind == ScenarioKind::kArmCircle; }
  const Eigen::MatrixXd& lqrGain() const { return lqrGain_; }  // empty unless mass-lqr

  // Runs the loop described at the top of this header. LP failures are reported on `err`.
  RunResult run(std::ostream& err);

 private:
  ScenarioSettings settings_;
  std::unique_ptr<dynamics::Plant> plant_;
  std::unique_ptr<trajectories::Reference> reference_;
  std::unique_ptr<Controller> controller_;
  dynamics::TwoLinkArm* arm_ = nullptr;  // plant_ as an arm (arm-circle only)
  const trajectories::ArmCircleReference* armReference_ = nullptr;
  Eigen::MatrixXd lqrGain_;
  double setupSeconds_ = 0.0;
};

}  // namespace app
