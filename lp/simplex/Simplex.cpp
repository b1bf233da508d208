// lp::Simplex: loading and scaling, in-place data changes, basis repair, rebuilds and the driver
// that decides between the zero-pivot path, the dual and the primal simplex.
#include "lp/simplex/Simplex.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "lp/simplex/Scaling.h"
#include "lp/simplex/SimplexImpl.h"

namespace lp {

void throwBoundPair(const char* what, const std::string& label, double lo, double hi) {
  throw std::invalid_argument(std::string("lp::Simplex: ") + what + " " + label + " bounds [" +
                              std::to_string(lo) + ", " + std::to_string(hi) +
                              "] invalid (expected lower <= upper, no NaN, lower < +inf, "
                              "upper > -inf)");
}

// ----------------------------------------------------------------------------------------------
// Set-up
// ----------------------------------------------------------------------------------------------

void Simplex::Impl::allocate() {
  N = n + m;
  lower.assign(N, 0.0);
  upper.assign(N, 0.0);
  cost.assign(N, 0.0);
  workCost.assign(N, 0.0);
  tolP.assign(N, 0.0);
  savedLower.assign(N, 0.0);
  boundPerturbedVar.assign(N, 0);
  boundsPerturbed = false;
  savedUpper.assign(N, 0.0);
  tolD.assign(N, 0.0);
  basicVar.assign(m, -1);
  basisPos.assign(N, -1);
  status.assign(N, VarStatus::kAtLower);
  x.assign(N, 0.0);
  d.assign(N, 0.0);
  dseWeight.assign(m, 1.0);
  devexWeight.assign(N, 1.0);
  nonzeroNonbasic.assign(n, 0);  // capacity n, pages touched now (not in a control sample)
  nonzeroNonbasic.clear();
  inNonzeroNonbasic.assign(n, 0);
  nonzeroNonbasicValid = false;
  rowEp.setup(m);
  colAq.setup(m);
  colDse.setup(m);
  colBfrt.setup(m);
  primalRhs.assign(m, 0.0);
  residual.assign(m, 0.0);
  yPhase1.assign(m, 0.0);
  infeasSq.assign(m, 0.0);
  infeasList.assign(m, 0);  // capacity m, pages touched now
  infeasList.clear();
  inInfeasList.assign(m, 0);
  y.assign(m, 0.0);
  cPhase1.assign(m, 0.0);
  row.assign(N, 0.0);
  rowList.assign(N, 0);
  rowList.clear();
  rowMark.assign(N, 0);
  candidate.assign(N, 0);
  candRatio.assign(N, 0.0);
  candHarris.assign(N, 0.0);
  candAbsAlpha.assign(N, 0.0);
  flips.assign(N, 0);
  dPhase1.assign(N, 0.0);
  int maxCol = 0, maxRow = 0;
  std::vector<int> rowCount(m, 0);
  for (int j = 0; j < n; ++j) {
    maxCol = std::max(maxCol, model.A.colStart[j + 1] - model.A.colStart[j]);
    for (int p = model.A.colStart[j]; p < model.A.colStart[j + 1]; ++p) ++rowCount[model.A.rowIndex[p]];
  }
  for (int i = 0; i < m; ++i) maxRow = std::max(maxRow, rowCount[i] + 1);  // + the logical
  factor.setup(m, maxCol, maxRow);
}

Simplex::Simplex() : impl_(std::make_unique<Impl>()) {}
Simplex::~Simplex() = default;

const SimplexStats& Simplex::stats() const { return impl_->stats; }

void Simplex::setOptions(const SolverOptions& options) {
  if (options.iterationLimit < 0)
    throw std::invalid_argument("lp::Simplex::setOptions: iterationLimit must be >= 0");
  if (!(options.primalFeasibilityTolerance > 0.0) || !(options.dualFeasibilityTolerance > 0.0))
    throw std::invalid_argument("lp::Simplex::setOptions: tolerances must be positive");
  impl_->options = options;
  Impl& s = *impl_;
  s.dualFeasibleKnown = false;
  if (!s.loaded) return;
  for (int j = 0; j < s.N; ++j) {
    const double scale = j < s.n ? s.colScale[j] : 1.0 / s.rowScale[j - s.n];
    // x = x'·scale: a scaled violation v is v·scale in model units.
    s.tolP[j] = kToleranceSafety * options.primalFeasibilityTolerance *
                std::clamp(1.0 / scale, kMinToleranceFactor, 1.0);
    // d = d'/scale for columns (y = y'·R for rows): a scaled dual error e is e/scale in model units.
    s.tolD[j] = kToleranceSafety * options.dualFeasibilityTolerance * std::clamp(scale, kMinToleranceFactor, 1.0);
  }
}

void Simplex::load(const Model& model) {
  model.validate();
  Impl& s = *impl_;
  s.model = model;
  s.m = model.numRows();
  s.n = model.numCols();
  s.allocate();
  detail::computeScaling(model.A, s.rowScale, s.colScale);
  s.invColScale.resize(s.colScale.size());
  for (std::size_t j = 0; j < s.colScale.size(); ++j) s.invColScale[j] = 1.0 / s.colScale[j];
  const int m = s.m, n = s.n;
  const SparseMatrix& A = model.A;
  s.aStart = A.colStart;
  s.aIndex = A.rowIndex;
  s.aValue.resize(A.value.size());
  for (int j = 0; j < n; ++j)
    for (int p = A.colStart[j]; p < A.colStart[j + 1]; ++p)
      s.aValue[p] = A.value[p] * s.rowScale[A.rowIndex[p]] * s.colScale[j];
  // Row-wise copy.
  s.arStart.assign(m + 1, 0);
  for (int p = 0; p < A.numNonzeros(); ++p) ++s.arStart[A.rowIndex[p] + 1];
  for (int i = 0; i < m; ++i) s.arStart[i + 1] += s.arStart[i];
  s.arIndex.resize(A.numNonzeros());
  s.arValue.resize(A.numNonzeros());
  s.cscToCsr.resize(A.numNonzeros());
  {
    std::vector<int> fill(s.arStart.begin(), s.arStart.end() - 1);
    for (int j = 0; j < n; ++j)
      for (int p = A.colStart[j]; p < A.colStart[j + 1]; ++p) {
        const int q = fill[A.rowIndex[p]]++;
        s.arIndex[q] = j;
        s.arValue[q] = s.aValue[p];
        s.cscToCsr[p] = q;
      }
  }
  s.findSplitTwins();
  for (int j = 0; j < n; ++j) {
    s.lower[j] = model.colLower[j] / s.colScale[j];
    s.upper[j] = model.colUpper[j] / s.colScale[j];
    s.cost[j] = model.cost[j] * s.colScale[j];
  }
  for (int i = 0; i < m; ++i) {
    s.lower[n + i] = model.rowLower[i] * s.rowScale[i];
    s.upper[n + i] = model.rowUpper[i] * s.rowScale[i];
    s.cost[n + i] = 0.0;
  }
  s.workCost = s.cost;
  s.workCostModified = false;
  s.loaded = true;
  setOptions(s.options);
  s.slackBasis();
  s.lastStatus = Status::kNotSolved;
}

void Simplex::Impl::defaultNonbasicStatus(int j) {
  if (lower[j] == upper[j]) status[j] = VarStatus::kFixed;
  else if (std::isfinite(lower[j]) && std::isfinite(upper[j]))
    status[j] = workCost[j] >= 0.0 ? VarStatus::kAtLower : VarStatus::kAtUpper;
  else if (std::isfinite(lower[j])) status[j] = VarStatus::kAtLower;
  else if (std::isfinite(upper[j])) status[j] = VarStatus::kAtUpper;
  else status[j] = VarStatus::kAtZero;
}

void Simplex::Impl::setNonbasicValue(int j) {
  // Per-sample fast path: the status still fits the bounds.
  if (statusFitsBounds(status[j], lower[j], upper[j])) {
    x[j] = status[j] == VarStatus::kAtUpper ? upper[j] : lower[j];
    noteNonbasicValue(j);
    return;
  }
  // Normalise the status against the (possibly changed) bounds, then place the value.
  VarStatus& st = status[j];
  const VarStatus before = st;
  const bool lo = std::isfinite(lower[j]), up = std::isfinite(upper[j]);
  if (lower[j] == upper[j]) st = VarStatus::kFixed;
  else if (st == VarStatus::kFixed) st = lo ? VarStatus::kAtLower : (up ? VarStatus::kAtUpper : VarStatus::kAtZero);
  if (st == VarStatus::kAtLower && !lo) st = up ? VarStatus::kAtUpper : VarStatus::kAtZero;
  if (st == VarStatus::kAtUpper && !up) st = lo ? VarStatus::kAtLower : VarStatus::kAtZero;
  if (st == VarStatus::kAtZero && (lo || up)) st = lo ? VarStatus::kAtLower : VarStatus::kAtUpper;
  if (st == VarStatus::kBasic) defaultNonbasicStatus(j);
  switch (st) {
    case VarStatus::kAtLower:
    case VarStatus::kFixed: x[j] = lower[j]; break;
    case VarStatus::kAtUpper: x[j] = upper[j]; break;
    default: x[j] = 0.0; break;
  }
  if (st != before) dualFeasibleKnown = false;
  noteNonbasicValue(j);
}

void Simplex::Impl::slackBasis() {
  for (int j = 0; j < n; ++j) {
    basisPos[j] = -1;
    defaultNonbasicStatus(j);
    setNonbasicValue(j);
  }
  for (int i = 0; i < m; ++i) {
    basicVar[i] = n + i;
    basisPos[n + i] = i;
    status[n + i] = VarStatus::kBasic;
  }
  std::fill(dseWeight.begin(), dseWeight.end(), 1.0);  // exact for B = −I
  nonzeroNonbasicValid = false;
  basisNeedsCheck = true;
  factorValid = false;
  dualValid = false;
  dualFeasibleKnown = false;
  coldStart = true;
}

// ----------------------------------------------------------------------------------------------
// Data changes (model units in, scaled state updated in O(1) or O(column))
// ----------------------------------------------------------------------------------------------

void Simplex::setRowBounds(int i, double lo, double hi) {
  Impl& s = *impl_;
  if (i < 0 || i >= s.m)
    throw std::invalid_argument("lp::Simplex::setRowBounds: row " + std::to_string(i) +
                                " outside 0.." + std::to_string(s.m - 1));
  if (badBoundPair(lo, hi)) throwBoundPair("row", s.model.rowName(i), lo, hi);
  s.model.rowLower[i] = lo;
  s.model.rowUpper[i] = hi;
  const int j = s.n + i;
  s.lower[j] = lo * s.rowScale[i];
  s.upper[j] = hi * s.rowScale[i];
  if (s.basisPos[j] < 0) s.setNonbasicValue(j);
}

void Simplex::setColBounds(int j, double lo, double hi) {
  Impl& s = *impl_;
  if (j < 0 || j >= s.n)
    throw std::invalid_argument("lp::Simplex::setColBounds: column " + std::to_string(j) +
                                " outside 0.." + std::to_string(s.n - 1));
  if (badBoundPair(lo, hi)) throwBoundPair("column", s.model.colName(j), lo, hi);
  s.model.colLower[j] = lo;
  s.model.colUpper[j] = hi;
  s.lower[j] = lo * s.invColScale[j];  // exact: powers of two
  s.upper[j] = hi * s.invColScale[j];
  if (s.basisPos[j] < 0) s.setNonbasicValue(j);
}

void Simplex::setCost(int j, double c) {
  Impl& s = *impl_;
  if (j < 0 || j >= s.n)
    throw std::invalid_argument("lp::Simplex::setCost: column " + std::to_string(j) +
                                " outside 0.." + std::to_string(s.n - 1));
  if (!std::isfinite(c))
    throw std::invalid_argument("lp::Simplex::setCost: non-finite cost for column " +
                                s.model.colName(j));
  s.model.cost[j] = c;
  const double scaled = c * s.colScale[j];
  const double delta = scaled - s.cost[j];
  s.cost[j] = scaled;
  s.workCost[j] = scaled;
  if (s.basisPos[j] >= 0) {
    s.dualValid = false;
    s.dualFeasibleKnown = false;
  } else {
    s.d[j] += delta;
    if (s.dualInfeasible(j)) s.dualFeasibleKnown = false;
  }
}

void Simplex::setCoefficient(int i, int j, double v) {
  Impl& s = *impl_;
  if (i < 0 || i >= s.m || j < 0 || j >= s.n)
    throw std::invalid_argument("lp::Simplex::setCoefficient: entry (" + std::to_string(i) + ", " +
                                std::to_string(j) + ") outside the loaded " +
                                std::to_string(s.m) + " x " + std::to_string(s.n) + " matrix");
  if (!std::isfinite(v))
    throw std::invalid_argument("lp::Simplex::setCoefficient: non-finite value for row " +
                                s.model.rowName(i) + ", column " + s.model.colName(j));
  const int p = s.model.A.find(i, j);
  if (p < 0)
    throw std::invalid_argument("lp::Simplex::setCoefficient: entry (" + s.model.rowName(i) + ", " +
                                s.model.colName(j) +
                                ") is not in the loaded sparsity pattern (structure is fixed)");
  s.model.A.value[p] = v;
  const double scaled = v * s.rowScale[i] * s.colScale[j];
  const double delta = scaled - s.aValue[p];
  s.aValue[p] = scaled;
  s.arValue[s.cscToCsr[p]] = scaled;
  s.breakTwinIfChanged(j, p);
  if (s.basisPos[j] >= 0) {
    s.factorValid = false;
    s.dualValid = false;
    s.dualFeasibleKnown = false;
  } else {
    // d_j = c_j − a_jᵀy and y_i = d_{n+i} (0 when the logical is basic).
    const double yi = s.basisPos[s.n + i] >= 0 ? 0.0 : s.d[s.n + i] - s.workCost[s.n + i];
    s.d[j] -= delta * yi;
    if (s.dualInfeasible(j)) s.dualFeasibleKnown = false;
  }
}

void Simplex::setBasis(const Basis& basis) {
  Impl& s = *impl_;
  if (basis.empty()) {
    s.slackBasis();
    return;
  }
  if (static_cast<int>(basis.colStatus.size()) != s.n ||
      static_cast<int>(basis.rowStatus.size()) != s.m)
    throw std::invalid_argument("lp::Simplex::setBasis: basis has " +
                                std::to_string(basis.colStatus.size()) + " column and " +
                                std::to_string(basis.rowStatus.size()) +
                                " row statuses, expected " + std::to_string(s.n) + " and " +
                                std::to_string(s.m));
  for (int j = 0; j < s.N; ++j) {
    s.status[j] = j < s.n ? basis.colStatus[j] : basis.rowStatus[j - s.n];
    s.basisPos[j] = -1;
  }
  // Basic variables in index order; repairAndFactor fixes a wrong count or singularity.
  int k = 0;
  for (int j = 0; j < s.N; ++j)
    if (s.status[j] == VarStatus::kBasic) {
      if (k < s.m) {
        s.basicVar[k] = j;
        s.basisPos[j] = k;
        ++k;
      } else {
        s.status[j] = VarStatus::kAtLower;  // surplus basic: made non-basic
      }
    }
  for (; k < s.m; ++k) s.basicVar[k] = -1;  // missing basics: filled by repair
  for (int j = 0; j < s.N; ++j)
    if (s.basisPos[j] < 0) s.setNonbasicValue(j);
  std::fill(s.dseWeight.begin(), s.dseWeight.end(), 1.0);
  s.nonzeroNonbasicValid = false;
  s.basisNeedsCheck = true;
  s.factorValid = false;
  s.dualValid = false;
  s.dualFeasibleKnown = false;
  s.coldStart = false;
}

// ----------------------------------------------------------------------------------------------
// Basis factor, primal and dual values
// ----------------------------------------------------------------------------------------------

bool Simplex::Impl::repairAndFactor() {
  nonzeroNonbasicValid = false;
  detail::ColumnView view{m, n, aStart.data(), aIndex.data(), aValue.data()};
  for (int attempt = 0; attempt < 4; ++attempt) {
    ++stats.refactorizations;
    const int rank = factor.factorize(view, basicVar.data());
    if (rank == m) {
      factorValid = true;
      basisNeedsCheck = false;
      return true;
    }
    const auto& bad = factor.singularPositions();
    const auto& freeRows = factor.unpivotedRows();
    const std::size_t count = std::min(bad.size(), freeRows.size());
    for (std::size_t t = 0; t < count; ++t) {
      const int pos = bad[t];
      const int old = basicVar[pos];
      if (old >= 0) {
        basisPos[old] = -1;
        defaultNonbasicStatus(old);
        setNonbasicValue(old);
      }
      const int logical = n + freeRows[t];
      if (basisPos[logical] >= 0) {  // cannot happen for an unpivoted row; be safe
        basicVar[basisPos[logical]] = -1;
      }
      basicVar[pos] = logical;
      basisPos[logical] = pos;
      status[logical] = VarStatus::kBasic;
      dseWeight[pos] = 1.0;
      ++stats.basisRepairs;
    }
    dualValid = false;
  }
  factorValid = false;
  return false;
}

void Simplex::Impl::loadColumn(int j, detail::SparseVector& v) const {
  if (j < n) {
    for (int p = aStart[j]; p < aStart[j + 1]; ++p) v.push(aIndex[p], aValue[p]);
  } else {
    v.push(j - n, -1.0);
  }
}

int Simplex::Impl::computePrimal() {
  // B x_B = −N x_N with [A −I]: structurals contribute −a_j x_j, logicals +e_i s_i. The row
  // logicals' values go in first (one pass over m, basic ones are skipped by value 0 below).
  double* rhs = primalRhs.data();
  const int* bp = basisPos.data();
  const double* xs = x.data();
  // Branch-free (the basic/non-basic pattern of the logicals is irregular): x of a basic logical
  // is finite, so multiplying it by 0 is exact.
  for (int i = 0; i < m; ++i) rhs[i] = static_cast<double>(bp[n + i] < 0) * xs[n + i];
  if (!nonzeroNonbasicValid) {
    for (int j : nonzeroNonbasic) inNonzeroNonbasic[j] = 0;
    nonzeroNonbasic.clear();
    for (int j = 0; j < n; ++j)
      if (bp[j] < 0 && xs[j] != 0.0) {
        nonzeroNonbasic.push_back(j);
        inNonzeroNonbasic[j] = 1;
      }
    nonzeroNonbasicValid = true;
  }
  for (int j : nonzeroNonbasic) {
    const double xj = xs[j];
    if (xj == 0.0 || bp[j] >= 0) continue;
    for (int p = aStart[j]; p < aStart[j + 1]; ++p) rhs[aIndex[p]] -= aValue[p] * xj;
  }
  factor.ftran(rhs);
  // Scatter, count primal infeasibilities and sum the basics' (clipped) objective in one pass.
  int infeasible = 0;
  double obj0 = 0.0, obj1 = 0.0;  // two sums: half the add-latency chain
  const double* c = cost.data();
  int k = 0;
  for (; k + 2 <= m; k += 2) {
    const int v0 = basicVar[k], v1 = basicVar[k + 1];
    const double x0 = rhs[k], x1 = rhs[k + 1];
    x[v0] = x0;
    x[v1] = x1;
    infeasible += (x0 < lower[v0] - tolP[v0]) | (x0 > upper[v0] + tolP[v0]);
    infeasible += (x1 < lower[v1] - tolP[v1]) | (x1 > upper[v1] + tolP[v1]);
    obj0 += c[v0] * std::min(std::max(x0, lower[v0]), upper[v0]);
    obj1 += c[v1] * std::min(std::max(x1, lower[v1]), upper[v1]);
  }
  for (; k < m; ++k) {
    const int v = basicVar[k];
    const double xv = rhs[k];
    x[v] = xv;
    infeasible += (xv < lower[v] - tolP[v]) | (xv > upper[v] + tolP[v]);
    obj0 += c[v] * std::min(std::max(xv, lower[v]), upper[v]);
  }
  lastBasicObjective = obj0 + obj1;
  return infeasible;
}

bool Simplex::Impl::primalResidualSmall() {
  double* res = residual.data();
  for (int i = 0; i < m; ++i) res[i] = -x[n + i];
  for (int j = 0; j < n; ++j) {
    const double xj = x[j];
    if (xj == 0.0) continue;
    for (int p = aStart[j]; p < aStart[j + 1]; ++p) res[aIndex[p]] += aValue[p] * xj;
  }
  for (int i = 0; i < m; ++i)
    if (std::fabs(res[i]) > kResidualFactor * tolP[n + i]) return false;
  return true;
}

void Simplex::Impl::computeDual() {
  for (int k = 0; k < m; ++k) y[k] = workCost[basicVar[k]];
  factor.btran(y.data());
  for (int j = 0; j < n; ++j) {
    if (basisPos[j] >= 0) {
      d[j] = 0.0;
      continue;
    }
    double dj = workCost[j];
    for (int p = aStart[j]; p < aStart[j + 1]; ++p) dj -= aValue[p] * y[aIndex[p]];
    d[j] = dj;
  }
  for (int i = 0; i < m; ++i) d[n + i] = basisPos[n + i] >= 0 ? 0.0 : workCost[n + i] + y[i];
  dualValid = true;
}

bool Simplex::Impl::rebuild(RebuildReason /*why*/) {
  if (!repairAndFactor()) return false;
  computePrimal();
  computeDual();
  return true;
}

void Simplex::Impl::computeRow(const detail::SparseVector& v) {
  // α_j = ρᵀ a_j for non-basic j (logicals: α_{n+i} = −ρ_i) with ρ = v.
  const double* rho = v.value.data();
  rowList.clear();
  if (v.count >= 0 && v.count < kDenseRowFraction * m) {
    for (int t = 0; t < v.count; ++t) {
      const int i = v.index[t];
      const double ri = rho[i];
      for (int q = arStart[i]; q < arStart[i + 1]; ++q) {
        const int j = arIndex[q];
        if (!rowMark[j]) {
          rowMark[j] = 1;
          rowList.push_back(j);
        }
        row[j] += ri * arValue[q];
      }
      const int li = n + i;
      if (!rowMark[li]) {
        rowMark[li] = 1;
        rowList.push_back(li);
      }
      row[li] = -ri;
    }
  } else {
    for (int j = 0; j < n; ++j) {
      if (basisPos[j] >= 0) continue;
      double a = 0.0;
      for (int p = aStart[j]; p < aStart[j + 1]; ++p) a += aValue[p] * rho[aIndex[p]];
      if (a != 0.0) {
        row[j] = a;
        rowMark[j] = 1;
        rowList.push_back(j);
      }
    }
    for (int i = 0; i < m; ++i) {
      if (rho[i] == 0.0 || basisPos[n + i] >= 0) continue;
      row[n + i] = -rho[i];
      rowMark[n + i] = 1;
      rowList.push_back(n + i);
    }
  }
}

double Simplex::Impl::btranUnitRow(int r) {
  rowEp.clear();
  rowEp.push(r, 1.0);
  factor.btranSparse(rowEp);
  return rowEp.squaredNorm();
}

void Simplex::Impl::ftranColumn(int q) {
  colAq.clear();
  loadColumn(q, colAq);
  factor.ftranSparse(colAq);
}

void Simplex::Impl::clearRow() {
  for (int j : rowList) {
    row[j] = 0.0;
    rowMark[j] = 0;
  }
  rowList.clear();
}

// ----------------------------------------------------------------------------------------------
// Feasibility tests, cost shifting and perturbation
// ----------------------------------------------------------------------------------------------

double Simplex::Impl::primalInfeasibility(int j) const {
  const double v = x[j];
  if (v < lower[j] - tolP[j]) return lower[j] - v;
  if (v > upper[j] + tolP[j]) return v - upper[j];
  return 0.0;
}

int Simplex::Impl::countPrimalInfeasibilities() const {
  int count = 0;
  for (int k = 0; k < m; ++k)
    if (primalInfeasibility(basicVar[k]) > 0.0) ++count;
  return count;
}


int Simplex::Impl::countDualInfeasibilities(bool ignoreBoxed) const {
  int count = 0;
  for (int j = 0; j < N; ++j) {
    if (basisPos[j] >= 0 || !dualInfeasible(j)) continue;
    if (ignoreBoxed && std::isfinite(lower[j]) && std::isfinite(upper[j])) continue;
    ++count;
  }
  return count;
}

int Simplex::Impl::flipBoxedToDualFeasible() {
  int count = 0;
  nonzeroNonbasicValid = false;
  for (int j = 0; j < N; ++j) {
    if (basisPos[j] >= 0 || !dualInfeasible(j)) continue;
    if (!std::isfinite(lower[j]) || !std::isfinite(upper[j])) continue;
    if (status[j] == VarStatus::kAtLower) {
      status[j] = VarStatus::kAtUpper;
      x[j] = upper[j];
    } else if (status[j] == VarStatus::kAtUpper) {
      status[j] = VarStatus::kAtLower;
      x[j] = lower[j];
    }
    ++count;
  }
  return count;
}

double Simplex::Impl::nextRandom() {
  // xorshift64*: deterministic across runs and platforms.
  rng ^= rng >> 12;
  rng ^= rng << 25;
  rng ^= rng >> 27;
  return static_cast<double>((rng * 2685821657736338717ULL) >> 11) * (1.0 / 9007199254740992.0);
}

int Simplex::Impl::shiftCostsToDualFeasible() {
  int count = 0;
  for (int j = 0; j < N; ++j) {
    if (basisPos[j] >= 0 || !dualInfeasible(j)) continue;
    // Shift so that d_j becomes slightly feasible (a margin keeps it off the breakpoint).
    const double margin = (status[j] == VarStatus::kAtZero)
                              ? 0.0
                              : kCostPerturbation * (1.0 + std::fabs(cost[j])) * (1.0 + nextRandom());
    double target = 0.0;
    if (status[j] == VarStatus::kAtLower) target = margin;
    else if (status[j] == VarStatus::kAtUpper) target = -margin;
    workCost[j] += target - d[j];
    d[j] = target;
    ++count;
  }
  if (count) workCostModified = true;
  stats.costShifts += count;
  return count;
}

void Simplex::Impl::perturbCosts() {
  // Non-basic costs only, moved further into dual feasibility: d stays consistent without a
  // recomputation of y. The perturbation breaks ties that make dual steps degenerate.
  double maxCost = 0.0;
  for (int j = 0; j < n; ++j) maxCost = std::max(maxCost, std::fabs(cost[j]));
  const double base = kCostPerturbation * std::max(1.0, std::min(maxCost, 1e3));
  for (int j = 0; j < n; ++j) {
    if (basisPos[j] >= 0) continue;
    double delta = base * (1.0 + std::fabs(cost[j]) / std::max(1.0, maxCost)) * (1.0 + nextRandom());
    if (status[j] == VarStatus::kAtLower) {
    } else if (status[j] == VarStatus::kAtUpper) {
      delta = -delta;
    } else {
      continue;
    }
    workCost[j] += delta;
    d[j] += delta;
  }
  workCostModified = true;
  stats.costPerturbed = true;
}

void Simplex::Impl::restoreCosts() {
  workCost = cost;
  workCostModified = false;
  computeDual();
}

bool Simplex::Impl::timeUp() const {
  if (options.timeLimitSeconds >= 1e29) return false;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - startTime).count();
  return elapsed > options.timeLimitSeconds;
}

