#include "app/output/RunJson.h"

#include <algorithm>
#include <ostream>
#include <stdexcept>

#include "app/run/Interruption.h"

namespace app {

namespace {

Json errorStats(const ErrorStats& e) {
  Json j;
  j["max"] = e.max;
  j["rms"] = e.rms;
  return j;
}

Json lpBlock(const RunSummary& s) {
  Json counts = Json::object();
  for (const auto& [status, count] : s.lpStatusCounts) counts[status] = count;
  return Json{{"solve_time_unit", "us"},
              {"solve_time_median_us", s.lpMedianMicros},
              {"solve_time_p99_us", s.lpP99Micros},
              {"solve_time_max_us", s.lpMaxMicros},
              {"solve_time_mean_us", s.lpMeanMicros},
              {"warm_max_us", s.lpWarmMaxMicros},
              {"warm_max_sample", s.lpWarmMaxSample},
              {"warm_max_iterations", s.lpWarmMaxIterations},
              {"warm_max_over_median", s.lpWarmMaxOverMedian},
              {"total_iterations", s.lpTotalIterations},
              {"non_optimal", s.lpNonOptimal},
              {"status_counts", counts}};
}

Json runTime(const RunTiming& tm, double csvWriteSeconds) {
  return Json{{"setup", tm.setup},           {"loop", tm.loop},
              {"plant_step", tm.plantStep},  {"model", tm.model},
              {"reference", tm.reference},   {"controller", tm.controller},
              {"recording", tm.recording},   {"csv_write", csvWriteSeconds},
              {"total", tm.setup + tm.loop + csvWriteSeconds}};
}

// Issue 19: the loop's cost split per sample, µs (wall clock; means over the samples recorded):
// the plant's step (Simbody), the model (M, c, G and with the Taylor model its differences; with
// an estimator also the filter), the reference, the controller, and of the controller the LP
// solve itself (the lp block's mean) and the rest (discretisation, constraints' Jacobians, the LP
// update), the recording; real_time_factor = dt·samples / loop.
Json perSampleCost(const RunTiming& tm, const RunSummary& s, bool hasLp) {
  const double n = std::max(1, s.numSamples), us = 1e6 / n;
  Json j{{"plant_step", tm.plantStep * us}, {"model", tm.model * us},       {"reference", tm.reference * us},
         {"controller", tm.controller * us}, {"recording", tm.recording * us}, {"loop", tm.loop * us}};
  if (hasLp) {
    j["lp_solve"] = s.lpMeanMicros;
    j["controller_besides_lp"] = tm.controller * us - s.lpMeanMicros;
  }
  return j;
}

Json endBlock(const RunReport& r) {
  const bool early = r.end != RunEnd::kCompleted;
  Json j;
  j["reason"] = toString(r.end);
  j["last_sample"] = early ? Json(r.endSample) : Json(nullptr);
  j["t_s"] = early ? Json(r.endTime) : Json(nullptr);
  j["signal"] = r.end == RunEnd::kInterrupted ? Json(signalName(r.endSignal)) : Json(nullptr);
  j["message"] = r.endMessage;
  return j;
}

Json nullIfEmpty(const std::string& s) { return s.empty() ? Json(nullptr) : Json(s); }

Json realtimeBlock(const RealtimeReport& r) {
  Json j;
  j["clock"] = "CLOCK_MONOTONIC";
  j["period_us"] = r.periodMicros;
  j["samples"] = r.samples;
  j["wall_time_s"] = r.wallSeconds;
  j["latency_unit"] = "us";
  j["latency_median_us"] = r.latencyMedianMicros;
  j["latency_p99_us"] = r.latencyP99Micros;
  j["latency_p999_us"] = r.latencyP999Micros;
  j["latency_max_us"] = r.latencyMaxMicros;
  j["wakeup_median_us"] = r.wakeupMedianMicros;
  j["wakeup_max_us"] = r.wakeupMaxMicros;
  j["deadline_misses"] = r.deadlineMisses;
  j["deadline_miss_episodes"] = r.missEpisodes;
  j["worst_lateness_us"] = r.samples > 0 ? Json(r.worstLatenessMicros) : Json(nullptr);
  j["worst_lateness_sample"] = r.samples > 0 ? Json(r.worstLatenessSample) : Json(nullptr);
  j["memory_locked"] = r.memoryLocked;
  j["memory_lock_error"] = nullIfEmpty(r.memoryLockError);
  j["scheduler"] = r.scheduler;
  j["priority"] = r.priority;
  j["scheduler_error"] = nullIfEmpty(r.schedulerError);
  return j;
}

}  // namespace

Json runJson(const RunReport& report) {
  const RunSummary& sum = *report.summary;
  Json j;
  j["scenario"] = report.scenario;
  j["name"] = report.name;
  j["controller"] = report.controller;
  j["exit_code"] = report.exitCode;
  j["parameters"] = report.parameters;

  j["tracking_error"] = Json::array();
  for (std::size_t i = 0; i < sum.stateError.size(); ++i) {
    Json e;
    e["state"] = "x" + std::to_string(i + 1);
    e["unit"] = report.stateUnits[i];
    e.update(errorStats(sum.stateError[i]));
    j["tracking_error"].push_back(e);
  }
  if (sum.hasEndEffector) {
    Json e;
    e["unit"] = "m";
    e.update(errorStats(sum.endEffectorError));
    j["end_effector_error"] = e;
  }
  j["input"] = Json::array();
  for (std::size_t i = 0; i < sum.maxAbsInput.size(); ++i) {
    Json e;
    e["input"] = "u" + std::to_string(i + 1);
    e["unit"] = report.inputUnits[i];
    e["max_abs"] = sum.maxAbsInput[i];
    e["effort"] = sum.inputEffort[i];
    e["effort_unit"] = report.inputUnits[i] + "·s";
    j["input"].push_back(e);
  }
  if (!sum.stateError.empty()) {
    const int w = sum.worstState;
    Json e;
    e["state"] = "x" + std::to_string(w + 1);
    e["unit"] = report.stateUnits[w];
    e.update(errorStats(sum.stateError[w]));
    e["sample"] = sum.worstStateSample;
    e["t_s"] = sum.worstStateTime;
    j["worst_tracked_state"] = e;
  }
  j["max_abs_u"] = sum.maxAbsU;
  j["max_abs_u_unit"] = report.inputUnits.front();
  j["samples_at_input_bound"] = sum.samplesAtInputBound;
  if (sum.hasLp) {
    j["lp"] = lpBlock(sum);
    if (report.listNonOptimalSamples) {
      Json ranges = Json::array();
      for (const auto& [first, last] : sum.lpNonOptimalRanges) ranges.push_back(Json::array({first, last}));
      j["lp"]["non_optimal_samples"] = ranges;
    }
    if (report.softFallbackSamples >= 0) j["lp"]["soft_fallback_samples"] = report.softFallbackSamples;
  }
  j["integrator"] = Json{{"steps_taken", report.integrator.stepsTaken},
                         {"steps_attempted", report.integrator.stepsAttempted},
                         {"realizations", report.integrator.realizations}};
  j["run_time_s"] = runTime(report.timing, report.csvWriteSeconds);
  j["run_time_per_sample_us"] = perSampleCost(report.timing, sum, j.contains("lp"));
  j["samples_recorded"] = sum.numSamples;
  j["interrupted"] = report.end == RunEnd::kInterrupted;
  j["failed"] = report.end == RunEnd::kFailed;
  j["end"] = endBlock(report);
  if (report.realtime) j["realtime"] = realtimeBlock(*report.realtime);
  return j;
}

std::string dumpJson(const Json& j) {
  return j.dump(2, ' ', false, Json::error_handler_t::replace);
}

void writeJson(std::ostream& out, const RunReport& report) {
  out << dumpJson(runJson(report)) << '\n';
  if (!out) throw std::runtime_error("writing the JSON summary failed");
}

}  // namespace app
