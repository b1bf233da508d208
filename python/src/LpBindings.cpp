// lpctl.lp: lp::Model (from NumPy or an MPS file) and lp::Solver ("simplex" | "glpk" | "clp")
// with in-place data changes and warm re-solves, as in lp/solver/Solver.h.
#include <chrono>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "Bindings.h"
#include "lp/model/MpsReader.h"
#include "lp/solver/Solver.h"

namespace lpctl_python {

namespace {

const char* varStatusWord(lp::VarStatus s) {
  switch (s) {
    case lp::VarStatus::kBasic: return "basic";
    case lp::VarStatus::kAtLower: return "at_lower";
    case lp::VarStatus::kAtUpper: return "at_upper";
    case lp::VarStatus::kAtZero: return "at_zero";
    case lp::VarStatus::kFixed: return "fixed";
  }
  return "basic";
}

lp::VarStatus varStatusOf(const std::string& word, const std::string& what) {
  for (lp::VarStatus s : {lp::VarStatus::kBasic, lp::VarStatus::kAtLower, lp::VarStatus::kAtUpper,
                          lp::VarStatus::kAtZero, lp::VarStatus::kFixed})
    if (word == varStatusWord(s)) return s;
  throw std::invalid_argument(what + ": '" + word + "' is no basis status (expected basic, at_lower, at_upper, at_zero or fixed)");
}

py::list statusWords(const std::vector<lp::VarStatus>& v) {
  py::list out;
  for (lp::VarStatus s : v) out.append(varStatusWord(s));
  return out;
}

// The status words as interned Python strings, made once: solve() returns one without
// building a string per call (the binding's cost per warm solve is what python/bench measures).
py::handle statusWord(lp::Status s) {
  static PyObject* words[8] = {};
  const int i = static_cast<int>(s) & 7;
  if (words[i] == nullptr) words[i] = PyUnicode_InternFromString(lp::toString(s));  // kept for the process
  return words[i];
}

lp::Model makeModel(const py::handle& c, const py::handle& A, const py::handle& rowLower, const py::handle& rowUpper,
                    const py::handle& colLower, const py::handle& colUpper, double offset, const std::string& name) {
  lp::Model m;
  m.name = name;
  m.objectiveOffset = offset;
  m.cost = toVector(c, "c");
  const long n = static_cast<long>(m.cost.size());
  m.rowLower = toVector(rowLower, "row_lower");
  const long rows = static_cast<long>(m.rowLower.size());
  m.rowUpper = toVector(rowUpper, "row_upper", rows);
  m.colLower = toVector(colLower, "col_lower", n);
  m.colUpper = toVector(colUpper, "col_upper", n);
  const Eigen::SparseMatrix<double> a = toSparse(A, "A", rows, n);
  m.A.numRows = static_cast<int>(rows);
  m.A.numCols = static_cast<int>(n);
  m.A.colStart.assign(a.outerIndexPtr(), a.outerIndexPtr() + n + 1);
  m.A.rowIndex.assign(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros());
  m.A.value.assign(a.valuePtr(), a.valuePtr() + a.nonZeros());
  m.validate();
  return m;
}

// One solver and the result of its last solve. Calls are serialised per object (the GIL is
// released inside): a second thread entering the same Solver gets RuntimeError.
struct PySolver {
  explicit PySolver(const std::string& name) : solver(lp::makeSolver(name)) {}
  std::unique_ptr<lp::Solver> solver;
  lp::SolverOptions options;
  lp::Result result;
  int numRows = -1, numCols = -1;
  std::mutex busy;