// ----------------------------------------------------------------------------------------------
// Driver
// ----------------------------------------------------------------------------------------------

Status Simplex::Impl::run() {
  stats = SimplexStats{};
  iterations = 0;
  basicObjectiveValid = false;
  accuracyRefactors = 0;
  message.clear();
  if (!loaded) {
    message = "no model loaded";
    return Status::kNotSolved;
  }
  if (!factorValid || basisNeedsCheck) {
    if (!repairAndFactor()) {
      message = "basis could not be repaired to a non-singular one";
      return Status::kNumericalFailure;
    }
    dualValid = false;
  }
  if (workCostModified) {
    workCost = cost;
    workCostModified = false;
    dualValid = false;
  }
  bool forcePrimal = false;
  int primalRuns = 0;
  bool preparedWarmStart = !(coldStart && options.prepareWarmStart);
  const int primalInfeasible = computePrimal();
  if (!dualValid) {
    computeDual();
    dualFeasibleKnown = false;
  }

  // Fast path: the held basis is already optimal (zero pivots). Dual feasibility is known without
  // a scan when nothing that can break it changed since the last optimal solve.
  if (primalInfeasible == 0 &&
      (dualFeasibleKnown || countDualInfeasibilities(false) == 0)) {
    stats.zeroPivotPath = stats.refactorizations == 0;
    coldStart = false;
    dualFeasibleKnown = true;
    basicObjectiveValid = true;  // x unchanged since computePrimal summed the basics
    return Status::kOptimal;
  }

  // Per-sample path: only bounds moved, the held basis is still dual feasible. The dual simplex
  // keeps dual feasibility and ends on a fresh primal feasibility check, so its optimum is final.
  if (dualFeasibleKnown && !workCostModified) {
    dualFeasibleKnown = false;
    exchangeSplitTwins();
    // x_B was computed from the factors just above, and the exchange keeps it exact.
    const PhaseResult result = dualSimplex(/*primalFresh=*/true);
    coldStart = false;
    if (result == PhaseResult::kOptimal && !workCostModified) {
      dualFeasibleKnown = true;
      return finishOptimal();
    }
    if (result != PhaseResult::kOptimal && result != PhaseResult::kLostFeasibility &&
        result != PhaseResult::kUncertifiedInfeasible)
      return finalStatus(result);
    if (workCostModified) restoreCosts();
    if (result == PhaseResult::kUncertifiedInfeasible) forcePrimal = true;
  }
  dualFeasibleKnown = false;

  bool phase1Done = false;
  for (int round = 0; round < kMaxPhaseRounds; ++round) {
    const int primalInf = countPrimalInfeasibilities();
    const int dualInfNonBoxed = countDualInfeasibilities(true);
    const int dualInfAll = countDualInfeasibilities(false);
    if (primalInf == 0 && dualInfAll == 0) {
      if (!workCostModified && !preparedWarmStart) {
        // One more round: the clean-up pivots leave x_B feasible up to rounding, which the
        // checks above then confirm (or the dual simplex repairs).
        preparedWarmStart = true;
        if (driveOutFixedBasics() > 0) {
          computePrimal();
          continue;
        }
      }
      if (!workCostModified) {
        coldStart = false;
        dualFeasibleKnown = true;
        return finishOptimal();
      }
      restoreCosts();
      continue;
    }
    PhaseResult result;
    if (forcePrimal) {
      // The dual could not prove infeasibility: composite primal phase 1 + phase 2 decide.
      forcePrimal = false;
      if (workCostModified) restoreCosts();
      result = primalSimplex();
    } else if (primalInf > 0 && dualInfNonBoxed > 0 && !phase1Done) {
      // Dual infeasibilities that no bound flip can remove: dual phase 1 on auxiliary bounds.
      phase1Done = true;
      if (coldStart && !stats.costPerturbed) perturbCosts();
      result = dualPhase1();
      if (result == PhaseResult::kOptimal || result == PhaseResult::kInfeasible) continue;
    } else if (primalInf > 0) {
      // Dual simplex, after making the basis dual feasible by bound flips and (if needed) shifts.
      if (flipBoxedToDualFeasible() > 0) computePrimal();
      shiftCostsToDualFeasible();
      if (coldStart && !stats.costPerturbed) perturbCosts();
      exchangeSplitTwins();
      result = dualSimplex();
      if (result == PhaseResult::kOptimal && workCostModified) {
        restoreCosts();
        continue;
      }
    } else {
      if (workCostModified) restoreCosts();
      result = primalSimplex();
    }
    coldStart = false;
    if (result == PhaseResult::kUncertifiedInfeasible) {
      if (primalRuns++ > 2) return finalStatus(PhaseResult::kNumericalFailure);
      forcePrimal = true;
      continue;
    }
    if (result == PhaseResult::kOptimal || result == PhaseResult::kLostFeasibility)
      continue;  // the top of the loop checks both feasibilities again
    return finalStatus(result);
  }
  message = "no convergence between dual and primal phases";
  return Status::kNumericalFailure;
}

