// app::runScenario — one simulation scenario run in-process from its options as text, the one
// path the command line (`lpctl NAME ...`) and in-process callers (tests, a parameter sweep)
// share:
//
//   1. options:  the descriptor's option list (app/scenarios/Registry.h) parses `options`
//                (name -> text, as the command line gives it; defaults filled in) and checks
//                every value; then the groups check what depends on the plant;
//   2. build:    plant, reference, extra columns, controller (timed as setup);
//   3. output folder (RunRequest::writeFiles only): created and probed;
//   4. the closed loop (app/run/ClosedLoop.h), the summary, the JSON report;
//   5. files (writeFiles only): DIR/NAME.csv and DIR/NAME.json, complete or not at all
//      (app/output/OutputFiles.h).
// Anything wrong in 1-3 is bad input: exit code 2, the message names the option and what was
// expected, and no file or folder exists afterwards. A run whose per-sample LPs did not all end
// optimal is exit code 3 (under --on-infeasible stop the run ends at the first one). A run that
// ends early keeps the samples recorded up to its end in the files (RunOutcome::end): a plant
// step that fails (integrator failure, non-finite state) is exit code 4, a stop request (SIGINT,
// SIGTERM with RunRequest::stopOnSignals) 128 + the signal. Any other failure in 4-5 is exit
// code 4 with no files (a failed write keeps the earlier pair).
#pragma once

#include <csignal>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/Options.h"
#include "app/output/RunJson.h"
#include "app/output/Summary.h"
#include "app/run/ClosedLoop.h"
#include "app/scenarios/EstimationOptions.h"
#include "app/scenarios/RunModeOptions.h"
#include "app/scenarios/ScenarioDescriptor.h"
#include "app/scenarios/SimulationOptions.h"

namespace app {

struct RunRequest {
  bool writeFiles = false;       // prepare --out and write DIR/NAME.csv and DIR/NAME.json
  bool keepRecord = false;       // hand the in-memory record back in RunOutcome::record
  std::ostream* log = nullptr;   // per-sample LP failures (the first 20, then a count); null: dropped
  // SIGINT/SIGTERM end the run after the sample in progress (app/run/Interruption.h); the
  // handlers are installed for the run and the file writing only. The command line sets it.
  bool stopOnSignals = false;
  // A progress bar of the samples is drawn here (app/output/ProgressBar.h) unless --quiet; the
  // command line sets it only when standard error is a terminal. Null: none.
  std::ostream* progress = nullptr;
};

struct RunOutcome {
  // 0, 2 (bad input), 3 (some per-sample LP not optimal), 4 (run failed), 130/143 (interrupted)
  int exitCode = 0;
  std::string message;   // exit codes 2 and 4: one line, without the "lpctl NAME: " prefix
  // How the loop ended (kCompleted also when it never ran), the last sample kept and its time
  // (early ends), and the signal (kInterrupted).
  RunEnd end = RunEnd::kCompleted;
  int endSample = -1;
  double endTime = 0.0;
  int signal = 0;
  // Whenever the loop ran (exit codes 0, 3, 130, 143, and 4 when end == kFailed):
  RunSummary summary;    // tracking errors, max |u|, effort, samples at bound, LP statistics
  int failedLps = 0;     // samples whose LP did not end optimal
  std::vector<std::string> stateUnits, inputUnits;
  double dt = 0.0;       // s
  RunTiming timing;
  std::optional<RealtimeReport> realtime;  // --realtime runs
  Json report;           // the JSON summary (NAME.json when written)
  std::string csvPath, jsonPath;      // the files written (writeFiles), else empty
  std::unique_ptr<Recorder> record;   // keepRecord only
};

// A scenario whose options are checked and whose plant, reference and controller are built.
class PreparedScenario {
 public:
  ~PreparedScenario();
  PreparedScenario(const PreparedScenario&) = delete;
  PreparedScenario& operator=(const PreparedScenario&) = delete;

  const ScenarioDescriptor& descriptor() const { return *descriptor_; }
  const SimulationSettings& simulation() const { return simulation_; }
  const RunMode& runMode() const { return runMode_; }
  const EstimationSettings& estimation() const { return estimation_; }
  // The Kalman filter, or null (--estimator none).
  const KalmanFilter* estimator() const { return estimator_.get(); }
  const PlantShape& shape() const { return shape_; }
  // The JSON `parameters` object: simulation group, plant and reference, controller.
  const Json& parameters() const { return parameters_; }
  double setupSeconds() const { return setupSeconds_; }
  // The built controller (e.g. to record a horizon controller's trace before run()).
  Controller& controller() { return *controller_; }
  // --on-infeasible (hold for controllers without an LP).
  LpFailurePolicy lpFailurePolicy() const { return onLpFailure_; }

  // Runs the closed loop once (a second call throws std::logic_error). LP failures go to `log`,
  // and with --realtime what the pacer was not permitted to set up (RunResult::realtime has the
  // measurements). `progress` (may be null) is told the samples done.
  RunResult run(std::ostream& log, ProgressBar* progress = nullptr);
  // The run ends after the sample in which *request becomes non-zero (null: never).
  void stopWhen(const volatile std::sig_atomic_t* request);
  // The JSON report of a run of this scenario with `summary` (held by pointer) ending with
  // `exitCode`: names, controller, parameters, units (timing and integrator left to the caller).
  RunReport report(const RunSummary& summary, int exitCode) const;

 private:
  friend std::unique_ptr<PreparedScenario> prepareScenario(const std::string&, const OptionMap&);
  PreparedScenario() = default;
  const ScenarioDescriptor* descriptor_ = nullptr;
  SimulationSettings simulation_;
  RunMode runMode_;
  PlantShape shape_;
  ScenarioParts parts_;
  EstimationSettings estimation_;
  std::unique_ptr<Measurement> measurement_;   // null: the controller sees x exactly
  std::unique_ptr<KalmanFilter> estimator_;
  std::unique_ptr<Controller> controller_;
  LpFailurePolicy onLpFailure_ = LpFailurePolicy::kHold;
  // The JSON's "controller" and whether the LP columns are recorded: the descriptor's group,
  // or the scenario's own controller (ScenarioParts::controller, e.g. robot's open loop).
  std::string controllerKind_;
  bool recordsLp_ = false;
  const volatile std::sig_atomic_t* stopRequest_ = nullptr;
  Json parameters_;
  double setupSeconds_ = 0.0;
  bool ran_ = false;
};

// Steps 1 and 2 above. Throws std::invalid_argument naming the option (or the unknown scenario).
std::unique_ptr<PreparedScenario> prepareScenario(const std::string& name, const OptionMap& options);

// Steps 1-5. Never throws for bad input or a failed run: see exitCode and message.
RunOutcome runScenario(const std::string& name, const OptionMap& options,
                       const RunRequest& request = {});

// Writes the files of a run made without them (RunRequest::keepRecord, writeFiles false) as
// `lpctl SCENARIO --out dir --name name` would have written them: DIR/NAME.csv from the record and
// DIR/NAME.json from o.report with its `name`, `parameters.out` and `run_time_s` (csv_write, total)
// set for this write (o.report is updated to match; o.csvPath/o.jsonPath name the files). The
// files are written as a pair (app/output/OutputFiles.h). Throws std::invalid_argument naming
// --out or --name (the command line's checks and messages), std::logic_error when o has no record,
// std::runtime_error when a write fails (nothing of this write remains).
void writeRunOutcome(RunOutcome& o, const std::string& dir, const std::string& name);

}  // namespace app