  std::unique_lock<std::mutex> enter() {
    std::unique_lock<std::mutex> lock(busy, std::try_to_lock);
    if (!lock.owns_lock()) throw std::runtime_error("lpctl.lp.Solver: in use by another thread (one thread per solver)");
    return lock;
  }
  void requireLoaded() const {
    if (numRows < 0) throw std::invalid_argument("lpctl.lp.Solver: no model loaded (call load(model) first)");
  }
};

const lp::Result& optimalResult(const PySolver& s, const char* what) {
  if (s.result.status != lp::Status::kOptimal)
    throw std::runtime_error(std::string("lpctl.lp.Solver.") + what + ": only after an optimal solve (status " +
                             lp::toString(s.result.status) + ")");
  return s.result;
}

}  // namespace

void bindLp(py::module_& lp) {
  lp.doc() = "The LP interface: lpctl.lp.Model, read_mps, Solver (the in-house simplex, GLPK, CLP).";
  lp.attr("INFINITE_BOUND") = lp::kInfiniteBound;

  py::class_<lp::Model>(lp, "Model", R"doc(
A linear program: minimise c·x + objective_offset subject to row_lower <= A x <= row_upper and
col_lower <= x <= col_upper (lp/model/Model.h). Use ±inf (or magnitudes from 1e20 on) for no bound.

Model(c, A, row_lower, row_upper, col_lower, col_upper, objective_offset=0.0, name="")
  c: n costs; A: m × n as a dense 2-D array or list of rows (its non-zero entries), a SciPy sparse
  matrix, or a compressed-column tuple (data, indices, indptr[, (m, n)]) (its stored entries; a
  tuple, never a list); row_lower, row_upper: m;
  col_lower, col_upper: n. Raises ValueError naming the offending row, column or entry (NaN,
  lower > upper, mismatched sizes). The model is copied: later changes go through the Solver.)doc")
      .def(py::init([](const py::object& c, const py::object& A, const py::object& rl, const py::object& ru,
                       const py::object& cl, const py::object& cu, double offset, const std::string& name) {
             return makeModel(c, A, rl, ru, cl, cu, offset, name);
           }),
           py::arg("c"), py::arg("A"), py::arg("row_lower"), py::arg("row_upper"), py::arg("col_lower"),
           py::arg("col_upper"), py::arg("objective_offset") = 0.0, py::arg("name") = "",
           "Builds and validates the model (see the class).")
      .def_property_readonly("num_rows", &lp::Model::numRows, "m, the number of rows")
      .def_property_readonly("num_cols", &lp::Model::numCols, "n, the number of columns")
      .def_property_readonly("c", [](const lp::Model& m) { return fromVector(m.cost); }, "the costs (n)")
      .def_property_readonly("row_lower", [](const lp::Model& m) { return fromVector(m.rowLower); }, "row lower bounds (m)")
      .def_property_readonly("row_upper", [](const lp::Model& m) { return fromVector(m.rowUpper); }, "row upper bounds (m)")
      .def_property_readonly("col_lower", [](const lp::Model& m) { return fromVector(m.colLower); }, "column lower bounds (n)")
      .def_property_readonly("col_upper", [](const lp::Model& m) { return fromVector(m.colUpper); }, "column upper bounds (n)")
      .def_property_readonly("objective_offset", [](const lp::Model& m) { return m.objectiveOffset; },
                             "the objective's constant term (MPS: minus the objective row's RHS)")
      .def_property_readonly("name", [](const lp::Model& m) { return m.name; }, "the model's name (MPS NAME)")
      .def_property_readonly("A", [](const lp::Model& m) {
        Eigen::SparseMatrix<double> a(m.A.numRows, m.A.numCols);
        std::vector<Eigen::Triplet<double>> t;
        for (int j = 0; j < m.A.numCols; ++j)
          for (int k = m.A.colStart[j]; k < m.A.colStart[j + 1]; ++k) t.emplace_back(m.A.rowIndex[k], j, m.A.value[k]);
        a.setFromTriplets(t.begin(), t.end());
        return fromSparse(a);
      }, "A as a compressed-column tuple (data, indices, indptr, (rows, cols)); "
         "scipy.sparse.csc_matrix(A[:3], shape=A[3]) makes it a SciPy matrix")
      .def("dense_A", [](const lp::Model& m) {
        Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m.A.numRows, m.A.numCols);
        for (int j = 0; j < m.A.numCols; ++j)
          for (int k = m.A.colStart[j]; k < m.A.colStart[j + 1]; ++k) a(m.A.rowIndex[k], j) = m.A.value[k];
        return fromEigen(a);
      }, "A as a dense m × n array")
      .def_property_readonly("row_names", [](const lp::Model& m) {
        std::vector<std::string> v;
        for (int i = 0; i < m.numRows(); ++i) v.push_back(m.rowName(i));
        return v;
      }, "row names (given, or R<i>)")
      .def_property_readonly("col_names", [](const lp::Model& m) {
        std::vector<std::string> v;
        for (int j = 0; j < m.numCols(); ++j) v.push_back(m.colName(j));
        return v;
      }, "column names (given, or C<j>)")
      .def("__repr__", [](const lp::Model& m) {
        return "<lpctl.lp.Model '" + m.name + "': " + std::to_string(m.numRows()) + " rows, " +
               std::to_string(m.numCols()) + " columns, " + std::to_string(m.A.numNonzeros()) + " non-zeros>";
      });

