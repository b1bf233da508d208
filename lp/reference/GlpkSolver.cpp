#include "lp/reference/GlpkSolver.h"

#include <stdexcept>

#ifndef LPCTL_WITH_REFERENCE_SOLVERS

namespace lp {
struct GlpkSolver::Impl {};
GlpkSolver::GlpkSolver() {
  throw std::invalid_argument("solver 'glpk' was not compiled in (LPCTL_WITH_REFERENCE_SOLVERS=OFF)");
}
GlpkSolver::~GlpkSolver() = default;
void GlpkSolver::load(const Model&) {}
void GlpkSolver::setOptions(const SolverOptions&) {}
void GlpkSolver::setRowBounds(int, double, double) {}
void GlpkSolver::setColBounds(int, double, double) {}
void GlpkSolver::setRowBoundsRange(int, int, const double*, const double*) {}
void GlpkSolver::setColBoundsRange(int, int, const double*, const double*) {}
void GlpkSolver::setCost(int, double) {}
void GlpkSolver::setCoefficient(int, int, double) {}
void GlpkSolver::setBasis(const Basis&) {}
Result GlpkSolver::solve() { return {}; }
Status GlpkSolver::solveInPlace(double*, int*) { return Status::kNotSolved; }
double GlpkSolver::primalValue(int) const { return 0.0; }
Result GlpkSolver::solveExact() { return {}; }
}  // namespace lp

#else

#include <glpk.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <string>
#include <vector>

#include "lp/reference/AdapterChecks.h"

namespace lp {
namespace {

// GLPK has no infinity of its own: every finite value is a finite bound, and its tolerances are
// relative to the bound (tol_bnd · (1 + |bound|)), so a bound of 1e300 would make any value
// "feasible". Bounds are therefore read as every lpctl solver reads them (lp::solverBound: from
// ±1e20 on infinite) and passed as GLPK bound types: GLP_LO/GLP_UP/GLP_FR for missing sides.
// GLPK's bound type for [lower, upper] (both already checked: lower <= upper, not NaN), with
// bounds read as solvers read them (huge = true: lp::solverBound) or as they stand (false: only
// ±inf is infinite; the exact solve's integral copy, whose finite values may exceed 1e20).
int glpkBoundType(double lower, double upper, bool readHugeAsInfinite = true) {
  if (readHugeAsInfinite) {
    lower = solverBound(lower);
    upper = solverBound(upper);
  }
  const bool hasLower = lower > -kInf, hasUpper = upper < kInf;
  if (hasLower && hasUpper) return lower == upper ? GLP_FX : GLP_DB;
  if (hasLower) return GLP_LO;
  if (hasUpper) return GLP_UP;
  return GLP_FR;
}

// GLPK's status for a variable with the given bounds; statuses that do not fit the bounds are
// replaced by the one that does (GLPK would reject or silently change them).
int toGlpkStatus(VarStatus s, double lower, double upper) {
  if (s == VarStatus::kBasic) return GLP_BS;
  switch (glpkBoundType(lower, upper)) {
    case GLP_FR: return GLP_NF;
    case GLP_LO: return GLP_NL;
    case GLP_UP: return GLP_NU;
    case GLP_FX: return GLP_NS;
    default: return s == VarStatus::kAtUpper ? GLP_NU : GLP_NL;  // GLP_DB
  }
}

VarStatus fromGlpkStatus(int s) {
  switch (s) {
    case GLP_BS: return VarStatus::kBasic;
    case GLP_NL: return VarStatus::kAtLower;
    case GLP_NU: return VarStatus::kAtUpper;
    case GLP_NF: return VarStatus::kAtZero;
    default: return VarStatus::kFixed;  // GLP_NS
  }
}

// glp_term_out is GLPK's global terminal switch; some routines (glp_adv_basis) print regardless of
// msg_lev. Restores the previous state on exit.
class TerminalGuard {
 public:
  explicit TerminalGuard(bool verbose) : previous_(glp_term_out(verbose ? GLP_ON : GLP_OFF)) {}
  ~TerminalGuard() { glp_term_out(previous_); }
  TerminalGuard(const TerminalGuard&) = delete;
  TerminalGuard& operator=(const TerminalGuard&) = delete;

