// lpctl._lpctl: the scenario registry, its options and help, runs (app::runScenario) and their
// files (app::writeRunOutcome), and recorded horizon LPs (app::recordHorizonTrace). The Python
// layer (python/lpctl/__init__.py) turns keyword options into the command line's text, and the
// handle below into lpctl.Run.
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "Bindings.h"
#include "app/cli/Command.h"
#include "app/output/CsvColumns.h"
#include "app/run/RecordHorizonTrace.h"
#include "app/run/RunScenario.h"
#include "app/scenarios/Registry.h"

namespace lpctl_python {

namespace {

// One run's outcome with its record, and what its LP-failure log said.
struct RunHandle {
  std::string scenario;
  app::RunOutcome outcome;
  std::string log;
  std::mutex writing;  // write() releases the GIL: one write at a time per run
};

// A record's n × (K+1) column-major matrix as a (K+1) × n NumPy array (samples first): the
// same memory layout, so one copy.
py::array_t<double> samplesFirst(const Eigen::MatrixXd& m) {
  py::array_t<double> a({static_cast<py::ssize_t>(m.cols()), static_cast<py::ssize_t>(m.rows())});
  std::copy(m.data(), m.data() + m.size(), a.mutable_data());
  return a;
}

// The record as NumPy: ({CSV column name -> array, in CSV order (app/output/CsvColumns.h)},
// {"x", "xd", "u", "extras" -> (K+1) × n arrays}). The state, reference, input and extra columns
// are views into those matrices (column i of x is CSV column x_{i+1}).
py::tuple recordArrays(const app::Recorder& rec) {
  const std::vector<std::string> names = app::csv::columns(rec);
  const int K = rec.numSamples();
  std::size_t next = 0;
  py::dict columns, matrices;
  auto add = [&](py::object column) {
    if (next >= names.size()) throw std::logic_error("lpctl: the record has more columns than its CSV header");
    columns[py::str(names[next++])] = column;
  };
  auto addMatrix = [&](const char* key, const Eigen::MatrixXd& m) {
    py::array_t<double> a = samplesFirst(m);
    matrices[key] = a;
    for (Eigen::Index i = 0; i < m.rows(); ++i) add(a[py::make_tuple(py::slice(py::none(), py::none(), py::none()), i)]);
  };
  add(fromVector(rec.time()));
  addMatrix("x", rec.state());
  addMatrix("xd", rec.reference());
  addMatrix("u", rec.input());
  addMatrix("extras", rec.extras());
  if (rec.hasLpStats()) {
    py::list status;
    py::object words[8];
    for (lp::Status s : rec.lpStatus()) {
      py::object& w = words[static_cast<int>(s) & 7];
      if (!w) w = py::str(lp::toString(s));
      status.append(w);
    }
    add(status);
    py::array_t<long> iterations(K);
    for (int k = 0; k < K; ++k) iterations.mutable_at(k) = rec.lpIterations()[k];
    add(iterations);
    add(fromVector(rec.lpMicros()));
  }
  if (next != names.size()) throw std::logic_error("lpctl: the record has fewer columns than its CSV header");
  return py::make_tuple(columns, matrices);
}

py::dict optionDict(const app::OptionSpec& spec, const std::string& section) {
  py::dict d;
  d["name"] = spec.name;
  d["kind"] = app::toString(spec.kind);
  d["default"] = spec.defaultText.empty() ? py::object(py::none()) : py::object(py::str(spec.defaultText));
  d["unit"] = spec.unit;
  d["help"] = app::helpText(spec);
  d["section"] = section;
  return d;
}

const app::ScenarioDescriptor& scenarioNamed(const std::string& name) {
  const app::ScenarioDescriptor* d = app::findScenario(name);
  if (d == nullptr)
    throw std::invalid_argument("unknown scenario '" + name + "' (expected one of " + app::scenarioNames() + ")");
  return *d;
}

py::list denseList(const std::vector<Eigen::MatrixXd>& v) {
  py::list out;
  for (const Eigen::MatrixXd& m : v) out.append(m.size() == 0 ? py::object(py::none()) : py::object(fromEigen(m)));
  return out;
}

}  // namespace

void bindRun(py::module_& m) {
  m.def("_scenarios", [] {
    py::list out;
    for (const app::ScenarioDescriptor& d : app::scenarios()) {
      py::dict s;
      s["name"] = d.name;
      s["summary"] = d.summary;
      s["states"] = d.states;
      s["input_unit"] = d.inputUnit;
      out.append(s);
    }
    return out;
  }, "The registered scenarios in `lpctl --help` order: dicts with name, summary, states, input_unit.");

  m.def("_scenario_options", [](const std::string& name) {
    py::list out;
    for (const app::OptionSection& section : app::scenarioOptionSections(scenarioNamed(name)))
      for (const app::OptionSpec& spec : section.options) out.append(optionDict(spec, section.title));
    return out;
  }, py::arg("scenario"),
     "A scenario's options as `lpctl NAME --help` lists them: dicts with name (as on the command line), kind, "
     "default (text or None), unit, help, section.");

  m.def("_help", [](const std::string& command) {
    std::ostringstream out;
    app::commandLineOptions(command, {"--help"}, out);
    return out.str();
  }, py::arg("command"), "The text `lpctl COMMAND --help` prints.");

  py::class_<RunHandle, std::shared_ptr<RunHandle>>(m, "_RunHandle",
      "One in-process run (app::runScenario) with its record; lpctl.Run wraps it.")
      .def_property_readonly("scenario", [](const RunHandle& h) { return h.scenario; })
      .def_property_readonly("exit_code", [](const RunHandle& h) { return h.outcome.exitCode; })
      .def_property_readonly("message", [](const RunHandle& h) { return h.outcome.message; })
      .def_property_readonly("end", [](const RunHandle& h) { return std::string(app::toString(h.outcome.end)); })
      .def_property_readonly("end_sample", [](const RunHandle& h) { return h.outcome.endSample; })
      .def_property_readonly("end_time", [](const RunHandle& h) { return h.outcome.endTime; })
      .def_property_readonly("signal", [](const RunHandle& h) { return h.outcome.signal; })
      .def_property_readonly("failed_lps", [](const RunHandle& h) { return h.outcome.failedLps; })
      .def_property_readonly("log", [](const RunHandle& h) { return h.log; })
      .def_property_readonly("has_record", [](const RunHandle& h) { return static_cast<bool>(h.outcome.record); })
      .def_property_readonly("report_json", [](const RunHandle& h) {
        return h.outcome.report.is_null() ? std::string() : app::dumpJson(h.outcome.report);
      })
      .def("arrays", [](const RunHandle& h) {
        if (!h.outcome.record) throw std::logic_error("lpctl: this run has no record (it did not get to the loop)");
        return recordArrays(*h.outcome.record);
      }, "({CSV column -> array}, {x, xd, u, extras -> samples-first matrices}); columns view the matrices")
      .def("write", [](RunHandle& h, const std::string& dir, const std::string& name) {
        py::gil_scoped_release release;
        std::lock_guard<std::mutex> lock(h.writing);
        app::writeRunOutcome(h.outcome, dir, name);
        return std::make_pair(h.outcome.csvPath, h.outcome.jsonPath);
      }, py::arg("out"), py::arg("name"));

  m.def("_run", [](const std::string& name, const app::OptionMap& options, bool stopOnSignals) {
    auto h = std::make_shared<RunHandle>();
    h->scenario = name;
    {
      py::gil_scoped_release release;
      std::ostringstream log;
      app::RunRequest request;
      request.keepRecord = true;
      request.log = &log;
      request.stopOnSignals = stopOnSignals;
      h->outcome = app::runScenario(name, options, request);
      h->log = log.str();
    }
    return h;
  }, py::arg("scenario"), py::arg("options"), py::arg("stop_on_signals"),
     "app::runScenario with the options as text (the command line's map), no files. stop_on_signals: SIGINT "
     "and SIGTERM end the run after the sample in progress (app/run/Interruption.h; main thread only).");

  m.def("_record_horizon_trace", [](const std::string& name, const app::OptionMap& options) {
    app::HorizonTrace tr;
    {
      py::gil_scoped_release release;
      tr = app::recordHorizonTrace(name, options);
    }
    const lp::HorizonLpSpec& s = tr.spec;
    py::dict spec;
    spec["horizon"] = s.horizon;
    spec["phi"] = fromSparse(s.phi);
    spec["delta"] = tr.factored ? py::object(py::none()) : py::object(fromSparse(s.delta));
    spec["weights"] = fromEigen(s.weights);
    spec["terminal_weights"] = s.terminalWeights.size() ? py::object(fromEigen(s.terminalWeights)) : py::object(py::none());
    spec["input_weight"] = s.inputWeight;
    spec["rate_weight"] = s.rateWeight;
    spec["u_lower"] = fromEigen(s.uLower);
    spec["u_upper"] = fromEigen(s.uUpper);
    spec["x_lower"] = fromEigen(s.xLower);
    spec["x_upper"] = fromEigen(s.xUpper);
    spec["soft_state_bound_weight"] = s.softStateBoundWeight;
    spec["constraints"] = s.constraints.rows() ? py::object(fromSparse(s.constraints)) : py::object(py::none());
    spec["input_basis"] = tr.factored ? py::object(fromSparse(s.inputBasis)) : py::object(py::none());
    spec["input_map"] = tr.factored ? py::object(fromEigen(s.inputMap)) : py::object(py::none());
    py::dict out;
    out["spec"] = spec;
    out["factored"] = tr.factored;
    out["constrained"] = tr.constrained;
    py::list x, c, targets, h;
    for (std::size_t k = 0; k < tr.x.size(); ++k) {
      x.append(fromEigen(tr.x[k]));
      c.append(fromEigen(tr.c[k]));
      targets.append(fromEigen(tr.targets[k]));
      h.append(tr.constrained ? py::object(fromEigen(tr.h[k])) : py::object(py::none()));
    }
    out["x"] = x;
    out["c"] = c;
    out["targets"] = targets;
    out["h"] = h;
    out["phi"] = denseList(tr.phi);
    out["model"] = denseList(tr.model);
    out["G"] = denseList(tr.G);
    return out;
  }, py::arg("scenario"), py::arg("options"),
     "app::recordHorizonTrace: the spec and per-sample data of a horizon-controller run's LPs.");
}

}  // namespace lpctl_python
