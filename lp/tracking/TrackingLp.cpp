#include "lp/tracking/TrackingLp.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace lp {

TrackingFormulation parseTrackingFormulation(const std::string& name) {
  if (name == "standard") return TrackingFormulation::kStandard;
  if (name == "compact") return TrackingFormulation::kCompact;
  throw std::invalid_argument("tracking LP formulation '" + name +
                              "' is not known (expected 'standard' or 'compact')");
}

const char* toString(TrackingFormulation formulation) {
  return formulation == TrackingFormulation::kStandard ? "standard" : "compact";
}

int trackingNumCols(TrackingFormulation formulation, int numStates, int numInputs) {
  return formulation == TrackingFormulation::kStandard ? 4 * numStates + 2 * numInputs
                                                       : 2 * numStates + numInputs;
}

int trackingNumRows(TrackingFormulation formulation, int numStates, int numInputs) {
  return formulation == TrackingFormulation::kStandard ? 3 * numStates + numInputs : numStates;
}

namespace {

// Tie-break tolerances (see the header): a one-sided slope of J along u_j is zero when it is at
// most kSlopeZero times the largest slope the weighted rows could give; a residual is at a kink
// when it is within kKinkTolerance·(1 + |p_i| + |x_t,i|) of zero — well above the rounding of a
// basic solution (~1e-16 relative) and far below any tracking error we report.
constexpr double kSlopeZero = 1e-12;
constexpr double kKinkTolerance = 1e-11;

double micros(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

// Whether a[0..n) and b[0..n) are all finite, without a branch per entry (the per-sample input
// check): v − v is +0 for finite v and NaN for ±inf and NaN, so each sum stays 0 exactly when all
// are finite. Four independent sums keep the adds from waiting on each other.
bool allFinite(const double* a, const double* b, int n) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  int i = 0;
  for (; i + 1 < n; i += 2) {
    s0 += a[i] - a[i];
    s1 += b[i] - b[i];
    s2 += a[i + 1] - a[i + 1];
    s3 += b[i + 1] - b[i + 1];
  }
  for (; i < n; ++i) s0 += (a[i] - a[i]) + (b[i] - b[i]);
  return (s0 + s1) + (s2 + s3) == 0.0;
}

void requireSize(const Eigen::VectorXd& v, Eigen::Index size, const char* what) {
  if (v.size() != size) {
    std::ostringstream os;
    os << "TrackingLp: " << what << " must have " << size << " entries, got " << v.size();
    throw std::invalid_argument(os.str());
  }
}

void requireNoNan(const Eigen::VectorXd& v, const char* what) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (std::isnan(v[i])) {
      std::ostringstream os;
      os << "TrackingLp: " << what << " entry " << i << " is NaN";
      throw std::invalid_argument(os.str());
    }
}

// The bounds as every solver reads them (lp::solverBound): magnitudes from 1e20 on are ±∞.
Eigen::VectorXd asSolverBounds(const Eigen::VectorXd& v) {
  return v.unaryExpr([](double b) { return solverBound(b); });
}

// The input-bound limit of the header's bound policy.
void requireCarriedInputBounds(const Eigen::VectorXd& bounds, const char* what) {
  for (Eigen::Index j = 0; j < bounds.size(); ++j)
    if (!inputBoundCarried(bounds[j])) {
      std::ostringstream os;
      os << "TrackingLp: " << what << " entry " << j << " is " << bounds[j]
         << ": finite input bounds must lie within +-" << kMaxFiniteInputBound
         << " (input units; beyond it u loses ~|bound| * 1e-16 in the standard form and in GLPK), "
            "and magnitudes from "
         << kInfiniteBound << " on mean no bound";
      throw std::invalid_argument(os.str());
    }
}

void requireOrdered(const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, const char* what) {
  for (Eigen::Index i = 0; i < lo.size(); ++i)
    if (badSolverBoundPair(lo[i], hi[i])) {
      std::ostringstream os;
      os << "TrackingLp: " << what << " entry " << i << " has lower " << lo[i] << " and upper "
         << hi[i] << " (expected lower <= upper, lower < 1e20, upper > -1e20: magnitudes from "
                     "1e20 on are infinite)";
      throw std::invalid_argument(os.str());
    }
}

}  // namespace

