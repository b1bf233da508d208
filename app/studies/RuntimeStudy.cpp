#include "app/studies/RuntimeStudy.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "app/cli/Options.h"
#include "app/control/HorizonController.h"
#include "app/control/LpController.h"
#include "app/output/OutputFiles.h"
#include "app/output/ProgressBar.h"
#include "app/run/RecordHorizonTrace.h"
#include "app/run/RunScenario.h"
#include "app/studies/TraceReplay.h"
#include "app/scenarios/ControllerOptions.h"
#include "app/scenarios/Registry.h"
#include "app/scenarios/SimulationOptions.h"
#include "dynamics/IntegratorChain.h"
#include "lp/tracking/TrackingLp.h"
#include "trajectories/Sinusoid.h"

namespace app {

namespace {

// The chain scenario's defaults (issue 4): 5 sin t, weights 1, state bounds ±1e6.
constexpr double kAmplitude = 5.0;
constexpr double kStateBound = 1e6;

}  // namespace

void checkRuntimeStudyOptions(const RuntimeStudyOptions& o) {
  const int maxOrder = dynamics::IntegratorChain::kMaxOrder;
  if (o.orders.empty()) throw std::invalid_argument("--orders: at least one order is required");
  for (long n : o.orders)
    if (n < 1 || n > maxOrder)
      throw std::invalid_argument("--orders: every entry must be an integer in 1.." +
                                  std::to_string(maxOrder) + ", got " + std::to_string(n));
  if (o.samples < 1 || o.samples > kMaxStudySamples)
    throw std::invalid_argument("--samples must be an integer in 1.." +
                                std::to_string(kMaxStudySamples) + ", got " + std::to_string(o.samples));
  if (o.solvers.empty()) throw std::invalid_argument("--solvers: at least one solver is required");
  for (const std::string& s : o.solvers) requireKnownSolver(s, "--solvers");
  parseFormulation(o.formulation, "--formulation");
  requireCarriedInputBound("--umax", o.umax);
  if (!(std::isfinite(o.umax) && o.umax > 0.0))
    throw std::invalid_argument("--umax must be a finite number > 0, got " + numberText(o.umax));
  if (!(std::isfinite(o.dt) && o.dt > 0.0 && o.dt <= kMaxStudyDt))
    throw std::invalid_argument("--dt must be a number in (0, " + numberText(kMaxStudyDt) + "] (s), got " +
                                numberText(o.dt));
  if (o.outDir.empty()) throw std::invalid_argument("--out must name a folder");
  if (o.replays < 1 || o.replays > kMaxStudyReplays)
    throw std::invalid_argument("--replays must be an integer in 1.." + std::to_string(kMaxStudyReplays) +
                                ", got " + std::to_string(o.replays));
  // The scenarios the study can run: an LP controller, and every option the run needs has a
  // default (runtime-study passes none of the scenario's own options: `robot` without --urdf
  // failed naming --urdf, an option runtime-study does not take).
  const auto needsAFile = [](const ScenarioDescriptor& s) {
    for (const OptionSpec& spec : s.options)
      if (spec.name == "urdf" && spec.defaultText.empty() && !s.defaults.count("urdf")) return true;
    return false;
  };
  std::string studied;
  for (const ScenarioDescriptor& s : scenarios())
    if (s.controller->solvesLp() && !needsAFile(s)) studied += (studied.empty() ? "" : ", ") + s.name;
  const ScenarioDescriptor* d = findScenario(o.scenario);
  if (d != nullptr && d->controller->solvesLp() && needsAFile(*d))
    throw std::invalid_argument("--scenario '" + o.scenario + "': needs --urdf FILE, which runtime-study does not "
                                "take; expected one of " + studied + " (ur5-circle and cartpole-balance are robots "
                                "with their own URDF)");
  if (d == nullptr || !d->controller->solvesLp())
    throw std::invalid_argument("--scenario '" + o.scenario + "': expected a scenario with an LP controller (" +
                                studied + ")");
  if (o.horizons.empty()) throw std::invalid_argument("--horizons: at least one horizon is required");
  for (long h : o.horizons)
    if (h < 1 || h > lp::kMaxHorizon)
      throw std::invalid_argument("--horizons: every entry must be an integer in 1.." +
                                  std::to_string(lp::kMaxHorizon) + ", got " + std::to_string(h));
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) throw std::invalid_argument("quantile: no values");
  if (!(q >= 0.0 && q <= 1.0)) throw std::invalid_argument("quantile: q must be in [0, 1]");
  // Nearest rank: the smallest value with at least q·size values at or below it.
  const std::size_t rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  const std::size_t idx = rank == 0 ? 0 : rank - 1;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(idx), v.end());
  return v[idx];
}

