// lp::detail::BasisFactor's Forrest–Tomlin updates of U and the solves through an updated U
// (the representation is described in lp/factor/ForrestTomlin.h).
#include "lp/factor/ForrestTomlin.h"

#include <algorithm>
#include <cmath>

#include "lp/factor/BasisFactor.h"

namespace lp::detail {

namespace {
template <class T>
void reserveTouched(std::vector<T>& v, std::size_t capacity) {  // as in BasisFactorize.cpp
  v.assign(std::max(capacity, v.size()), T{});
  v.clear();
}
}  // namespace

void ForrestTomlinUpdates::reserve(int m, int maxUpdates, std::size_t entryCapacity) {
  const std::size_t slots = static_cast<std::size_t>(m) + maxUpdates;
  slotRow.assign(slots, -1);
  slotPos.assign(slots, -1);
  slotInvDiag.assign(slots, 0.0);
  slotSign.assign(slots, 1.0);
  dead.assign(slots, 0);
  posSlot.assign(m, -1);
  input.assign(maxUpdates + 1, 0.0);
  spike.assign(m, 0.0);
  reserveTouched(colStart, maxUpdates + 2);
  reserveTouched(rStart, maxUpdates + 2);
  reserveTouched(rTarget, maxUpdates + 1);
  reserveTouched(colRow, entryCapacity);
  reserveTouched(colValue, entryCapacity);
  reserveTouched(rIndex, entryCapacity);
  reserveTouched(rValue, entryCapacity);
  reset();
}

void ForrestTomlinUpdates::reset() {
  active = false;
  anyNegative = false;
  numUpdates = 0;
  numSlots = 0;
  unstable = false;
  colStart.assign(1, 0);
  colRow.clear();
  colValue.clear();
  rStart.assign(1, 0);
  rTarget.clear();
  rIndex.clear();
  rValue.clear();
}

bool BasisFactor::forrestTomlinPossible() const {
  if (rank_ != m_) return false;
  // only signs (merged sign batches share one record)
  if (static_cast<int>(etaPivotPos_.size()) != signBatches_ - mergedSignBatches_) return false;
  const int slots = ft_.active ? ft_.numSlots : rank_;
  return slots < static_cast<int>(ft_.slotRow.size());
}

void BasisFactor::forrestTomlinStart() {
  if (signStale_) materializeSignRecord();  // the sign records are read below
  ForrestTomlinUpdates& f = ft_;
  f.numSlots = rank_;
  for (int k = 0; k < rank_; ++k) {
    f.slotRow[k] = pivotRow_[k];
    f.slotPos[k] = pivotPos_[k];
    f.slotInvDiag[k] = invDiag_[k];
    f.slotSign[k] = 1.0;
    f.dead[k] = 0;
  }
  std::copy(posStep_.begin(), posStep_.end(), f.posSlot.begin());
  // The eta file holds only sign records (forrestTomlinPossible): fold them into the slot signs.
  for (int e = 0; e < static_cast<int>(etaPivotPos_.size()); ++e)
    for (int t = etaStart_[e]; t < etaStart_[e + 1]; ++t) {
      f.slotSign[f.posSlot[etaIndex_[t]]] *= -1.0;
      f.anyNegative = true;
    }
  closeSignBatch();
  etaStart_.assign(1, 0);
  etaIndex_.clear();
  etaValue_.clear();
  etaPivotPos_.clear();
  etaPivotValue_.clear();
  clearRowBlocks();
  signBatches_ = 0;
  mergedSignBatches_ = 0;
  signEntryOffset_ = 0;
  f.active = true;
}

void BasisFactor::applyRowEtas(double* v) const {
  const ForrestTomlinUpdates& f = ft_;
  const int numEtas = static_cast<int>(f.rTarget.size());
  for (int e = 0; e < numEtas; ++e) {
    double s = 0.0;
    for (int t = f.rStart[e]; t < f.rStart[e + 1]; ++t) s += f.rValue[t] * v[f.rIndex[t]];
    v[f.rTarget[e]] -= s;
  }
}

void BasisFactor::applyRowEtasTranspose(double* v, int* index, int* count) {
  const ForrestTomlinUpdates& f = ft_;
  for (int e = static_cast<int>(f.rTarget.size()) - 1; e >= 0; --e) {
    const double x = v[f.rTarget[e]];
    if (x == 0.0) continue;
    for (int t = f.rStart[e]; t < f.rStart[e + 1]; ++t) {
      const int i = f.rIndex[t];
      if (!mark_[i]) {
        mark_[i] = 1;
        index[(*count)++] = i;
      }
      v[i] -= f.rValue[t] * x;
    }
  }
}

int BasisFactor::forrestTomlinSolveU(double* v, double* w, int* index) {
  // Reverse slot order: the appended slots (newest first), then the fresh steps. An entry that
  // points at a row eliminated by a later update belongs to a column older than that update, so
  // it is pushed after the row's new slot (appended later) has read it: harmless, and the row
  // is cleared when its retired slot is passed. Retired slots neither read nor write.
  ForrestTomlinUpdates& f = ft_;
  applyRowEtas(v);
  int count = 0;
  for (int k = f.numSlots - 1; k >= rank_; --k) {
    const int row = f.slotRow[k];
    double x = v[row];
    v[row] = 0.0;
    if (x == 0.0 || f.dead[k]) continue;
    x *= f.slotInvDiag[k];
    const int a = k - rank_;
    for (int t = f.colStart[a]; t < f.colStart[a + 1]; ++t) v[f.colRow[t]] -= f.colValue[t] * x;
    const int pos = f.slotPos[k];
    w[pos] = x * f.slotSign[k];
    index[count++] = pos;
  }
  for (int k = rank_ - 1; k >= 0; --k) {
    const int row = pivotRow_[k];
    double x = v[row];
    v[row] = 0.0;
    if (x == 0.0 || f.dead[k]) continue;
    x *= f.slotInvDiag[k];
    for (int t = ucStart_[k]; t < ucStart_[k + 1]; ++t) v[ucRow_[t]] -= ucVal_[t] * x;
    const int pos = pivotPos_[k];
    w[pos] = x * f.slotSign[k];
    index[count++] = pos;
  }
  return count;
}

int BasisFactor::forrestTomlinSolveUTranspose(double* v, double* w, int* index) {
  // Slot order: the fresh steps push along their U rows (positions), then the appended slots
  // pull their columns from the rows' results. Pushes into a replaced position are garbage, so
  // the appended slots' inputs are taken out first and a retired step clears its position. A
  // pull from a row whose slot was retired after the column was appended reads the row's new
  // slot, which comes later and has not written yet: 0, as the elimination requires.
  ForrestTomlinUpdates& f = ft_;
  double* in = f.input.data();
  for (int k = rank_; k < f.numSlots; ++k) {
    if (f.dead[k]) continue;
    const int pos = f.slotPos[k];
    in[k - rank_] = v[pos] * f.slotSign[k];
    v[pos] = 0.0;
  }
  if (f.anyNegative)  // (U S)ᵀ y = b ⇔ Uᵀ y = S b: the signs scale the inputs only
    for (int k = 0; k < rank_; ++k)
      if (f.slotSign[k] < 0.0) v[pivotPos_[k]] = -v[pivotPos_[k]];
  int count = 0;
  for (int k = 0; k < rank_; ++k) {
    const int pos = pivotPos_[k];
    double x = v[pos];
    v[pos] = 0.0;
    if (x == 0.0 || f.dead[k]) continue;
    x *= f.slotInvDiag[k];
    for (int t = urStart_[k]; t < urStart_[k + 1]; ++t) v[urPos_[t]] -= urVal_[t] * x;
    const int row = pivotRow_[k];
    w[row] = x;
    index[count++] = row;
  }
  for (int k = rank_; k < f.numSlots; ++k) {
    if (f.dead[k]) continue;
    const int a = k - rank_;
    double x = in[a];
    in[a] = 0.0;
    for (int t = f.colStart[a]; t < f.colStart[a + 1]; ++t) x -= f.colValue[t] * w[f.colRow[t]];
    if (x == 0.0) continue;
    x *= f.slotInvDiag[k];
    const int row = f.slotRow[k];
    w[row] = x;
    index[count++] = row;
  }
  return count;
}

void BasisFactor::forrestTomlinReplace(const ColumnView& A, int enteringVar, double alphaPivot,
                                       int pivotPos) {
  if (!ft_.active) forrestTomlinStart();
  ForrestTomlinUpdates& f = ft_;
  const int kr = f.posSlot[pivotPos];
  const int targetRow = f.slotRow[kr];

  // 1. y = U⁻ᵀ e_kr (by rows; the slot signs scale y as a whole, so the ratios do not see them);
  // the row eta's multipliers m_i = −y_i / y_kr eliminate row kr with the rows of later slots.
  double* y = work_.data();  // row-indexed result, all zero between calls
  double* rhs = denseWork_.data();
  std::fill(rhs, rhs + m_, 0.0);
  rhs[pivotPos] = 1.0;
  const int count = forrestTomlinSolveUTranspose(rhs, y, scratchIndex_.data());
  const double ykr = y[targetRow];
  f.rTarget.push_back(targetRow);
  for (int t = 0; t < count; ++t) {
    const int row = scratchIndex_[t];
    if (row != targetRow && y[row] != 0.0) {
      f.rIndex.push_back(row);
      f.rValue.push_back(-y[row] / ykr);
    }
    y[row] = 0.0;
  }
  f.rStart.push_back(static_cast<int>(f.rIndex.size()));

  // 2. The spike R·L⁻¹·a_q (all row etas, the new one included): the new slot's column.
  double* s = f.spike.data();
  if (enteringVar < A.numCols) {
    for (int p = A.colStart[enteringVar]; p < A.colStart[enteringVar + 1]; ++p)
      s[A.rowIndex[p]] += A.value[p];
  } else {
    s[enteringVar - A.numCols] = -1.0;
  }
  for (int k : lSteps_) {
    const double x = s[pivotRow_[k]];
    if (x == 0.0) continue;
    for (int t = lStart_[k]; t < lStart_[k + 1]; ++t) s[lRow_[t]] -= lVal_[t] * x;
  }
  applyRowEtas(s);
  double diag = s[targetRow];
  s[targetRow] = 0.0;
  for (int i = 0; i < m_; ++i) {
    if (s[i] == 0.0) continue;
    f.colRow.push_back(i);
    f.colValue.push_back(s[i]);
    s[i] = 0.0;
  }
  f.colStart.push_back(static_cast<int>(f.colRow.size()));

  // Stability: the new diagonal equals u_kr,kr · α_r · sign_kr in exact arithmetic.
  const double expected = alphaPivot * f.slotSign[kr] / f.slotInvDiag[kr];
  if (!(std::fabs(diag - expected) <=
        ForrestTomlinUpdates::kDiagonalTolerance * std::max(1.0, std::fabs(expected)))) {
    f.unstable = true;
    if (diag == 0.0) diag = expected;  // keeps the solves finite until the refactorisation
  }

  // 3. Retire slot kr; the new slot (last in the order) takes its row and position r.
  const int ns = f.numSlots++;
  f.slotRow[ns] = targetRow;
  f.slotPos[ns] = pivotPos;
  f.slotInvDiag[ns] = 1.0 / diag;
  f.slotSign[ns] = 1.0;
  f.dead[ns] = 0;
  f.dead[kr] = 1;
  f.posSlot[pivotPos] = ns;
  ++f.numUpdates;
}

void BasisFactor::update(const ColumnView& A, int enteringVar, const SparseVector& alpha,
                         int pivotPos) {
  if (!forrestTomlinPossible()) {
    update(alpha, pivotPos);
    return;
  }
  forrestTomlinReplace(A, enteringVar, alpha.value[pivotPos], pivotPos);
  closeRowBatch();
}

}  // namespace lp::detail
