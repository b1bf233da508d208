#include "app/run/ClosedLoop.h"

#include <chrono>
#include <exception>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "app/output/ProgressBar.h"

namespace app {

namespace {

using Clock = std::chrono::steady_clock;

double secondsBetween(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

constexpr int kMaxReportedFailures = 20;

}  // namespace

const char* toString(RunEnd end) {
  switch (end) {
    case RunEnd::kCompleted: return "completed";
    case RunEnd::kInterrupted: return "interrupted";
    case RunEnd::kStoppedOnLpFailure: return "stopped_on_lp_failure";
    case RunEnd::kFailed: return "failed";
  }
  return "?";
}

const char* toString(LpFailurePolicy policy) {
  switch (policy) {
    case LpFailurePolicy::kHold: return "hold";
    case LpFailurePolicy::kStop: return "stop";
    case LpFailurePolicy::kSoft: return "soft";
  }
  return "?";
}

RunResult runClosedLoop(const ClosedLoopParts& parts, double dt, int numSamples, std::ostream& log) {
  dynamics::Plant& plant = *parts.plant;
  const trajectories::Reference& reference = *parts.reference;
  Controller& controller = *parts.controller;
  const int lastStep = numSamples - 1;
  const int n = plant.numStates();
  const int r = plant.numInputs();

  std::vector<std::string> extraNames;
  std::vector<int> extraOffset;
  for (const SampleColumns* c : parts.columns) {
    extraOffset.push_back(static_cast<int>(extraNames.size()));
    for (std::string& name : c->names()) extraNames.push_back(std::move(name));
  }

  RunResult result;
  result.record = std::make_unique<Recorder>(numSamples, n, r, std::move(extraNames), parts.recordsLp);
  Recorder& rec = *result.record;

  Eigen::VectorXd xd(n), xdNext(n), u = Eigen::VectorXd::Zero(r), uHeld = Eigen::VectorXd::Zero(r);
  dynamics::LinearModel model;
  reference.evaluate(0.0, &xd);
  if (!parts.x0.empty()) {
    plant.reset(Eigen::Map<const Eigen::VectorXd>(parts.x0.data(), n), 0.0);
  } else {
    if (!parts.x0Offset.empty()) xd += Eigen::Map<const Eigen::VectorXd>(parts.x0Offset.data(), n);
    plant.reset(xd, 0.0);  // on the reference, or off it by the offset
  }
  Measurement const* const measurement = parts.measurement;
  KalmanFilter* const estimator = measurement != nullptr ? parts.estimator : nullptr;
  Eigen::VectorXd y = Eigen::VectorXd::Zero(measurement != nullptr ? measurement->numMeasured() : 0);
  if (estimator != nullptr) estimator->reset(plant.state());
  const bool compensates = estimator != nullptr && estimator->settings().estimateDisturbance;

  RunTiming& tm = result.timing;
  const auto loopStart = Clock::now();
  for (int k = 0; k <= lastStep; ++k) {
    if (parts.pacer != nullptr) parts.pacer->waitForRelease(k);
    const double t = plant.time();  // exactly k·dt
    const Eigen::VectorXd& x = plant.state();
    const auto t0 = Clock::now();
    reference.evaluate(t, &xd);
    reference.evaluate(static_cast<double>(k + 1) * dt, &xdNext);
    const auto t1 = Clock::now();
    auto t2 = t1;
    const Eigen::VectorXd* seen = &x;  // what the controller sees
    ControlStats stats;
    // Anything the measurement, the model or the controller throws ends the run here (exit 4)
    // with this sample recorded (its state is good; the previous input held), instead of losing
    // every sample to the caller's catch: e.g. a state beyond the LP's 1e20 bound limit.
    std::string controlFailure;
    try {
      if (measurement != nullptr) {
        measurement->measure(k, x, &y);
        seen = &y;
        if (estimator != nullptr) {
          estimator->correct(y);
          seen = &estimator->state();
        }
      }
      if (seen == &x) plant.model(&model);
      else plant.modelAt(*seen, &model);
      if (estimator != nullptr) estimator->useModel(&model);
      t2 = Clock::now();
      ControlInput in;
      in.t = t;
      in.x = seen;
      if (compensates) in.disturbance = &estimator->disturbance();
      in.xd = &xd;
      in.xdNext = &xdNext;
      in.model = &model;
      in.dt = dt;
      stats = controller.control(in, &u);
    } catch (const std::exception& e) {
      controlFailure = e.what();
      u = uHeld;
      stats = ControlStats{};
      stats.hasLp = parts.recordsLp;
      stats.status = parts.recordsLp ? lp::Status::kNumericalFailure : lp::Status::kNotSolved;
    }
    const auto t3 = Clock::now();
    if (parts.pacer != nullptr) parts.pacer->inputReady(k);
    // A solve a signal cut short is no LP failure: the run ends interrupted after this sample.
    const bool solveInterrupted = stats.hasLp && stats.status == lp::Status::kInterrupted;
    const bool lpFailed =
        controlFailure.empty() && stats.hasLp && stats.status != lp::Status::kOptimal && !solveInterrupted;
    const bool stopOnLp = lpFailed && parts.onLpFailure == LpFailurePolicy::kStop;
    // An LP that stopped on its pivot or time bound ends the run whatever the policy (see the
    // header).
    const bool onPivotBound = stats.hasLp && stats.status == lp::Status::kIterationLimit;
    const bool onTimeBound = stats.hasLp && stats.status == lp::Status::kTimeLimit;
    if (stats.softFallback && ++result.softFallbacks <= kMaxReportedFailures)
      log << "lpctl: LP " << lp::toString(stats.hardStatus) << " at sample " << k << " (t = " << t
          << " s); applied the soft-bounded LP's input (--on-infeasible soft)\n";
    if (solveInterrupted) u = uHeld;
    if (lpFailed) {
      // The previous sample's input is held; the status is recorded and the caller turns any
      // failure into a non-zero exit code.
      ++result.failedLps;
      u = uHeld;
      if (result.failedLps <= kMaxReportedFailures)
        log << "lpctl: LP failed at sample " << k << " (t = " << t << " s): status "
            << lp::toString(stats.status)
            << (stopOnLp ? "; stopping the run (--on-infeasible stop)\n" : "; holding the previous input\n");
    }
    uHeld = u;
    rec.record(k, t, x, xd, u, stats);
    const SampleContext sample{k, t, &x, &xd, &u, measurement != nullptr ? &y : nullptr};
    double* extras = rec.extraValues(k);
    for (std::size_t c = 0; c < parts.columns.size(); ++c)
      parts.columns[c]->record(sample, extras + extraOffset[c]);
    if (estimator != nullptr) estimator->predict(u);  // x̂(k+1|k), after the columns read x̂(k|k)
    const auto t4 = Clock::now();
    tm.reference += secondsBetween(t0, t1);
    tm.model += secondsBetween(t1, t2);
    tm.controller += secondsBetween(t2, t3);
    tm.recording += secondsBetween(t3, t4);
    const int stopSignal = parts.stopRequest != nullptr ? *parts.stopRequest : 0;
    if (!controlFailure.empty()) {
      std::ostringstream os;
      os << "the controller failed at sample " << k << " (t = " << t << " s): " << controlFailure;
      result.end = RunEnd::kFailed;
      result.endMessage = os.str();
    } else if ((k < lastStep || solveInterrupted) && (stopOnLp || stopSignal != 0)) {
      result.end = stopOnLp ? RunEnd::kStoppedOnLpFailure : RunEnd::kInterrupted;
      result.signal = stopOnLp ? 0 : stopSignal;
    } else if (onPivotBound) {
      std::ostringstream os;
      os << "the LP at sample " << k << " (t = " << t << " s) reached no optimum within its bound of "
         << stats.iterations
         << " pivots (README \"Exit codes\"); its prediction model is too badly conditioned for "
            "double precision: lower --order, --prediction-dt or --horizon";
      result.end = RunEnd::kFailed;
      result.endMessage = os.str();
    } else if (onTimeBound) {
      std::ostringstream os;
      os << "the LP at sample " << k << " (t = " << t << " s) reached no optimum within its time limit ("
         << stats.iterations << " pivots in " << stats.solveMicros * 1e-6
         << " s; --lp-time-limit): lower --order or --horizon, or raise --lp-time-limit";
      result.end = RunEnd::kFailed;
      result.endMessage = os.str();
    } else if (k < lastStep) {
      try {
        plant.step(u);
      } catch (const std::exception& e) {
        result.end = RunEnd::kFailed;
        result.endMessage = e.what();
      }
      tm.plantStep += secondsBetween(t4, Clock::now());
    }
    if (parts.progress != nullptr) parts.progress->setDone(k + 1);
    if (result.end != RunEnd::kCompleted) {
      result.endSample = k;
      result.endTime = t;
      rec.truncate(k + 1);
      break;
    }
  }
  tm.loop = secondsBetween(loopStart, Clock::now());
  result.integrator = plant.integratorStats();
  if (result.softFallbacks > kMaxReportedFailures)
    log << "lpctl: " << result.softFallbacks << " samples applied the soft-bounded LP's input in total "
        << "(only the first " << kMaxReportedFailures << " were listed)\n";
  if (result.failedLps > kMaxReportedFailures)
    log << "lpctl: " << result.failedLps << " LP failures in total (only the first "
        << kMaxReportedFailures << " were listed)\n";
  return result;
}

}  // namespace app