namespace {

// The chain's closed loop as replayLoop's LP object: sample(k) is the loop's sample k (reference,
// model, control, then the plant's step), its SampleCost the controller's solve.
class ChainClosedLoop {
 public:
  ChainClosedLoop(int order, const std::string& solver, bool warm, const std::string& formulation, double umax,
                  double dt)
      : plant_(order, integratorAt(dt)), ref_(trajectories::Sinusoid(kAmplitude, 1.0), order),
        controller_(settings(order, solver, warm, formulation, umax), order, 1), dt_(dt) {
    ref_.evaluate(0.0, &xd_);
    plant_.reset(xd_, 0.0);
  }
  int numCols() const { return controller_.trackingLp()->numCols(); }
  int numRows() const { return controller_.trackingLp()->numRows(); }
  const lp::Solver& solver() const { return controller_.trackingLp()->solver(); }
  // The LP of the last sample (replayLoop's answer check).
  const lp::Model& model() const { return controller_.trackingLp()->model(); }
  double maxTrackingErrorX1() const { return maxErrorX1_; }

  SampleCost sample() {
    const double t = plant_.time();
    ref_.evaluate(t, &xd_);
    maxErrorX1_ = std::max(maxErrorX1_, std::abs(plant_.state()[0] - xd_[0]));
    plant_.model(&model_);
    ControlInput in;
    in.t = t;
    in.x = &plant_.state();
    in.xd = &xd_;
    in.xdNext = &xd_;  // the study uses the report's target x_d(k)
    in.model = &model_;
    in.dt = dt_;
    const ControlStats st = controller_.control(in, &u_);
    plant_.step(u_);
    SampleCost c;
    c.solveUs = st.solveMicros;
    c.iterations = st.iterations;
    c.status = st.status;
    return c;
  }

 private:
  static dynamics::IntegratorSettings integratorAt(double dt) {
    dynamics::IntegratorSettings is;
    is.sampleTime = dt;
    return is;
  }
  static LpControllerSettings settings(int order, const std::string& solver, bool warm,
                                       const std::string& formulation, double umax) {
    LpControllerSettings s;
    s.weights = Eigen::VectorXd::Ones(order);
    s.uLower = Eigen::VectorXd::Constant(1, -umax);
    s.uUpper = Eigen::VectorXd::Constant(1, umax);
    s.xLower = Eigen::VectorXd::Constant(order, -kStateBound);
    s.xUpper = Eigen::VectorXd::Constant(order, kStateBound);
    s.formulation = lp::parseTrackingFormulation(formulation);
    s.solver = solver;
    s.warmStart = warm;
    return s;
  }

  dynamics::IntegratorChain plant_;
  trajectories::SinusoidStack ref_;
  LpController controller_;
  double dt_;
  Eigen::VectorXd xd_, u_;
  dynamics::LinearModel model_;
  double maxErrorX1_ = 0.0;
};

}  // namespace

ReplayCosts timeChainClosedLoops(int order, const std::string& solver, bool warm, int samples,
                                 const std::string& formulation, double umax, double dt, int replays,
                                 double* maxTrackingErrorX1) {
  if (samples < 1)
    throw std::invalid_argument("samples must be >= 1, got " + std::to_string(samples));
  if (replays < 1)
    throw std::invalid_argument("replays must be >= 1, got " + std::to_string(replays));
  int run = 0;
  double error = 0.0;
  ReplayCosts c = replayLoop(
      samples, replays,
      [&] {
        ++run;
        return std::make_unique<ChainClosedLoop>(order, solver, warm, formulation, umax, dt);
      },
      [](ChainClosedLoop&, int) {},
      [&](ChainClosedLoop& loop, int k) {
        const SampleCost s = loop.sample();
        if (run == 1 && k == samples) error = loop.maxTrackingErrorX1();
        return s;
      });
  if (maxTrackingErrorX1 != nullptr) *maxTrackingErrorX1 = error;
  return c;
}