struct TrackingLp::Impl {
  TrackingFormulation formulation;
  int n = 0, r = 0;
  Eigen::SparseMatrix<double> delta;  // compressed, column-major; values = current Δ
  Eigen::VectorXd w, alpha, beta, theta, lambda;  // bounds as solvers read them (solverBound)
  // Standard form: ũ = u − shift, shift_j = α_j (the report's form), or 0 when α_j = −∞ (then ũ
  // is free instead of ≥ 0; see the header's bound policy).
  Eigen::VectorXd shift;
  Model model;
  std::unique_ptr<Solver> solver;
  bool warm = true;
  bool reportObjective = true;  // spec.reportObjective
  SolverOptions options;  // the solver's: spec.solverOptions with prepareWarmStart = warm

  // For each stored entry k of Δ (storage order): index into model.A.value of its LP coefficient
  // (−Δ_ij in the u / ũ column).
  std::vector<int> deltaSlot;
  std::vector<int> deltaRow;  // row i of entry k
  // Standard form only: Δ α (n), part of the prediction rows' right-hand side.
  Eigen::VectorXd deltaAlpha;
  // Rows that Δ touches (sorted, unique): the only states u can move.
  std::vector<int> touchedRows;
  std::vector<char> rowTouched;  // n flags, 1 for the rows in touchedRows
  // Compact form, state boxes: openBox[i] = 1 when state i is untouched by Δ and e±_i hold
  // [0, ∞) in `model` and in the solver (then, while p_i stays inside [θ_i, λ_i], nothing is to
  // be done for it); closedStates lists the others in increasing order (rebuilt when stale).
  std::vector<char> openBox;
  std::vector<int> closedStates;
  bool closedStatesStale = false;
  // max θ_i and min λ_i over the untouched states (−∞ / +∞ when there are none): p inside
  // [untouchedThetaMax, untouchedLambdaMin] means every untouched state is inside its bounds.
  double untouchedThetaMax = -kInf, untouchedLambdaMin = kInf;
  void updateStateBox(int i, const double* pv, const double* tv);  // e± bounds of state i
  // Standard form: maximal segments [a, b) of states with finite θ (λ): their bound rows are
  // the equalities updated per sample; the other bound rows stay free.
  std::vector<std::pair<int, int>> thetaSegments, lambdaSegments;
  // Work for the tie-break: x̂ on touched rows (other entries unused).
  Eigen::VectorXd xhat;
  Eigen::VectorXd uPrev;  // last returned input (hold-last-input on failure)

  int uCol(int j) const { return 2 * n + j; }  // u (compact) or ũ (standard)

  // The solver's data may differ from `model` after a setter threw (the model already holds
  // the values of a whole run, the solver only those before the bad entry): then the next
  // update sends every value instead of only the changed ones.
  bool solverOutOfSync = false;

  // Rows [begin, end), equalities in `model` that stay equalities, get [v, v] with v = rhs(i).
  // Only rows whose value changed are written, into `model` and, as maximal runs of consecutive
  // changed rows, through the solver's batched setter (one call per run: for the chain every
  // row changes, so one call). O(end − begin), no allocation.
  template <class Rhs>
  void updateEqualityRows(int begin, int end, Rhs rhs);
  void sendRows(int first, int count) {
    solver->setRowBoundsRange(first, count, model.rowLower.data() + first,
                              model.rowUpper.data() + first);
  }
  void setCol(int j, double lo, double up) {
    if (!solverOutOfSync && model.colLower[j] == lo && model.colUpper[j] == up) return;
    model.colLower[j] = lo;
    model.colUpper[j] = up;
    solver->setColBounds(j, lo, up);
  }

  void build();
  void updateData(const Eigen::VectorXd& p, const Eigen::VectorXd& target);
  void writeData(const Eigen::VectorXd& p, const Eigen::VectorXd& target);  // updateData's body
  void recomputeDeltaAlpha();
  void applyDeltaValues(const double* values);
  void tieBreak(const Eigen::VectorXd& p, const Eigen::VectorXd& target, Eigen::VectorXd* u);
};

void TrackingLp::Impl::recomputeDeltaAlpha() {
  deltaAlpha.setZero();
  for (int j = 0; j < r; ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(delta, j); it; ++it)
      deltaAlpha[it.row()] += it.value() * shift[j];
}

