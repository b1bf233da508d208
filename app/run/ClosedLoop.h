// app::runClosedLoop — the sample loop of every simulation scenario and its in-memory record.
//
// Loop (k = 0..K, K = numSamples − 1, t_k = k·dt):
//   read x(k), t_k; evaluate x_d(k), x_d(k+1); plant model at x(k); controller -> u(k);
//   record (t, x, x_d, u, the LP's statistics, the extra columns); if k < K: plant.step(u(k)).
// The last sample's u(K) is the input the controller would apply next; it is recorded (so every
// row has an input) but never applied. A run starts at ClosedLoopParts::x0 if given, else at
// x_d(0) + x0Offset (on the reference without an offset).
//
// A failed LP (status other than optimal): the sample index, time and status go to `log` (the
// first 20, then a count), the input is held at the previous sample's u (zero at k = 0) and the
// status is recorded; with LpFailurePolicy::kHold (default) the run goes on and the caller turns
// failedLps > 0 into exit code 3, with kStop the run ends after that sample.
// The run also ends early, keeping the samples recorded so far (the record is truncated to
// them, RunResult::end says why):
//   - when *ClosedLoopParts::stopRequest becomes non-zero (a signal, app/run/Interruption.h):
//     after the sample in progress is recorded, before the plant is stepped (the controller's
//     solve in progress, if the same flag was given to Controller::interruptSolvesWith, ends
//     early with status "interrupted" and the previous input is recorded for that sample);
//   - when plant.step throws (integrator failure, non-finite state; dynamics names the sample):
//     the sample whose step failed is the last one kept.
//   - when a sample's LP stops on its per-sample pivot bound (Status::kIterationLimit, the
//     bound of app/control/SampleIterationLimit.h): that sample is the last one kept (input
//     held), RunEnd::kFailed with a message naming the sample, its time and the pivots, since
//     every later sample would take as long; likewise on its time bound (Status::kTimeLimit,
//     LpControllerSettings::lpTimeLimitSeconds, --lp-time-limit);
//   - when the measurement, the model or the controller throws (e.g. a state whose LP bound
//     reaches 1e20): that sample is the last one kept, with the previous input held and the LP
//     status numerical_failure, RunEnd::kFailed with a message naming the sample and the time.
// What the controller sees (issue 11): without a measurement the true state x(k) and the model
// at it; with a Measurement the measured y(k) (then the full state, possibly noisy) and the model
// at y; with a KalmanFilter (which needs the measurement) x̂(k|k) after its correction with
// y(k), the model at x̂ (Plant::modelAt) with the estimated disturbance folded in (and given as
// ControlInput::disturbance), and after u(k) is fixed (held or not) the filter's prediction.
// The record's x is always the true state; y, x̂, d̂ reach the extra columns (SampleContext).
// Inside the loop nothing allocates and nothing is written (the record is preallocated), except
// the progress bar's line on a terminal (ClosedLoopParts::progress, after the sample's step), the
// log lines of the first 20 LP failures and soft fallbacks, and --on-infeasible soft's build of
// its soft LP at the first sample that needs it; Simbody's own allocations in the plant's step
// and model are counted in tests/app/TestScenarioAllocations.cpp.
// --realtime (ClosedLoopParts::pacer): each sample waits for its release t0 + k·dt on the wall
// clock before x(k) is read, and u(k) is reported ready after the controller
// (app/run/RealtimePacer.h); the simulation itself is the same.
#pragma once

#include <csignal>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/control/Controller.h"
#include "app/control/KalmanFilter.h"
#include "app/run/Measurement.h"
#include "app/run/RealtimePacer.h"
#include "app/run/Recorder.h"
#include "app/run/SampleColumns.h"
#include "dynamics/Plant.h"
#include "trajectories/Reference.h"