Status Simplex::Impl::finishOptimal() {
  if (iterations >= kBurstPivots && 2 * factor.numUpdates() > detail::BasisFactor::kMaxUpdates) {
    detail::ColumnView view{m, n, aStart.data(), aIndex.data(), aValue.data()};
    ++stats.refactorizations;
    if (factor.factorize(view, basicVar.data()) != m) factorValid = false;  // next solve repairs
  }
  return Status::kOptimal;
}

Status Simplex::Impl::finalStatus(PhaseResult result) {
  switch (result) {
    case PhaseResult::kInfeasible:
      message = "primal infeasible";
      return Status::kInfeasible;
    case PhaseResult::kUnbounded:
      message = "primal unbounded";
      return Status::kUnbounded;
    case PhaseResult::kIterationLimit:
      message = "iteration limit reached";
      return Status::kIterationLimit;
    case PhaseResult::kTimeLimit:
      message = "time limit reached";
      return Status::kTimeLimit;
    case PhaseResult::kNumericalFailure:
      if (message.empty()) message = "numerical failure";
      return Status::kNumericalFailure;
    default:
      return Status::kOptimal;
  }
}

double Simplex::Impl::userValue(int j) const {
  const double v = x[j] * colScale[j];
  return std::clamp(v, model.colLower[j], model.colUpper[j]);
}

