// app::runJson — the JSON summary of a run (README "JSON summary"), built with nlohmann-json
// (ordered_json: the fields in the order below; non-finite numbers are written as null):
//
//   scenario, name, controller, exit_code,
//   parameters {…as the scenario's option groups and descriptor put them…},
//   tracking_error [{state, unit, max, rms}], end_effector_error {unit, max, rms} (arm only),
//   worst_tracked_state {state, unit, max, rms, sample, t_s},
//   input [{input, unit, max_abs, effort, effort_unit}], max_abs_u, max_abs_u_unit,
//   samples_at_input_bound, lp {…} (LP controllers only), integrator {…}, run_time_s {…},
//   samples_recorded (the CSV's rows), interrupted, failed,
//   end {reason (completed | interrupted | stopped_on_lp_failure | failed), last_sample, t_s,
//        signal, message} (how the loop ended; last_sample and t_s null for a completed run),
//   realtime {...} (--realtime runs only: app/run/RealtimePacer.h's measurements and set-up)
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/output/Summary.h"
#include "app/run/ClosedLoop.h"

namespace app {

using Json = nlohmann::ordered_json;

// Everything the JSON summary reports.
struct RunReport {
  std::string scenario;    // the scenario's name
  std::string name;        // the output base name
  std::string controller;  // "lp" | "lqr"
  int exitCode = 0;        // the exit code the run ends with (0, or 3 after LP failures)
  Json parameters = Json::object();
  const RunSummary* summary = nullptr;
  std::vector<std::string> stateUnits, inputUnits;  // n and r units ("m", "N·m", …)
  RunTiming timing;
  dynamics::IntegratorStats integrator;
  double csvWriteSeconds = 0.0;
  // Write lp.non_optimal_samples ([[first, last], ...] sample ranges): horizon-controller runs
  // (the one-step runs' JSON keeps the keys it had).
  bool listNonOptimalSamples = false;
  // --on-infeasible soft: lp.soft_fallback_samples, the samples whose input came from the
  // soft-bounded LP (-1: another policy, no key).
  int softFallbackSamples = -1;
  RunEnd end = RunEnd::kCompleted;  // how the loop ended, and for early ends:
  int endSample = -1;               // the last sample kept
  double endTime = 0.0;             // its time, s
  int endSignal = 0;                // kInterrupted: the signal
  std::string endMessage;           // kFailed: why
  std::optional<RealtimeReport> realtime;  // --realtime runs
};

Json runJson(const RunReport& report);
// Writes runJson(report), indented, with a final newline. Throws std::runtime_error if the stream
// fails.
void writeJson(std::ostream& out, const RunReport& report);
// The text of a JSON value as lpctl writes it (2-space indent; invalid UTF-8 replaced).
std::string dumpJson(const Json& j);

}  // namespace app
