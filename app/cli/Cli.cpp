#include "app/cli/Cli.h"

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include <boost/program_options.hpp>

#include "app/output/Output.h"
#include "app/output/Plot.h"
#include "app/studies/RuntimeStudy.h"
#include "app/scenarios/Scenario.h"
#include "app/output/Summary.h"
#include "lp/model/MpsReader.h"
#include "lp/simplex/Simplex.h"
#include "lp/solver/Solver.h"

namespace po = boost::program_options;

namespace app {


namespace {

const char* const kOverview =
    "lpctl - LP tracking control of Simbody plants under hard input and state limits\n"
    "\n"
    "Usage: lpctl <scenario> [options]      (lpctl <scenario> --help lists its options)\n"
    "\n"
    "Scenarios:\n"
    "  mass           LP controller on a 1 kg point mass tracking [5 sin t, 5 cos t]\n"
    "  mass-lqr       LQR baseline (Q = diag(10, 1), R = 0.1) on the same task, clipped at --umax\n"
    "  chain          LP controller on the n-th order integrator chain x^(n) = u (--order, 400)\n"
    "  arm-circle     LP controller on the two-link arm, end effector on a circle (main job)\n"
    "  lp             solve one MPS file: status, objective, iterations, time\n"
    "  runtime-study  per-sample LP solve times of the chain for many orders and solvers\n"
    "  plot           draw a run's CSV as an SVG (tracking, error, input; arm path)\n"
    "\n"
    "Every simulation run writes DIR/NAME.csv and DIR/NAME.json (--out DIR, default output;\n"
    "--name NAME, default the scenario's name). Options may also come from an INI file\n"
    "(--config FILE, lines 'option = value'); the command line wins.\n"
    "\n"
    "Exit codes: 0 ok; 1 lp: LP not optimal; 2 bad input (no files written);\n"
    "            3 some per-sample LPs failed (files written); 4 other failure during a run.\n";

struct ScenarioInfo {
  const char* name;
  const char* summary;
};

const ScenarioInfo kScenarios[] = {
    {"mass", "LP controller on the point mass (the report's double integrator)"},
    {"mass-lqr", "LQR baseline u = -K (x - x_d) on the point mass, clipped at --umax"},
    {"chain", "LP controller on the n-th order integrator chain"},
    {"arm-circle", "LP controller on the two-link arm following a task-space circle"},
    {"lp", "solve one LP from an MPS file"},
    {"runtime-study", "time the per-sample chain LP for many orders and solvers"},
    {"plot", "write an SVG plot of a run's CSV"},
};

const ScenarioInfo* findScenario(const std::string& name) {
  for (const auto& s : kScenarios)
    if (name == s.name) return &s;
  return nullptr;
}

std::string scenarioList() {
  std::string list;
  for (const auto& s : kScenarios) list += (list.empty() ? "" : ", ") + std::string(s.name);
  return list;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

// Options of one scenario: what the command line and the config file accept.
struct OptionTables {
  po::options_description visible;  // everything a user can give, for --help
  po::options_description config;   // without --help/--config, for the INI file
  po::options_description all;      // visible + the hidden catch-all for stray arguments
  po::positional_options_description positional;
  OptionTables() : visible("Options", kLineLength, kLineLength / 2), config("Config"), all("All") {}
  static constexpr unsigned kLineLength = 110;
};

std::string fmtDefault(double v) {
  std::ostringstream os;
  os << std::setprecision(16) << v;
  return os.str();
}

void addOption(po::options_description* d, const char* name, const std::string& def,
               const char* help) {
  if (def.empty())
    d->add_options()(name, po::value<std::string>()->value_name("VALUE"), help);
  else
    d->add_options()(name, po::value<std::string>()->default_value(def)->value_name("VALUE"), help);
}

// Builds the option tables of scenario `name`.
void buildOptions(const std::string& name, OptionTables* t) {
  po::options_description generic("General", OptionTables::kLineLength, OptionTables::kLineLength / 2);
  generic.add_options()("help,h", po::bool_switch(), "show this scenario's options and exit")(
      "config", po::value<std::string>()->value_name("FILE"),
      "read options from an INI file (lines 'option = value'); the command line wins");

  po::options_description own(std::string(name) + " options", OptionTables::kLineLength,
                             OptionTables::kLineLength / 2);
  const bool simulation = name == "mass" || name == "mass-lqr" || name == "chain" || name == "arm-circle";
  if (simulation) {
    const ScenarioSettings d = defaultsFor(parseScenarioKind(name));
    const bool arm = name == "arm-circle";
    addOption(&own, "dt", "0.001", "sample time (s), > 0");
    addOption(&own, "duration", "6.283185307179586", "run time (s), > 0; t = 0 .. duration, "
              "round(duration/dt) steps (default 2 pi)");
    addOption(&own, "umax", fmtDefault(d.umax),
              arm ? "torque bound |u_i| <= umax (N m)" : name == "chain" ? "input bound |u| <= umax (input units)"
                                                                     : "force bound |u| <= umax (N)");
    addOption(&own, "accuracy", "1e-10", "Simbody integrator accuracy (relative)");
    addOption(&own, "out", "output", "output folder for NAME.csv and NAME.json (created if missing)");
    addOption(&own, "name", "", "output base name (default: the scenario's name)");
    if (name == "mass-lqr") {
      addOption(&own, "lqr-q", "10,1", "diagonal of Q, 2 entries (per m^2, per (m/s)^2)");
      addOption(&own, "lqr-r", "0.1", "R, the input weight (per N^2), > 0");
      own.add_options()("no-clip", po::bool_switch(), "do not clip the LQR input at +-umax");
    } else {
      const char* wHelp = name == "mass"   ? "LP weights w_i >= 0, comma list of 2 (default 1,1)"
                          : arm            ? "LP weights w_i >= 0, comma list of 4 (default 10,10,1,1)"
                                           : "LP weights w_i >= 0, comma list of n (default 1 for every state)";
      addOption(&own, "weights", "", wHelp);
      const char* loHelp = name == "mass" ? "lower state bounds on x(k+1): comma list of 2 (m, m/s) or one "
                                            "value for all (default -6,-50)"
                           : arm ? "lower state bounds: comma list of 4 (rad, rad, rad/s, rad/s) or one "
                                   "value for all (default -100, loose)"
                                 : "lower state bounds: comma list of n or one value for all (default -1e6)";
      const char* hiHelp = name == "mass" ? "upper state bounds: comma list of 2 (m, m/s) or one value for "
                                            "all (default 6,50)"
                           : arm ? "upper state bounds: comma list of 4 (rad, rad, rad/s, rad/s) or one "
                                   "value for all (default 100, loose)"
                                 : "upper state bounds: comma list of n or one value for all (default 1e6)";
      addOption(&own, "xmin", "", loHelp);
      addOption(&own, "xmax", "", hiHelp);
      addOption(&own, "formulation", "compact", "LP form: standard (the report's) or compact (bounded)");
      addOption(&own, "solver", "simplex", "LP solver: simplex (in-house), glpk or clp");
      addOption(&own, "reference-at", "k", "compare the prediction x(k+1) with x_d(k) (k, as the "
                "report) or x_d(k+1) (k+1)");
    }
    if (name == "mass" || name == "mass-lqr") addOption(&own, "mass", "1", "mass (kg), > 0");
    if (name == "chain") addOption(&own, "order", "400", "chain order n, integer in 1..1000");
    if (arm) {
      addOption(&own, "l1", "1", "link 1 length (m)");
      addOption(&own, "l2", "1", "link 2 length (m)");
      addOption(&own, "m1", "1", "link 1 mass (kg), uniform slender rod");
      addOption(&own, "m2", "1", "link 2 mass (kg), uniform slender rod");
      addOption(&own, "elbow", "positive", "inverse-kinematics branch: positive (elbow angle in (0, pi)) "
                "or negative");
      addOption(&own, "center", "1,0", "circle centre x,y (m)");
      addOption(&own, "radius", "0.5", "circle radius (m)");
      addOption(&own, "period", "6.283185307179586", "time for one turn (s), counter-clockwise "
                "(default 2 pi)");
    }
  } else if (name == "lp") {
    own.add_options()("file", po::value<std::string>()->value_name("FILE.mps"),
                      "the MPS file (fixed or free format); also the first positional argument");
    addOption(&own, "solver", "simplex", "LP solver: simplex (in-house), glpk or clp");
    t->positional.add("file", 1);
  } else if (name == "runtime-study") {
    addOption(&own, "orders", "50,100,150,200,250,300,350,400,450,500,550,600,650,700,750,800,850,900,950,1000",
              "chain orders, comma list of integers in 1..1000");
    addOption(&own, "samples", "200", "closed-loop samples per order, solver and start (warm/cold)");
    addOption(&own, "solvers", "simplex,glpk,clp", "comma list of LP solvers");
    addOption(&own, "formulation", "compact", "LP form: standard or compact");
    addOption(&own, "umax", "10", "input bound |u| <= umax (input units)");
    addOption(&own, "dt", "0.001", "sample time (s)");
    addOption(&own, "out", "output", "output folder for runtime_study.csv");
  } else if (name == "plot") {
    own.add_options()("file", po::value<std::string>()->value_name("FILE.csv"),
                      "a run's CSV; also the first positional argument");
    addOption(&own, "out", "", "the SVG to write (default: FILE with .svg in place of .csv)");
    t->positional.add("file", 1);
  }
  // Positional arguments beyond the ones a scenario takes land here and are reported by name.
  po::options_description hidden("Hidden");
  hidden.add_options()("unexpected", po::value<std::vector<std::string>>());
  t->positional.add("unexpected", -1);
  t->config.add(own);
  t->visible.add(generic).add(own);
  t->all.add(t->visible).add(hidden);
}

// Values given (command line or config), as strings.
class Values {
 public:
  explicit Values(const po::variables_map& vm) : vm_(vm) {}
  bool given(const char* key) const { return vm_.count(key) && !vm_[key].defaulted(); }
  bool has(const char* key) const { return vm_.count(key) > 0; }
  std::string str(const char* key) const { return vm_[key].as<std::string>(); }
  bool flag(const char* key) const { return vm_.count(key) && vm_[key].as<bool>(); }
  double number(const char* key) const { return parseNumber(str(key), std::string("--") + key); }

 private:
  const po::variables_map& vm_;
};

// A list of n numbers, or one number repeated n times.
Eigen::VectorXd parseStateVector(const std::string& text, const char* option, int n) {
  const std::vector<double> v = parseNumberList(text, option);
  if (v.size() == 1) return Eigen::VectorXd::Constant(n, v[0]);
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

ScenarioSettings settingsFrom(const std::string& name, const Values& v) {
  const ScenarioKind kind = parseScenarioKind(name);
  int order = 400;
  if (kind == ScenarioKind::kChain) {
    const long o = parseInteger(v.str("order"), "--order");
    if (o < 1 || o > 1000)
      throw std::invalid_argument("--order must be an integer in 1..1000, got " + v.str("order"));
    order = static_cast<int>(o);
  }
  ScenarioSettings s = defaultsFor(kind, order);
  const int n = numStatesOf(s);
  s.dt = v.number("dt");
  s.duration = v.number("duration");
  s.umax = v.number("umax");
  s.accuracy = v.number("accuracy");
  s.outDir = v.str("out");
  if (v.given("name")) {
    s.name = v.str("name");
    if (s.name.empty()) throw std::invalid_argument("--name must not be empty");
  }
  if (kind == ScenarioKind::kMassLqr) {
    const std::vector<double> q = parseNumberList(v.str("lqr-q"), "--lqr-q");
    s.lqrQ = Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size()));
    s.lqrR = v.number("lqr-r");
    s.clip = !v.flag("no-clip");
  } else {
    if (v.given("weights")) {
      const std::vector<double> w = parseNumberList(v.str("weights"), "--weights");  // length: validate()
      s.weights = Eigen::Map<const Eigen::VectorXd>(w.data(), static_cast<Eigen::Index>(w.size()));
    }
    if (v.given("xmin")) s.xLower = parseStateVector(v.str("xmin"), "--xmin", n);
    if (v.given("xmax")) s.xUpper = parseStateVector(v.str("xmax"), "--xmax", n);
    s.formulation = v.str("formulation");
    s.solver = v.str("solver");
    const std::string at = v.str("reference-at");
    if (at == "k")
      s.referenceAtNextSample = false;
    else if (at == "k+1")
      s.referenceAtNextSample = true;
    else
      throw std::invalid_argument("--reference-at '" + at + "': expected k or k+1");
  }
  if (kind == ScenarioKind::kMass || kind == ScenarioKind::kMassLqr) s.mass = v.number("mass");
  if (kind == ScenarioKind::kArmCircle) {
    s.l1 = v.number("l1");
    s.l2 = v.number("l2");
    s.m1 = v.number("m1");
    s.m2 = v.number("m2");
    s.elbow = v.str("elbow");
    const std::vector<double> c = parseNumberList(v.str("center"), "--center");
    if (c.size() != 2)
      throw std::invalid_argument("--center must be two numbers x,y (m), got '" + v.str("center") + "'");
    s.center = Eigen::Vector2d(c[0], c[1]);
    s.radius = v.number("radius");
    s.period = v.number("period");
  }
  return s;
}

std::string formatSeconds(double s) {
  std::ostringstream os;
  os << std::setprecision(4) << s << " s";
  return os.str();
}

int runSimulation(const std::string& name, const Values& v, std::ostream& out, std::ostream& err) {
  // Phase 1: everything that can be wrong with the input, before any file exists.
  ScenarioSettings settings = settingsFrom(name, v);
  Scenario scenario(settings);  // validates and builds plant, reference, controller
  settings = scenario.settings();
  prepareOutputFolder(settings.outDir);

  // Phase 2: the run. Failures from here on are not bad input.
  try {
    RunResult result = scenario.run(err);
    const RunSummary summary = summarize(*result.record, settings.dt, settings.umax);
    RunReport report;
    report.settings = &settings;
    report.summary = &summary;
    report.timing = &result.timing;
    report.lqrGain = scenario.lqrGain();
    report.integrator = result.integrator;
    report.exitCode = result.failedLps > 0 ? kExitLpFailure : kExitOk;
    writeRunFiles(settings, *result.record, report);

    const std::vector<std::string> units = stateUnits(settings);
    out << name << ": " << summary.numSamples << " samples, dt = " << settings.dt << " s";
    for (std::size_t i = 0; i < summary.stateError.size() && i < 4; ++i)
      out << (i == 0 ? "; max |e|: " : ", ") << "x" << i + 1 << " " << summary.stateError[i].max
          << " " << units[i];
    if (summary.stateError.size() > 4) out << ", ...";
    if (summary.hasEndEffector) out << "; end effector " << summary.endEffectorError.max << " m";
    out << "; max |u| " << summary.maxAbsU << " " << inputUnits(settings).front();
    if (summary.hasLp) {
      out << "; LP median " << summary.lpMedianMicros << " us, p99 " << summary.lpP99Micros
          << " us, max " << summary.lpMaxMicros << " us";
      if (summary.lpWarmMaxSample > 0)
        out << "; after sample 0: max " << summary.lpWarmMaxMicros << " us at sample "
            << summary.lpWarmMaxSample << " (" << summary.lpWarmMaxIterations << " pivots, "
            << summary.lpWarmMaxOverMedian << "x the median)";
    }
    out << "; loop " << formatSeconds(result.timing.loop) << "\n";
    out << "wrote " << csvPathOf(settings) << " and " << jsonPathOf(settings) << "\n";
    if (result.failedLps > 0) {
      err << "lpctl " << name << ": " << result.failedLps
          << " sample LP(s) did not end optimal (statuses in the CSV); exit code 3\n";
      return kExitLpFailure;
    }
    return kExitOk;
  } catch (const std::exception& e) {
    err << "lpctl " << name << ": run failed: " << e.what() << "\n";
    return kExitRunFailure;
  }
}

// The in-house simplex's phases and rebuilds of the solve, non-zero entries only:
//   phases:     dual_phase1 1, dual 2, remove_shifts 1
//   rebuilds:   invalid_factor 1 (1 LU), update_limit 26 (26 LU), possibly_optimal 3 (0 LU); 27 LU in all
void printSimplexStats(const lp::SimplexStats& st, std::ostream& out) {
  out << "phases:     ";
  const char* sep = "";
  for (int p = 0; p < lp::kNumSimplexPhases; ++p) {
    if (st.phaseRuns[p] == 0) continue;
    out << sep << lp::toString(static_cast<lp::SimplexPhase>(p)) << " " << st.phaseRuns[p];
    sep = ", ";
  }
  out << "\nrebuilds:   ";
  sep = "";
  for (int r = 0; r < lp::kNumRebuildReasons; ++r) {
    if (st.rebuilds[r] == 0) continue;
    out << sep << lp::toString(static_cast<lp::RebuildReason>(r)) << " " << st.rebuilds[r] << " ("
        << st.refactorizationsBy[r] << " LU)";
    sep = ", ";
  }
  out << (*sep ? "; " : "none; ") << st.refactorizations << " LU in all\n";
}

int runLp(const Values& v, std::ostream& out, std::ostream& err) {
  if (!v.has("file")) throw std::invalid_argument("missing FILE.mps (usage: lpctl lp FILE.mps [--solver NAME])");
  const std::string path = v.str("file");
  const std::string solverName = v.str("solver");
  requireKnownSolver(solverName, "--solver");
  lp::MpsInfo info;
  lp::Model model = lp::readMps(path, lp::MpsFormat::kAuto, &info);  // throws invalid_argument
  std::unique_ptr<lp::Solver> solver = lp::makeSolver(solverName);  // throws invalid_argument
  solver->load(model);
  const auto start = std::chrono::steady_clock::now();
  const lp::Result r = solver->solve();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double objective = info.maximise ? -r.objective : r.objective;
  out << "file:       " << path << "\n"
      << "problem:    " << (model.name.empty() ? "(unnamed)" : model.name) << ", " << model.numRows()
      << " rows, " << model.numCols() << " columns, " << model.A.numNonzeros() << " nonzeros\n"
      << "solver:     " << solver->name() << "\n"
      << "status:     " << lp::toString(r.status) << "\n";
  if (r.status == lp::Status::kOptimal)
    out << "objective:  " << std::setprecision(17) << objective << std::setprecision(6)
        << (info.maximise ? " (maximised)" : "") << "\n";
  out << "iterations: " << r.iterations << "\n"
      << "time:       " << std::setprecision(6) << wall * 1e6 << " us (solve " << r.solveSeconds * 1e6
      << " us)\n";
  if (!r.message.empty()) out << "message:    " << r.message << "\n";
  if (const auto* simplex = dynamic_cast<const lp::Simplex*>(solver.get()))
    printSimplexStats(simplex->stats(), out);
  if (r.status != lp::Status::kOptimal) {
    err << "lpctl lp: " << path << ": status " << lp::toString(r.status) << "\n";
    return kExitNotOptimal;
  }
  return kExitOk;
}

int runRuntimeStudyCommand(const Values& v, std::ostream& out) {
  RuntimeStudyOptions o;
  for (double d : parseNumberList(v.str("orders"), "--orders")) {
    if (d != std::floor(d) || d < 1 || d > 1000)
      throw std::invalid_argument("--orders: every entry must be an integer in 1..1000, got " +
                                  fmtDefault(d));
    o.orders.push_back(static_cast<int>(d));
  }
  const long samples = parseInteger(v.str("samples"), "--samples");
  if (samples < 1 || samples > 1000000)
    throw std::invalid_argument("--samples must be an integer in 1..1000000, got " + v.str("samples"));
  o.samples = static_cast<int>(samples);
  o.solvers.clear();
  std::string list = v.str("solvers");
  std::stringstream ss(list);
  for (std::string item; std::getline(ss, item, ',');) {
    item = trim(item);
    if (item.empty()) throw std::invalid_argument("--solvers '" + list + "': empty entry");
    requireKnownSolver(item, "--solvers");
    o.solvers.push_back(item);
  }
  o.formulation = v.str("formulation");
  requireKnownFormulation(o.formulation, "--formulation");
  o.umax = v.number("umax");
  if (!(std::isfinite(o.umax) && o.umax > 0))
    throw std::invalid_argument("--umax must be a finite number > 0, got " + v.str("umax"));
  o.dt = v.number("dt");
  if (!(std::isfinite(o.dt) && o.dt > 0))
    throw std::invalid_argument("--dt must be a finite number > 0 (s), got " + v.str("dt"));
  o.outDir = v.str("out");
  prepareOutputFolder(o.outDir);
  const int rc = runRuntimeStudy(o);
  // 3: some LP was not optimal; the CSV is written anyway (runRuntimeStudy names them on stderr).
  if (rc == kExitOk || rc == kExitLpFailure) out << "wrote " << o.outDir << "/runtime_study.csv\n";
  return rc;
}

int runPlot(const Values& v, std::ostream& out) {
  if (!v.has("file")) throw std::invalid_argument("missing FILE.csv (usage: lpctl plot FILE.csv [--out FILE.svg])");
  const std::string csv = v.str("file");
  std::string svg = v.given("out") ? v.str("out") : std::string();
  if (svg.empty()) {
    svg = csv;
    if (svg.size() > 4 && svg.compare(svg.size() - 4, 4, ".csv") == 0) svg.resize(svg.size() - 4);
    svg += ".svg";
  }
  plotCsvToSvg(csv, svg);
  out << "wrote " << svg << "\n";
  return kExitOk;
}

}  // namespace

double parseNumber(const std::string& textIn, const std::string& option) {
  const std::string text = trim(textIn);
  errno = 0;
  char* end = nullptr;
  const double v = text.empty() ? 0.0 : std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || std::isnan(v) ||
      (errno == ERANGE && std::isinf(v) && text.find("inf") == std::string::npos))
    throw std::invalid_argument(option + ": '" + textIn + "' is not a number (expected e.g. 0.001)");
  return v;
}