namespace app {

// Wall-clock split of a run (steady clock), s.
struct RunTiming {
  double setup = 0.0;       // checking the options, building plant, reference, controller
  double loop = 0.0;        // whole sample loop
  double plantStep = 0.0;   // plant.step (Simbody integration)
  double model = 0.0;       // plant.model (A, B, g at x(k)); with issue 11's measurement and
                            // filter also y(k), the correction and the model at x̂
  double reference = 0.0;   // x_d(k), x_d(k+1)
  double controller = 0.0;  // controller.control (LP update + solve, or LQR)
  double recording = 0.0;   // Recorder::record and the extra columns
};

// How a run ended.
enum class RunEnd {
  kCompleted,         // all samples
  kInterrupted,       // a stop request (SIGINT/SIGTERM)
  kStoppedOnLpFailure,  // an LP not optimal under LpFailurePolicy::kStop
  kFailed,            // plant.step threw
};
// "completed", "interrupted", "stopped_on_lp_failure", "failed" (the JSON's end.reason).
const char* toString(RunEnd end);

// What the loop does after a sample whose LP did not end optimal (--on-infeasible).
enum class LpFailurePolicy {
  kHold,  // hold the previous input and go on
  kStop,  // hold the previous input for the record and end the run after this sample
  // The controller applies the soft-bounded LP's input (app/control/SoftFallbackController.h;
  // such a sample is logged and counted in RunResult::softFallbacks, not a failure); a sample
  // where the soft LP fails too is held, as kHold.
  kSoft,
};

// "hold", "stop", "soft" (the option's words, the JSON's parameters.on_infeasible).
const char* toString(LpFailurePolicy policy);

struct RunResult {
  std::unique_ptr<Recorder> record;  // the samples recorded (all, or up to the early end)
  RunTiming timing;          // setup is the caller's (left 0 here)
  int failedLps = 0;         // samples whose LP did not end optimal
  int softFallbacks = 0;     // samples whose input came from the soft-bounded LP (kSoft)
  dynamics::IntegratorStats integrator;  // Simbody integrator work over the run
  RunEnd end = RunEnd::kCompleted;
  int endSample = -1;      // early ends: the last sample recorded (k), else -1
  double endTime = 0.0;    // early ends: its time t_k, s
  int signal = 0;          // kInterrupted: the signal number that was requested
  std::string endMessage;  // kFailed: what plant.step threw
  std::optional<RealtimeReport> realtime;  // --realtime runs (set by the pacer's owner)
};

class ProgressBar;

// What one loop runs on; the caller keeps ownership.
struct ClosedLoopParts {
  dynamics::Plant* plant = nullptr;
  const trajectories::Reference* reference = nullptr;
  Controller* controller = nullptr;
  std::vector<SampleColumns*> columns;  // extra CSV columns, in order
  bool recordsLp = false;               // record the LP statistics (LP controllers)
  std::vector<double> x0, x0Offset;     // the start (n entries each, or empty; see above)
  // What the controller sees (see above); null: the true state. The estimator needs the
  // measurement and starts at x̂(0|−1) = x(0), the run's configured start.
  const Measurement* measurement = nullptr;
  KalmanFilter* estimator = nullptr;
  LpFailurePolicy onLpFailure = LpFailurePolicy::kHold;
  // Polled after every sample; non-zero (a signal number) ends the run. Null: never.
  const volatile std::sig_atomic_t* stopRequest = nullptr;
  // --realtime: the loop waits for sample k's release before reading x(k) and reports u(k)
  // ready after the controller (app/run/RealtimePacer.h; prepared by the caller). Null: unpaced.
  RealtimePacer* pacer = nullptr;
  // Told the samples done after each sample (app/output/ProgressBar.h). Null: none.
  ProgressBar* progress = nullptr;
};

// Runs numSamples (≥ 1) samples of dt seconds. Throws what the reference or the controller throw
// (the record is then lost); a throwing plant.step ends the run as kFailed (see above).
RunResult runClosedLoop(const ClosedLoopParts& parts, double dt, int numSamples, std::ostream& log);

}  // namespace app