ChainTiming timeChainClosedLoop(int order, const std::string& solver, bool warm, int samples,
                                const std::string& formulation, double umax, double dt) {
  ChainTiming out;
  out.order = order;
  out.solver = solver;
  out.warm = warm;
  const ReplayCosts c =
      timeChainClosedLoops(order, solver, warm, samples, formulation, umax, dt, 1, &out.maxTrackingErrorX1);
  out.numCols = c.numCols;
  out.numRows = c.numRows;
  out.solveMicros = c.solveUs;
  out.iterations = c.iterations;
  out.nonOptimal = c.nonOptimal;
  return out;
}

// The scenario's closed loop under the horizon LP (in-house simplex), its LPs recorded.
HorizonTrace recordStudyTrace(const RuntimeStudyOptions& o, long order, long horizon, const OptionMap& extra,
                              RunResult* run) {
  OptionMap options{{"horizon", std::to_string(horizon)},
                    {"dt", numberText(o.dt)},
                    {"duration", numberText(static_cast<double>(o.samples) * o.dt)},
                    {"solver", "simplex"}};
  if (o.umaxGiven || o.scenario == "chain") options["umax"] = numberText(o.umax);
  const ScenarioDescriptor& d = *findScenario(o.scenario);
  const std::vector<OptionSpec> specs = scenarioOptions(d);
  // order <= 0: the scenario's own default (bench_horizon's chain-long case).
  if (order > 0 &&
      std::any_of(specs.begin(), specs.end(), [](const OptionSpec& s) { return s.name == "order"; }))
    options["order"] = std::to_string(order);
  // At H = 1 a given horizon option makes the horizon LP run: the one-step LP (Euler at dt) in
  // the horizon form, so that it can be recorded and replayed.
  if (horizon == 1) options["discretization"] = "euler";
  for (const auto& [name, value] : extra) options[name] = value;
  return recordHorizonTrace(o.scenario, options, run);
}

namespace {

// One row of the CSV before the ratios are known.
struct StudyRow {
  SolverSummary s;
  int numCols = 0, numRows = 0, nonOptimal = 0;
  ReplayCosts costs;  // for the answer check against the in-house row of the same start
};

std::string ratioText(double r) {
  if (std::isnan(r)) return "";
  std::ostringstream o;
  o << std::setprecision(6) << r;
  return o.str();
}

}  // namespace