void TrackingLp::Impl::build() {
  const bool standard = formulation == TrackingFormulation::kStandard;
  const int numRows = trackingNumRows(formulation, n, r);
  model = Model{};
  model.name = standard ? "tracking_standard" : "tracking_compact";
  // Every row starts as an equality at 0 (or free where a bound is infinite); solve() writes the
  // sample's data before the first solve.
  for (int i = 0; i < numRows; ++i) model.addRow(0.0, 0.0);
  if (standard) {
    for (int i = 0; i < n; ++i) {
      if (!std::isfinite(theta[i])) {
        model.rowLower[n + i] = -kInf;
        model.rowUpper[n + i] = kInf;
      }
      if (!std::isfinite(lambda[i])) {
        model.rowLower[2 * n + i] = -kInf;
        model.rowUpper[2 * n + i] = kInf;
      }
    }
    for (int j = 0; j < r; ++j) {
      const double range = beta[j] - shift[j];
      model.rowLower[3 * n + j] = std::isfinite(range) ? range : -kInf;
      model.rowUpper[3 * n + j] = std::isfinite(range) ? range : kInf;
    }
  }
  // Column entries of the u / ũ columns, from Δ (−Δ_ij in prediction row i).
  std::vector<std::vector<int>> uRows(r);
  std::vector<std::vector<double>> uVals(r);
  for (int j = 0; j < r; ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(delta, j); it; ++it) {
      uRows[j].push_back(static_cast<int>(it.row()));
      uVals[j].push_back(-it.value());
    }
  if (standard) {
    // x⁺: +1 in the prediction, lower and upper rows; x⁻: −1 in the same rows.
    for (int i = 0; i < n; ++i)
      model.addColumn(w[i], 0.0, kInf, {i, n + i, 2 * n + i}, {1.0, 1.0, 1.0});
    for (int i = 0; i < n; ++i)
      model.addColumn(w[i], 0.0, kInf, {i, n + i, 2 * n + i}, {-1.0, -1.0, -1.0});
    for (int j = 0; j < r; ++j) {
      uRows[j].push_back(3 * n + j);
      uVals[j].push_back(1.0);
      model.addColumn(0.0, std::isfinite(alpha[j]) ? 0.0 : -kInf, kInf, uRows[j], uVals[j]);  // ũ
    }
    for (int i = 0; i < n; ++i) model.addColumn(0.0, 0.0, kInf, {2 * n + i}, {1.0});   // xs⁺
    for (int i = 0; i < n; ++i) model.addColumn(0.0, 0.0, kInf, {n + i}, {-1.0});      // xs⁻
    for (int j = 0; j < r; ++j) model.addColumn(0.0, 0.0, kInf, {3 * n + j}, {1.0});   // us⁺
  } else {
    for (int i = 0; i < n; ++i) model.addColumn(w[i], 0.0, kInf, {i}, {1.0});   // e⁺
    for (int i = 0; i < n; ++i) model.addColumn(w[i], 0.0, kInf, {i}, {-1.0});  // e⁻
    for (int j = 0; j < r; ++j) model.addColumn(0.0, alpha[j], beta[j], uRows[j], uVals[j]);
  }
  deltaSlot.clear();
  deltaRow.clear();
  for (int j = 0; j < r; ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(delta, j); it; ++it) {
      deltaSlot.push_back(model.A.find(static_cast<int>(it.row()), uCol(j)));
      deltaRow.push_back(static_cast<int>(it.row()));
    }
  touchedRows = deltaRow;
  std::sort(touchedRows.begin(), touchedRows.end());
  touchedRows.erase(std::unique(touchedRows.begin(), touchedRows.end()), touchedRows.end());
  rowTouched.assign(n, 0);
  for (int i : touchedRows) rowTouched[i] = 1;
  openBox.assign(n, 0);
  closedStates.clear();
  closedStates.reserve(n);
  for (int i = 0; i < n; ++i) {
    openBox[i] = !standard && !rowTouched[i];  // e± are built with [0, ∞)
    if (!openBox[i]) closedStates.push_back(i);
  }
  closedStatesStale = false;
  untouchedThetaMax = -kInf;
  untouchedLambdaMin = kInf;
  for (int i = 0; i < n; ++i)
    if (!rowTouched[i]) {
      untouchedThetaMax = std::max(untouchedThetaMax, theta[i]);
      untouchedLambdaMin = std::min(untouchedLambdaMin, lambda[i]);
    }
  auto finiteSegments = [this](const Eigen::VectorXd& bound) {
    std::vector<std::pair<int, int>> segments;
    for (int a = 0; a < n;) {
      if (!std::isfinite(bound[a])) {
        ++a;
        continue;
      }
      int b = a + 1;
      while (b < n && std::isfinite(bound[b])) ++b;
      segments.emplace_back(a, b);
      a = b;
    }
    return segments;
  };
  thetaSegments = finiteSegments(theta);
  lambdaSegments = finiteSegments(lambda);
  deltaAlpha = Eigen::VectorXd::Zero(n);
  if (standard) recomputeDeltaAlpha();
  xhat = Eigen::VectorXd::Zero(n);
  uPrev = Eigen::VectorXd::Zero(r);
  for (int j = 0; j < r; ++j) uPrev[j] = std::clamp(0.0, alpha[j], beta[j]);
  model.validate();
}