  lp.def("read_mps", [](const std::string& path, const std::string& format) {
    lp::MpsFormat f = lp::MpsFormat::kAuto;
    if (format == "fixed") f = lp::MpsFormat::kFixed;
    else if (format == "free") f = lp::MpsFormat::kFree;
    else if (format != "auto") throw std::invalid_argument("format '" + format + "': expected auto, fixed or free");
    py::gil_scoped_release release;
    return lp::readMps(path, f);
  }, py::arg("path"), py::arg("format") = "auto", R"doc(
Reads an MPS file (fixed or free format; lp/model/MpsReader.h) into a Model. OBJSENSE MAX negates the
costs (the model always minimises); integer markers are read as continuous (the LP relaxation).
Raises ValueError "<file>:<line>: <what was expected>" on malformed input or a missing file.)doc");

  lp.def("available_solvers", &lp::availableSolvers, "The solver names Solver() accepts: simplex, then glpk and clp when built in.");

  py::class_<PySolver>(lp, "Solver", R"doc(
An LP solver behind lp::Solver: Solver("simplex") (the in-house dual simplex, default), "glpk" or "clp".

  s = Solver("simplex"); s.load(model); s.solve()        -> "optimal", "infeasible", "unbounded", ...
  s.set_col_bounds(j, lo, hi); s.solve()                  -> a warm re-solve from the held basis

solve() returns the status word (the CLI's lp_status words) and keeps the result: objective, x,
row_activity, duals, reduced_costs (after an optimal solve), col_status, row_status, iterations,
solve_time (s), message. The GIL is released during load and solve. One thread per Solver.)doc")
      .def(py::init<const std::string&>(), py::arg("name") = "simplex",
           "A solver by name (lpctl.lp.available_solvers()); ValueError for an unknown one.")
      .def_property_readonly("name", [](const PySolver& s) { return s.solver->name(); }, "the solver's name")
      .def("load", [](PySolver& s, const lp::Model& model) {
        auto lock = s.enter();
        py::gil_scoped_release release;
        s.solver->load(model);
        s.numRows = model.numRows();
        s.numCols = model.numCols();
        s.result = lp::Result();
      }, py::arg("model"), "Loads (copies) a model and validates it (ValueError on bad data); the next solve starts cold.")
      .def("set_options", [](PySolver& s, py::object iterationLimit, py::object timeLimit, py::object verbose) {
        auto lock = s.enter();
        if (!iterationLimit.is_none()) s.options.iterationLimit = iterationLimit.cast<int>();
        if (!timeLimit.is_none()) s.options.timeLimitSeconds = timeLimit.cast<double>();
        if (!verbose.is_none()) s.options.verbose = verbose.cast<bool>();
        s.solver->setOptions(s.options);
      }, py::arg("iteration_limit") = py::none(), py::arg("time_limit") = py::none(), py::arg("verbose") = py::none(),
         "Pivot limit per solve, wall-clock limit per solve (s), solver output; None keeps the current value.")
      .def("solve", [](PySolver& s) {
        auto lock = s.enter();
        s.requireLoaded();
        {
          py::gil_scoped_release release;
          s.result = s.solver->solve();
        }
        return py::reinterpret_borrow<py::str>(statusWord(s.result.status));
      }, "Solves from the held basis (warm after the first solve) and returns the status word.")
      .def("set_col_bounds", [](PySolver& s, int j, double lo, double hi) {
        auto lock = s.enter();
        s.requireLoaded();
        s.solver->setColBounds(j, lo, hi);
      }, py::arg("j"), py::arg("lower"), py::arg("upper"), "Column j's bounds, in place (ValueError on a bad index or pair).")
      .def("set_row_bounds", [](PySolver& s, int i, double lo, double hi) {
        auto lock = s.enter();
        s.requireLoaded();
        s.solver->setRowBounds(i, lo, hi);
      }, py::arg("i"), py::arg("lower"), py::arg("upper"), "Row i's bounds, in place.")
      .def("set_cost", [](PySolver& s, int j, double c) {
        auto lock = s.enter();
        s.requireLoaded();
        s.solver->setCost(j, c);
      }, py::arg("j"), py::arg("cost"), "Column j's cost, in place.")
      .def("set_objective", [](PySolver& s, const py::object& c) {
        auto lock = s.enter();
        s.requireLoaded();
        const std::vector<double> cost = toVector(c, "c", s.numCols);
        for (int j = 0; j < s.numCols; ++j) s.solver->setCost(j, cost[j]);
      }, py::arg("c"), "All n costs, in place.")
      .def("set_coefficient", [](PySolver& s, int i, int j, double v) {
        auto lock = s.enter();
        s.requireLoaded();
        s.solver->setCoefficient(i, j, v);
      }, py::arg("i"), py::arg("j"), py::arg("value"), "A(i, j) for an entry stored in the loaded model (ValueError otherwise).")
      .def("set_basis", [](PySolver& s, const std::vector<std::string>& cols, const std::vector<std::string>& rows) {
        auto lock = s.enter();
        s.requireLoaded();
        lp::Basis b;
        for (const std::string& w : cols) b.colStatus.push_back(varStatusOf(w, "col_status"));
        for (const std::string& w : rows) b.rowStatus.push_back(varStatusOf(w, "row_status"));
        s.solver->setBasis(b);
      }, py::arg("col_status"), py::arg("row_status"), "Replaces the held basis (words as col_status / row_status give them).")
      .def("clear_basis", [](PySolver& s) {
        auto lock = s.enter();
        s.requireLoaded();
        s.solver->setBasis(lp::Basis());
      }, "The next solve starts cold (slack basis).")
      .def_property_readonly("status", [](const PySolver& s) { return std::string(lp::toString(s.result.status)); },
                             "the last solve's status word (not_solved before the first)")
      .def_property_readonly("objective", [](const PySolver& s) { return s.result.objective; }, "c·x + offset of the last solve")
      .def_property_readonly("x", [](const PySolver& s) { return fromVector(optimalResult(s, "x").x); },
                             "column values (n) of the last optimal solve")
      .def_property_readonly("row_activity", [](const PySolver& s) { return fromVector(optimalResult(s, "row_activity").rowActivity); },
                             "A x (m) of the last optimal solve")
      .def_property_readonly("duals", [](const PySolver& s) { return fromVector(optimalResult(s, "duals").rowDual); },
                             "row duals y = ∂objective/∂(row bound), with c − Aᵀy = reduced_costs")
      .def_property_readonly("reduced_costs", [](const PySolver& s) { return fromVector(optimalResult(s, "reduced_costs").reducedCost); },
                             "d = c − Aᵀy (n) of the last optimal solve")
      .def_property_readonly("col_status", [](const PySolver& s) { return statusWords(s.result.basis.colStatus); },
                             "the final basis' column statuses: basic, at_lower, at_upper, at_zero, fixed")
      .def_property_readonly("row_status", [](const PySolver& s) { return statusWords(s.result.basis.rowStatus); },
                             "the final basis' row (logical) statuses")
      .def_property_readonly("iterations", [](const PySolver& s) { return s.result.iterations; }, "pivots of the last solve")
      .def_property_readonly("solve_time", [](const PySolver& s) { return s.result.solveSeconds; }, "s, the last solve")
      .def_property_readonly("message", [](const PySolver& s) { return s.result.message; },
                             "the solver's note on the last solve (why a failure, ...)")
      .def("_cpp_solve_loop_ns", [](PySolver& s, int calls, bool perCall) {
        // Benchmark hook (python/bench/bench_overhead.py): `calls` solve() calls in C++, the same
        // work as Solver.solve() without the binding. perCall: ns of each call (a clock pair per
        // call); else one element, the mean ns per call of the whole loop (one clock pair).
        auto lock = s.enter();
        s.requireLoaded();
        py::array_t<double> ns(perCall ? calls : 1);
        double* p = ns.mutable_data();
        {
          py::gil_scoped_release release;
          using Clock = std::chrono::steady_clock;
          const auto loopStart = Clock::now();
          for (int i = 0; i < calls; ++i) {
            const auto start = perCall ? Clock::now() : loopStart;
            s.result = s.solver->solve();
            if (perCall) p[i] = std::chrono::duration<double, std::nano>(Clock::now() - start).count();
          }
          if (!perCall) p[0] = std::chrono::duration<double, std::nano>(Clock::now() - loopStart).count() / calls;
        }
        return ns;
      }, py::arg("calls"), py::arg("per_call") = false,
         "Benchmark only: times `calls` C++ solve() calls (ns; per call, or the loop's mean).");
}

}  // namespace lpctl_python
