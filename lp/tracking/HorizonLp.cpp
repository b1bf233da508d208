#include "lp/tracking/HorizonLp.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "lp/tracking/HorizonLayout.h"
#include "lp/tracking/TrackingLp.h"  // kMaxObjectiveWeight

namespace lp {

namespace {

using It = Eigen::SparseMatrix<double>::InnerIterator;

double micros(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

[[noreturn]] void fail(const std::string& what) {
  throw std::invalid_argument("HorizonLp: " + what);
}

void requireSize(Eigen::Index actual, Eigen::Index expected, const char* what) {
  if (actual != expected) {
    std::ostringstream os;
    os << what << " must have " << expected << " entries, got " << actual;
    fail(os.str());
  }
}

// True iff every entry is finite: x·0 is 0 for a finite x and NaN for ±∞ or NaN, so the sum is
// 0 exactly when all are finite (one vectorisable pass; Eigen's allFinite was ~10 instructions
// an entry on the 200 targets of the arm's horizon, per sample).
// Four partial sums (the predicate does not depend on the order: a NaN stays NaN, ±0 sums to
// ±0), so that the loop is not one chain of dependent additions.
bool allFinite(const double* __restrict v, Eigen::Index size) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  Eigen::Index k = 0;
  for (; k + 4 <= size; k += 4) {
    s0 += v[k] * 0.0;
    s1 += v[k + 1] * 0.0;
    s2 += v[k + 2] * 0.0;
    s3 += v[k + 3] * 0.0;
  }
  for (; k < size; ++k) s0 += v[k] * 0.0;
  return (s0 + s1) + (s2 + s3) == 0.0;
}

void requireFinite(const Eigen::Ref<const Eigen::MatrixXd>& v, const char* what) {
  if (v.outerStride() == v.rows() ? allFinite(v.data(), v.size()) : v.allFinite()) return;
  for (Eigen::Index j = 0; j < v.cols(); ++j)
    for (Eigen::Index i = 0; i < v.rows(); ++i)
      if (!std::isfinite(v(i, j))) {
        std::ostringstream os;
        os << what << " entry (" << i << ", " << j << ") is " << v(i, j)
           << " (expected a finite value)";
        fail(os.str());
      }
}

void requireWeights(const Eigen::VectorXd& w, const char* what) {
  for (Eigen::Index i = 0; i < w.size(); ++i)
    if (!(w[i] >= 0.0 && w[i] <= kMaxObjectiveWeight)) {
      std::ostringstream os;
      os << what << " entry " << i << " is " << w[i] << " (expected 0 .. " << kMaxObjectiveWeight << ")";
      fail(os.str());
    }
}

void requireWeight(double w, const char* what) {
  if (!(w >= 0.0 && w <= kMaxObjectiveWeight)) {
    std::ostringstream os;
    os << what << " is " << w << " (expected 0 .. " << kMaxObjectiveWeight << ")";
    fail(os.str());
  }
}

void requireOrdered(const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, const char* what) {
  for (Eigen::Index i = 0; i < lo.size(); ++i)
    if (!(lo[i] <= hi[i]) || lo[i] == kInf || hi[i] == -kInf) {
      std::ostringstream os;
      os << what << " entry " << i << " has lower " << lo[i] << " and upper " << hi[i]
         << " (expected lower <= upper, lower < +inf, upper > -inf)";
      fail(os.str());
    }
}

void requireFinitePattern(const Eigen::SparseMatrix<double>& m, const char* what) {
  for (Eigen::Index k = 0; k < m.nonZeros(); ++k)
    if (!std::isfinite(m.valuePtr()[k])) fail(std::string(what) + " has a non-finite entry");
}

// y = M x for a compressed column-major sparse M (no allocation).
void multiply(const Eigen::SparseMatrix<double>& M, const double* __restrict x, double* __restrict y) {
  std::fill(y, y + M.rows(), 0.0);
  const int* __restrict outer = M.outerIndexPtr();
  const int* __restrict rows = M.innerIndexPtr();
  const double* __restrict values = M.valuePtr();
  const int cols = static_cast<int>(M.outerSize());
  for (int k = 0; k < cols; ++k) {
    const double xk = x[k];
    if (xk == 0.0) continue;
    for (int p = outer[k]; p < outer[k + 1]; ++p) y[rows[p]] += values[p] * xk;
  }
}

// multiply as one pass over M's stored entries, colOf[p] the column of entry p (the same
// products, skipped for a zero x_k as there, added in the same order).
void multiplyFlat(const Eigen::SparseMatrix<double>& M, const int* __restrict colOf,
                  const double* __restrict x, double* __restrict y) {
  std::fill(y, y + M.rows(), 0.0);
  const int* __restrict rows = M.innerIndexPtr();
  const double* __restrict values = M.valuePtr();
  const int nnz = static_cast<int>(M.nonZeros());
  for (int p = 0; p < nnz; ++p) {
    const double xk = x[colOf[p]];
    if (xk != 0.0) y[rows[p]] += values[p] * xk;
  }
}

// The bit pattern of v (kept products compare targets bitwise: 0.0 and −0.0 differ).
inline std::uint64_t bitsOf(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

#if defined(__SSE2__)
// setCol on two adjacent columns c, c + 1 at once (lane 0, lane 1): each lane keeps its held
// pair when both bounds compare equal (so a held −0.0 stays, as setCol leaves it), else takes
// the new pair and marks its column. _mm_cmpeq_pd is ==.
inline void markColPair(int c, __m128d lo, __m128d up, double* __restrict colLo,
                        double* __restrict colUp, char* __restrict colMark) {
  const __m128d heldLo = _mm_loadu_pd(colLo + c), heldUp = _mm_loadu_pd(colUp + c);
  const __m128d same = _mm_and_pd(_mm_cmpeq_pd(heldLo, lo), _mm_cmpeq_pd(heldUp, up));
  const int sameMask = _mm_movemask_pd(same);
  if (sameMask == 3) return;
  _mm_storeu_pd(colLo + c, _mm_or_pd(_mm_and_pd(same, heldLo), _mm_andnot_pd(same, lo)));
  _mm_storeu_pd(colUp + c, _mm_or_pd(_mm_and_pd(same, heldUp), _mm_andnot_pd(same, up)));
  if (!(sameMask & 1)) colMark[c] = 1;
  if (!(sameMask & 2)) colMark[c + 1] = 1;
}

// writeSample's hard-bound error boxes for steps j, j + 1 of one state (t: its target at step j,
// t[stride] at j + 1): e⁺ ∈ [max(0, θ − t), max(0, λ − t)], e⁻ ∈ [max(0, t − λ), max(0, t − θ)]
// into columns plus, plus + 1 and minus, minus + 1. _mm_max_pd(v, 0) is std::max(0.0, v) bit
// for bit: maxpd returns its second operand, +0.0, when v is ±0 or NaN, and v when v > 0; the
// differences are the scalar ones (one rounding each).
inline void errorBoxPair(const double* t, int stride, double th, double la, int plus, int minus,
                         double* __restrict colLo, double* __restrict colUp,
                         char* __restrict colMark) {
  const __m128d tt = _mm_set_pd(t[stride], t[0]);  // lane 0: step j
  const __m128d zero = _mm_setzero_pd(), vth = _mm_set1_pd(th), vla = _mm_set1_pd(la);
  markColPair(plus, _mm_max_pd(_mm_sub_pd(vth, tt), zero), _mm_max_pd(_mm_sub_pd(vla, tt), zero),
              colLo, colUp, colMark);
  markColPair(minus, _mm_max_pd(_mm_sub_pd(tt, vla), zero), _mm_max_pd(_mm_sub_pd(tt, vth), zero),
              colLo, colUp, colMark);
}
#endif

// *out = K with its rounding-noise entries (|K_lm| <= kInputMapNoise · max|K|, header) as exact
// zeros; true when *out changed. No allocation when *out already has K's size.
// The column of each stored entry of a compressed M, in storage order (for multiplyFlat and
// writeSample's G pass).
std::vector<int> storageColumns(const Eigen::SparseMatrix<double>& M) {
  std::vector<int> colOf;
  colOf.reserve(static_cast<std::size_t>(M.nonZeros()));
  for (int i = 0; i < M.outerSize(); ++i)
    for (int p = M.outerIndexPtr()[i]; p < M.outerIndexPtr()[i + 1]; ++p) colOf.push_back(i);
  return colOf;
}

bool copyInputMap(const Eigen::MatrixXd& K, Eigen::MatrixXd* out) {
  const double noise = kInputMapNoise * (K.size() > 0 ? K.cwiseAbs().maxCoeff() : 0.0);
  if (out->rows() != K.rows() || out->cols() != K.cols()) out->resize(K.rows(), K.cols());
  bool changed = false;
  for (Eigen::Index k = 0; k < K.size(); ++k) {
    const double v = std::abs(K.data()[k]) <= noise ? 0.0 : K.data()[k];
    if (out->data()[k] != v) {
      out->data()[k] = v;
      changed = true;
    }
  }
  return changed;
}

}  // namespace

struct HorizonLp::Impl {
  HorizonLpSpec spec;  // phi, delta, constraints: compressed, values current
  int n = 0, r = 0, H = 0, mG = 0;
  detail::HorizonLayout L;
  Eigen::VectorXd wTerminal;                     // n (zeros when not given)
  Eigen::VectorXd tieWeight;                     // r: ε_l
  Model model;
  std::unique_ptr<Solver> solver;
  bool warm = true;
  SolverOptions options;
  bool factored = false;  // factored inputs (spec.inputBasis, spec.inputMap)
  bool phiChanged = false, deltaChanged = false, gChanged = false, kChanged = false;
  bool resendAll = false;  // a solver setter threw: send every value at the next update
  std::vector<char> rowDirty, colDirty;
  Eigen::VectorXd work, gWork;       // n, m_G
  Eigen::VectorXd zeros;             // n zeros: the affine term when the sample has none
  // State (column of G) of each stored entry of G, in storage order (the pattern is fixed at
  // construction): writeSample's h − G t(j) as one pass over the entries.
  std::vector<int> gColOf;
  std::vector<int> phiColOf;  // the same for Φ (writeSample's products Φ x(k), Φ t(j−1))
  Eigen::MatrixXd targets;           // n × H of the last solve
  // The products Φ t(j) by the absolute stage a = (sample count) + j · period (setTargetPeriod;
  // period 0: none kept): with Δt_pred = period · dt, target column j of sample k and column
  // j − 1 of sample k + period are the same time, so they share the entry a mod (H · period)
  // (the live entries, j = 0..H − 2, are distinct modulo H · period). An entry is taken when its
  // target is bitwise this column's and its Φ is this sample's (phiEpoch): multiplyFlat is a
  // function of Φ's stored values and the column alone, so it is bitwise the product.
  int period = 0;
  long long samplesWritten = 0;
  long long phiEpoch = 0;            // counts Φ's value changes
  std::vector<double> keptProduct;   // H · period entries of n: Φ t
  std::vector<double> keptTarget;    // the t each entry was formed from
  std::vector<long long> keptEpoch;  // phiEpoch of each entry's product, −1 = none
  long long productsFormed = 0, productsReused = 0;  // the counts (tests)
  void notePhiChange() { ++phiEpoch; }
  Eigen::VectorXd uLast;             // last returned input
  Eigen::VectorXd firstInput;        // r: the LP's u(0) (a(0) with factored inputs)
  // Input l of the plant from the LP's input values v (r): v_l, or (K v)_l with factored inputs.
  double inputOf(const double* v, int l) const {
    if (!factored) return v[l];
    double s = 0.0;
    for (int m = 0; m < r; ++m) s += spec.inputMap(l, m) * v[m];
    return s;
  }