double Simplex::Impl::objectiveValue() const {
  // Σ c_j x_j with the returned (clipped) x: in the scaled space c'_j x'_j = c_j x_j exactly
  // (power-of-two scales), non-basics sit exactly on their bounds, so only basics need the clip.
  const double* c = cost.data();
  const double* xs = x.data();
  double obj = 0.0;
  if (nonzeroNonbasicValid) {
    // Basics (clipped; summed by computePrimal on the zero-pivot path) plus the non-basics that
    // can be non-zero: O(m + their count), not O(n).
    if (basicObjectiveValid) {
      obj = lastBasicObjective;
    } else {
      for (int k = 0; k < m; ++k) {
        const int v = basicVar[k];
        if (v < n) obj += c[v] * std::clamp(xs[v], lower[v], upper[v]);
      }
    }
    for (int j : nonzeroNonbasic)
      if (basisPos[j] < 0) obj += c[j] * xs[j];
    return obj + model.objectiveOffset;
  }
  double acc[4] = {0.0, 0.0, 0.0, 0.0};  // independent sums: no add-latency chain
  int j = 0;
  for (; j + 4 <= n; j += 4)
    for (int t = 0; t < 4; ++t) acc[t] += c[j + t] * xs[j + t];
  for (; j < n; ++j) acc[0] += c[j] * xs[j];
  obj = (acc[0] + acc[1]) + (acc[2] + acc[3]);
  for (int k = 0; k < m; ++k) {
    const int v = basicVar[k];
    if (v >= n) continue;
    const double clipped = std::clamp(xs[v], lower[v], upper[v]);
    if (clipped != xs[v]) obj += c[v] * (clipped - xs[v]);
  }
  return obj + model.objectiveOffset;
}

