// lp::Simplex: loading, options and the in-place data changes (model units in, the scaled state
// updated in O(1) or O(column)), and the public solve calls. The driver is SimplexDriver.cpp, the
// batched setters SimplexBatchUpdate.cpp; the parts are listed in lp/simplex/SimplexImpl.h.
#include "lp/simplex/Simplex.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>

#include "lp/simplex/SimplexImpl.h"

namespace lp {

namespace detail {
void throwBoundPair(const char* what, const std::string& label, double lo, double hi) {
  char range[80];  // %g: std::to_string's %f prints 1e300 with 300 digits
  std::snprintf(range, sizeof range, "[%.17g, %.17g]", lo, hi);
  throw std::invalid_argument(std::string("lp::Simplex: ") + what + " " + label + " bounds " + range +
                              " invalid (expected lower <= upper, no NaN, lower < 1e20, "
                              "upper > -1e20: magnitudes from 1e20 on are infinite)");
}
}  // namespace detail

const char* toString(RebuildReason reason) {
  switch (reason) {
    case RebuildReason::kInvalidFactor: return "invalid_factor";
    case RebuildReason::kUpdateLimit: return "update_limit";
    case RebuildReason::kAccuracy: return "accuracy";
    case RebuildReason::kPivotMismatch: return "pivot_mismatch";
    case RebuildReason::kPossiblyInfeasible: return "possibly_infeasible";
    case RebuildReason::kPossiblyUnbounded: return "possibly_unbounded";
    case RebuildReason::kPossiblyOptimal: return "possibly_optimal";
    case RebuildReason::kPivotBurst: return "pivot_burst";
  }
  return "unknown";
}

const char* toString(SimplexPhase phase) {
  switch (phase) {
    case SimplexPhase::kZeroPivot: return "zero_pivot";
    case SimplexPhase::kWarmDual: return "warm_dual";
    case SimplexPhase::kDualPhase1: return "dual_phase1";
    case SimplexPhase::kDual: return "dual";
    case SimplexPhase::kPrimal: return "primal";
    case SimplexPhase::kRemoveShifts: return "remove_shifts";
    case SimplexPhase::kCleanBasis: return "clean_basis";
  }
  return "unknown";
}

Simplex::Simplex() : impl_(std::make_unique<Impl>()) {}
Simplex::~Simplex() = default;

const SimplexStats& Simplex::stats() const { return impl_->core.stats; }

FactorSize Simplex::factorSize() const {
  const detail::BasisFactor& f = impl_->core.factor;
  const detail::BasisFactor::UpdateFileSize u = f.updateFileSize();
  FactorSize size;
  size.rows = impl_->core.lp.m;
  size.factorNonzeros = f.factorNonzeros();
  size.pivotEtas = u.pivotEtas;
  size.pivotEtaEntries = u.pivotEtaEntries;
  size.records = u.records;
  size.entries = u.entries;
  return size;
}

void Simplex::setPivotLog(std::vector<int>* log) { impl_->core.pivotLog = log; }

void Simplex::setTwinExchangeShortcuts(bool on) {
  impl_->twins.setShortcuts(on);
  impl_->core.factor.setMergeSignRecords(on);
  impl_->core.factor.setFoldSignRecords(on);
}

void Simplex::setZeroPivotShortcuts(bool on) {
  impl_->core.packedScatter = on;
  impl_->core.factor.setRowBlocks(on);
}

void Simplex::setPivotSampleShortcuts(bool on) {
  impl_->core.pivotSampleShortcuts = on;  // (SplitTwins and primalResidualSmall read it there)
  impl_->core.factor.setReachCache(on);
}

long long Simplex::btranReachCacheHits() const { return impl_->core.factor.reachCacheHits(); }

void Simplex::setOptions(const SolverOptions& options) {
  if (options.iterationLimit < 0)
    throw std::invalid_argument("lp::Simplex::setOptions: iterationLimit must be >= 0");
  if (!(options.primalFeasibilityTolerance > 0.0) || !(options.dualFeasibilityTolerance > 0.0))
    throw std::invalid_argument("lp::Simplex::setOptions: tolerances must be positive");
  if (options.refactorAfterPivots < 0 || !(options.refactorAfterPivotsFill >= 0.0))
    throw std::invalid_argument(
        "lp::Simplex::setOptions: refactorAfterPivots and refactorAfterPivotsFill must be >= 0");
  detail::SimplexCore& s = impl_->core;
  s.options = options;
  s.basis.dualsMayBeInfeasible();
  if (impl_->loaded) s.lp.setTolerances(options);
}

void Simplex::load(const Model& model) {
  model.validate();
  Impl& impl = *impl_;
  detail::SimplexCore& s = impl.core;
  impl.model = model;
  s.lp.load(model);
  s.setup(model);
  impl.twins.find();
  impl.dual.setup(s.lp.m, s.lp.N);
  impl.primal.setup(s.lp.m, s.lp.N);
  impl.loaded = true;
  for (Impl::CoefficientList& list : impl.coefficientLists) list.resolved = impl.resolveCoefficientList(list);
  setOptions(s.options);
  s.slackBasis();
  impl.lastStatus = Status::kNotSolved;
}

void Simplex::setRowBounds(int i, double lo, double hi) {
  Impl& impl = *impl_;
  detail::SimplexCore& s = impl.core;
  if (i < 0 || i >= s.lp.m)
    throw std::invalid_argument("lp::Simplex::setRowBounds: row " + std::to_string(i) +
                                " outside 0.." + std::to_string(s.lp.m - 1));
  if (badSolverBoundPair(lo, hi)) detail::throwBoundPair("row", impl.model.rowName(i), lo, hi);
  impl.model.rowLower[i] = lo;
  impl.model.rowUpper[i] = hi;
  const int j = s.lp.n + i;
  s.lp.lower[j] = solverBound(lo) * s.lp.rowScale[i];
  s.lp.upper[j] = solverBound(hi) * s.lp.rowScale[i];
  if (!s.basis.isBasic(j)) s.placeNonbasic(j);
}

void Simplex::setColBounds(int j, double lo, double hi) {
  Impl& impl = *impl_;
  detail::SimplexCore& s = impl.core;
  if (j < 0 || j >= s.lp.n)
    throw std::invalid_argument("lp::Simplex::setColBounds: column " + std::to_string(j) +
                                " outside 0.." + std::to_string(s.lp.n - 1));
  if (badSolverBoundPair(lo, hi)) detail::throwBoundPair("column", impl.model.colName(j), lo, hi);
  impl.model.colLower[j] = lo;
  impl.model.colUpper[j] = hi;
  s.lp.lower[j] = solverBound(lo) * s.lp.invColScale[j];  // exact: powers of two
  s.lp.upper[j] = solverBound(hi) * s.lp.invColScale[j];
  if (!s.basis.isBasic(j)) s.placeNonbasic(j);
}

void Simplex::setCost(int j, double c) {
  Impl& impl = *impl_;
  detail::SimplexCore& s = impl.core;
  if (j < 0 || j >= s.lp.n)
    throw std::invalid_argument("lp::Simplex::setCost: column " + std::to_string(j) +
                                " outside 0.." + std::to_string(s.lp.n - 1));
  if (!std::isfinite(c))
    throw std::invalid_argument("lp::Simplex::setCost: non-finite cost for column " +
                                impl.model.colName(j));
  impl.model.cost[j] = c;
  const double scaled = c * s.lp.colScale[j];
  const double delta = scaled - s.lp.cost[j];
  s.lp.cost[j] = scaled;
  s.workCost[j] = scaled;
  if (s.basis.isBasic(j)) {
    s.basis.duals = detail::DualKnowledge::kStale;
  } else {
    s.basis.d[j] += delta;
    if (s.dualInfeasible(j)) s.basis.dualsMayBeInfeasible();
  }
}

namespace {

// setCoefficient's checks before the search: the entry's indices and the value (the messages
// tests compare).
void checkCoefficient(const Model& model, const detail::SimplexCore& s, int i, int j,
                             double v) {
  const int m = s.lp.m, n = s.lp.n;
  if (i < 0 || i >= m || j < 0 || j >= n)
    throw std::invalid_argument("lp::Simplex::setCoefficient: entry (" + std::to_string(i) + ", " +
                                std::to_string(j) + ") outside the loaded " +
                                std::to_string(m) + " x " + std::to_string(n) + " matrix");
  if (!std::isfinite(v))
    throw std::invalid_argument("lp::Simplex::setCoefficient: non-finite value for row " +
                                model.rowName(i) + ", column " + model.colName(j));
}

// The stored position of entry (i, j) (in range, checked): A.find, which throws when the entry is
// not in the pattern.
int findCoefficient(const Model& model, int i, int j) {
  const int p = model.A.find(i, j);
  if (p < 0)
    throw std::invalid_argument("lp::Simplex::setCoefficient: entry (" + model.rowName(i) +
                                ", " + model.colName(j) +
                                ") is not in the loaded sparsity pattern (structure is fixed)");
  return p;
}

// Everything setCoefficient does once entry (i, j) is found at position p of A's storage (the
// unscaled copy, ScaledLp's CSC and CSR values and the split twins share that index).
inline void applyCoefficient(Model& model, detail::SimplexCore& s, detail::SplitTwins& twins,
                             int i, int j, int p, double v) {
  const int n = s.lp.n;
  model.A.value[p] = v;
  const double scaled = v * s.lp.rowScale[i] * s.lp.colScale[j];
  const double delta = scaled - s.lp.aValue[p];
  s.lp.setEntry(p, scaled);
  twins.breakIfChanged(j, p);
  if (s.basis.isBasic(j) && s.factorValid && s.basis.isBasic(n + i) && s.workCost[n + i] == 0.0) {
    // Row i's logical is basic: the change is an exact row record in the factor (B'⁻¹ =
    // (I + δ e_q e_pᵀ) B⁻¹), and y = B⁻ᵀ c_B keeps its value (c_q = 0), so d does too.
    s.factor.addLogicalRowChange(s.basis.basisPos[j], s.basis.basisPos[n + i], delta);
  } else if (s.basis.isBasic(j)) {
    s.factorValid = false;
    s.basis.duals = detail::DualKnowledge::kStale;
  } else {
    // d_j = c_j − a_jᵀy and y_i = d_{n+i} (0 when the logical is basic).
    const double yi = s.basis.isBasic(n + i) ? 0.0 : s.basis.d[n + i] - s.workCost[n + i];
    s.basis.d[j] -= delta * yi;
    if (s.dualInfeasible(j)) s.basis.dualsMayBeInfeasible();
  }
}

// applyCoefficient on storage pointers loaded once per call, for the batched setters
// (setCoefficients, setCoefficientList): the same statements in the same order per entry, the
// dual feasibility test on the new d_j without reloading it. Issue 20 (callgrind, arm-wall
// 6,283 samples, 2.41 M list entries, ~75 instructions each in setCoefficientList): tried and
// removed, a run object holding addLogicalRowChange's fast-path state (the open row batch's
// arrays and cursor) in locals for the whole call: its fast path shrank from ~30 to ~12
// instructions, but the extra live values spilled the loop's pointers to the stack:
// setCoefficientList 206.8 M -> 225.8 M. Of addLogicalRowChange's 1.67 M calls there, 1.43 M
// hit the cursor and 244 k took the hash (136 k merges: 45 k one entry past the cursor, 49 k
// behind it, 41 k further ahead; 108 k appends after a new factor or record), ~100 each.
class CoefficientWriter {
 public:
  CoefficientWriter(Model& model, detail::SimplexCore& s, detail::SplitTwins& twins)
      : s_(s),
        twins_(twins),
        n_(s.lp.n),
        modelValue_(model.A.value.data()),
        rowScale_(s.lp.rowScale.data()),
        colScale_(s.lp.colScale.data()),
        aValue_(s.lp.aValue.data()),
        arValue_(s.lp.arValue.data()),
        cscToCsr_(s.lp.cscToCsr.data()),
        basisPos_(s.basis.basisPos.data()),
        workCost_(s.workCost.data()),
        d_(s.basis.d.data()) {}

