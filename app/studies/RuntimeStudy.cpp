#include "app/studies/RuntimeStudy.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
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
  const ScenarioDescriptor* d = findScenario(o.scenario);
  if (d == nullptr || !d->controller->solvesLp())
    throw std::invalid_argument("--scenario '" + o.scenario + "': expected a scenario with an LP controller (" +
                                scenarioNames() + " except mass-lqr)");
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

ChainTiming timeChainClosedLoop(int order, const std::string& solver, bool warm, int samples,
                                const std::string& formulation, double umax, double dt) {
  if (samples < 1)
    throw std::invalid_argument("samples must be >= 1, got " + std::to_string(samples));
  dynamics::IntegratorSettings is;
  is.sampleTime = dt;
  dynamics::IntegratorChain plant(order, is);
  trajectories::SinusoidStack ref(trajectories::Sinusoid(kAmplitude, 1.0), order);

  LpControllerSettings s;
  s.weights = Eigen::VectorXd::Ones(order);
  s.uLower = Eigen::VectorXd::Constant(1, -umax);
  s.uUpper = Eigen::VectorXd::Constant(1, umax);
  s.xLower = Eigen::VectorXd::Constant(order, -kStateBound);
  s.xUpper = Eigen::VectorXd::Constant(order, kStateBound);
  s.formulation = lp::parseTrackingFormulation(formulation);
  s.solver = solver;
  s.warmStart = warm;
  LpController controller(s, order, 1);

  ChainTiming out;
  out.order = order;
  out.solver = solver;
  out.warm = warm;
  out.solveMicros.reserve(samples);
  out.iterations.reserve(samples);

  Eigen::VectorXd xd, u;
  ref.evaluate(0.0, &xd);
  plant.reset(xd, 0.0);
  dynamics::LinearModel model;
  for (int k = 0; k <= samples; ++k) {
    const double t = plant.time();
    ref.evaluate(t, &xd);
    out.maxTrackingErrorX1 = std::max(out.maxTrackingErrorX1, std::abs(plant.state()[0] - xd[0]));
    plant.model(&model);
    ControlInput in;
    in.t = t;
    in.x = &plant.state();
    in.xd = &xd;
    in.xdNext = &xd;  // the study uses the report's target x_d(k)
    in.model = &model;
    in.dt = dt;
    const ControlStats st = controller.control(in, &u);
    if (st.status != lp::Status::kOptimal) ++out.nonOptimal;
    if (k > 0) {
      out.solveMicros.push_back(st.solveMicros);
      out.iterations.push_back(st.iterations);
    }
    if (k < samples) plant.step(u);
  }
  out.numCols = controller.trackingLp()->numCols();
  out.numRows = controller.trackingLp()->numRows();
  return out;
}

HorizonReplayTiming replayHorizonTrace(const HorizonTrace& tr, const std::string& solver, bool warm) {
  lp::HorizonLp lp(tr.spec, lp::makeSolver(solver));
  lp.setWarmStart(warm);
  HorizonReplayTiming out;
  out.numCols = lp.numCols();
  out.numRows = lp.numRows();
  Eigen::VectorXd u;
  for (std::size_t k = 0; k < tr.x.size(); ++k) {
    if (tr.phi[k].size() > 0) lp.setPhi(tr.phi[k]);
    if (tr.factored) lp.setInputMap(tr.model[k]);
    else lp.setDelta(tr.model[k]);
    if (tr.constrained) lp.setConstraintMatrix(tr.G[k]);
    lp::HorizonSample sample;
    sample.x = &tr.x[k];
    sample.targets = &tr.targets[k];
    sample.c = &tr.c[k];
    if (tr.constrained) sample.h = &tr.h[k];
    const lp::HorizonSolution r = lp.solve(sample, &u);
    if (r.status != lp::Status::kOptimal) ++out.nonOptimal;
    if (k > 0) {
      out.solveMicros.push_back(r.solveMicros + r.loadMicros);
      out.iterations.push_back(r.iterations);
    }
  }
  return out;
}

namespace {

// The scenario's closed loop under the horizon LP (in-house simplex), its LPs recorded.
HorizonTrace recordStudyTrace(const RuntimeStudyOptions& o, long order, long horizon) {
  OptionMap options{{"horizon", std::to_string(horizon)},
                    {"dt", numberText(o.dt)},
                    {"duration", numberText(static_cast<double>(o.samples) * o.dt)},
                    {"solver", "simplex"}};
  if (o.umaxGiven || o.scenario == "chain") options["umax"] = numberText(o.umax);
  const ScenarioDescriptor& d = *findScenario(o.scenario);
  const std::vector<OptionSpec> specs = scenarioOptions(d);
  if (std::any_of(specs.begin(), specs.end(), [](const OptionSpec& s) { return s.name == "order"; }))
    options["order"] = std::to_string(order);
  // At H = 1 a given horizon option makes the horizon LP run: the one-step LP (Euler at dt) in
  // the horizon form, so that it can be recorded and replayed.
  if (horizon == 1) options["discretization"] = "euler";
  return recordHorizonTrace(o.scenario, options);
}

}  // namespace

