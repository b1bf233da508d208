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
  rowSlot.assign(m, -1);
  posSlot.assign(m, -1);
  acc.assign(slots, 0.0);
  result.assign(slots, 0.0);
  spike.assign(m, 0.0);
  reserveTouched(colStart, maxUpdates + 2);
  reserveTouched(rStart, maxUpdates + 2);
  reserveTouched(rTarget, maxUpdates + 1);
  reserveTouched(colSlot, entryCapacity);
  reserveTouched(colValue, entryCapacity);
  reserveTouched(rIndex, entryCapacity);
  reserveTouched(rValue, entryCapacity);
  reset();
}

void ForrestTomlinUpdates::reset() {
  active = false;
  numUpdates = 0;
  numSlots = 0;
  unstable = false;
  colStart.assign(1, 0);
  colSlot.clear();
  colValue.clear();
  rStart.assign(1, 0);
  rTarget.clear();
  rIndex.clear();
  rValue.clear();
}

bool BasisFactor::forrestTomlinPossible() const {
  if (rank_ != m_) return false;
  if (static_cast<int>(etaPivotPos_.size()) != signBatches_) return false;  // only signs
  const int slots = ft_.active ? ft_.numSlots : rank_;
  return slots < static_cast<int>(ft_.slotRow.size());
}

void BasisFactor::forrestTomlinStart() {
  ForrestTomlinUpdates& f = ft_;
  f.numSlots = rank_;
  for (int k = 0; k < rank_; ++k) {
    f.slotRow[k] = pivotRow_[k];
    f.slotPos[k] = pivotPos_[k];
    f.slotInvDiag[k] = invDiag_[k];
    f.slotSign[k] = 1.0;
    f.dead[k] = 0;
  }
  std::copy(rowStep_.begin(), rowStep_.end(), f.rowSlot.begin());
  std::copy(posStep_.begin(), posStep_.end(), f.posSlot.begin());
  // The eta file holds only sign records (forrestTomlinPossible): fold them into the slot signs.
  for (int e = 0; e < static_cast<int>(etaPivotPos_.size()); ++e)
    for (int t = etaStart_[e]; t < etaStart_[e + 1]; ++t) f.slotSign[f.posSlot[etaIndex_[t]]] *= -1.0;
  etaStart_.assign(1, 0);
  etaIndex_.clear();
  etaValue_.clear();
  etaPivotPos_.clear();
  etaPivotValue_.clear();
  signBatches_ = 0;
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
  ForrestTomlinUpdates& f = ft_;
  applyRowEtas(v);
  const int numSlots = f.numSlots;
  double* acc = f.acc.data();
  for (int k = 0; k < numSlots; ++k) {
    if (f.dead[k]) continue;
    acc[k] = v[f.slotRow[k]];
    v[f.slotRow[k]] = 0.0;
  }
  int count = 0;
  for (int k = numSlots - 1; k >= 0; --k) {
    double x = acc[k];
    acc[k] = 0.0;  // a retired slot absorbs the pushes of eliminated entries
    if (x == 0.0 || f.dead[k]) continue;
    x *= f.slotInvDiag[k];
    if (k < rank_) {
      for (int t = ucStart_[k]; t < ucStart_[k + 1]; ++t) acc[rowStep_[ucRow_[t]]] -= ucVal_[t] * x;
    } else {
      const int a = k - rank_;
      for (int t = f.colStart[a]; t < f.colStart[a + 1]; ++t) acc[f.colSlot[t]] -= f.colValue[t] * x;
    }
    const int pos = f.slotPos[k];
    w[pos] = x * f.slotSign[k];
    index[count++] = pos;
  }
  return count;
}

int BasisFactor::forrestTomlinSolveUTranspose(double* v, double* w, int* index) {
  ForrestTomlinUpdates& f = ft_;
  const int numSlots = f.numSlots;
  double* acc = f.acc.data();
  double* y = f.result.data();
  for (int k = 0; k < numSlots; ++k) {
    if (f.dead[k]) continue;
    acc[k] = v[f.slotPos[k]] * f.slotSign[k];
    v[f.slotPos[k]] = 0.0;
  }
  int count = 0;
  for (int k = 0; k < numSlots; ++k) {
    double x = acc[k];
    acc[k] = 0.0;
    if (f.dead[k]) continue;
    if (k >= rank_) {  // appended column: pulled from the earlier slots' values (retired: 0)
      const int a = k - rank_;
      for (int t = f.colStart[a]; t < f.colStart[a + 1]; ++t) x -= f.colValue[t] * y[f.colSlot[t]];
    }
    if (x == 0.0) continue;
    x *= f.slotInvDiag[k];
    y[k] = x;
    if (k < rank_)
      for (int t = urStart_[k]; t < urStart_[k + 1]; ++t) acc[posStep_[urPos_[t]]] -= urVal_[t] * x;
    const int row = f.slotRow[k];
    w[row] = x;
    index[count++] = row;
  }
  std::fill(y, y + numSlots, 0.0);
  return count;
}

void BasisFactor::forrestTomlinReplace(const ColumnView& A, int enteringVar, double alphaPivot,
                                       int pivotPos) {
  if (!ft_.active) forrestTomlinStart();
  ForrestTomlinUpdates& f = ft_;
  const int kr = f.posSlot[pivotPos];
  const int targetRow = f.slotRow[kr];
  const int numSlots = f.numSlots;

  // 1. y = U⁻ᵀ e_kr (U without the signs: the multipliers do not depend on them); the row eta's
  // multipliers m_i = −y_i / y_kr eliminate row kr with the rows of the later slots.
  double* acc = f.acc.data();
  double* y = f.result.data();
  acc[kr] = 1.0;
  for (int k = kr; k < numSlots; ++k) {
    double x = acc[k];
    acc[k] = 0.0;
    if (f.dead[k]) continue;
    if (k >= rank_) {
      const int a = k - rank_;
      for (int t = f.colStart[a]; t < f.colStart[a + 1]; ++t) x -= f.colValue[t] * y[f.colSlot[t]];
    }
    if (x == 0.0) continue;
    x *= f.slotInvDiag[k];
    y[k] = x;
    if (k < rank_)
      for (int t = urStart_[k]; t < urStart_[k + 1]; ++t) acc[posStep_[urPos_[t]]] -= urVal_[t] * x;
  }
  const double ykr = y[kr];
  y[kr] = 0.0;
  f.rTarget.push_back(targetRow);
  for (int k = kr + 1; k < numSlots; ++k) {
    if (y[k] == 0.0) continue;
    f.rIndex.push_back(f.slotRow[k]);
    f.rValue.push_back(-y[k] / ykr);
    y[k] = 0.0;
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
    f.colSlot.push_back(f.rowSlot[i]);
    f.colValue.push_back(s[i]);
    s[i] = 0.0;
  }
  f.colStart.push_back(static_cast<int>(f.colSlot.size()));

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
  f.rowSlot[targetRow] = ns;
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
  openRowBatch_ = -1;
}

}  // namespace lp::detail