 private:
  int previous_;
};

const char* glpkReturnText(int rc) {
  switch (rc) {
    case 0: return "ok";
    case GLP_EBADB: return "invalid basis";
    case GLP_ESING: return "singular basis";
    case GLP_ECOND: return "ill-conditioned basis";
    case GLP_EBOUND: return "invalid bounds";
    case GLP_EFAIL: return "solver failure";
    case GLP_EITLIM: return "iteration limit";
    case GLP_ETMLIM: return "time limit";
    default: return "other error";
  }
}

// Column j of `model` into GLPK's column j + 1 (`index`/`value` are 1-based scratch).
void setGlpkColumn(glp_prob* P, const Model& model, int j, std::vector<int>& index, std::vector<double>& value) {
  const int begin = model.A.colStart[j], len = model.A.colStart[j + 1] - begin;
  index.resize(len + 1);
  value.resize(len + 1);
  for (int k = 0; k < len; ++k) {
    index[k + 1] = model.A.rowIndex[begin + k] + 1;
    value[k + 1] = model.A.value[begin + k];
  }
  glp_set_mat_col(P, j + 1, len, index.data(), value.data());
}

// Fills an empty glp_prob with `model` (minimise; bounds as GLPK bound types, see glpkBoundType
// for readHugeAsInfinite; costs, offset, matrix). `index`/`value` are 1-based scratch.
void fillProblem(glp_prob* P, const Model& model, std::vector<int>& index, std::vector<double>& value,
                 bool readHugeAsInfinite) {
  glp_set_obj_dir(P, GLP_MIN);
  const int m = model.numRows(), n = model.numCols();
  if (m > 0) glp_add_rows(P, m);
  if (n > 0) glp_add_cols(P, n);
  for (int i = 0; i < m; ++i)
    glp_set_row_bnds(P, i + 1,
                     glpkBoundType(model.rowLower[i], model.rowUpper[i], readHugeAsInfinite),
                     model.rowLower[i], model.rowUpper[i]);
  for (int j = 0; j < n; ++j) {
    glp_set_col_bnds(P, j + 1,
                     glpkBoundType(model.colLower[j], model.colUpper[j], readHugeAsInfinite),
                     model.colLower[j], model.colUpper[j]);
    glp_set_obj_coef(P, j + 1, model.cost[j]);
    setGlpkColumn(P, model, j, index, value);
  }
  glp_set_obj_coef(P, 0, model.objectiveOffset);
}

// The objective of the basic solution glp_exact left in P, as Σ over non-basic variables of
// reduced cost × bound (cᵀx = Σ_j d_j x_j + Σ_i y_i (Ax)_i, basic terms zero), plus the constant.
// glp_get_obj_val sums c_j x_j over values rounded to double instead, which loses everything
// when the vertex sits on huge bounds (seen: 1e12 values, the objective off in the 5th digit),
// while a non-basic variable on a huge bound has reduced cost exactly 0 in the usual such case.
double exactObjective(glp_prob* P) {
  long double sum = glp_get_obj_coef(P, 0);
  for (int i = 1; i <= glp_get_num_rows(P); ++i)
    if (glp_get_row_stat(P, i) != GLP_BS && glp_get_row_dual(P, i) != 0.0)
      sum += static_cast<long double>(glp_get_row_dual(P, i)) * glp_get_row_prim(P, i);
  for (int j = 1; j <= glp_get_num_cols(P); ++j)
    if (glp_get_col_stat(P, j) != GLP_BS && glp_get_col_dual(P, j) != 0.0)
      sum += static_cast<long double>(glp_get_col_dual(P, j)) * glp_get_col_prim(P, j);
  return static_cast<double>(sum);
}

// The exponent of the lowest set bit of a finite v != 0: v = odd · 2^t (every double is such a
// dyadic rational). Large for 0 (no constraint).
int lowBitExponent(double v) {
  if (v == 0.0) return 1 << 20;
  int e = 0;
  const double f = std::frexp(std::fabs(v), &e);  // |v| = f · 2^e, f in [0.5, 1)
  const auto mantissa = static_cast<unsigned long long>(std::ldexp(f, 53));
  return e - 53 + __builtin_ctzll(mantissa);
}

// An equivalent model whose every number is an integer: row i times 2^r_i, x_j = 2^s_j x'_j
// (entries and cost times 2^s_j, bounds divided by it), the objective times 2^objectiveExponent;
// powers of two, so exact in double. Why: glp_exact does not take non-integral doubles exactly
// but replaces each by a simple fraction within 1e-9 relative (GLPK's set_d_eps), which turned
// degenerate LPs infeasible or unbounded; integers it takes exactly. Bounds from ±1e20 on become
// ±inf first. Returns false if an exponent would leave the double range.
bool integralModel(const Model& in, Model* out, int* objectiveExponent) {
  Model m = in;
  for (auto* v : {&m.colLower, &m.colUpper, &m.rowLower, &m.rowUpper})
    for (double& b : *v) b = solverBound(b);
  const int rows = m.numRows(), cols = m.numCols();
  auto finiteExponent = [](double v) { return std::isfinite(v) ? lowBitExponent(v) : (1 << 20); };
  std::vector<int> s(cols), r(rows, 0);
  int o = std::max(0, -finiteExponent(m.objectiveOffset));
  for (int j = 0; j < cols; ++j) {
    s[j] = std::min({0, finiteExponent(m.colLower[j]), finiteExponent(m.colUpper[j])});
    o = std::max(o, -finiteExponent(m.cost[j]) - s[j]);
  }
  for (int i = 0; i < rows; ++i)
    r[i] = std::max({0, -finiteExponent(m.rowLower[i]), -finiteExponent(m.rowUpper[i])});
  for (int j = 0; j < cols; ++j)
    for (int p = m.A.colStart[j]; p < m.A.colStart[j + 1]; ++p) {
      int& ri = r[m.A.rowIndex[p]];
      ri = std::max(ri, -lowBitExponent(m.A.value[p]) - s[j]);
    }
  bool ok = true;
  auto scale = [&ok](double& v, int e) {  // exact unless it overflows (then ok = false)
    if (!std::isfinite(v)) return;
    v = std::ldexp(v, e);
    ok = ok && std::isfinite(v);
  };
  for (int j = 0; j < cols; ++j) {
    scale(m.colLower[j], -s[j]);
    scale(m.colUpper[j], -s[j]);
    scale(m.cost[j], s[j] + o);
    for (int p = m.A.colStart[j]; p < m.A.colStart[j + 1]; ++p)
      scale(m.A.value[p], r[m.A.rowIndex[p]] + s[j]);
  }
  for (int i = 0; i < rows; ++i) {
    scale(m.rowLower[i], r[i]);
    scale(m.rowUpper[i], r[i]);
  }
  scale(m.objectiveOffset, o);
  *out = std::move(m);
  *objectiveExponent = o;
  return ok;
}

}  // namespace

struct GlpkSolver::Impl {
  glp_prob* P = nullptr;
  Model model;  // copy of the loaded model, kept in step with in-place changes
  bool loaded = false;
  SolverOptions options;
  glp_smcp parm{};
  // What changed since the last solve; decides whether the held basis is known dual feasible.
  bool lastOptimal = false;
  bool costOrMatrixOrBasisChanged = true;
  std::vector<int> index;     // 1-based scratch for glp_set_mat_col
  std::vector<double> value;  // 1-based scratch

