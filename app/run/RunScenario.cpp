#include "app/run/RunScenario.h"

#include <chrono>
#include <optional>
#include <ostream>
#include <stdexcept>

#include "app/cli/ExitCodes.h"
#include "app/output/OutputFiles.h"
#include "app/output/ProgressBar.h"
#include "app/run/Interruption.h"
#include "app/scenarios/ControllerOptions.h"
#include "app/scenarios/Registry.h"

namespace app {

namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

PreparedScenario::~PreparedScenario() = default;

void PreparedScenario::stopWhen(const volatile std::sig_atomic_t* request) {
  stopRequest_ = request;
  controller_->interruptSolvesWith(request);  // a signal also ends a long LP solve in progress
}

RunResult PreparedScenario::run(std::ostream& log, ProgressBar* progress) {
  if (ran_) throw std::logic_error("PreparedScenario::run: a prepared scenario runs once");
  ran_ = true;
  ClosedLoopParts loop;
  loop.plant = parts_.plant.get();
  loop.reference = parts_.reference.get();
  loop.controller = controller_.get();
  for (const auto& c : parts_.columns) loop.columns.push_back(c.get());
  if (SampleColumns* c = controller_->sampleColumns()) loop.columns.push_back(c);
  loop.recordsLp = recordsLp_;
  loop.x0 = simulation_.x0;
  loop.x0Offset = simulation_.x0Offset;
  loop.onLpFailure = onLpFailure_;
  loop.measurement = measurement_.get();
  loop.estimator = estimator_.get();
  loop.stopRequest = stopRequest_;
  loop.progress = progress;
  std::optional<RealtimePacer> pacer;
  if (runMode_.realtime) {
    pacer.emplace(simulation_.dt, simulation_.numSamples);
    for (const std::string& note : pacer->prepare()) log << "lpctl: --realtime: " << note << "\n";
    loop.pacer = &*pacer;
  }
  RunResult result = runClosedLoop(loop, simulation_.dt, simulation_.numSamples, log);
  result.timing.setup = setupSeconds_;
  if (pacer) {
    pacer->finish();
    result.realtime = pacer->report();
  }
  return result;
}

RunReport PreparedScenario::report(const RunSummary& summary, int exitCode) const {
  RunReport r;
  r.scenario = descriptor_->name;
  r.name = simulation_.name;
  r.controller = controllerKind_;
  r.exitCode = exitCode;
  r.parameters = parameters_;
  r.summary = &summary;
  r.stateUnits = shape_.stateUnits;
  r.inputUnits = shape_.inputUnits;
  r.listNonOptimalSamples = parameters_.contains("horizon");  // a horizon controller ran
  return r;
}

std::unique_ptr<PreparedScenario> prepareScenario(const std::string& name, const OptionMap& options) {
  const auto start = Clock::now();
  const ScenarioDescriptor* d = findScenario(name);
  if (d == nullptr)
    throw std::invalid_argument("unknown scenario '" + name + "' (expected one of " +
                                scenarioNames() + ")");
  const OptionValues values = parseOptions(scenarioOptions(*d), options, name);
  std::unique_ptr<PreparedScenario> p(new PreparedScenario);
  p->descriptor_ = d;
  p->shape_ = d->shape(values);
  p->simulation_ = simulationSettings(values, p->shape_.numStates, d->controller->solvesLp(), d->umaxPerInput);
  resolveInputBounds(*d, p->shape_, &p->simulation_);
  p->runMode_ = runMode(values);
  const std::unique_ptr<ControllerBuilder> controller =
      d->controller->configure(values, p->shape_, p->simulation_.inputBounds);
  const dynamics::IntegratorSettings integrator{p->simulation_.dt, p->simulation_.accuracy};
  p->parts_ = d->build(values, integrator, p->simulation_.duration);
  if (p->parts_.plant->numStates() != p->shape_.numStates ||
      p->parts_.plant->numInputs() != p->shape_.numInputs)
    throw std::logic_error("scenario " + name + ": the plant's sizes differ from the descriptor's shape");
  p->estimation_ = estimationSettings(values, p->shape_);
  const EstimationSettings& est = p->estimation_;
  p->parts_.plant->setDisturbance(est.disturbance);
  if (est.measures())
    p->measurement_ = std::make_unique<Measurement>(est.numMeasured, est.noiseStd, est.seed);
  p->estimator_ = makeEstimator(est, p->shape_, *p->parts_.plant, *p->parts_.reference, p->simulation_.dt);
  if (std::unique_ptr<SampleColumns> c = estimationColumns(est, *p->parts_.plant, p->estimator_.get()))
    p->parts_.columns.push_back(std::move(c));
  const bool ownController = p->parts_.controller != nullptr;
  if (ownController) {  // the scenario's own (robot --controller open-loop): no LP
    p->controller_ = std::move(p->parts_.controller);
    p->controllerKind_ = p->parts_.controllerKind;
    p->recordsLp_ = false;
  } else {
    p->controller_ =
        controller->build(*p->parts_.plant, *p->parts_.reference, p->parts_.constraints.get());
    p->onLpFailure_ = controller->lpFailurePolicy();
    p->controllerKind_ = d->controller->kind();
    p->recordsLp_ = d->controller->solvesLp();
  }
  p->parameters_ = Json::object();
  addSimulationParameters(p->simulation_, p->shape_.inputUnits.front(), &p->parameters_);
  p->parameters_.update(d->parameters(values));
  if (!ownController) controller->addParameters(&p->parameters_);
  addEstimationParameters(est, p->shape_, &p->parameters_);
  p->setupSeconds_ = std::chrono::duration<double>(Clock::now() - start).count();
  return p;
}

namespace {

// The exit code of a run that got as far as the loop (README "Exit codes").
int exitCodeOf(const RunResult& r) {
  switch (r.end) {
    case RunEnd::kInterrupted: return kExitSignalBase + r.signal;
    case RunEnd::kFailed: return kExitRunFailure;
    case RunEnd::kStoppedOnLpFailure: return kExitLpFailure;
    case RunEnd::kCompleted: break;
  }
  return r.failedLps > 0 ? kExitLpFailure : kExitOk;
}

}  // namespace

RunOutcome runScenario(const std::string& name, const OptionMap& options, const RunRequest& request) {
  RunOutcome o;
  std::unique_ptr<PreparedScenario> p;
  try {
    p = prepareScenario(name, options);
    if (request.writeFiles) prepareOutputFolder(p->simulation().outDir);
  } catch (const std::invalid_argument& e) {
    o.exitCode = kExitBadInput;
    o.message = oneLine(e.what());
    return o;
  } catch (const std::exception& e) {
    o.exitCode = kExitRunFailure;
    o.message = oneLine(std::string("failed: ") + e.what());
    return o;
  }

  std::optional<Interruption> interruption;
  try {
    if (request.stopOnSignals) {
      interruption.emplace();
      p->stopWhen(Interruption::flag());
    }
    std::ostream discard(nullptr);  // no buffer: writes are dropped
    std::optional<ProgressBar> bar;
    if (request.progress != nullptr && !p->runMode().quiet)
      bar.emplace(*request.progress, true, name, p->simulation().numSamples, "samples");
    // Lines to the bar's stream appear above the bar.
    std::ostream& log = request.log == nullptr                       ? discard
                        : bar && request.log == request.progress ? bar->lines()
                                                                   : *request.log;
    RunResult result = p->run(log, bar ? &*bar : nullptr);
    if (bar) bar->finish();
    const SimulationSettings& sim = p->simulation();
    o.summary = summarize(*result.record, sim.dt, sim.umax);
    o.failedLps = result.failedLps;
    o.exitCode = exitCodeOf(result);
    o.end = result.end;
    o.endSample = result.endSample;
    o.endTime = result.endTime;
    o.signal = result.signal;
    if (result.end == RunEnd::kFailed) o.message = oneLine("run failed: " + result.endMessage);
    o.stateUnits = p->shape().stateUnits;
    o.inputUnits = p->shape().inputUnits;
    o.dt = sim.dt;
    o.timing = result.timing;
    o.realtime = result.realtime;

    RunReport report = p->report(o.summary, o.exitCode);
    report.timing = result.timing;
    report.integrator = result.integrator;
    report.end = result.end;
    report.endSample = result.endSample;
    report.endTime = result.endTime;
    report.endSignal = result.signal;
    report.endMessage = result.endMessage;
    if (p->lpFailurePolicy() == LpFailurePolicy::kSoft) report.softFallbackSamples = result.softFallbacks;
    report.realtime = result.realtime;
    if (request.writeFiles) {
      const std::string csv = csvPathOf(sim.outDir, sim.name), json = jsonPathOf(sim.outDir, sim.name);
      writeRunFiles(csv, json, *result.record, [&](std::ostream& out, double csvSeconds) {
        report.csvWriteSeconds = csvSeconds;
        o.report = runJson(report);
        out << dumpJson(o.report) << '\n';
      });
      o.csvPath = csv;
      o.jsonPath = json;
    } else {
      o.report = runJson(report);
    }
    if (request.keepRecord) o.record = std::move(result.record);
  } catch (const std::exception& e) {
    RunOutcome failed;
    failed.exitCode = kExitRunFailure;
    failed.message = oneLine(std::string("run failed: ") + e.what());
    return failed;
  }
  return o;
}

void writeRunOutcome(RunOutcome& o, const std::string& dir, const std::string& name) {
  if (!o.record) throw std::logic_error("writeRunOutcome: the run kept no record (RunRequest::keepRecord)");
  requireOutputName(name);
  if (dir.empty()) throw std::invalid_argument("--out must name a folder, got an empty string");
  prepareOutputFolder(dir);
  Json report = o.report;
  report["name"] = name;
  if (report.contains("parameters") && report["parameters"].contains("out")) report["parameters"]["out"] = dir;
  const std::string csv = csvPathOf(dir, name), json = jsonPathOf(dir, name);
  writeRunFiles(csv, json, *o.record, [&](std::ostream& out, double csvSeconds) {
    Json& time = report["run_time_s"];
    time["csv_write"] = csvSeconds;
    time["total"] = o.timing.setup + o.timing.loop + csvSeconds;
    out << dumpJson(report) << '\n';
  });
  o.report = std::move(report);
  o.csvPath = csv;
  o.jsonPath = json;
}

}  // namespace app