void TrackingLp::Impl::applyDeltaValues(const double* values) {
  double* stored = delta.valuePtr();
  bool changed = false;
  for (std::size_t k = 0; k < deltaSlot.size(); ++k) {
    if (!std::isfinite(values[k])) {
      std::ostringstream os;
      os << "TrackingLp::setDelta: entry " << k << " (row " << deltaRow[k] << ") is " << values[k];
      throw std::invalid_argument(os.str());
    }
  }
  int k = 0;
  for (int j = 0; j < r; ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(delta, j); it; ++it, ++k) {
      if (stored[k] == values[k]) continue;
      stored[k] = values[k];
      model.A.value[deltaSlot[k]] = -values[k];
      solver->setCoefficient(deltaRow[k], uCol(j), -values[k]);
      changed = true;
    }
  if (changed && formulation == TrackingFormulation::kStandard) recomputeDeltaAlpha();
}

template <class Rhs>
void TrackingLp::Impl::updateEqualityRows(int begin, int end, Rhs rhs) {
  double* lower = model.rowLower.data();
  double* upper = model.rowUpper.data();
  if (solverOutOfSync) {  // resend everything
    for (int i = begin; i < end; ++i) lower[i] = upper[i] = rhs(i);
    if (end > begin) sendRows(begin, end - begin);
    return;
  }
  int runStart = -1;  // first row of the current run of changed rows, or -1
  for (int i = begin; i < end; ++i) {
    const double v = rhs(i);
    if (lower[i] == v) {  // upper[i] == lower[i]: these rows are always equalities
      if (runStart >= 0) {
        sendRows(runStart, i - runStart);
        runStart = -1;
      }
      continue;
    }
    lower[i] = v;
    upper[i] = v;
    if (runStart < 0) runStart = i;
  }
  if (runStart >= 0) sendRows(runStart, end - runStart);
}

void TrackingLp::Impl::updateStateBox(int i, const double* pv, const double* tv) {
  const char wasOpen = openBox[i];
  if (!rowTouched[i] && theta[i] <= pv[i] && pv[i] <= lambda[i]) {
    // x̂_i = p_i whatever u is, and it satisfies its bounds: the state-bound boxes cannot be
    // active, so e± keep (or get back) [0, ∞) (header: per-sample cost).
    setCol(i, 0.0, kInf);
    setCol(n + i, 0.0, kInf);
    openBox[i] = 1;
  } else {
    // e⁺ − e⁻ ranges over exactly [θ − x_t, λ − x_t] (header); max(0, ±inf) keeps infinities.
    setCol(i, std::max(0.0, theta[i] - tv[i]), std::max(0.0, lambda[i] - tv[i]));
    setCol(n + i, std::max(0.0, tv[i] - lambda[i]), std::max(0.0, tv[i] - theta[i]));
    openBox[i] = 0;
  }
  if (openBox[i] != wasOpen) closedStatesStale = true;
}

void TrackingLp::Impl::updateData(const Eigen::VectorXd& p, const Eigen::VectorXd& target) {
  try {
    writeData(p, target);
  } catch (...) {
    solverOutOfSync = true;  // a setter threw part-way (bad data): resend everything next time
    throw;
  }
  solverOutOfSync = false;
}