int runRuntimeStudy(const RuntimeStudyOptions& options, ProgressBar* progress) {
  checkRuntimeStudyOptions(options);
  // Only this command's process is affected; every solver is timed in its best configuration.
  setAllocatorForTiming();
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(options.outDir, ec);
  if (!fs::is_directory(options.outDir))
    throw std::runtime_error("runtime-study: cannot create output folder '" + options.outDir +
                             "'" + (ec ? ": " + ec.message() : std::string()));

  std::ostringstream csv;
  csv << "order,N,M,solver,warm,median_us,p99_us,max_us,mean_iterations,scenario,horizon,replays,"
         "timed_samples,median_ratio,p99_ratio,answers_checked,answers_failing,worst_primal_infeasibility,"
         "worst_objective_gap\n";
  csv << std::setprecision(6);  // timings: 6 significant digits are far below their noise
  int failedConfigurations = 0;
  // The per-configuration lines go to the bar's stream (stderr on the command line, the caller's
  // capture under lpctl report) even when it draws no bar; the warnings to stderr unless drawn.
  std::ostream& log = progress != nullptr ? progress->lines() : std::clog;
  std::ostream& warn = progress != nullptr && progress->enabled() ? progress->lines() : std::cerr;
  auto measured = [&](long order, long horizon, const StudyRow& row) {
    const ReplaySummary& m = row.s.summary;
    log << "runtime-study: " << options.scenario << " H " << horizon << " order " << order << " "
        << row.s.solver << " " << (row.s.warm ? "warm" : "cold") << ": median " << m.medianUs << " us, p99 "
        << m.p99Us << " us, max " << m.maxUs << " us, mean iterations " << m.meanIterations << "\n";
    if (row.nonOptimal > 0) {
      ++failedConfigurations;
      warn << "runtime-study: " << options.scenario << ", horizon " << horizon << ", order " << order
           << ", solver " << row.s.solver << ", " << (row.s.warm ? "warm" : "cold") << ": " << row.nonOptimal
           << " samples whose LP did not end optimal\n";
    }
    if (progress != nullptr) progress->add();
  };
  // The configuration's rows, with the ratios of each to the faster reference of the same start.
  auto write = [&](long order, long horizon, const std::vector<StudyRow>& rows) {
    std::vector<SolverSummary> all;
    for (const StudyRow& r : rows) all.push_back(r.s);
    for (const StudyRow& r : rows) {
      const ReplaySummary& m = r.s.summary;
      const ReferenceRatios q = ratiosToFasterReference(m, r.s.warm, all);
      const ReplayCosts* inHouse = nullptr;  // the in-house simplex's answers with the same start
      for (const StudyRow& o : rows)
        if (o.s.solver == "simplex" && o.s.warm == r.s.warm) inHouse = &o.costs;
      const AnswerCheck a = checkAnswers(r.costs, inHouse);
      csv << order << ',' << r.numCols << ',' << r.numRows << ',' << r.s.solver << ',' << (r.s.warm ? 1 : 0)
          << ',' << m.medianUs << ',' << m.p99Us << ',' << m.maxUs << ',' << m.meanIterations << ','
          << options.scenario << ',' << horizon << ',' << m.replays << ',' << m.samples << ','
          << ratioText(q.median) << ',' << ratioText(q.p99) << ',' << a.checked << ',' << a.failing << ','
          << a.worstPrimal << ',' << ratioText(a.worstObjectiveGap) << '\n';
      if (a.failing > 0)
        warn << "runtime-study: " << options.scenario << ", horizon " << horizon << ", order " << order
             << ", solver " << r.s.solver << ", " << (r.s.warm ? "warm" : "cold") << ": " << a.failing << " of "
             << a.checked << " answers fail the check (" << a.primalFailing << " primal infeasibility > "
             << kAnswerPrimalTolerance << ", worst " << a.worstPrimal << "; " << a.objectiveFailing
             << " objective off the in-house simplex's by > " << kAnswerObjectiveTolerance << " relative, worst "
             << ratioText(a.worstObjectiveGap) << "; worst at sample " << a.worstSample
             << "): its times are those of wrong answers\n";
      if (r.s.solver == "simplex" && !std::isnan(q.median))
        log << "runtime-study: " << options.scenario << " H " << horizon << " order " << order << " "
            << (r.s.warm ? "warm" : "cold") << ": simplex / faster of GLPK and CLP: median " << ratioText(q.median)
            << "x, p99 " << ratioText(q.p99) << "x (" << m.samples << " samples, per-sample minimum over replays "
            << m.replays << ")\n";
    }
  };
  const ScenarioDescriptor& scenario = *findScenario(options.scenario);
  const std::vector<OptionSpec> specs = scenarioOptions(scenario);
  const bool hasOrder =
      std::any_of(specs.begin(), specs.end(), [](const OptionSpec& s) { return s.name == "order"; });
  // Scenarios without --order: one pass (the order column is the plant's n).
  const std::vector<long> orders = hasOrder ? options.orders : std::vector<long>{0};
  const int replays = static_cast<int>(options.replays);
  if (progress != nullptr)
    progress->setTotal(static_cast<long>(options.horizons.size() * orders.size() * options.solvers.size() * 2));
  for (const long horizon : options.horizons)
    for (const long order : orders) {
      std::vector<StudyRow> rows;
      const bool chainLoop = options.scenario == "chain" && horizon == 1;
      HorizonTrace trace;
      if (!chainLoop) trace = recordStudyTrace(options, order, horizon);
      const long n = chainLoop ? order : static_cast<long>(trace.spec.weights.size());
      for (const std::string& solver : options.solvers)
        for (bool warm : {true, false}) {
          const ReplayCosts c =
              chainLoop ? timeChainClosedLoops(static_cast<int>(order), solver, warm, static_cast<int>(options.samples),
                                               options.formulation, options.umax, options.dt, replays)
                        : replayHorizonTrace(trace, solver, warm, replays);
          StudyRow row;
          row.s = {solver, warm, summarizeReplay(c)};
          row.numCols = c.numCols;
          row.numRows = c.numRows;
          row.nonOptimal = c.nonOptimal;
          row.costs.objective = c.objective;
          row.costs.primalInfeasibility = c.primalInfeasibility;
          measured(n, horizon, row);
          rows.push_back(row);
        }
      write(n, horizon, rows);
    }

  const fs::path path = fs::path(options.outDir) / "runtime_study.csv";
  writeFileAtomically(path.string(), [&](std::ostream& f) { f << csv.str(); });
  return failedConfigurations > 0 ? 3 : 0;
}

}  // namespace app