  Impl() { configure(); }
  ~Impl() {
    if (P) glp_delete_prob(P);
  }

  void configure() {
    glp_init_smcp(&parm);
    parm.msg_lev = options.verbose ? GLP_MSG_ALL : GLP_MSG_OFF;
    parm.presolve = GLP_OFF;  // the presolver would discard the warm-start basis
    parm.tol_bnd = options.primalFeasibilityTolerance;
    parm.tol_dj = options.dualFeasibilityTolerance;
    parm.it_lim = options.iterationLimit;
    const double ms = options.timeLimitSeconds * 1000.0;
    parm.tm_lim = ms >= static_cast<double>(INT_MAX) ? INT_MAX : std::max(1, static_cast<int>(ms));
  }

  void setColumn(int j) { setGlpkColumn(P, model, j, index, value); }

  // Replaces an unusable basis (wrong count of basics, singular, ill-conditioned).
  void repairBasis() {
    glp_adv_basis(P, 0);
    if (glp_warm_up(P) != 0) glp_std_basis(P);
  }

  struct Outcome {
    Status status;
    int iterations;
    std::string message;
  };

  Outcome run() {
    TerminalGuard guard(options.verbose);
    const int itBefore = glp_get_it_cnt(P);
    std::string note;
    bool useDual;
    if (lastOptimal && !costOrMatrixOrBasisChanged) {
      useDual = true;  // only bounds changed: the optimal basis stays dual feasible
    } else {
      int rc = glp_warm_up(P);
      if (rc != 0) {
        note = std::string("held basis unusable (") + glpkReturnText(rc) + "): replaced by a crash basis; ";
        repairBasis();
      }
      useDual = glp_get_dual_stat(P) == GLP_FEAS;
    }
    parm.meth = useDual ? GLP_DUALP : GLP_PRIMAL;
    int rc = glp_simplex(P, &parm);
    if (rc == GLP_EBADB || rc == GLP_ESING || rc == GLP_ECOND) {
      note += std::string("glp_simplex rejected the basis (") + glpkReturnText(rc) +
              "): replaced by a crash basis and retried; ";
      repairBasis();
      parm.meth = GLP_PRIMAL;
      rc = glp_simplex(P, &parm);
    }
    Outcome out =
        outcome(P, rc, itBefore, note, parm.meth == GLP_PRIMAL ? "primal simplex" : "dual simplex");
    lastOptimal = out.status == Status::kOptimal;
    costOrMatrixOrBasisChanged = false;
    return out;
  }

