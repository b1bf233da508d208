// The simulation option group — what every simulation scenario accepts: the sample time, the run
// time, the input bound, the integrator accuracy and where the files go. The defaults are the
// report's (shared/method.md); a scenario may set its own (ScenarioDescriptor::defaults, e.g. the
// arm's umax 50), --name's default is the scenario's name.
//
//   --dt S          sample time, s, > 0                                        0.001
//   --duration S    run time, s, > 0, at least one step                        2π
//   --umax U        input bound |u_i| <= umax, > 0 (the scenario's input unit) 10
//                   at most 1e6, or from 1e20 on: no input bound (TrackingLp's bound policy)
//   --accuracy A    Simbody integrator accuracy, > 0                           1e-10
//   --out DIR       output folder                                              output
//   --name NAME     output base name, a plain file name of at most 237 bytes   the scenario's name
//   --x0 LIST       initial state x(0), n entries                              x_d(0)
//   --x0-offset L   x(0) = x_d(0) + L, n entries (not with --x0 given)         0
//
// A new option of this group: its OptionSpec in simulationOptions(), its field in
// SimulationSettings, its parse line in simulationSettings(), its JSON entry in
// addSimulationParameters() (if the run's parameters should show it), and its use.
#pragma once

#include <string>
#include <vector>

#include "app/cli/Options.h"
#include "app/output/RunJson.h"

namespace app {

struct ScenarioDescriptor;
struct PlantShape;

inline constexpr double kTwoPi = 6.283185307179586;

struct SimulationSettings {
  std::string name;           // output base name (DIR/NAME.csv, DIR/NAME.json)
  std::string outDir;         // output folder
  double dt = 1e-3;           // s
  double duration = kTwoPi;   // s, t runs from 0 to duration inclusive
  double umax = 10.0;         // input bound |u_i| <= umax (the plant's input unit)
  double accuracy = 1e-10;    // Simbody integrator accuracy
  int numSamples = 0;         // K + 1 with K = round(duration / dt)
  // Start: x(0) = x0 when non-empty (n), else x_d(0) + x0Offset (n, or empty = on the reference).
  std::vector<double> x0, x0Offset;
  // --umax of a descriptor with umaxPerInput as given (1 or r entries; empty: the model's).
  std::vector<double> umaxList;
  // The input bound per input, |u_i| <= inputBounds[i] (r entries; resolveInputBounds). umax
  // is then the largest of them (the summary's and the plot's single bound).
  std::vector<double> inputBounds;
};

std::vector<OptionSpec> simulationOptions(const ScenarioDescriptor& scenario);

// The group's settings from parsed values (rules already checked by parseOptions). Throws
// std::invalid_argument naming the option: a run shorter than one step, more samples than the
// record may hold for n states (app/run/Recorder.h), --umax in (1e6, 1e20) (see
// requireCarriedInputBound), an empty or non-plain --name, an empty --out, --x0 / --x0-offset
// without n finite entries, both given.
// `solvesLp`: the scenario's controller solves LPs (the --umax message gives the reason that fits);
// `umaxPerInput`: the descriptor's (--umax is a list, see resolveInputBounds).
SimulationSettings simulationSettings(const OptionValues& values, int numStates, bool solvesLp,
                                      bool umaxPerInput = false);

// Fills s->inputBounds (r = shape.numInputs entries) and s->umax: --umax for every input, or for
// a descriptor with umaxPerInput the list given (one entry for all or one per input) or else the
// model's bounds (shape.inputBounds). Throws std::invalid_argument naming --umax: a list of
// another length, or an input whose model has no bound (naming shape.inputBoundSource[i]).
void resolveInputBounds(const ScenarioDescriptor& scenario, const PlantShape& shape, SimulationSettings* s);

// The --name rule, shared with writing an in-process run's files under another name
// (app::writeRunOutcome): not empty, a plain file name (no '/', not "." or ".."), at most
// kMaxOutputNameBytes bytes. Throws std::invalid_argument naming --name and what was expected.
void requireOutputName(const std::string& name);

// The bound policy's check of an input-bound option (lp/tracking/TrackingLp.h): a finite input
// bound must be at most lp::kMaxFiniteInputBound (1e6) in magnitude, and from lp::kInfiniteBound
// (1e20) on it means no bound (every solver, both formulations). Throws std::invalid_argument
// naming `option` (e.g. "--umax") and both limits for a value in between; the reason it gives is
// the LP's precision, or for a controller without LP (`solvesLp` false: the LQR) that the rule is
// every scenario's.
void requireCarriedInputBound(const std::string& option, double value, bool solvesLp = true);

// JSON parameters: dt_s, duration_s, samples, steps, umax, umax_unit, integrator_accuracy, out,
// start (and x0 or x0_offset when the run does not start on the reference); with bounds that
// differ between inputs also umax_per_input (the list; umax is then the largest).
void addSimulationParameters(const SimulationSettings& s, const std::string& umaxUnit, Json* p);

}  // namespace app