void Simplex::Impl::fillResult(Result& r) const {
  r.status = lastStatus;
  r.iterations = iterations;
  r.solveSeconds = lastSolveSeconds;
  r.message = message;
  r.basis.colStatus.assign(status.begin(), status.begin() + n);
  r.basis.rowStatus.assign(status.begin() + n, status.end());
  if (lastStatus != Status::kOptimal) {
    r.objective = 0.0;
    r.x.clear();
    r.rowActivity.clear();
    r.rowDual.clear();
    r.reducedCost.clear();
    return;
  }
  r.x.resize(n);
  r.reducedCost.resize(n);
  r.rowDual.resize(m);
  r.rowActivity.assign(m, 0.0);
  for (int j = 0; j < n; ++j) {
    r.x[j] = userValue(j);
    r.reducedCost[j] = basisPos[j] >= 0 ? 0.0 : d[j] / colScale[j];
  }
  for (int i = 0; i < m; ++i) r.rowDual[i] = basisPos[n + i] >= 0 ? 0.0 : d[n + i] * rowScale[i];
  const SparseMatrix& A = model.A;
  for (int j = 0; j < n; ++j)
    for (int p = A.colStart[j]; p < A.colStart[j + 1]; ++p)
      r.rowActivity[A.rowIndex[p]] += A.value[p] * r.x[j];
  r.objective = objectiveValue();
}

Status Simplex::solveInPlace(double* objective, int* iterations) {
  Impl& s = *impl_;
  s.startTime = std::chrono::steady_clock::now();
  s.lastStatus = s.run();
  s.lastSolveSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - s.startTime).count();
  if (objective) *objective = s.lastStatus == Status::kOptimal ? s.objectiveValue() : 0.0;
  if (iterations) *iterations = s.iterations;
  return s.lastStatus;
}

Result Simplex::solve() {
  solveInPlace(nullptr, nullptr);
  Result r;
  impl_->fillResult(r);
  return r;
}

double Simplex::primalValue(int j) const {
  const Impl& s = *impl_;
  if (j < 0 || j >= s.n)
    throw std::invalid_argument("lp::Simplex::primalValue: column " + std::to_string(j) +
                                " outside 0.." + std::to_string(s.n - 1));
  return s.userValue(j);
}

}  // namespace lp
