// `lpctl runtime-study [options] [--plot]`: the options as text -> RuntimeStudyOptions, checked once by
// checkRuntimeStudyOptions (app/studies/RuntimeStudy.h) before the output folder is made.
#include <ostream>
#include <string>

#include "app/cli/Command.h"
#include "app/cli/ExitCodes.h"
#include "app/scenarios/Registry.h"
#include "app/output/OutputFiles.h"
#include "app/output/Png.h"
#include "app/output/ProgressBar.h"
#include "app/scenarios/RunModeOptions.h"
#include "app/studies/RuntimeStudy.h"
#include "app/studies/RuntimeStudyPlot.h"
#include "dynamics/IntegratorChain.h"
#include "lp/tracking/HorizonLp.h"

namespace app {

namespace {

std::string defaultOrders() {
  std::string list;
  for (int n = 50; n <= dynamics::IntegratorChain::kMaxOrder; n += 50)
    list += (list.empty() ? "" : ",") + std::to_string(n);
  return list;
}

}  // namespace

// Syntax only (numbers, integers, lists); the ranges are checkRuntimeStudyOptions'.
std::vector<OptionSpec> runtimeStudyOptions() {
  const std::string maxOrder = std::to_string(dynamics::IntegratorChain::kMaxOrder);
  OptionSpec orders{"orders", OptionKind::kIntegerList, defaultOrders(), "",
                    "chain orders, comma list of integers in 1.." + maxOrder};
  orders.valueName = "LIST";
  OptionSpec samples{"samples", OptionKind::kInteger, "200", "",
                     "closed-loop samples per order, solver and start (warm/cold), 1.." +
                         std::to_string(kMaxStudySamples)};
  OptionSpec solvers{"solvers", OptionKind::kTextList, "simplex,glpk,clp", "", "comma list of LP solvers"};
  solvers.valueName = "LIST";
  OptionSpec horizons{"horizons", OptionKind::kIntegerList, "1", "",
                      "prediction horizons, comma list of integers in 1.." + std::to_string(lp::kMaxHorizon) +
                          " (a --scenario other than chain: its own horizon unless given)"};
  horizons.valueName = "LIST";
  OptionSpec replays{"replays", OptionKind::kInteger, "3", "",
                     "runs of every order, solver and start; a sample's time is its minimum over them, 1.." +
                         std::to_string(kMaxStudyReplays)};
  return {orders,
          samples,
          solvers,
          {"formulation", OptionKind::kText, "compact", "", "LP form: standard or compact"},
          {"umax", OptionKind::kNumber, "10", "input units",
           "input bound |u| <= umax, > 0 (a --scenario other than chain: its own unless given)"},
          {"dt", OptionKind::kNumber, "0.001", "s", "sample time, in (0, " + numberText(kMaxStudyDt) + "]"},
          {"out", OptionKind::kText, "output", "", "output folder for runtime_study.csv"},
          {"scenario", OptionKind::kText, "chain", "",
           "LP scenario whose closed loop is timed (other than chain or at H > 1: recorded once, "
           "replayed by every solver)"},
          horizons,
          replays,
          {"plot", OptionKind::kFlag, "", "",
           "also write DIR/runtime_study.svg and .png: time per sample against N, per solver, warm and cold"},
          quietOption()};
}

int runRuntimeStudyCommand(const OptionMap& given, std::ostream& out, std::ostream& err) {
  const OptionValues v = parseOptions(runtimeStudyOptions(), given, "runtime-study");
  RuntimeStudyOptions o;
  o.orders = v.integers("orders");
  o.samples = v.integer("samples");
  o.solvers = v.words("solvers");
  o.formulation = v.text("formulation");
  o.umax = v.number("umax");
  o.dt = v.number("dt");
  o.outDir = v.text("out");
  o.scenario = v.text("scenario");
  o.horizons = v.integers("horizons");
  o.replays = v.integer("replays");
  o.umaxGiven = v.given("umax");
  o.horizonsGiven = v.given("horizons");
  if (!o.horizonsGiven && o.scenario != "chain") {
    // The scenario's own horizon (arm-offset's 50, ur5-circle's), as its runs use it.
    if (const ScenarioDescriptor* d = findScenario(o.scenario)) {
      const auto h = d->defaults.find("horizon");
      if (h != d->defaults.end()) o.horizons = {parseInteger(h->second, "--horizons")};
    }
  }
  checkRuntimeStudyOptions(o);
  prepareOutputFolder(o.outDir);
  ProgressBar progress(err, ProgressBar::wanted(err, v.flag("quiet")), "runtime-study", 0, "configurations");
  const int rc = runRuntimeStudy(o, &progress);
  progress.finish();
  // 3: some LP was not optimal; the CSV is written anyway (runRuntimeStudy names them on stderr).
  if (rc != kExitOk && rc != kExitLpFailure) return rc;
  const std::string csv = o.outDir + "/runtime_study.csv";
  out << "wrote " << csv << "\n";
  if (v.flag("plot")) {
    const std::string svg = o.outDir + "/runtime_study.svg", png = o.outDir + "/runtime_study.png";
    writeSvgAndPng(runtimeStudySvg(csv), svg, png);
    out << "wrote " << svg << " and " << png << "\n";
  }
  return rc;
}

}  // namespace app