  // glp_exact on the integral copy of the model (integralModel), from the basis GLPK's own
  // floating-point simplex ends with on that copy (the standard basis if GLPK rejects it).
  Outcome runExact(double* objective) {
    TerminalGuard guard(options.verbose);
    Model exactModel;
    int objectiveExponent = 0;
    if (!integralModel(model, &exactModel, &objectiveExponent))
      return {Status::kNumericalFailure, 0,
              "exact: the data need powers of two beyond the double range to become integers"};
    glp_prob* E = glp_create_prob();
    fillProblem(E, exactModel, index, value, false);  // huge bounds are ±inf in it already
    if (exactModel.numRows() > 0 && exactModel.numCols() > 0) glp_scale_prob(E, GLP_SF_AUTO);
    glp_std_basis(E);
    glp_smcp floating = parm;
    floating.meth = GLP_DUALP;
    floating.presolve = GLP_OFF;
    glp_simplex(E, &floating);  // only a starting basis: its outcome does not matter
    std::string note;
    int rc = glp_exact(E, &parm);
    if (rc == GLP_EBADB || rc == GLP_ESING) {
      note = std::string("glp_exact rejected the basis (") + glpkReturnText(rc) +
             "): restarted from the standard basis; ";
      glp_std_basis(E);
      rc = glp_exact(E, &parm);
    }
    Outcome out = outcome(E, rc, 0, note, "exact (rational) primal simplex on the integral model");
    *objective = std::ldexp(exactObjective(E), -objectiveExponent);
    glp_delete_prob(E);
    return out;
  }

  // Status and message of a glp_simplex / glp_exact return code and GLPK's solution status.
  Outcome outcome(glp_prob* Q, int rc, int itBefore, const std::string& note,
                  const char* method) const {
    Outcome out{Status::kNumericalFailure, glp_get_it_cnt(Q) - itBefore, note};
    out.message += std::string(method) + ": ";
    if (rc == 0) {
      switch (glp_get_status(Q)) {
        case GLP_OPT: out.status = Status::kOptimal; break;
        case GLP_NOFEAS: out.status = Status::kInfeasible; break;
        case GLP_UNBND: out.status = Status::kUnbounded; break;
        default: out.status = Status::kNumericalFailure; break;
      }
      out.message += toString(out.status);
    } else {
      if (rc == GLP_EITLIM) out.status = Status::kIterationLimit;
      else if (rc == GLP_ETMLIM) out.status = Status::kTimeLimit;
      else out.status = Status::kNumericalFailure;
      out.message += glpkReturnText(rc);
    }
    return out;
  }

