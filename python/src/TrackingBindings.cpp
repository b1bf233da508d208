// lpctl.HorizonLp and lpctl.TrackingLp: lp::HorizonLp and lp::TrackingLp built from NumPy data and
// solved warm per sample, for a user's own control loop in Python (lp/tracking/HorizonLp.h,
// lp/tracking/TrackingLp.h state the LPs).
#include <memory>
#include <mutex>
#include <stdexcept>

#include "Bindings.h"
#include "lp/solver/Solver.h"
#include "lp/tracking/HorizonLp.h"
#include "lp/tracking/TrackingLp.h"

namespace lpctl_python {

namespace {

// Serialises the calls on one object (the GIL is released inside its solves).
std::unique_lock<std::mutex> enter(std::mutex& busy, const char* what) {
  std::unique_lock<std::mutex> lock(busy, std::try_to_lock);
  if (!lock.owns_lock()) throw std::runtime_error(std::string(what) + ": in use by another thread (one thread per object)");
  return lock;
}

Eigen::VectorXd vectorOr(const py::object& v, const char* what, long size, double fill) {
  Eigen::VectorXd out = Eigen::VectorXd::Constant(size, fill);
  if (!v.is_none()) toEigen(v, what, size, &out);
  return out;
}

struct PyHorizonLp {
  std::unique_ptr<lp::HorizonLp> lp;
  Eigen::VectorXd x, c, uPrev, h, u;
  Eigen::MatrixXd targets, dense;
  lp::HorizonSolution last;
  std::mutex busy;
};

struct PyTrackingLp {
  std::unique_ptr<lp::TrackingLp> lp;
  Eigen::SparseMatrix<double> deltaPattern;
  std::vector<double> deltaValues;
  Eigen::VectorXd p, target, u;
  Eigen::MatrixXd dense;
  lp::TrackingSolution last;
  std::mutex busy;
};

// The values of a dense matrix at a pattern's entries, in its storage order; an entry outside the
// pattern must be 0 (as lp::HorizonLp::setDelta requires).
void patternValues(const Eigen::SparseMatrix<double>& pattern, const Eigen::MatrixXd& dense, const char* what,
                   std::vector<double>* values) {
  values->resize(pattern.nonZeros());
  Eigen::MatrixXd rest = dense;
  std::size_t k = 0;
  for (int j = 0; j < pattern.outerSize(); ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(pattern, j); it; ++it) {
      (*values)[k++] = dense(it.row(), it.col());
      rest(it.row(), it.col()) = 0.0;
    }
  for (Eigen::Index j = 0; j < rest.cols(); ++j)
    for (Eigen::Index i = 0; i < rest.rows(); ++i)
      if (rest(i, j) != 0.0)
        throw std::invalid_argument(std::string(what) + ": entry (" + std::to_string(i) + ", " + std::to_string(j) +
                                    ") is outside the construction's sparsity pattern (rebuild with it stored)");
}

py::dict horizonStats(const lp::HorizonSolution& s) {
  py::dict d;
  d["status"] = lp::toString(s.status);
  d["iterations"] = s.iterations;
  d["solve_us"] = s.solveMicros;
  d["load_us"] = s.loadMicros;
  d["update_us"] = s.updateMicros;
  d["objective"] = s.objective;
  d["input_bound_violation"] = s.inputBoundViolation;
  d["planned_violation"] = s.plannedViolation;
  return d;
}

}  // namespace

void bindTracking(py::module_& m) {
  py::class_<PyHorizonLp>(m, "HorizonLp", R"doc(
The receding-horizon L1 tracking LP (lp/tracking/HorizonLp.h), built once, updated and solved warm
per sample: for the prediction model x̂(j+1) = phi x̂(j) + delta u(j) + c it minimises

  Σ_{j=1..H} Σ_i w_i |x̂_i(j) − t_i(j)| + Σ_i wT_i |x̂_i(H) − t_i(H)|
    + R Σ_j Σ_l |u_l(j)| + S Σ_j Σ_l |u_l(j) − u_l(j−1)|
  subject to u_lower <= u(j) <= u_upper, x_lower <= x̂(j) <= x_upper, G x̂(j) <= h

and returns u(0) (least |u(0)| among optimal first inputs).

HorizonLp(phi, delta, weights, u_lower, u_upper, horizon, x_lower=None, x_upper=None,
          terminal_weights=None, input_weight=0.0, rate_weight=0.0, soft_state_bound_weight=0.0,
          constraints=None, input_basis=None, input_map=None, solver="simplex", warm=True)
  phi (n × n), delta (n × r), constraints G (m × n), input_basis (n × r): dense arrays (sparsity
  pattern = their non-zero entries), SciPy sparse matrices or (data, indices, indptr[, shape])
  tuples (pattern = the stored entries): later set_phi/set_delta values must lie on the pattern.
  weights (n, >= 0), u_lower/u_upper (r), x_lower/x_upper (n, default ±inf), horizon H in 1..200.
  Factored inputs: input_basis and input_map K (r × r) instead of delta (lp::HorizonLpSpec).
  Raises ValueError naming the field on wrong sizes, NaN, negative weights, lower > upper.
  Units are the plant's; the prediction step is in phi, delta, c and the targets' times.)doc")
      .def(py::init([](const py::object& phi, const py::object& delta, const py::object& weights,
                       const py::object& uLower, const py::object& uUpper, int horizon, const py::object& xLower,
                       const py::object& xUpper, const py::object& terminalWeights, double inputWeight,
                       double rateWeight, double softWeight, const py::object& constraints,
                       const py::object& inputBasis, const py::object& inputMap, const std::string& solver,
                       bool warm) {
             lp::HorizonLpSpec spec;
             spec.horizon = horizon;
             toEigen(weights, "weights", -1, &spec.weights);
             const long n = spec.weights.size();
             toEigen(uLower, "u_lower", -1, &spec.uLower);
             const long r = spec.uLower.size();
             toEigen(uUpper, "u_upper", r, &spec.uUpper);
             spec.phi = toSparse(phi, "phi", n, n);
             const bool factored = !inputBasis.is_none() || !inputMap.is_none();
             if (factored) {
               if (!delta.is_none()) throw std::invalid_argument("delta: give either delta or input_basis and input_map");
               spec.inputBasis = toSparse(inputBasis, "input_basis", n, r);
               toEigen(inputMap, "input_map", r, r, &spec.inputMap);
             } else {
               if (delta.is_none()) throw std::invalid_argument("delta: required (or input_basis and input_map)");
               spec.delta = toSparse(delta, "delta", n, r);
             }
             spec.xLower = vectorOr(xLower, "x_lower", n, -lp::kInf);
             spec.xUpper = vectorOr(xUpper, "x_upper", n, lp::kInf);
             if (!terminalWeights.is_none()) toEigen(terminalWeights, "terminal_weights", n, &spec.terminalWeights);
             spec.inputWeight = inputWeight;
             spec.rateWeight = rateWeight;
             spec.softStateBoundWeight = softWeight;
             spec.constraints = constraints.is_none() ? Eigen::SparseMatrix<double>(0, n)
                                                      : toSparse(constraints, "constraints", -1, n);
             auto p = std::make_unique<PyHorizonLp>();
             {
               py::gil_scoped_release release;
               p->lp = std::make_unique<lp::HorizonLp>(spec, lp::makeSolver(solver));
               p->lp->setWarmStart(warm);
             }
             return p;
           }),
           py::arg("phi"), py::arg("delta") = py::none(), py::arg("weights") = py::none(), py::arg("u_lower") = py::none(),
           py::arg("u_upper") = py::none(), py::arg("horizon") = 1, py::arg("x_lower") = py::none(), py::arg("x_upper") = py::none(),
           py::arg("terminal_weights") = py::none(), py::arg("input_weight") = 0.0, py::arg("rate_weight") = 0.0,
           py::arg("soft_state_bound_weight") = 0.0, py::arg("constraints") = py::none(),
           py::arg("input_basis") = py::none(), py::arg("input_map") = py::none(), py::arg("solver") = "simplex",
           py::arg("warm") = true, "Builds the LP and loads it into a new solver (see the class).")
      .def("solve", [](PyHorizonLp& s, const py::object& x, const py::object& targets, const py::object& c,
                       const py::object& uPrev, const py::object& h) {
        auto lock = enter(s.busy, "lpctl.HorizonLp");
        const long n = s.lp->numStates();
        toEigen(x, "x", n, &s.x);
        toEigen(targets, "targets", n, s.lp->horizon(), &s.targets);
        lp::HorizonSample sample;
        sample.x = &s.x;
        sample.targets = &s.targets;
        if (!c.is_none()) {
          toEigen(c, "c", n, &s.c);
          sample.c = &s.c;
        }
        if (!uPrev.is_none()) {
          toEigen(uPrev, "u_prev", s.lp->numInputs(), &s.uPrev);
          sample.uPrev = &s.uPrev;
        }
        if (!h.is_none()) {
          toEigen(h, "h", s.lp->numConstraints(), &s.h);
          sample.h = &s.h;
        }
        {
          py::gil_scoped_release release;
          s.last = s.lp->solve(sample, &s.u);
        }
        return fromEigen(s.u);
      }, py::arg("x"), py::arg("targets"), py::arg("c") = py::none(), py::arg("u_prev") = py::none(),
         py::arg("h") = py::none(), R"doc(
One sample: x = x(k) (n), targets (n × H, column j−1 = t(j)), c (n, default 0), u_prev (r, needed with
rate_weight > 0; default the input returned last), h (m, with constraints). Solves warm and returns
u(0) (r), clipped into [u_lower, u_upper]. On an LP that does not end optimal it returns the last
input (hold) and status says why; the next sample starts from a fresh basis.)doc")
      .def_property_readonly("status", [](const PyHorizonLp& s) { return std::string(lp::toString(s.last.status)); },
                             "the last solve's status word (optimal, infeasible, ...; not_solved before the first)")
      .def_property_readonly("iterations", [](const PyHorizonLp& s) { return s.last.iterations; }, "pivots of the last solve")
      .def_property_readonly("solve_us", [](const PyHorizonLp& s) { return s.last.solveMicros; }, "µs, the solver's solve call")
      .def_property_readonly("update_us", [](const PyHorizonLp& s) { return s.last.updateMicros; }, "µs, writing the sample's data")
      .def_property_readonly("objective", [](const PyHorizonLp& s) { return s.last.objective; }, "J of the plan (tie-break term excluded)")
      .def_property_readonly("last", [](const PyHorizonLp& s) { return horizonStats(s.last); }, "the last solve's statistics as a dict")
      .def("plan", [](const PyHorizonLp& s) {
        Eigen::MatrixXd states, inputs;
        s.lp->plan(&states, &inputs);
        return py::make_tuple(fromEigen(states), fromEigen(inputs));
      }, "(states n × H, inputs r × H): the last optimal plan x̂(1..H), u(0..H−1)")
      .def("set_phi", [](PyHorizonLp& s, const py::object& phi) {
        auto lock = enter(s.busy, "lpctl.HorizonLp");
        toEigen(phi, "phi", s.lp->numStates(), s.lp->numStates(), &s.dense);
        s.lp->setPhi(s.dense);
      }, py::arg("phi"), "New Φ values (dense n × n, on the construction's pattern).")
      .def("set_delta", [](PyHorizonLp& s, const py::object& delta) {
        auto lock = enter(s.busy, "lpctl.HorizonLp");
        toEigen(delta, "delta", s.lp->numStates(), s.lp->numInputs(), &s.dense);
        s.lp->setDelta(s.dense);
      }, py::arg("delta"), "New Δ values (dense n × r, on the construction's pattern).")
      .def("set_constraint_matrix", [](PyHorizonLp& s, const py::object& G) {
        auto lock = enter(s.busy, "lpctl.HorizonLp");
        toEigen(G, "G", s.lp->numConstraints(), s.lp->numStates(), &s.dense);
        s.lp->setConstraintMatrix(s.dense);
      }, py::arg("G"), "New G values (dense m × n, on the construction's pattern).")
      .def("set_input_map", [](PyHorizonLp& s, const py::object& K) {
        auto lock = enter(s.busy, "lpctl.HorizonLp");
        toEigen(K, "input_map", s.lp->numInputs(), s.lp->numInputs(), &s.dense);
        s.lp->setInputMap(s.dense);
      }, py::arg("K"), "Factored inputs: this sample's K (r × r).")
      .def_property("warm", [](const PyHorizonLp& s) { return s.lp->warmStart(); },
                    [](PyHorizonLp& s, bool warm) { s.lp->setWarmStart(warm); },
                    "warm (default): each solve starts from the held basis; cold: reload and solve from the slack basis")
      .def("set_iteration_limit", [](PyHorizonLp& s, int limit) { s.lp->setIterationLimit(limit); }, py::arg("limit"),
           "Pivots per solve (>= 0); past it the solve ends with status iteration_limit.")
      .def("set_time_limit", [](PyHorizonLp& s, double seconds) { s.lp->setTimeLimit(seconds); }, py::arg("seconds"),
           "Wall-clock bound per solve (s, > 0); past it the solve ends with status time_limit.")
      .def_property_readonly("horizon", [](const PyHorizonLp& s) { return s.lp->horizon(); }, "H")
      .def_property_readonly("num_states", [](const PyHorizonLp& s) { return s.lp->numStates(); }, "n")
      .def_property_readonly("num_inputs", [](const PyHorizonLp& s) { return s.lp->numInputs(); }, "r")
      .def_property_readonly("num_constraints", [](const PyHorizonLp& s) { return s.lp->numConstraints(); }, "m, the rows of G")
      .def_property_readonly("num_cols", [](const PyHorizonLp& s) { return s.lp->numCols(); }, "the LP's columns")
      .def_property_readonly("num_rows", [](const PyHorizonLp& s) { return s.lp->numRows(); }, "the LP's rows")
      .def("model", [](const PyHorizonLp& s) { return s.lp->model(); },
           "A copy of the LP (lpctl.lp.Model) with the data of the last solve: the same LP for another solver.");

  py::class_<PyTrackingLp>(m, "TrackingLp", R"doc(
The one-step tracking LP (lp/tracking/TrackingLp.h): per sample, with the free response p = Φ x(k) + g dt
and target x_t, minimise Σ_i w_i |p_i + (delta u)_i − x_t,i| subject to u_lower <= u <= u_upper and
x_lower <= p + delta u <= x_upper; least |u| among optimal inputs (r = 1).

TrackingLp(delta, weights, u_lower, u_upper, x_lower=None, x_upper=None, formulation="compact",
           solver="simplex", warm=True)
  delta = B dt (n × r: dense, SciPy sparse or (data, indices, indptr) tuple; pattern as HorizonLp's);
  finite input bounds within ±1e6 (lp::kMaxFiniteInputBound), magnitudes from 1e20 on mean none.)doc")
      .def(py::init([](const py::object& delta, const py::object& weights, const py::object& uLower,
                       const py::object& uUpper, const py::object& xLower, const py::object& xUpper,
                       const std::string& formulation, const std::string& solver, bool warm) {
             lp::TrackingLpSpec spec;
             spec.formulation = lp::parseTrackingFormulation(formulation);
             toEigen(weights, "weights", -1, &spec.weights);
             const long n = spec.weights.size();
             toEigen(uLower, "u_lower", -1, &spec.uLower);
             const long r = spec.uLower.size();
             toEigen(uUpper, "u_upper", r, &spec.uUpper);
             spec.delta = toSparse(delta, "delta", n, r);
             spec.xLower = vectorOr(xLower, "x_lower", n, -lp::kInf);
             spec.xUpper = vectorOr(xUpper, "x_upper", n, lp::kInf);
             auto p = std::make_unique<PyTrackingLp>();
             p->deltaPattern = spec.delta;
             {
               py::gil_scoped_release release;
               p->lp = std::make_unique<lp::TrackingLp>(spec, lp::makeSolver(solver));
               p->lp->setWarmStart(warm);
             }
             return p;
           }),
           py::arg("delta"), py::arg("weights"), py::arg("u_lower"), py::arg("u_upper"),
           py::arg("x_lower") = py::none(), py::arg("x_upper") = py::none(), py::arg("formulation") = "compact",
           py::arg("solver") = "simplex", py::arg("warm") = true, "Builds the LP and loads it into a new solver (see the class).")
      .def("solve", [](PyTrackingLp& s, const py::object& p, const py::object& target) {
        auto lock = enter(s.busy, "lpctl.TrackingLp");
        toEigen(p, "p", s.lp->numStates(), &s.p);
        toEigen(target, "target", s.lp->numStates(), &s.target);
        {
          py::gil_scoped_release release;
          s.last = s.lp->solve(s.p, s.target, &s.u);
        }
        return fromEigen(s.u);
      }, py::arg("p"), py::arg("target"),
         "One sample: p (n), target x_t (n); returns u (r). On a non-optimal LP: the last input (hold), status says why.")
      .def("set_delta", [](PyTrackingLp& s, const py::object& delta) {
        auto lock = enter(s.busy, "lpctl.TrackingLp");
        toEigen(delta, "delta", s.lp->numStates(), s.lp->numInputs(), &s.dense);
        patternValues(s.deltaPattern, s.dense, "delta", &s.deltaValues);
        s.lp->setDeltaValues(s.deltaValues.data());
      }, py::arg("delta"), "New Δ values (dense n × r, on the construction's pattern).")
      .def_property_readonly("status", [](const PyTrackingLp& s) { return std::string(lp::toString(s.last.status)); },
                             "the last solve's status word (optimal, infeasible, ...; not_solved before the first)")
      .def_property_readonly("iterations", [](const PyTrackingLp& s) { return s.last.iterations; }, "pivots of the last solve")
      .def_property_readonly("solve_us", [](const PyTrackingLp& s) { return s.last.solveMicros; }, "µs, the solver's solve call")
      .def_property_readonly("objective", [](const PyTrackingLp& s) { return s.last.objective; }, "J* of the last solve")
      .def_property("warm", [](const PyTrackingLp& s) { return s.lp->warmStart(); },
                    [](PyTrackingLp& s, bool warm) { s.lp->setWarmStart(warm); },
                    "warm (default): each solve starts from the held basis; cold: reload and solve from the slack basis")
      .def_property_readonly("num_states", [](const PyTrackingLp& s) { return s.lp->numStates(); }, "n")
      .def_property_readonly("num_inputs", [](const PyTrackingLp& s) { return s.lp->numInputs(); }, "r")
      .def_property_readonly("num_cols", [](const PyTrackingLp& s) { return s.lp->numCols(); }, "N, the LP's columns")
      .def_property_readonly("num_rows", [](const PyTrackingLp& s) { return s.lp->numRows(); }, "M, the LP's rows")
      .def("model", [](const PyTrackingLp& s) { return s.lp->model(); }, "A copy of the LP with the last solve's data.");
}

}  // namespace lpctl_python