  // Entry (i, j) at position p of A's storage takes the (finite) value v.
  void operator()(int i, int j, int p, double v) const {
    const int n = n_;
    modelValue_[p] = v;
    const double scaled = v * rowScale_[i] * colScale_[j];
    const double delta = scaled - aValue_[p];
    aValue_[p] = scaled;  // ScaledLp::setEntry
    arValue_[cscToCsr_[p]] = scaled;
    if (twins_.paired(j)) twins_.breakIfChanged(j, p);
    const int posJ = basisPos_[j], posLogical = basisPos_[n + i];
    if (posJ >= 0 && s_.factorValid && posLogical >= 0 && workCost_[n + i] == 0.0) {
      s_.factor.addLogicalRowChange(posJ, posLogical, delta);
    } else if (posJ >= 0) {
      s_.factorValid = false;
      s_.basis.duals = detail::DualKnowledge::kStale;
    } else {
      const double yi = posLogical >= 0 ? 0.0 : d_[n + i] - workCost_[n + i];
      const double dj = d_[j] - delta * yi;
      d_[j] = dj;
      if (s_.dualInfeasibleWith(j, dj)) s_.basis.dualsMayBeInfeasible();
    }
  }

 private:
  detail::SimplexCore& s_;
  detail::SplitTwins& twins_;
  const int n_;
  double* const modelValue_;
  const double* const rowScale_;
  const double* const colScale_;
  double* const aValue_;
  double* const arValue_;
  const int* const cscToCsr_;
  const int* const basisPos_;
  const double* const workCost_;
  double* const d_;
};

}  // namespace

void Simplex::setCoefficient(int i, int j, double v) {
  Impl& impl = *impl_;
  checkCoefficient(impl.model, impl.core, i, j, v);
  applyCoefficient(impl.model, impl.core, impl.twins, i, j, findCoefficient(impl.model, i, j), v);
}

// setCoefficient's sequence (applyCoefficient, spelled out on local data pointers, loaded once) without the virtual
// call per entry and, when the position hint is right (O(1) check: the stored row index at p is
// i and p lies in column j; row indices are unique within a column), without A.find's scan of
// the column. The values written, their order, and the twin, factor and dual bookkeeping are
// applyCoefficient's; the checks throw through the single setter's code (same messages).
// Measured (callgrind, arm-offset 0.5 s, 94,299 entries): 182.6 instructions an entry through
// setCoefficient (A.find 23, BasisFactor::addLogicalRowChange 88 of them) -> 160.8 here; the rest
// is mostly addLogicalRowChange's batch-slot lookup, left as it is.
void Simplex::setCoefficients(int count, const int* rows, const int* cols, const int* positions,
                              const double* values) {
  detail::checkCoefficientsArguments("lp::Simplex::setCoefficients", count, rows, cols, values);
  Impl& impl = *impl_;
  detail::SimplexCore& s = impl.core;
  const int m = s.lp.m, n = s.lp.n;
  const int* colStart = impl.model.A.colStart.data();
  const int* rowIndex = impl.model.A.rowIndex.data();
  const CoefficientWriter write(impl.model, s, impl.twins);
  for (int k = 0; k < count; ++k) {
    const int i = rows[k], j = cols[k];
    const double v = values[k];
    if (i < 0 || i >= m || j < 0 || j >= n || !std::isfinite(v)) checkCoefficient(impl.model, s, i, j, v);
    int p = positions ? positions[k] : -1;
    if (!(p >= colStart[j] && p < colStart[j + 1] && rowIndex[p] == i))
      p = findCoefficient(impl.model, i, j);
    write(i, j, p, v);
  }
}

bool Simplex::Impl::resolveCoefficientList(CoefficientList& list) const {
  const int m = core.lp.m, n = core.lp.n;
  const std::vector<int>& colStart = model.A.colStart;
  const std::vector<int>& rowIndex = model.A.rowIndex;
  const int count = static_cast<int>(list.rows.size());
  list.positions.assign(list.rows.size(), -1);
  for (int k = 0; k < count; ++k) {
    const int i = list.rows[k], j = list.cols[k];
    if (i < 0 || i >= m || j < 0 || j >= n) return false;
    int p = list.hints[k];
    if (!(p >= colStart[j] && p < colStart[j + 1] && rowIndex[p] == i)) p = model.A.find(i, j);
    if (p < 0) return false;
    list.positions[k] = p;
  }
  list.resolvedEntries.resize(list.rows.size());
  for (int k = 0; k < count; ++k) {
    const int p = list.positions[k];
    const int i = list.rows[k], j = list.cols[k];
    list.resolvedEntries[k] = CoefficientList::Resolved{p, core.lp.cscToCsr[p], n + i, j,
                                                        core.lp.rowScale[i], core.lp.colScale[j]};
  }
  return true;
}

int Simplex::addCoefficientList(int count, const int* rows, const int* cols, const int* positions) {
  if (count < 0 || (count > 0 && (rows == nullptr || cols == nullptr)))
    throw std::invalid_argument("lp::Simplex::addCoefficientList: count " + std::to_string(count) +
                                " must be >= 0 with rows and cols of count entries");
  Impl& impl = *impl_;
  Impl::CoefficientList list;
  list.rows.assign(rows, rows + count);
  list.cols.assign(cols, cols + count);
  list.hints.assign(count, -1);
  if (positions) list.hints.assign(positions, positions + count);
  list.resolved = impl.resolveCoefficientList(list);
  if (!list.resolved) {
    for (int k = 0; k < count; ++k) {  // the first bad entry, with setCoefficient's message
      checkCoefficient(impl.model, impl.core, rows[k], cols[k], 0.0);
      findCoefficient(impl.model, rows[k], cols[k]);
    }
  }
  impl.coefficientLists.push_back(std::move(list));
  return static_cast<int>(impl.coefficientLists.size()) - 1;
}

// setCoefficients' loop (the same statements in the same order per entry, CoefficientWriter's)
// with the storage index resolved at registration: no argument checks, hint check or search per
// entry (an entry index is checked; the value's finiteness too). The loop reads one resolved
// record per entry (Impl::CoefficientList::Resolved: p, its row-wise index, the row's logical,
// the column and the two scales, all fixed between loads) on local restrict pointers, where it
// read rows, cols and positions (three spilled pointers), cscToCsr and both scale vectors.
// Issue 20, sixth round (callgrind, `lpctl <scenario> --duration 1`, setCoefficientList with
// the factor's row records, 1,000 samples): arm-wall (386 entries a sample) 31.75 M -> 30.77 M
// (record of p, csr, row, col) -> 29.90 M (the scales in it) -> 29.51 M (the logical for the
// row: n not live); ur5-circle (370 a sample) 36.71 M -> 34.56 M; arm-offset 20.94 M -> 20.52 M
// (with the first step). Tried and removed: factorValid and the two dual-knowledge updates
// held in locals and stored after the loop (and before a throw): 30.77 M -> 33.14 M (the flags
// spilled); the column's twin flag at the resolve in the record (a 40-byte record; the call's
// test skipped for columns never paired): arm-wall 29.51 M -> 29.57 M, ur5-circle 34.56 M ->
// 34.09 M. Measured and left: arm-wall's addLogicalRowChange misses its cursor on 44 of ~46
// calls a sample (32 appends of new (pos, logical) pairs to the open batch, 11 merges by hash),
// ~110 instructions each (4.8 k a sample); ur5-circle's 297 of 336 hit it inline. Skipping the
// d_j update while the duals are stale (computeDual overwrites d before any read) would touch
// only 6.9 k of arm-wall's 130.8 k d-path entries (0 on ur5-circle): not done.
void Simplex::setCoefficientList(int id, int count, const int* entries, const double* values) {
  Impl& impl = *impl_;
  detail::checkCoefficientListArguments("lp::Simplex::setCoefficientList", id,
                                        static_cast<int>(impl.coefficientLists.size()), count,
                                        entries, values);
  const Impl::CoefficientList& list = impl.coefficientLists[static_cast<std::size_t>(id)];
  if (!list.resolved)
    throw std::invalid_argument("lp::Simplex::setCoefficientList: list " + std::to_string(id) +
                                " has entries outside the loaded model's sparsity pattern");
  const unsigned size = static_cast<unsigned>(list.rows.size());
  detail::SimplexCore& s = impl.core;
  detail::SplitTwins& twins = impl.twins;
  detail::BasisFactor& factor = s.factor;
  const Impl::CoefficientList::Resolved* __restrict record = list.resolvedEntries.data();
  double* __restrict modelValue = impl.model.A.value.data();
  double* aValue = s.lp.aValue.data();  // not restrict: breakIfChanged reads it
  double* __restrict arValue = s.lp.arValue.data();
  const int* __restrict basisPos = s.basis.basisPos.data();
  const double* __restrict workCost = s.workCost.data();
  double* __restrict d = s.basis.d.data();
  const VarStatus* __restrict status = s.basis.status.data();
  const double* __restrict tolD = s.lp.tolD.data();
  for (int k = 0; k < count; ++k) {
    const int e = entries[k];
    const double v = values[k];
    if (static_cast<unsigned>(e) >= size)
      detail::throwListEntry("lp::Simplex::setCoefficientList", id, e, static_cast<int>(size));
    const Impl::CoefficientList::Resolved r = record[e];
    const int p = r.p, j = r.col, logical = r.logical;
    if (!std::isfinite(v)) checkCoefficient(impl.model, s, list.rows[e], j, v);
    modelValue[p] = v;
    const double scaled = v * r.rowScale * r.colScale;  // v * rowScale[i] * colScale[j]
    const double delta = scaled - aValue[p];
    aValue[p] = scaled;  // ScaledLp::setEntry
    arValue[r.csr] = scaled;
    if (twins.paired(j)) twins.breakIfChanged(j, p);
    const int posJ = basisPos[j], posLogical = basisPos[logical];
    if (posJ >= 0 && s.factorValid && posLogical >= 0 && workCost[logical] == 0.0) {
      factor.addLogicalRowChange(posJ, posLogical, delta);
    } else if (posJ >= 0) {
      s.factorValid = false;
      s.basis.duals = detail::DualKnowledge::kStale;
    } else {
      const double yi = posLogical >= 0 ? 0.0 : d[logical] - workCost[logical];
      const double dj = d[j] - delta * yi;
      d[j] = dj;
      if (detail::dualInfeasibleAt(status[j], dj, tolD[j])) s.basis.dualsMayBeInfeasible();
    }
  }
}

void Simplex::setBasis(const Basis& basis) {
  detail::SimplexCore& s = impl_->core;
  if (basis.empty()) {
    s.slackBasis();
    return;
  }
  const int m = s.lp.m, n = s.lp.n, N = s.lp.N;
  if (static_cast<int>(basis.colStatus.size()) != n || static_cast<int>(basis.rowStatus.size()) != m)
    throw std::invalid_argument("lp::Simplex::setBasis: basis has " +
                                std::to_string(basis.colStatus.size()) + " column and " +
                                std::to_string(basis.rowStatus.size()) +
                                " row statuses, expected " + std::to_string(n) + " and " +
                                std::to_string(m));
  detail::BasisState& b = s.basis;
  for (int j = 0; j < N; ++j) {
    b.status[j] = j < n ? basis.colStatus[j] : basis.rowStatus[j - n];
    b.basisPos[j] = -1;
  }
  // Basic variables in index order; repairAndFactor fixes a wrong count or singularity.
  int k = 0;
  for (int j = 0; j < N; ++j)
    if (b.status[j] == VarStatus::kBasic) {
      if (k < m) {
        b.basicVar[k] = j;
        b.basisPos[j] = k;
        ++k;
      } else {
        b.status[j] = VarStatus::kAtLower;  // surplus basic: made non-basic
      }
    }
  for (; k < m; ++k) b.basicVar[k] = -1;  // missing basics: filled by repair
  for (int j = 0; j < N; ++j)
    if (!b.isBasic(j)) s.placeNonbasic(j);
  s.dualPricing.resetWeights();
  b.nonzeroNonbasicValid = false;
  s.factorValid = false;
  b.duals = detail::DualKnowledge::kStale;
  b.coldStart = false;
}

// No clock read here (issue 20): two steady_clock::now() calls cost ~26 ns of CPU each on this
// VM (kvm-clock), ~7 % of the horizon LP's 0.77 µs median sample. The time limit's clock starts
// in run() when the solve leaves the zero-pivot path (SimplexCore::startClock); solve() times
// itself for Result::solveSeconds, as the GLPK and CLP adapters do.
Status Simplex::solveInPlace(double* objective, int* iterations) {
  Impl& impl = *impl_;
  // No J* asked for: computePrimal leaves out the basics' objective sum (SimplexCore.h).
  impl.core.sumBasicObjective = objective != nullptr;
  impl.lastStatus = impl.run();
  if (objective) *objective = impl.lastStatus == Status::kOptimal ? impl.objectiveValue() : 0.0;
  if (iterations) *iterations = impl.core.iterations;
  return impl.lastStatus;
}

Result Simplex::solve() {
  const auto t0 = std::chrono::steady_clock::now();
  impl_->core.sumBasicObjective = true;  // fillResult reports J*
  impl_->lastStatus = impl_->run();
  impl_->lastSolveSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  Result r;
  impl_->fillResult(r);
  return r;
}

double Simplex::primalValue(int j) const {
  const Impl& impl = *impl_;
  if (j < 0 || j >= impl.core.lp.n)
    throw std::invalid_argument("lp::Simplex::primalValue: column " + std::to_string(j) +
                                " outside 0.." + std::to_string(impl.core.lp.n - 1));
  return impl.userValue(j);
}

}  // namespace lp
