#include "app/scenarios/SimulationOptions.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "app/output/OutputFiles.h"
#include "app/run/Recorder.h"
#include "dynamics/Plant.h"
#include "app/scenarios/ScenarioDescriptor.h"
#include "lp/model/Model.h"
#include "lp/tracking/TrackingLp.h"

namespace app {

std::vector<OptionSpec> simulationOptions(const ScenarioDescriptor& scenario) {
  OptionSpec dt{"dt", OptionKind::kNumber, "0.001", "s", "sample time"};
  dt.rule = NumberRule::kPositive;
  OptionSpec duration{"duration", OptionKind::kNumber, numberText(kTwoPi), "s", "run time"};
  duration.rule = NumberRule::kPositive;
  duration.note = "t = 0 .. duration in round(duration/dt) steps; the default is 2 pi";
  OptionSpec umax{"umax", OptionKind::kNumber, "10", scenario.inputUnit, "input bound |u_i| <= umax"};
  umax.rule = NumberRule::kPositive;
  if (scenario.umaxPerInput) {
    umax.kind = OptionKind::kNumberList;
    umax.defaultText = "";
    umax.valueName = "LIST";
    umax.help = "input bounds |u_i| <= umax_i: one value for every input or one per input";
    umax.note = "default: the model's effort limits";
  }
  OptionSpec accuracy{"accuracy", OptionKind::kNumber, "1e-10", "", "Simbody integrator accuracy (relative)"};
  accuracy.rule = NumberRule::kPositive;
  accuracy.minNumber = dynamics::kMinAccuracy;  // tighter is below double precision's rounding
  accuracy.note = "tighter is below double precision's rounding (dynamics/Plant.h)";
  OptionSpec out{"out", OptionKind::kText, "output", "",
                 "output folder for NAME.csv and NAME.json (created if missing)"};
  out.valueName = "DIR";
  OptionSpec name{"name", OptionKind::kText, scenario.name, "",
                  "output base name: DIR/NAME.csv and DIR/NAME.json"};
  name.note = "a plain file name of at most " + std::to_string(kMaxOutputNameBytes) + " bytes";
  name.valueName = "NAME";
  OptionSpec x0{"x0", OptionKind::kNumberList, "", "state units",
                "initial state x(0), one entry per state (default: on the reference, x_d(0))"};
  x0.valueName = "LIST";
  OptionSpec x0Offset{"x0-offset", OptionKind::kNumberList, "", "state units",
                      "start off the reference: x(0) = x_d(0) + LIST, one entry per state"};
  x0Offset.valueName = "LIST";
  x0Offset.note = "not together with --x0";
  return {dt, duration, umax, accuracy, out, name, x0, x0Offset};
}

SimulationSettings simulationSettings(const OptionValues& v, int numStates, bool solvesLp, bool umaxPerInput) {
  SimulationSettings s;
  s.name = v.text("name");
  s.outDir = v.text("out");
  s.dt = v.number("dt");
  s.duration = v.number("duration");
  if (umaxPerInput) {
    if (v.has("umax")) s.umaxList = v.numbers("umax");
    for (double u : s.umaxList) requireCarriedInputBound("--umax", u, solvesLp);
    s.umax = s.umaxList.empty() ? lp::kInfiniteBound : *std::max_element(s.umaxList.begin(), s.umaxList.end());
  } else {
    s.umax = v.number("umax");
  }
  s.accuracy = v.number("accuracy");
  const double steps = std::round(s.duration / s.dt);
  if (steps < 1.0)
    throw std::invalid_argument("--duration " + numberText(s.duration) + " s is shorter than half a sample (--dt " +
                                numberText(s.dt) + " s): expected at least one sample step");
  if ((steps + 1.0) * numStates > kMaxRecordedValues || steps > kMaxRecordedSteps)
    throw std::invalid_argument("--duration / --dt gives " + numberText(steps) + " samples of " +
                                std::to_string(numStates) + " states: more than the recorder can hold (" +
                                numberText(kMaxRecordedValues) + " values, " + numberText(kMaxRecordedSteps) +
                                " steps); expected a shorter run");
  s.numSamples = static_cast<int>(std::llround(s.duration / s.dt)) + 1;
  if (!umaxPerInput) requireCarriedInputBound("--umax", s.umax, solvesLp);
  requireOutputName(s.name);
  if (s.outDir.empty()) throw std::invalid_argument("--out must name a folder, got an empty string");
  if (v.given("x0") && v.given("x0-offset"))
    throw std::invalid_argument("--x0 and --x0-offset both given: expected one of them");
  auto initial = [&](const char* option) {
    const std::vector<double>& list = v.numbers(option);
    if (static_cast<int>(list.size()) != numStates)
      throw std::invalid_argument("--" + std::string(option) + " must have " +
                                  std::to_string(numStates) + " entries (one per state), got " +
                                  std::to_string(list.size()));
    for (double x : list)
      if (!std::isfinite(x))
        throw std::invalid_argument("--" + std::string(option) + " must have finite entries, got " +
                                    numberText(x));
    return list;
  };
  if (v.has("x0")) s.x0 = initial("x0");
  else if (v.has("x0-offset")) s.x0Offset = initial("x0-offset");
  return s;
}

void resolveInputBounds(const ScenarioDescriptor& scenario, const PlantShape& shape, SimulationSettings* s) {
  const size_t r = static_cast<size_t>(shape.numInputs);
  if (!scenario.umaxPerInput) {
    s->inputBounds.assign(r, s->umax);
    return;
  }
  if (!s->umaxList.empty()) {
    if (s->umaxList.size() != 1 && s->umaxList.size() != r)
      throw std::invalid_argument("--umax must have 1 entry (every input) or " + std::to_string(r) +
                                  " (one per input), got " + std::to_string(s->umaxList.size()));
    s->inputBounds = s->umaxList.size() == 1 ? std::vector<double>(r, s->umaxList[0]) : s->umaxList;
  } else {
    if (shape.inputBounds.size() != r)
      throw std::logic_error(scenario.name + ": the shape has no input bound per input");
    s->inputBounds = shape.inputBounds;
    for (size_t i = 0; i < r; ++i) {
      if (lp::inputBoundCarried(s->inputBounds[i]) && std::isfinite(s->inputBounds[i])) continue;
      const std::string source = i < shape.inputBoundSource.size() ? shape.inputBoundSource[i]
                                                                   : "input u" + std::to_string(i + 1);
      if (!std::isfinite(s->inputBounds[i]))
        throw std::invalid_argument(source + " is missing: input u" + std::to_string(i + 1) +
                                    " has no bound; give --umax (one value or one per input)");
      throw std::invalid_argument(source + " " + numberText(s->inputBounds[i]) +
                                  ": expected at most " + numberText(lp::kMaxFiniteInputBound) +
                                  "; give --umax (one value or one per input)");
    }
  }
  s->umax = *std::max_element(s->inputBounds.begin(), s->inputBounds.end());
}

void requireOutputName(const std::string& name) {
  if (name.empty()) throw std::invalid_argument("--name must not be empty");
  if (name.find('/') != std::string::npos || name == "." || name == "..")
    throw std::invalid_argument("--name '" + name +
                                "' must be a plain file name (no '/'), used as NAME.csv and NAME.json");
  // A newline in NAME split the file's path into two where lpctl reads lists of paths (compare's
  // RUN.csv arguments and --run texts are joined by '\n'); other control bytes garble the messages
  // and terminals that show the name.
  for (std::size_t i = 0; i < name.size(); ++i) {
    const auto c = static_cast<unsigned char>(name[i]);
    if (c < 0x20 || c == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x", c);
      throw std::invalid_argument("--name contains the control character " + std::string(hex) + " at byte " +
                                  std::to_string(i) + ": expected a plain file name (printable characters)");
    }
  }
  if (name.size() > kMaxOutputNameBytes)
    throw std::invalid_argument("--name is " + std::to_string(name.size()) + " bytes long: expected at most " +
                                std::to_string(kMaxOutputNameBytes) + " (its temporary NAME.json.XXXXXXXX.tmp must fit the " +
                                std::to_string(kMaxFileNameBytes) + "-byte file-name limit)");
}

void requireCarriedInputBound(const std::string& option, double value, bool solvesLp) {
  if (lp::inputBoundCarried(value)) return;
  // An LQR run solves no LP; it keeps the LP scenarios' rule so that one --umax means the same
  // bound in every scenario (lpctl compare, sweeps over scenarios' shared options).
  const std::string why = solvesLp ? " (beyond it the LP loses about |bound| * 1e-16 of u)"
                                   : " (the rule of every scenario, set by the LP controllers' precision, so "
                                     "that --umax means the same bound here as in the LP scenarios)";
  throw std::invalid_argument(option + " " + numberText(value) + ": a finite input bound must be at most " +
                              numberText(lp::kMaxFiniteInputBound) + why + "; " + numberText(lp::kInfiniteBound) +
                              " or more means no input bound");
}

void addSimulationParameters(const SimulationSettings& s, const std::string& umaxUnit, Json* p) {
  Json& j = *p;
  j["dt_s"] = s.dt;
  j["duration_s"] = s.duration;
  j["samples"] = s.numSamples;
  j["steps"] = s.numSamples - 1;
  j["umax"] = s.umax;
  j["umax_unit"] = umaxUnit;
  if (!s.inputBounds.empty() &&
      std::any_of(s.inputBounds.begin(), s.inputBounds.end(), [&](double u) { return u != s.umax; }))
    j["umax_per_input"] = s.inputBounds;
  j["integrator_accuracy"] = s.accuracy;
  j["out"] = s.outDir;
  if (!s.x0.empty()) {
    j["start"] = "x(0) = --x0";
    j["x0"] = s.x0;
  } else if (!s.x0Offset.empty()) {
    j["start"] = "off the reference, x(0) = x_d(0) + x0_offset";
    j["x0_offset"] = s.x0Offset;
  } else {
    j["start"] = "on the reference, x(0) = x_d(0)";
  }
}

}  // namespace app