  // Δ, or Δ0 with factored inputs: the dynamics rows' input coefficients.
  const Eigen::SparseMatrix<double>& inputMatrix() const {
    return factored ? spec.inputBasis : spec.delta;
  }
  detail::HorizonData data() const {
    detail::HorizonData d;
    d.phi = &spec.phi;
    d.delta = &inputMatrix();
    d.G = &spec.constraints;
    d.K = &spec.inputMap;
    return d;
  }

  void validate(const HorizonLpSpec& s) const;
  void computeTieWeights();
  double columnCost(int col) const;
  void columnBox(int col, double* lo, double* up) const;
  void build();
  void refreshCoefficients(int firstCol, int endCol);
  // The LP entries made of each model source's values (Φ, Δ, G, K: EntrySource), each list in
  // the built model's column order, so that a change of one source alone sends the changed
  // entries in the order refreshCoefficients would (the solver's factor records row changes in
  // call order) without regenerating the other entries of their columns.
  struct DataEntry {
    int p, row, col, index;  // model.A position, LP row and column, source index
    double factor;           // ±1: value = factor · source[index]
  };
  std::vector<DataEntry> sourced[5];  // by EntrySource (kFixed's list stays empty)
  void recordDataEntries();
  // Each non-empty source list registered with the solver (Solver::addCoefficientList, after
  // the first load; −1: none) and one call's changed entries (list indices) and values (held,
  // sized to the list: no allocation per sample).
  int listId[5] = {-1, -1, -1, -1, -1};
  std::vector<int> listEntries[5];
  std::vector<double> listValues[5];
  void registerCoefficientLists();
  void refreshSource(detail::EntrySource source);
  // The changed coefficients of one refresh, sent by one Solver::setCoefficients call in the
  // order found (the order the single setCoefficient calls had), with their model.A positions
  // as hints (the solver's loaded copy of model has the same storage). Sized to nnz(A) by
  // build(): no allocation per sample.
  std::vector<int> coefRow, coefCol, coefPos;
  std::vector<double> coefValue;
  int coefCount = 0;
  void queueCoefficient(int p, int row, int col, double v) {
    coefRow[coefCount] = row;
    coefCol[coefCount] = col;
    coefPos[coefCount] = p;
    coefValue[coefCount] = v;
    ++coefCount;
  }
  void flushCoefficients() {
    const int count = coefCount;
    coefCount = 0;
    if (count > 0)
      solver->setCoefficients(count, coefRow.data(), coefCol.data(), coefPos.data(),
                              coefValue.data());
  }
  void applyModelChanges();
  void setRow(int i, double lo, double up) {
    if (model.rowLower[i] == lo && model.rowUpper[i] == up) return;
    model.rowLower[i] = lo;
    model.rowUpper[i] = up;
    rowDirty[i] = 1;
  }
  void setCol(int j, double lo, double up) {
    if (model.colLower[j] == lo && model.colUpper[j] == up) return;
    model.colLower[j] = lo;
    model.colUpper[j] = up;
    colDirty[j] = 1;
  }
  void writeSample(const HorizonSample& sample);
  void sendDirty();
};

void HorizonLp::Impl::validate(const HorizonLpSpec& s) const {
  if (s.horizon < 1 || s.horizon > kMaxHorizon) {
    std::ostringstream os;
    os << "horizon must be in 1.." << kMaxHorizon << ", got " << s.horizon;
    fail(os.str());
  }
  const bool factoredInputs = s.inputBasis.size() != 0;
  const Eigen::SparseMatrix<double>& in = factoredInputs ? s.inputBasis : s.delta;
  const char* inName = factoredInputs ? "inputBasis" : "delta";
  const Eigen::Index nn = in.rows(), rr = in.cols();
  if (nn < 1 || rr < 1) {
    std::ostringstream os;
    os << inName << " must be n x r with n, r >= 1, got " << nn << " x " << rr;
    fail(os.str());
  }
  if (factoredInputs) {
    if (s.delta.size() != 0) fail("delta must be empty with factored inputs (inputBasis given)");
    if (s.inputMap.rows() != rr || s.inputMap.cols() != rr) {
      std::ostringstream os;
      os << "inputMap (K) must be " << rr << " x " << rr << ", got " << s.inputMap.rows() << " x "
         << s.inputMap.cols();
      fail(os.str());
    }
    requireFinite(s.inputMap, "inputMap (K)");
    if (s.inputWeight != 0.0 || s.rateWeight != 0.0)
      fail("factored inputs need inputWeight = rateWeight = 0 (give delta instead)");
  }
  if (s.phi.rows() != nn || s.phi.cols() != nn) {
    std::ostringstream os;
    os << "phi must be " << nn << " x " << nn << ", got " << s.phi.rows() << " x " << s.phi.cols();
    fail(os.str());
  }
  if (s.constraints.rows() > 0 && s.constraints.cols() != nn) {
    std::ostringstream os;
    os << "constraints (G) must have " << nn << " columns, got " << s.constraints.cols();
    fail(os.str());
  }
  requireFinitePattern(s.phi, "phi");
  requireFinitePattern(in, inName);
  requireFinitePattern(s.constraints, "constraints (G)");
  requireSize(s.weights.size(), nn, "weights");
  if (s.terminalWeights.size() != 0) requireSize(s.terminalWeights.size(), nn, "terminalWeights");
  requireSize(s.uLower.size(), rr, "uLower");
  requireSize(s.uUpper.size(), rr, "uUpper");
  requireSize(s.xLower.size(), nn, "xLower");
  requireSize(s.xUpper.size(), nn, "xUpper");
  requireWeights(s.weights, "weights");
  requireWeights(s.terminalWeights, "terminalWeights");
  requireWeight(s.inputWeight, "inputWeight");
  requireWeight(s.rateWeight, "rateWeight");
  requireWeight(s.softStateBoundWeight, "softStateBoundWeight");
  requireOrdered(s.uLower, s.uUpper, "input bounds (uLower, uUpper)");
  requireOrdered(s.xLower, s.xUpper, "state bounds (xLower, xUpper)");
}

// σ_l from the powers Φ^{j−1} Δ (dense, set-up only).
void HorizonLp::Impl::computeTieWeights() {
  tieWeight.resize(r);
  Eigen::MatrixXd P(inputMatrix()), next(n, r);
  double largest = 0.0;
  for (int l = 0; l < r; ++l) tieWeight[l] = spec.inputWeight;
  for (int j = 1; j <= H; ++j) {
    for (int l = 0; l < r; ++l)
      for (int i = 0; i < n; ++i) {
        const double w = spec.weights[i] + (j == H ? wTerminal[i] : 0.0);
        tieWeight[l] += w * std::abs(P(i, l));
      }
    if (j == H) break;
    for (int l = 0; l < r; ++l) multiply(spec.phi, P.col(l).data(), next.col(l).data());
    P.swap(next);
  }
  for (int l = 0; l < r; ++l) {
    if (!std::isfinite(tieWeight[l])) tieWeight[l] = 1.0 / kHorizonTieBreak;
    largest = std::max(largest, tieWeight[l]);
  }
  for (int l = 0; l < r; ++l) {
    // An input no weighted state sees still gets a tie-break (the others' scale, or 1).
    const double sigma = tieWeight[l] > 0.0 ? tieWeight[l] : (largest > 0.0 ? largest : 1.0);
    tieWeight[l] = kHorizonTieBreak * sigma;
  }
}

double HorizonLp::Impl::columnCost(int col) const {
  if (col < L.u) {
    const int k = col - (col < L.eMinus ? L.ePlus : L.eMinus);
    const int i = k / H, j = k % H;
    return spec.weights[i] + (j == H - 1 ? wTerminal[i] : 0.0);
  }
  if (col < L.dPlus) {
    const bool minus = col >= L.uMinus;
    const int k = col - (minus ? L.uMinus : L.u);
    const int j = k / r, l = k % r;
    if (j >= L.splitSteps) return 0.0;  // plain u column
    return spec.inputWeight + (j == 0 ? tieWeight[l] : 0.0);
  }
  if (col < L.vPlus) return spec.rateWeight;
  return spec.softStateBoundWeight;  // v± and s
}

void HorizonLp::Impl::columnBox(int col, double* lo, double* up) const {
  *lo = 0.0;
  *up = kInf;
  if (col < L.u || col >= L.dPlus) return;  // e± (per-sample bounds later), d, v, s
  const bool minus = col >= L.uMinus;
  const int k = col - (minus ? L.uMinus : L.u);
  const int j = k / r, l = k % r;
  const double a = spec.uLower[l], b = spec.uUpper[l];
  if (factored) {  // a(j) free, a±(0) ≥ 0: the bounds are the input rows
    *lo = j >= L.splitSteps ? -kInf : 0.0;
    return;
  }
  if (j >= L.splitSteps) {
    *lo = a;
    *up = b;
  } else if (!minus) {  // u⁺ ∈ [max(0, α), max(0, β)]
    *lo = std::max(0.0, a);
    *up = std::max(0.0, b);
  } else {  // u⁻ ∈ [max(0, −β), max(0, −α)]
    *lo = std::max(0.0, -b);
    *up = std::max(0.0, -a);
  }
}

void HorizonLp::Impl::build() {
  std::vector<int> bounded;
  for (int i = 0; i < n; ++i)
    if (std::isfinite(spec.xLower[i]) || std::isfinite(spec.xUpper[i])) bounded.push_back(i);
  const bool soft = spec.softStateBoundWeight > 0.0;
  L.setUp(n, r, H, mG, bounded, spec.inputWeight > 0.0, spec.rateWeight > 0.0, soft, factored);
  computeTieWeights();
  model = Model{};
  model.name = "horizon";
  for (int i = 0; i < L.numRows; ++i) {
    const bool inequality = i >= L.softRow;  // soft and G rows: per-sample bounds, start free
    model.addRow(inequality ? -kInf : 0.0, inequality ? kInf : 0.0);
  }
  for (int j = 0; j < (factored ? H : 0); ++j)
    for (int l = 0; l < r; ++l) {
      model.rowLower[L.inputRowOf(j, l)] = spec.uLower[l];
      model.rowUpper[L.inputRowOf(j, l)] = spec.uUpper[l];
    }
  const detail::HorizonData d = data();
  std::vector<int> rows;
  std::vector<double> values;
  for (int col = 0; col < L.numCols; ++col) {
    rows.clear();
    values.clear();
    detail::forEachEntry(L, d, col, [&](int row, double v) {
      rows.push_back(row);
      values.push_back(v);
    });
    double lo, up;
    columnBox(col, &lo, &up);
    model.addColumn(columnCost(col), lo, up, rows, values);
  }
  model.validate();
  recordDataEntries();
  const std::size_t nnz = model.A.value.size();
  coefRow.assign(nnz, 0);
  coefCol.assign(nnz, 0);
  coefPos.assign(nnz, 0);
  coefValue.assign(nnz, 0.0);
  coefCount = 0;
  rowDirty.assign(L.numRows, 0);
  colDirty.assign(L.numCols, 0);
  work = Eigen::VectorXd::Zero(n);
  zeros = Eigen::VectorXd::Zero(n);
  gWork = Eigen::VectorXd::Zero(mG);
  targets = Eigen::MatrixXd::Zero(n, H);
  uLast.resize(r);
  firstInput = Eigen::VectorXd::Zero(r);
  for (int l = 0; l < r; ++l) uLast[l] = std::clamp(0.0, spec.uLower[l], spec.uUpper[l]);
}

void HorizonLp::Impl::recordDataEntries() {
  const detail::HorizonData d = data();
  for (std::vector<DataEntry>& list : sourced) list.clear();
  for (int col = 0; col < L.numCols; ++col) {
    int p = model.A.colStart[col];
    detail::forEachSourcedEntry(L, d, col, [&](int row, double factor, detail::EntrySource source, int index) {
      if (source != detail::EntrySource::kFixed)
        sourced[static_cast<int>(source)].push_back(DataEntry{p, row, col, index, factor});
      ++p;
    });
  }
}

// refreshCoefficients over one source's entries: the same values (factor · source[index], as the
// generator forms them), compared and sent in the same order, when only that source changed in
// the columns it feeds.
void HorizonLp::Impl::refreshSource(detail::EntrySource source) {
  const double* values = nullptr;
  switch (source) {
    case detail::EntrySource::kPhi: values = spec.phi.valuePtr(); break;
    case detail::EntrySource::kDelta: values = inputMatrix().valuePtr(); break;
    case detail::EntrySource::kG: values = spec.constraints.valuePtr(); break;
    case detail::EntrySource::kK: values = spec.inputMap.data(); break;
    case detail::EntrySource::kFixed: return;
  }
  const int s = static_cast<int>(source);
  double* __restrict stored = model.A.value.data();
  const DataEntry* __restrict entries = sourced[s].data();
  const int size = static_cast<int>(sourced[s].size());
  if (listId[s] >= 0) {
    // The changed entries by their index in the solver's list (Solver::setCoefficientList: the
    // same setCoefficients call, without the rows, columns and hints per entry).
    int* __restrict sentEntry = listEntries[s].data();
    double* __restrict sentValue = listValues[s].data();
    int count = 0;
    for (int t = 0; t < size; ++t) {
      const DataEntry& e = entries[t];
      const double v = e.factor * values[e.index];
      if (stored[e.p] != v) {
        sentEntry[count] = t;
        sentValue[count] = v;
        ++count;
        stored[e.p] = v;
      }
    }
    if (count > 0) solver->setCoefficientList(listId[s], count, sentEntry, sentValue);
    return;
  }
  // queueCoefficient's stores on local pointers and a local count: through the members, an int
  // store into the queue may alias coefCount, which was reloaded and stored back per entry.
  int* __restrict qRow = coefRow.data();
  int* __restrict qCol = coefCol.data();
  int* __restrict qPos = coefPos.data();
  double* __restrict qValue = coefValue.data();
  int count = coefCount;
  for (int t = 0; t < size; ++t) {
    const DataEntry& e = entries[t];
    const double v = e.factor * values[e.index];
    if (stored[e.p] != v) {
      qRow[count] = e.row;
      qCol[count] = e.col;
      qPos[count] = e.p;
      qValue[count] = v;
      ++count;
      stored[e.p] = v;
    }
  }
  coefCount = count;
  flushCoefficients();
}

void HorizonLp::Impl::registerCoefficientLists() {
  for (int s = 0; s < 5; ++s) {
    const std::vector<DataEntry>& list = sourced[s];
    if (list.empty()) continue;
    std::vector<int> rows, cols, positions;
    for (const DataEntry& e : list) {
      rows.push_back(e.row);
      cols.push_back(e.col);
      positions.push_back(e.p);
    }
    listId[s] = solver->addCoefficientList(static_cast<int>(list.size()), rows.data(), cols.data(),
                                           positions.data());
    listEntries[s].assign(list.size(), 0);
    listValues[s].assign(list.size(), 0.0);
  }
}

// Regenerates the entries of columns [firstCol, endCol) from the current data and sends the
// changed ones (the generator visits them in the built model's storage order).
void HorizonLp::Impl::refreshCoefficients(int firstCol, int endCol) {
  const detail::HorizonData d = data();
  for (int col = firstCol; col < endCol; ++col) {
    int p = model.A.colStart[col];
    detail::forEachEntry(L, d, col, [&](int row, double v) {
      if (model.A.value[p] != v || resendAll) {
        queueCoefficient(p, row, col, v);
        model.A.value[p] = v;
      }
      ++p;
    });
  }
  flushCoefficients();
}

// The e columns hold Φ's and G's entries, the u columns Δ's (Δ0's) and K's: one changed source
// of a range goes through its entry list (arm-wall's G every sample: 200 entries instead of the
// 400 e columns' ~1,800), two through the range's regeneration (the same calls either way).
void HorizonLp::Impl::applyModelChanges() {
  if (!(phiChanged || deltaChanged || gChanged || kChanged || resendAll)) return;
  using detail::EntrySource;
  if (resendAll || (phiChanged && gChanged)) refreshCoefficients(L.ePlus, L.u);
  else if (phiChanged) refreshSource(EntrySource::kPhi);
  else if (gChanged) refreshSource(EntrySource::kG);
  if (resendAll || (deltaChanged && kChanged)) refreshCoefficients(L.u, L.dPlus);
  else if (deltaChanged) refreshSource(EntrySource::kDelta);
  else if (kChanged) refreshSource(EntrySource::kK);
  phiChanged = deltaChanged = gChanged = kChanged = false;
}

// The loops run on local (restrict) pointers: through setRow / setCol the compiler reloaded every
// vector's data pointer after each dirty mark (a char store may alias anything). The values,
// the comparisons with the held bounds and the marks are setRow's and setCol's.
void HorizonLp::Impl::writeSample(const HorizonSample& sm) {
  const int n = this->n, H = this->H, mG = this->mG;  // not reloaded after each mark
  const Eigen::VectorXd& x = *sm.x;
  const Eigen::MatrixXd& t = *sm.targets;
  const double* __restrict c = sm.c ? sm.c->data() : zeros.data();  // c_i + 0.0 as before
  std::copy(t.data(), t.data() + t.size(), targets.data());  // same size (n × H, checked)
  const double* __restrict tp = t.data();  // t(i, j) = tp[j·n + i]
  double* __restrict w = work.data();
  double* __restrict rowLo = model.rowLower.data();
  double* __restrict rowUp = model.rowUpper.data();
  char* __restrict rowMark = rowDirty.data();
  double* __restrict colLo = model.colLower.data();
  double* __restrict colUp = model.colUpper.data();
  char* __restrict colMark = colDirty.data();
  auto markRow = [&](int i, double lo, double up) {  // setRow
    if (rowLo[i] == lo && rowUp[i] == up) return;
    rowLo[i] = lo;
    rowUp[i] = up;
    rowMark[i] = 1;
  };
  auto markCol = [&](int j, double lo, double up) {  // setCol
    if (colLo[j] == lo && colUp[j] == up) return;
    colLo[j] = lo;
    colUp[j] = up;
    colMark[j] = 1;
  };
  // Dynamics rows (the prediction's right-hand sides), row dyn(j, i) = dyn(j, 0) + i.
  const int* phiCol = phiColOf.data();
  multiplyFlat(spec.phi, phiCol, x.data(), w);  // Φ x(k)
  // Kept products (period > 0): entry of stage j − 1, a = samplesWritten + (j − 1) · period.
  const int keptSize = H * period;
  int entry = period > 0 ? static_cast<int>(samplesWritten % keptSize) : 0;
  if (period > 0) ++samplesWritten;
  double* __restrict keptP = keptProduct.data();
  double* __restrict keptT = keptTarget.data();
  long long* __restrict keptE = keptEpoch.data();
  const long long epoch = phiEpoch;
  long long formed = 0;
  for (int j = 0; j < H; ++j) {
    const double* __restrict wj = w;
    if (j > 0) {
      const double* __restrict tPrev = tp + static_cast<std::ptrdiff_t>(j - 1) * n;
      if (period > 0) {
        double* __restrict pe = keptP + static_cast<std::ptrdiff_t>(entry) * n;
        double* __restrict te = keptT + static_cast<std::ptrdiff_t>(entry) * n;
        // Every bit of the epoch and the n targets compared, without a branch per value.
        std::uint64_t diff = static_cast<std::uint64_t>(keptE[entry] ^ epoch);
        for (int i = 0; i < n; ++i) diff |= bitsOf(te[i]) ^ bitsOf(tPrev[i]);
        if (diff != 0) {
          multiplyFlat(spec.phi, phiCol, tPrev, pe);  // Φ t(j−1), kept
          for (int i = 0; i < n; ++i) te[i] = tPrev[i];
          keptE[entry] = epoch;
          ++formed;
        }
        wj = pe;
        entry += period;
        if (entry >= keptSize) entry -= keptSize;
      } else {
        multiplyFlat(spec.phi, phiCol, tPrev, w);  // Φ t(j−1)
      }
    }
    const double* __restrict tj = tp + static_cast<std::ptrdiff_t>(j) * n;
    const int row0 = L.dynRow(j, 0);
    for (int i = 0; i < n; ++i) {
      const double v = wj[i] + c[i] - tj[i];
      markRow(row0 + i, v, v);
    }
  }
  if (period > 0) {
    productsFormed += formed;
    productsReused += (H - 1) - formed;
  }
  if (L.rate)
    for (int l = 0; l < r; ++l) {
      const double up = sm.uPrev ? (*sm.uPrev)[l] : uLast[l];
      markRow(L.rateRowOf(0, l), up, up);
    }
  // State bounds: hard ones as the error split's column bounds, soft ones as range rows.
  const int nb = L.nb;
  const bool soft = L.soft;
  for (int b = 0; b < nb; ++b) {
    const int i = L.boundedState[b];
    const double th = spec.xLower[i], la = spec.xUpper[i];
    const int plus0 = L.ePlusCol(0, i), minus0 = L.eMinusCol(0, i);  // step j: + j
    if (soft) {
      for (int j = 0; j < H; ++j) {
        const double tij = tp[static_cast<std::ptrdiff_t>(j) * n + i];
        markRow(L.softRowOf(j, b), th - tij, la - tij);
      }
      continue;
    }
    int j = 0;
#if defined(__SSE2__)
    // Steps j, j + 1 in the two lanes (their columns are adjacent): errorBoxPair.
    for (; j + 2 <= H; j += 2)
      errorBoxPair(tp + static_cast<std::ptrdiff_t>(j) * n + i, n, th, la, plus0 + j, minus0 + j,
                   colLo, colUp, colMark);
#endif
    for (; j < H; ++j) {
      const double tij = tp[static_cast<std::ptrdiff_t>(j) * n + i];
      markCol(plus0 + j, std::max(0.0, th - tij), std::max(0.0, la - tij));
      markCol(minus0 + j, std::max(0.0, tij - la), std::max(0.0, tij - th));
    }
  }
  // G x̂ ≤ h: G e(j) ≤ h − G t(j).
  // The entries in storage order (state i = gColOf[p], i.e. the loop over i and G's column i),
  // so each h_g receives the same subtractions in the same order; one wall row (arm-wall) is
  // accumulated in a register (gw[0] then holds the same value at every step).
  if (mG > 0) {
    const int* __restrict gRows = spec.constraints.innerIndexPtr();
    const double* __restrict gValues = spec.constraints.valuePtr();
    const int* __restrict gCol = gColOf.data();
    const int nnzG = static_cast<int>(gColOf.size());
    const double* __restrict hp = sm.h->data();
    double* __restrict gw = gWork.data();
    for (int j = 0; j < H; ++j) {
      const double* __restrict tj = tp + static_cast<std::ptrdiff_t>(j) * n;
      if (mG == 1) {
        double g0 = hp[0];
        for (int p = 0; p < nnzG; ++p) g0 -= gValues[p] * tj[gCol[p]];
        markRow(L.gRowOf(j, 0), -kInf, g0);
        continue;
      }
      std::copy(hp, hp + mG, gw);
      for (int p = 0; p < nnzG; ++p) gw[gRows[p]] -= gValues[p] * tj[gCol[p]];
      for (int g = 0; g < mG; ++g) markRow(L.gRowOf(j, g), -kInf, gw[g]);
    }
  }
}

// Runs of marked entries, found a word (8 marks) at a time: most words are all clear or all
// marked. The runs, and so the solver calls, are the ones a mark-by-mark scan finds.
void HorizonLp::Impl::sendDirty() {
  if (resendAll) {
    std::fill(rowDirty.begin(), rowDirty.end(), 1);
    std::fill(colDirty.begin(), colDirty.end(), 1);
  }
  auto sendRuns = [](std::vector<char>& dirty, auto send) {
    const int size = static_cast<int>(dirty.size());
    char* mark = dirty.data();
    auto word = [mark](int a) {
      std::uint64_t w;
      std::memcpy(&w, mark + a, sizeof w);
      return w;
    };
    constexpr std::uint64_t kAllMarked = 0x0101010101010101ull;
    for (int a = 0; a < size;) {
      if (a + 8 <= size && word(a) == 0) {
        a += 8;
        continue;
      }
      if (!mark[a]) {
        ++a;
        continue;
      }
      int b = a;
      while (b + 8 <= size && word(b) == kAllMarked) b += 8;
      while (b < size && mark[b]) ++b;
      std::fill(mark + a, mark + b, 0);
      send(a, b - a);
      a = b;
    }
  };
  sendRuns(rowDirty, [this](int first, int count) {
    solver->setRowBoundsRange(first, count, model.rowLower.data() + first,
                              model.rowUpper.data() + first);
  });
  sendRuns(colDirty, [this](int first, int count) {
    solver->setColBoundsRange(first, count, model.colLower.data() + first,
                              model.colUpper.data() + first);
  });
}

HorizonLp::HorizonLp(const HorizonLpSpec& spec, std::unique_ptr<Solver> solver)
    : impl_(std::make_unique<Impl>()) {
  if (!solver) fail("solver must not be null");
  Impl& d = *impl_;
  d.validate(spec);
  d.spec = spec;
  d.spec.phi.makeCompressed();
  d.phiColOf = storageColumns(d.spec.phi);
  d.spec.delta.makeCompressed();
  d.spec.inputBasis.makeCompressed();
  d.factored = spec.inputBasis.size() != 0;
  if (d.factored) copyInputMap(spec.inputMap, &d.spec.inputMap);  // noise entries as 0
  d.n = static_cast<int>(d.inputMatrix().rows());
  d.r = static_cast<int>(d.inputMatrix().cols());
  if (d.spec.constraints.rows() == 0) d.spec.constraints.resize(0, d.n);
  d.spec.constraints.makeCompressed();
  d.gColOf = storageColumns(d.spec.constraints);
  d.H = spec.horizon;
  d.mG = static_cast<int>(d.spec.constraints.rows());
  d.wTerminal = spec.terminalWeights.size() ? spec.terminalWeights : Eigen::VectorXd::Zero(d.n);
  d.solver = std::move(solver);
  d.options = spec.solverOptions;
  d.options.prepareWarmStart = d.warm;
  d.build();
  d.solver->setOptions(d.options);
  d.solver->load(d.model);
  d.registerCoefficientLists();
}

HorizonLp::~HorizonLp() = default;


int HorizonLp::horizon() const { return impl_->H; }
int HorizonLp::numStates() const { return impl_->n; }
int HorizonLp::numInputs() const { return impl_->r; }
int HorizonLp::numConstraints() const { return impl_->mG; }
int HorizonLp::numCols() const { return impl_->L.numCols; }
int HorizonLp::numRows() const { return impl_->L.numRows; }
const Model& HorizonLp::model() const { return impl_->model; }
const HorizonLpSpec& HorizonLp::spec() const { return impl_->spec; }
Solver& HorizonLp::solver() { return *impl_->solver; }
bool HorizonLp::warmStart() const { return impl_->warm; }
void HorizonLp::setIterationLimit(int limit) {
  if (limit < 0)
    throw std::invalid_argument("HorizonLp::setIterationLimit: limit must be >= 0, got " +
                                std::to_string(limit));
  impl_->options.iterationLimit = limit;
  impl_->solver->setOptions(impl_->options);
}
void HorizonLp::setTimeLimit(double seconds) {
  if (!(seconds > 0.0))
    throw std::invalid_argument("HorizonLp::setTimeLimit: seconds must be > 0, got " + std::to_string(seconds));
  impl_->options.timeLimitSeconds = seconds;
  impl_->solver->setOptions(impl_->options);
}
void HorizonLp::setInterrupt(const volatile std::sig_atomic_t* flag) {
  impl_->options.interrupt = flag;
  impl_->solver->setOptions(impl_->options);
}

void HorizonLp::setWarmStart(bool warm) {
  impl_->warm = warm;
  impl_->options.prepareWarmStart = warm;
  impl_->solver->setOptions(impl_->options);
}

namespace {

// Copies values into m's storage; returns whether any changed. Throws on a non-finite value.
bool storeValues(Eigen::SparseMatrix<double>* m, const double* values, const char* what) {
  const Eigen::Index nnz = m->nonZeros();
  for (Eigen::Index k = 0; k < nnz; ++k)
    if (!std::isfinite(values[k])) {
      std::ostringstream os;
      os << what << " value " << k << " is " << values[k] << " (expected a finite value)";
      fail(os.str());
    }
  double* stored = m->valuePtr();
  bool changed = false;
  for (Eigen::Index k = 0; k < nnz; ++k)
    if (stored[k] != values[k]) {
      stored[k] = values[k];
      changed = true;
    }
  return changed;
}

// Values of dense at m's pattern (into m); every entry outside the pattern must be 0.
bool storeDense(Eigen::SparseMatrix<double>* m, const Eigen::MatrixXd& dense, const char* what) {
  if (dense.rows() != m->rows() || dense.cols() != m->cols()) {
    std::ostringstream os;
    os << what << " must be " << m->rows() << " x " << m->cols() << ", got " << dense.rows()
       << " x " << dense.cols();
    fail(os.str());
  }
  requireFinite(dense, what);
  bool changed = false;
  for (int c = 0; c < m->outerSize(); ++c) {
    int row = 0;
    for (Eigen::SparseMatrix<double>::InnerIterator it(*m, c); it; ++it) {
      for (; row < it.row(); ++row)
        if (dense(row, c) != 0.0) {
          std::ostringstream os;
          os << what << " entry (" << row << ", " << c
             << ") is non-zero but outside the construction pattern";
          fail(os.str());
        }
      if (it.valueRef() != dense(it.row(), c)) {
        it.valueRef() = dense(it.row(), c);
        changed = true;
      }
      row = static_cast<int>(it.row()) + 1;
    }
    for (; row < m->rows(); ++row)
      if (dense(row, c) != 0.0) {
        std::ostringstream os;
        os << what << " entry (" << row << ", " << c
           << ") is non-zero but outside the construction pattern";
        fail(os.str());
      }
  }
  return changed;
}

}  // namespace

void HorizonLp::setPhiValues(const double* v) {
  if (storeValues(&impl_->spec.phi, v, "phi")) {
    impl_->phiChanged = true;
    impl_->notePhiChange();
  }
}
void HorizonLp::setDeltaValues(const double* v) {
  impl_->deltaChanged |= storeValues(&impl_->spec.delta, v, "delta");
}
void HorizonLp::setConstraintValues(const double* v) {
  impl_->gChanged |= storeValues(&impl_->spec.constraints, v, "constraints (G)");
}
void HorizonLp::setPhi(const Eigen::MatrixXd& m) {
  if (storeDense(&impl_->spec.phi, m, "phi")) {
    impl_->phiChanged = true;
    impl_->notePhiChange();
  }
}
void HorizonLp::setDelta(const Eigen::MatrixXd& m) {
  impl_->deltaChanged |= storeDense(&impl_->spec.delta, m, "delta");
}
void HorizonLp::setConstraintMatrix(const Eigen::MatrixXd& m) {
  impl_->gChanged |= storeDense(&impl_->spec.constraints, m, "constraints (G)");
}
bool HorizonLp::factoredInputs() const { return impl_->factored; }

void HorizonLp::setTargetPeriod(int samples) {
  if (samples < 0 || samples > kMaxTargetPeriod)
    throw std::invalid_argument("HorizonLp::setTargetPeriod: samples must be in 0.." +
                                std::to_string(kMaxTargetPeriod) + ", got " + std::to_string(samples));
  Impl& d = *impl_;
  d.period = samples;
  d.samplesWritten = 0;
  const std::size_t block = static_cast<std::size_t>(d.n) * static_cast<std::size_t>(d.H);
  d.keptProduct.assign(block * static_cast<std::size_t>(samples), 0.0);
  d.keptTarget.assign(block * static_cast<std::size_t>(samples), 0.0);
  d.keptEpoch.assign(static_cast<std::size_t>(d.H) * static_cast<std::size_t>(samples), -1);
}
int HorizonLp::targetPeriod() const { return impl_->period; }
long long HorizonLp::targetProductsFormed() const { return impl_->productsFormed; }
long long HorizonLp::targetProductsReused() const { return impl_->productsReused; }
void HorizonLp::setInputMap(const Eigen::MatrixXd& K) {
  Impl& d = *impl_;
  if (!d.factored) fail("setInputMap needs factored inputs (inputBasis given at construction)");
  if (K.rows() != d.r || K.cols() != d.r) {
    std::ostringstream os;
    os << "inputMap (K) must be " << d.r << " x " << d.r << ", got " << K.rows() << " x " << K.cols();
    fail(os.str());
  }
  requireFinite(K, "inputMap (K)");
  if (copyInputMap(K, &d.spec.inputMap)) d.kChanged = true;  // same size: no allocation
}

HorizonSolution HorizonLp::solve(const HorizonSample& sm, Eigen::VectorXd* u) {
  Impl& d = *impl_;
  if (!sm.x || !sm.targets || !u) fail("solve needs x, targets and u");
  requireSize(sm.x->size(), d.n, "x");
  if (sm.targets->rows() != d.n || sm.targets->cols() != d.H) {
    std::ostringstream os;
    os << "targets must be " << d.n << " x " << d.H << " (states x horizon), got "
       << sm.targets->rows() << " x " << sm.targets->cols();
    fail(os.str());
  }
  requireFinite(*sm.x, "x");
  requireFinite(*sm.targets, "targets");
  if (sm.c) {
    requireSize(sm.c->size(), d.n, "c (affine term)");
    requireFinite(*sm.c, "c (affine term)");
  }
  if (sm.uPrev) {
    requireSize(sm.uPrev->size(), d.r, "uPrev");
    requireFinite(*sm.uPrev, "uPrev");
  }
  if (d.mG > 0) {
    if (!sm.h) fail("h must be given with general constraints");
    requireSize(sm.h->size(), d.mG, "h");
    requireFinite(*sm.h, "h");
  }
  if (u->size() != d.r) u->resize(d.r);

  HorizonSolution out;
  const auto tu = std::chrono::steady_clock::now();
  try {
    d.applyModelChanges();
    d.writeSample(sm);
    d.sendDirty();
  } catch (...) {
    d.resendAll = true;
    throw;
  }
  d.resendAll = false;
  out.updateMicros = micros(tu, std::chrono::steady_clock::now());
  if (!d.warm) {
    const auto t0 = std::chrono::steady_clock::now();
    d.solver->load(d.model);
    d.solver->setBasis(Basis{});
    out.loadMicros = micros(t0, std::chrono::steady_clock::now());
  }
  double objective = 0.0;
  int iterations = 0;
  const auto t0 = std::chrono::steady_clock::now();
  out.status = d.solver->solveInPlace(&objective, &iterations);
  out.solveMicros = micros(t0, std::chrono::steady_clock::now());
  out.iterations = iterations;
  if (out.status != Status::kOptimal) {
    for (int l = 0; l < d.r; ++l) (*u)[l] = std::clamp(d.uLast[l], d.spec.uLower[l], d.spec.uUpper[l]);
    d.solver->setBasis(Basis{});
    return out;
  }
  double tieCost = 0.0;
  for (int l = 0; l < d.r; ++l) {
    const double plus = d.solver->primalValue(d.L.uCol(0, l));
    const double minus = d.solver->primalValue(d.L.uMinusCol(0, l));
    tieCost += d.tieWeight[l] * (plus + minus);
    d.firstInput[l] = plus - minus;  // u(0), or a(0) with factored inputs
  }
  for (int l = 0; l < d.r; ++l) {
    const double ul = d.inputOf(d.firstInput.data(), l);
    const double clipped = std::clamp(ul, d.spec.uLower[l], d.spec.uUpper[l]);
    out.inputBoundViolation = std::max(out.inputBoundViolation, std::abs(ul - clipped));
    (*u)[l] = clipped;
    d.uLast[l] = clipped;
  }
  out.objective = objective - tieCost;
  if (d.L.soft)
    for (int col = d.L.vPlus; col < d.L.numCols; ++col)
      out.plannedViolation = std::max(out.plannedViolation, d.solver->primalValue(col));
  return out;
}

void HorizonLp::plan(Eigen::MatrixXd* states, Eigen::MatrixXd* inputs) const {
  const Impl& d = *impl_;
  states->resize(d.n, d.H);
  inputs->resize(d.r, d.H);
  for (int j = 0; j < d.H; ++j) {
    for (int i = 0; i < d.n; ++i)
      (*states)(i, j) = d.targets(i, j) + d.solver->primalValue(d.L.ePlusCol(j, i)) -
                        d.solver->primalValue(d.L.eMinusCol(j, i));
    Eigen::VectorXd v(d.r);
    for (int l = 0; l < d.r; ++l) {
      v[l] = d.solver->primalValue(d.L.uCol(j, l));
      if (j < d.L.splitSteps) v[l] -= d.solver->primalValue(d.L.uMinusCol(j, l));
    }
    for (int l = 0; l < d.r; ++l) (*inputs)(l, j) = d.inputOf(v.data(), l);
  }
}

}  // namespace lp