long parseInteger(const std::string& textIn, const std::string& option) {
  const std::string text = trim(textIn);
  errno = 0;
  char* end = nullptr;
  const long v = text.empty() ? 0 : std::strtol(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE)
    throw std::invalid_argument(option + ": '" + textIn + "' is not an integer");
  return v;
}

std::vector<double> parseNumberList(const std::string& text, const std::string& option) {
  std::vector<double> v;
  if (trim(text).empty())
    throw std::invalid_argument(option + ": expected a comma-separated list of numbers, got an empty value");
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (trim(item).empty())
      throw std::invalid_argument(option + ": '" + text +
                                  "' has an empty entry (expected numbers separated by commas)");
    try {
      v.push_back(parseNumber(item, option));
    } catch (const std::invalid_argument&) {
      throw std::invalid_argument(option + ": entry '" + trim(item) + "' of '" + text +
                                  "' is not a number (expected numbers separated by commas)");
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return v;
}

int runCli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  if (argc < 2) {
    err << "lpctl: missing scenario (expected one of " << scenarioList() << ")\n\n" << kOverview;
    return kExitBadInput;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    out << kOverview;
    return kExitOk;
  }
  if (name == "--version") {
    out << "lpctl 0.1.0\n";
    return kExitOk;
  }
  if (findScenario(name) == nullptr) {
    err << "lpctl: unknown scenario '" << name << "' (expected one of " << scenarioList()
        << "; lpctl --help lists them)\n";
    return kExitBadInput;
  }

  try {
    OptionTables tables;
    buildOptions(name, &tables);
    po::variables_map vm;
    std::vector<std::string> args(argv + 2, argv + argc);
    const auto style = po::command_line_style::unix_style & ~po::command_line_style::allow_guessing;
    po::store(po::command_line_parser(args).options(tables.all).positional(tables.positional)
                  .style(style).run(),
              vm);
    if (vm.count("unexpected"))
      throw std::invalid_argument("unexpected argument '" +
                                  vm["unexpected"].as<std::vector<std::string>>().front() +
                                  "' (see lpctl " + name + " --help)");
    if (vm["help"].as<bool>()) {
      out << "Usage: lpctl " << name
          << (name == "lp" ? " FILE.mps" : name == "plot" ? " FILE.csv" : "") << " [options]\n"
          << findScenario(name)->summary << "\n\n"
          << tables.visible << "\n"
          << "Lists are comma-separated, e.g. 10,10,1,1; write one that starts with '-' as "
             "--xmin=-6,-50 or --xmin -6,-50.\n";
      return kExitOk;
    }
    if (vm.count("config")) {
      const std::string path = vm["config"].as<std::string>();
      std::ifstream f(path);
      if (!f)
        throw std::invalid_argument("--config '" + path + "': cannot read the file (" +
                                    std::strerror(errno) + ")");
      try {
        po::store(po::parse_config_file(f, tables.config, false), vm);
      } catch (const po::error& e) {
        throw std::invalid_argument("--config '" + path + "': " + e.what());
      }
    }
    po::notify(vm);
    const Values values(vm);
    if (name == "lp") return runLp(values, out, err);
    if (name == "runtime-study") return runRuntimeStudyCommand(values, out);
    if (name == "plot") return runPlot(values, out);
    return runSimulation(name, values, out, err);
  } catch (const po::error& e) {
    err << "lpctl " << name << ": " << e.what() << " (see lpctl " << name << " --help)\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    err << "lpctl " << name << ": " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << "lpctl " << name << ": failed: " << e.what() << "\n";
    return kExitRunFailure;
  }
}

}  // namespace app
