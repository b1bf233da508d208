// `lpctl SCENARIO [options] [--plot]`: runScenario() with files written, the one-line summary,
// and with --plot the run's figure beside the CSV (DIR/NAME.svg and DIR/NAME.png, app/output/Plot.h).
// --plot belongs to the command, not to the scenario's options: runScenario and the sweep never
// see it (the sweep has a --plot of its own).
#include <iomanip>
#include <ostream>
#include <sstream>

#include "app/cli/Command.h"
#include "app/cli/ExitCodes.h"
#include "app/output/Plot.h"
#include "app/output/ProgressBar.h"
#include "app/run/Interruption.h"
#include "app/run/RunScenario.h"
#include "app/scenarios/Registry.h"

namespace app {

namespace {

std::string formatSeconds(double s) {
  std::ostringstream os;
  os << std::setprecision(4) << s << " s";
  return os.str();
}

void printSummary(const std::string& name, const RunOutcome& o, std::ostream& out) {
  const RunSummary& s = o.summary;
  out << name << ": " << s.numSamples << " samples, dt = " << o.dt << " s";
  for (std::size_t i = 0; i < s.stateError.size() && i < 4; ++i)
    out << (i == 0 ? "; max |e|: " : ", ") << "x" << i + 1 << " " << s.stateError[i].max << " "
        << o.stateUnits[i];
  if (s.stateError.size() > 4) out << ", ...";
  if (!s.stateError.empty())
    out << "; worst state x" << s.worstState + 1 << ": max error " << s.stateError[s.worstState].max
        << " " << o.stateUnits[s.worstState] << " at t = " << s.worstStateTime << " s";
  if (s.hasEndEffector) out << "; end effector " << s.endEffectorError.max << " m";
  out << "; max |u| " << s.maxAbsU << " " << o.inputUnits.front();
  if (s.hasLp) {
    out << "; LP median " << s.lpMedianMicros << " us, p99 " << s.lpP99Micros << " us, max "
        << s.lpMaxMicros << " us";
    if (s.lpWarmMaxSample > 0)
      out << "; after sample 0: max " << s.lpWarmMaxMicros << " us at sample " << s.lpWarmMaxSample
          << " (" << s.lpWarmMaxIterations << " pivots, " << s.lpWarmMaxOverMedian
          << "x the median)";
  }
  out << "; loop " << formatSeconds(o.timing.loop) << "\n";
  if (o.realtime) {
    const RealtimeReport& r = *o.realtime;
    out << "realtime: " << r.samples << " samples paced every " << r.periodMicros << " us; latency median "
        << r.latencyMedianMicros << " us, p99 " << r.latencyP99Micros << " us, p99.9 " << r.latencyP999Micros
        << " us, max " << r.latencyMaxMicros << " us; " << r.deadlineMisses << " deadline misses, worst lateness "
        << r.worstLatenessMicros << " us; " << r.scheduler << (r.memoryLocked ? ", memory locked" : ", memory not locked")
        << "\n";
  }
  out << "wrote " << o.csvPath << " and " << o.jsonPath << "\n";
}

OptionSpec plotOption() {
  return {"plot", OptionKind::kFlag, "", "",
          "also write the run's figure: DIR/NAME.svg and DIR/NAME.png (the PNG rendered from the SVG)"};
}

}  // namespace

Command scenarioCommand(const ScenarioDescriptor& scenario) {
  Command c;
  c.name = scenario.name;
  c.summary = scenario.summary;
  c.usage = " [options]";
  c.description = scenario.states;
  c.sections = scenarioOptionSections(scenario);
  c.sections.push_back({"figure", {plotOption()}});
  const std::string name = scenario.name;
  c.run = [name](const OptionMap& given, std::ostream& out, std::ostream& err) {
    RunRequest request;
    request.writeFiles = true;
    request.log = &err;
    request.stopOnSignals = true;
    request.progress = ProgressBar::wanted(err, false) ? &err : nullptr;  // --quiet: runScenario
    OptionMap options = given;
    const auto plotIt = options.find("plot");
    const bool plot = plotIt != options.end() && plotIt->second == "true";
    if (plotIt != options.end()) options.erase(plotIt);
    RunOutcome o = runScenario(name, options, request);
    const bool ran = o.exitCode != kExitBadInput && (o.exitCode != kExitRunFailure || o.end == RunEnd::kFailed);
    if (ran) printSummary(name, o, out);
    const std::string kept = " (the files hold samples 0.." + std::to_string(o.endSample) + ")";
    if (!ran || o.end == RunEnd::kFailed) {
      err << "lpctl " << name << ": " << o.message << (ran ? kept : "") << "\n";
    } else if (o.end == RunEnd::kInterrupted) {
      err << "lpctl " << name << ": interrupted by " << signalName(o.signal) << " after sample "
          << o.endSample << " (t = " << o.endTime << " s)" << kept << "; exit code " << o.exitCode << "\n";
    } else if (o.end == RunEnd::kStoppedOnLpFailure) {
      err << "lpctl " << name << ": stopped at sample " << o.endSample << " (t = " << o.endTime
          << " s), whose LP did not end optimal (--on-infeasible stop)" << kept << "; exit code 3\n";
    } else if (o.exitCode == kExitLpFailure) {
      err << "lpctl " << name << ": " << o.failedLps
          << " sample LP(s) did not end optimal (statuses in the CSV); exit code 3\n";
    }
    if (plot && !o.csvPath.empty()) {
      const std::string svg = figurePathOf(o.csvPath, ".svg"), png = figurePathOf(o.csvPath, ".png");
      try {
        plotRun(o.csvPath, svg, png);
        out << "wrote " << svg << " and " << png << "\n";
      } catch (const std::exception& e) {
        err << "lpctl " << name << ": the figure failed: " << oneLine(e.what()) << "\n";
        if (o.exitCode == kExitOk) o.exitCode = kExitRunFailure;
      }
    }
    return o.exitCode;
  };
  return c;
}

}  // namespace app