  Result result(const Outcome& out, const char* prefix) const;

  Basis basis() const {
    Basis b;
    b.colStatus.resize(model.numCols());
    b.rowStatus.resize(model.numRows());
    for (int j = 0; j < model.numCols(); ++j) b.colStatus[j] = fromGlpkStatus(glp_get_col_stat(P, j + 1));
    for (int i = 0; i < model.numRows(); ++i) b.rowStatus[i] = fromGlpkStatus(glp_get_row_stat(P, i + 1));
    return b;
  }
};

GlpkSolver::GlpkSolver() : impl_(std::make_unique<Impl>()) {}
GlpkSolver::~GlpkSolver() = default;

void GlpkSolver::load(const Model& model) {
  model.validate();
  detail::checkNoDuplicateEntries(model, "GlpkSolver");
  Impl& s = *impl_;
  if (s.P) glp_delete_prob(s.P);
  s.P = glp_create_prob();
  s.model = model;
  s.loaded = true;
  TerminalGuard guard(s.options.verbose);
  fillProblem(s.P, model, s.index, s.value, true);
  if (model.numRows() > 0 && model.numCols() > 0) glp_scale_prob(s.P, GLP_SF_AUTO);
  glp_std_basis(s.P);
  s.lastOptimal = false;
  s.costOrMatrixOrBasisChanged = true;
}

void GlpkSolver::setOptions(const SolverOptions& options) {
  detail::checkOptions(options, "GlpkSolver");
  impl_->options = options;
  impl_->configure();
}

void GlpkSolver::setRowBounds(int row, double lower, double upper) {
  Impl& s = *impl_;
  detail::requireLoaded(s.loaded, "GlpkSolver", "setRowBounds");
  detail::checkRowIndex(s.model, row, "GlpkSolver::setRowBounds");
  detail::checkBoundPair(lower, upper, [&] {
    return "GlpkSolver::setRowBounds(row " + s.model.rowName(row) + ")";
  });
  s.model.rowLower[row] = lower;
  s.model.rowUpper[row] = upper;
  glp_set_row_bnds(s.P, row + 1, glpkBoundType(lower, upper), lower, upper);
}

void GlpkSolver::setColBounds(int col, double lower, double upper) {
  Impl& s = *impl_;
  detail::requireLoaded(s.loaded, "GlpkSolver", "setColBounds");
  detail::checkColIndex(s.model, col, "GlpkSolver::setColBounds");
  detail::checkBoundPair(lower, upper, [&] {
    return "GlpkSolver::setColBounds(column " + s.model.colName(col) + ")";
  });
  s.model.colLower[col] = lower;
  s.model.colUpper[col] = upper;
  glp_set_col_bnds(s.P, col + 1, glpkBoundType(lower, upper), lower, upper);
}

// GLPK has no batched bound setter: the loop of single setters, called directly (no virtual
// dispatch per entry); the checks build their messages only on failure, so it does not allocate.
void GlpkSolver::setRowBoundsRange(int first, int count, const double* lower, const double* upper) {
  detail::checkBoundsRangeArguments("GlpkSolver::setRowBoundsRange", first, count, lower, upper);
  for (int k = 0; k < count; ++k) GlpkSolver::setRowBounds(first + k, lower[k], upper[k]);
}

void GlpkSolver::setColBoundsRange(int first, int count, const double* lower, const double* upper) {
  detail::checkBoundsRangeArguments("GlpkSolver::setColBoundsRange", first, count, lower, upper);
  for (int k = 0; k < count; ++k) GlpkSolver::setColBounds(first + k, lower[k], upper[k]);
}

void GlpkSolver::setCost(int col, double cost) {
  Impl& s = *impl_;
  detail::requireLoaded(s.loaded, "GlpkSolver", "setCost");
  detail::checkColIndex(s.model, col, "GlpkSolver::setCost");
  detail::checkFiniteValue(cost, [&] {
    return "GlpkSolver::setCost(column " + s.model.colName(col) + ")";
  });
  s.model.cost[col] = cost;
  glp_set_obj_coef(s.P, col + 1, cost);
  s.costOrMatrixOrBasisChanged = true;
}

void GlpkSolver::setCoefficient(int row, int col, double value) {
  Impl& s = *impl_;
  detail::requireLoaded(s.loaded, "GlpkSolver", "setCoefficient");
  detail::checkRowIndex(s.model, row, "GlpkSolver::setCoefficient");
  detail::checkColIndex(s.model, col, "GlpkSolver::setCoefficient");
  detail::checkFiniteValue(value, "GlpkSolver::setCoefficient");
  const int p = s.model.A.find(row, col);
  if (p < 0)
    throw std::invalid_argument("GlpkSolver::setCoefficient: entry (" + s.model.rowName(row) + ", " +
                                s.model.colName(col) +
                                ") is not in the loaded sparsity pattern (expected an existing entry)");
  s.model.A.value[p] = value;
  s.setColumn(col);  // O(column length); invalidates GLPK's factorisation if the column is basic
  s.costOrMatrixOrBasisChanged = true;
}

void GlpkSolver::setBasis(const Basis& basis) {
  Impl& s = *impl_;
  detail::requireLoaded(s.loaded, "GlpkSolver", "setBasis");
  detail::checkBasisSizes(s.model, basis, "GlpkSolver");
  if (basis.empty()) {
    glp_std_basis(s.P);
  } else {
    for (int i = 0; i < s.model.numRows(); ++i)
      glp_set_row_stat(s.P, i + 1,
                       toGlpkStatus(basis.rowStatus[i], s.model.rowLower[i], s.model.rowUpper[i]));
    for (int j = 0; j < s.model.numCols(); ++j)
      glp_set_col_stat(s.P, j + 1,
                       toGlpkStatus(basis.colStatus[j], s.model.colLower[j], s.model.colUpper[j]));
  }
  s.lastOptimal = false;
  s.costOrMatrixOrBasisChanged = true;
}

Result GlpkSolver::solve() {
  Impl& s = *impl_;
  detail::requireLoaded(s.loaded, "GlpkSolver", "solve");
  const auto t0 = std::chrono::steady_clock::now();
  Result r = s.result(s.run(), "glpk ");
  r.solveSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

Result GlpkSolver::solveExact() {
  Impl& s = *impl_;
  detail::requireLoaded(s.loaded, "GlpkSolver", "solveExact");
  const auto t0 = std::chrono::steady_clock::now();
  double objective = 0.0;
  const Impl::Outcome out = s.runExact(&objective);
  Result r;
  r.status = out.status;
  r.iterations = out.iterations;
  r.message = "glpk " + out.message;
  r.objective = objective;
  r.solveSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

Result GlpkSolver::Impl::result(const Outcome& out, const char* prefix) const {
  Result r;
  r.status = out.status;
  r.iterations = out.iterations;
  r.message = prefix + out.message;
  r.objective = glp_get_obj_val(P);
  const int m = model.numRows(), n = model.numCols();
  if (r.status == Status::kOptimal) {
    r.x.resize(n);
    r.reducedCost.resize(n);
    r.rowActivity.resize(m);
    r.rowDual.resize(m);
    for (int j = 0; j < n; ++j) {
      r.x[j] = glp_get_col_prim(P, j + 1);
      r.reducedCost[j] = glp_get_col_dual(P, j + 1);
    }
    for (int i = 0; i < m; ++i) {
      r.rowActivity[i] = glp_get_row_prim(P, i + 1);
      r.rowDual[i] = glp_get_row_dual(P, i + 1);
    }
  }
  r.basis = basis();
  return r;
}

Status GlpkSolver::solveInPlace(double* objective, int* iterations) {
  Impl& s = *impl_;
  detail::requireLoaded(s.loaded, "GlpkSolver", "solveInPlace");
  const Impl::Outcome out = s.run();
  if (objective) *objective = glp_get_obj_val(s.P);
  if (iterations) *iterations = out.iterations;
  return out.status;
}

double GlpkSolver::primalValue(int col) const {
  const Impl& s = *impl_;
  detail::requireLoaded(s.loaded, "GlpkSolver", "primalValue");
  detail::checkColIndex(s.model, col, "GlpkSolver::primalValue");
  return glp_get_col_prim(s.P, col + 1);
}

}  // namespace lp

#endif  // LPCTL_WITH_REFERENCE_SOLVERS