void TrackingLp::Impl::writeData(const Eigen::VectorXd& p, const Eigen::VectorXd& target) {
  const double* pv = p.data();
  const double* tv = target.data();
  if (formulation == TrackingFormulation::kStandard) {
    const double* da = deltaAlpha.data();
    const double* th = theta.data();
    const double* la = lambda.data();
    updateEqualityRows(0, n, [&](int i) { return pv[i] - tv[i] + da[i]; });
    // Rows of infinite state bounds stay free and are never written: only the segments of
    // finite bounds are updated.
    for (const auto& [a, b] : thetaSegments)
      updateEqualityRows(n + a, n + b, [&](int i) { return th[i - n] - tv[i - n]; });
    for (const auto& [a, b] : lambdaSegments)
      updateEqualityRows(2 * n + a, 2 * n + b,
                         [&](int i) { return la[i - 2 * n] - tv[i - 2 * n]; });
    return;
  }
  double pMin = kInf, pMax = -kInf;  // range of p, for the state-box fast path below
  updateEqualityRows(0, n, [&](int i) {
    const double pi = pv[i];
    pMin = std::min(pMin, pi);
    pMax = std::max(pMax, pi);
    return pi - tv[i];
  });
  if (!solverOutOfSync && untouchedThetaMax <= pMin && pMax <= untouchedLambdaMin) {
    // Every untouched state with open boxes stays inside its bounds (p lies within
    // [max θ, min λ] of the untouched states): only the other states need their boxes
    // recomputed. (The chain: one state, x_n.)
    for (int i : closedStates) updateStateBox(i, pv, tv);
  } else {
    for (int i = 0; i < n; ++i) {
      if (openBox[i] && theta[i] <= pv[i] && pv[i] <= lambda[i] && !solverOutOfSync) continue;
      updateStateBox(i, pv, tv);
    }
  }
  if (closedStatesStale) {
    closedStates.clear();  // capacity n reserved at build: no allocation
    for (int i = 0; i < n; ++i)
      if (!openBox[i]) closedStates.push_back(i);
    closedStatesStale = false;
  }
}

void TrackingLp::Impl::tieBreak(const Eigen::VectorXd& p, const Eigen::VectorXd& target,
                                Eigen::VectorXd* u) {
  for (int i : touchedRows) xhat[i] = p[i];
  for (int j = 0; j < r; ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(delta, j); it; ++it)
      xhat[it.row()] += it.value() * (*u)[j];
  for (int j = 0; j < r; ++j) {
    const double goal = std::clamp(0.0, alpha[j], beta[j]);
    const double uj = (*u)[j];
    if (uj == goal) continue;
    const double dir = goal > uj ? 1.0 : -1.0;
    double step = std::abs(goal - uj);
    double slope = 0.0, slopeScale = 0.0;
    for (Eigen::SparseMatrix<double>::InnerIterator it(delta, j); it; ++it) {
      const double a = it.value() * dir;  // change of x̂_i per unit step
      if (a == 0.0) continue;
      const int i = static_cast<int>(it.row());
      if (w[i] > 0.0) {
        const double res = xhat[i] - target[i];
        const double kink = kKinkTolerance * (1.0 + std::abs(p[i]) + std::abs(target[i]));
        slopeScale += w[i] * std::abs(a);
        if (std::abs(res) <= kink) {
          slope += w[i] * std::abs(a);  // leaving a kink always costs
        } else {
          const double s = res > 0.0 ? a : -a;  // d|res|/dstep
          slope += w[i] * s;
          if (s < 0.0) step = std::min(step, std::abs(res) / std::abs(a));  // next kink
        }
      }
      if (a > 0.0 && std::isfinite(lambda[i])) step = std::min(step, (lambda[i] - xhat[i]) / a);
      if (a < 0.0 && std::isfinite(theta[i])) step = std::min(step, (theta[i] - xhat[i]) / a);
    }
    if (std::abs(slope) > kSlopeZero * slopeScale || !(step > 0.0)) continue;
    const double moved = std::clamp(uj + dir * step, alpha[j], beta[j]);
    const double du = moved - uj;
    (*u)[j] = moved;
    for (Eigen::SparseMatrix<double>::InnerIterator it(delta, j); it; ++it)
      xhat[it.row()] += it.value() * du;
  }
}