int runRuntimeStudy(const RuntimeStudyOptions& options, ProgressBar* progress) {
  checkRuntimeStudyOptions(options);
#if defined(__GLIBC__)
  // Allocator set for a long-running process (no trimming, no mmap for big blocks): GLPK's time
  // depends on it (shared/simplex-notes.md) and every solver is timed in its best configuration,
  // as in bench/bench_tracking.cpp. Only this command's process is affected.
  mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);
  mallopt(M_TOP_PAD, 64 * 1024 * 1024);
  mallopt(M_MMAP_THRESHOLD, 512 * 1024 * 1024);
#endif
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(options.outDir, ec);
  if (!fs::is_directory(options.outDir))
    throw std::runtime_error("runtime-study: cannot create output folder '" + options.outDir +
                             "'" + (ec ? ": " + ec.message() : std::string()));

  std::ostringstream csv;
  csv << "order,N,M,solver,warm,median_us,p99_us,max_us,mean_iterations,scenario,horizon\n";
  csv << std::setprecision(6);  // timings: 6 significant digits are far below their noise
  int failedConfigurations = 0;
  auto write = [&](long order, int numCols, int numRows, const std::string& solver, bool warm,
                   const std::vector<double>& micros, const std::vector<int>& iterations,
                   int nonOptimal, long horizon) {
    const double meanIt = std::accumulate(iterations.begin(), iterations.end(), 0.0) /
                          static_cast<double>(iterations.size());
    const double median = quantile(micros, 0.5);
    const double p99 = quantile(micros, 0.99);
    const double mx = quantile(micros, 1.0);
    csv << order << ',' << numCols << ',' << numRows << ',' << solver << ',' << (warm ? 1 : 0) << ','
        << median << ',' << p99 << ',' << mx << ',' << meanIt << ',' << options.scenario << ','
        << horizon << '\n';
    std::ostream& log = progress != nullptr && progress->enabled() ? progress->lines() : std::clog;
    std::ostream& warn = progress != nullptr && progress->enabled() ? progress->lines() : std::cerr;
    log << "runtime-study: " << options.scenario << " H " << horizon << " order " << order
              << " " << solver << " " << (warm ? "warm" : "cold") << ": median " << median
              << " us, p99 " << p99 << " us, max " << mx << " us, mean iterations " << meanIt << "\n";
    if (nonOptimal > 0) {
      ++failedConfigurations;
      warn << "runtime-study: " << options.scenario << ", horizon " << horizon << ", order "
                << order << ", solver " << solver << ", " << (warm ? "warm" : "cold") << ": "
                << nonOptimal << " samples whose LP did not end optimal\n";
    }
  };
  const ScenarioDescriptor& scenario = *findScenario(options.scenario);
  const std::vector<OptionSpec> specs = scenarioOptions(scenario);
  const bool hasOrder =
      std::any_of(specs.begin(), specs.end(), [](const OptionSpec& s) { return s.name == "order"; });
  // Scenarios without --order: one pass (the order column is the plant's n).
  const std::vector<long> orders = hasOrder ? options.orders : std::vector<long>{0};
  if (progress != nullptr)
    progress->setTotal(static_cast<long>(options.horizons.size() * orders.size() * options.solvers.size() * 2));
  for (const long horizon : options.horizons)
    for (const long order : orders) {
      if (options.scenario == "chain" && horizon == 1) {
        for (const std::string& solver : options.solvers)
          for (bool warm : {true, false}) {
            const ChainTiming r = timeChainClosedLoop(static_cast<int>(order), solver, warm,
                                                      static_cast<int>(options.samples),
                                                      options.formulation, options.umax, options.dt);
            write(order, r.numCols, r.numRows, solver, warm, r.solveMicros, r.iterations,
                  r.nonOptimal, horizon);
            if (progress != nullptr) progress->add();
          }
        continue;
      }
      const HorizonTrace trace = recordStudyTrace(options, order, horizon);
      const long n = trace.spec.weights.size();
      for (const std::string& solver : options.solvers)
        for (bool warm : {true, false}) {
          const HorizonReplayTiming r = replayHorizonTrace(trace, solver, warm);
          write(n, r.numCols, r.numRows, solver, warm, r.solveMicros, r.iterations, r.nonOptimal,
                horizon);
          if (progress != nullptr) progress->add();
        }
    }

  const fs::path path = fs::path(options.outDir) / "runtime_study.csv";
  writeFileAtomically(path.string(), [&](std::ostream& f) { f << csv.str(); });
  return failedConfigurations > 0 ? 3 : 0;
}

}  // namespace app