TrackingLp::TrackingLp(const TrackingLpSpec& spec, std::unique_ptr<Solver> solver)
    : impl_(std::make_unique<Impl>()) {
  if (!solver) throw std::invalid_argument("TrackingLp: solver must not be null");
  const Eigen::Index n = spec.delta.rows(), r = spec.delta.cols();
  if (n < 1 || r < 1) {
    std::ostringstream os;
    os << "TrackingLp: delta must be n x r with n, r >= 1, got " << n << " x " << r;
    throw std::invalid_argument(os.str());
  }
  requireSize(spec.weights, n, "weights");
  requireSize(spec.uLower, r, "uLower");
  requireSize(spec.uUpper, r, "uUpper");
  requireSize(spec.xLower, n, "xLower");
  requireSize(spec.xUpper, n, "xUpper");
  for (Eigen::Index i = 0; i < n; ++i)
    if (!(spec.weights[i] >= 0.0 && spec.weights[i] <= kMaxObjectiveWeight)) {
      std::ostringstream os;
      os << "TrackingLp: weights entry " << i << " is " << spec.weights[i] << " (expected 0 .. "
         << kMaxObjectiveWeight << ")";
      throw std::invalid_argument(os.str());
    }
  requireNoNan(spec.uLower, "uLower");
  requireNoNan(spec.uUpper, "uUpper");
  requireNoNan(spec.xLower, "xLower");
  requireNoNan(spec.xUpper, "xUpper");
  requireOrdered(spec.uLower, spec.uUpper, "input bounds (uLower, uUpper)");
  requireOrdered(spec.xLower, spec.xUpper, "state bounds (xLower, xUpper)");
  requireCarriedInputBounds(spec.uLower, "uLower");
  requireCarriedInputBounds(spec.uUpper, "uUpper");
  Impl& d = *impl_;
  d.formulation = spec.formulation;
  d.n = static_cast<int>(n);
  d.r = static_cast<int>(r);
  d.delta = spec.delta;
  d.delta.makeCompressed();
  for (Eigen::Index k = 0; k < d.delta.nonZeros(); ++k)
    if (!std::isfinite(d.delta.valuePtr()[k]))
      throw std::invalid_argument("TrackingLp: delta has a non-finite entry");
  d.w = spec.weights;
  d.alpha = asSolverBounds(spec.uLower);
  d.beta = asSolverBounds(spec.uUpper);
  d.theta = asSolverBounds(spec.xLower);
  d.lambda = asSolverBounds(spec.xUpper);
  d.shift = d.alpha.unaryExpr([](double a) { return std::isfinite(a) ? a : 0.0; });
  d.solver = std::move(solver);
  d.reportObjective = spec.reportObjective;
  d.options = spec.solverOptions;
  d.options.prepareWarmStart = d.warm;
  d.build();
  d.solver->setOptions(d.options);
  d.solver->load(d.model);
}

TrackingLp::~TrackingLp() = default;

TrackingFormulation TrackingLp::formulation() const { return impl_->formulation; }
int TrackingLp::numStates() const { return impl_->n; }
int TrackingLp::numInputs() const { return impl_->r; }
int TrackingLp::numCols() const { return impl_->model.numCols(); }
int TrackingLp::numRows() const { return impl_->model.numRows(); }
void TrackingLp::setWarmStart(bool warm) {
  // A cold sequence never warm-starts, so the first-solve clean-up for warm starts is wasted.
  impl_->warm = warm;
  impl_->options.prepareWarmStart = warm;
  impl_->solver->setOptions(impl_->options);
}
bool TrackingLp::warmStart() const { return impl_->warm; }
void TrackingLp::setIterationLimit(int limit) {
  if (limit < 0)
    throw std::invalid_argument("TrackingLp::setIterationLimit: limit must be >= 0, got " +
                                std::to_string(limit));
  impl_->options.iterationLimit = limit;
  impl_->solver->setOptions(impl_->options);
}
void TrackingLp::setTimeLimit(double seconds) {
  if (!(seconds > 0.0))
    throw std::invalid_argument("TrackingLp::setTimeLimit: seconds must be > 0, got " + std::to_string(seconds));
  impl_->options.timeLimitSeconds = seconds;
  impl_->solver->setOptions(impl_->options);
}
void TrackingLp::setInterrupt(const volatile std::sig_atomic_t* flag) {
  impl_->options.interrupt = flag;
  impl_->solver->setOptions(impl_->options);
}
const Model& TrackingLp::model() const { return impl_->model; }
TrackingLpSpec TrackingLp::spec() const {
  const Impl& d = *impl_;
  TrackingLpSpec s;
  s.formulation = d.formulation;
  s.delta = d.delta;
  s.weights = d.w;
  s.uLower = d.alpha;
  s.uUpper = d.beta;
  s.xLower = d.theta;
  s.xUpper = d.lambda;
  s.solverOptions = d.options;
  s.reportObjective = d.reportObjective;
  return s;
}
Solver& TrackingLp::solver() { return *impl_->solver; }
const Solver& TrackingLp::solver() const { return *impl_->solver; }

void TrackingLp::setDelta(const Eigen::SparseMatrix<double>& delta) {
  const Impl& d = *impl_;
  bool same = delta.rows() == d.delta.rows() && delta.cols() == d.delta.cols() &&
              delta.isCompressed() && delta.nonZeros() == d.delta.nonZeros();
  if (same) {
    same = std::equal(d.delta.outerIndexPtr(), d.delta.outerIndexPtr() + d.r + 1,
                      delta.outerIndexPtr()) &&
           std::equal(d.delta.innerIndexPtr(), d.delta.innerIndexPtr() + d.delta.nonZeros(),
                      delta.innerIndexPtr());
  }
  if (!same) {
    std::ostringstream os;
    os << "TrackingLp::setDelta: delta must be compressed with the construction pattern ("
       << d.delta.rows() << " x " << d.delta.cols() << ", " << d.delta.nonZeros()
       << " stored entries), got " << delta.rows() << " x " << delta.cols() << " with "
       << delta.nonZeros();
    throw std::invalid_argument(os.str());
  }
  impl_->applyDeltaValues(delta.valuePtr());
}

void TrackingLp::setDeltaValues(const double* values) { impl_->applyDeltaValues(values); }

TrackingSolution TrackingLp::solve(const Eigen::VectorXd& p, const Eigen::VectorXd& target,
                                   Eigen::VectorXd* u) {
  Impl& d = *impl_;
  requireSize(p, d.n, "free response p");
  requireSize(target, d.n, "target x_t");
  if (!allFinite(p.data(), target.data(), d.n))
    for (int i = 0; i < d.n; ++i)
      if (!std::isfinite(p[i]) || !std::isfinite(target[i])) {
        std::ostringstream os;
        os << "TrackingLp::solve: state " << i << " has p = " << p[i] << ", x_t = " << target[i]
           << " (expected finite values)";
        throw std::invalid_argument(os.str());
      }
  if (u->size() != d.r) u->resize(d.r);
  TrackingSolution out;
  const auto tu = std::chrono::steady_clock::now();
  d.updateData(p, target);
  out.updateMicros = micros(tu, std::chrono::steady_clock::now());

  if (!d.warm) {
    const auto t0 = std::chrono::steady_clock::now();
    d.solver->load(d.model);
    d.solver->setBasis(Basis{});
    out.loadMicros = micros(t0, std::chrono::steady_clock::now());
  }
  double objective = std::numeric_limits<double>::quiet_NaN();
  int iterations = 0;
  const auto t0 = std::chrono::steady_clock::now();
  out.status = d.solver->solveInPlace(d.reportObjective ? &objective : nullptr, &iterations);
  const auto t1 = std::chrono::steady_clock::now();
  out.solveMicros = micros(t0, t1);
  out.iterations = iterations;
  out.objective = objective;

  if (out.status != Status::kOptimal) {
    for (int j = 0; j < d.r; ++j) (*u)[j] = std::clamp(d.uPrev[j], d.alpha[j], d.beta[j]);
    d.solver->setBasis(Basis{});  // recover: next sample starts from the slack basis
    return out;
  }
  const bool standard = d.formulation == TrackingFormulation::kStandard;
  for (int j = 0; j < d.r; ++j) {
    double uj = d.solver->primalValue(d.uCol(j));
    if (standard) {
      // ũ + us⁺ = β − α: read u from whichever of the two is smaller (the one at or near its
      // bound 0), so a saturated input is exactly α or β instead of α + (β − α) rounded.
      const double slack = std::isfinite(d.beta[j])
                               ? d.solver->primalValue(4 * d.n + d.r + j)  // us⁺
                               : kInf;
      uj = slack < uj ? d.beta[j] - slack : uj + d.shift[j];
    }
    const double clipped = std::clamp(uj, d.alpha[j], d.beta[j]);
    out.inputBoundViolation = std::max(out.inputBoundViolation, std::abs(uj - clipped));
    (*u)[j] = clipped;
    d.uPrev[j] = clipped;  // LP vertex, before the tie-break (uPrev is overwritten below)
  }
  d.tieBreak(p, target, u);
  for (int j = 0; j < d.r; ++j) {
    out.tieBreakShift = std::max(out.tieBreakShift, std::abs((*u)[j] - d.uPrev[j]));
    d.uPrev[j] = (*u)[j];
  }
  return out;
}

}  // namespace lp
